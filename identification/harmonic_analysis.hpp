#pragma once
// Harmonic analysis of planar-motion-mechanism runs: the classical second route to the
// linear and added-mass derivatives (Gertler 1959, "The DTMB planar-motion-mechanism
// system"; Goodman 1960), reported beside the time-domain fit (coefficient_fit.hpp).
//
// In a PMM run the oscillating velocity is x(t) = x0 cos(omega t) (captive_test.hpp), its
// derivative x_dot = -x0 omega sin(omega t). Each force channel F'(t) (prime) over the last
// whole periods of the record is fitted by least squares with
//
//   F'(t) = F0 + sum_{h=1..H} (Fc_h cos(h omega t) + Fs_h sin(h omega t)),
//
// H harmonics (up to 20) so that the higher harmonics of the nonlinear terms do not leak
// into the first; the residual gives the noise level and the variance of Fc_1, Fs_1.
// The first harmonic of the term table's model is, exactly,
//
//   Fc_1 = c_lin x0' + (8 / 3 pi) c_nl x0'^2       (c_lin: u x term, c_nl: x |x| term)
//   Fs_1 = -c_acc x0' omega'                        (c_acc: the x_dot added-mass term)
//
// (the first Fourier coefficient of cos|cos| is 8/(3 pi)). With x0' = a omega/U for sway,
// heave, surge and a omega L/U for yaw, pitch, roll, omega' = omega L/U. The classical
// reduction: c_acc = -Fs_1/(x0' omega') from each run (weighted mean over the runs);
// c_lin and c_nl from the straight line Fc_1/x0' = c_lin + (8/3pi) c_nl x0' through the
// runs' amplitudes (weighted least squares; with one amplitude only the equivalent linear
// value c_lin + (8/3pi) c_nl x0' is available, and is reported as such). Pure surge:
// u'|u'| = (1 + x0' cos)^2 has first harmonic 2 x0', so Fc_1 = 2 X'u|u| x0'.
#include <span>
#include <string>
#include <vector>

#include "identification/captive_record.hpp"
#include "identification/coefficient_fit.hpp"

namespace freerun::identification {

struct HarmonicFit {
  double mean = 0.0;
  double in_phase = 0.0;        ///< Fc_1 (with cos(omega t))
  double quadrature = 0.0;      ///< Fs_1 (with sin(omega t))
  double var_in_phase = 0.0, var_quadrature = 0.0;
  double noise_sigma = 0.0;     ///< residual standard deviation of the H-harmonic fit
  int harmonics = 0;
  double cycles = 0.0;          ///< whole periods analysed
  std::size_t samples = 0;
};

/// Least-squares harmonic fit over the last whole periods of (t, y); throws
/// std::invalid_argument if less than one period is given.
HarmonicFit harmonic_fit(std::span<const double> t, std::span<const double> y, double omega,
                         int max_harmonics = 20);

/// One derived quantity: a linear combination sum w_j c_j of term coefficients.
struct HarmonicEstimate {
  std::vector<std::pair<std::size_t, double>> combination;  ///< (term, weight)
  std::string label;           ///< "Y'v", or "Y'v + 0.0849 Y'v|v| (equivalent linear, v0' = 0.1)"
  double value = 0.0, std_error = 0.0;
  std::vector<std::string> records;
  std::string method;
};

/// The reduction of one channel of one PMM run.
struct PmmChannel {
  std::string record;
  TestType type = TestType::pmm_pure_sway;
  int axis = 0;
  double amplitude_prime = 0.0;  ///< x0'
  double omega_prime = 0.0;
  HarmonicFit fit;
};

struct HarmonicRoute {
  std::vector<HarmonicEstimate> estimates;
  std::vector<PmmChannel> channels;
  std::vector<std::string> notes;
};

/// The classical reduction of every PMM record among `records` (others are ignored).
HarmonicRoute harmonic_route(const std::vector<CaptiveRecord>& records);

struct RouteComparison {
  std::string label;
  double harmonic = 0.0, harmonic_se = 0.0;
  double time_domain = 0.0, time_domain_se = 0.0;
  double difference = 0.0;   ///< harmonic - time domain
  double tolerance = 0.0;    ///< 2 sqrt(se_h^2 + se_t^2) + relative_floor |time domain| + 1e-9
  bool agree = true;
};

/// Compare each harmonic estimate with the time-domain fit's value of the same
/// combination (standard error from the fit's covariance). Disagreement beyond the
/// tolerance is flagged (agree = false). `relative_floor` covers the harmonic route's own
/// numerical error (finite samples per period), 1e-4 by default; an absolute 1e-9 (prime)
/// covers quantities that are zero.
std::vector<RouteComparison> compare_routes(const HarmonicRoute& h, const FitResult& fit,
                                            double relative_floor = 1e-4);

}  // namespace freerun::identification
