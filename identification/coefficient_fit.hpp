#pragma once
// Identification of the hydrodynamic coefficients from captive records: a Ceres least-
// squares problem over all records jointly, on non-dimensional forces.
//
// Model (hydrodynamic_terms.hpp, prime system of prime_record.hpp): for record k, sample i
// and axis a,
//
//   F'_a(k, i) = sum_{j in S_a} c_j regressor_j(m'(k, i)) + e(k, i, a),
//
// S_a the terms of axis a in the model structure (term_selection.hpp). The residuals of
// record k on axis a are weighted by 1/sigma_ka, the noise level of that block, estimated
// from the residuals themselves (feasible generalised least squares: a first pass weighted
// by the blocks' force levels, then `reweight_passes` passes weighted by the residual RMS,
// shrunk towards the axis' pooled level for short blocks). One parameter block per axis;
// one Ceres residual block per record and axis, QR-compressed (R c - Q^T b: the same cost
// up to a constant, gradient and Gauss-Newton matrix as its samples, so the same solution
// and covariance at a fraction of the work), or one per sample with a robust loss (Ceres
// applies a loss per residual block). The problem is linear in c, so the Jacobian is the
// regressor matrix itself, given to Ceres analytically; coefficient_fit_test checks it
// against term_wrench() differentiated with ceres::Jet.
//
// Uncertainty: ceres::Covariance of the weighted problem at the solution, scaled by the
// residual variance of each axis, chi^2_a / (m_a - p_a) (with a robust loss Huber's
// sum psi^2 / (m_a - p_a) / mean(psi')^2, an approximation); standard errors and
// correlations follow. Identifiability is checked BEFORE the solve: a term of the
// structure that no record excites, or a set of terms whose weighted, column-normalised
// regressors are (nearly) linearly dependent in the given records, is reported by name
// with the test that would fix it, and the fit returns status not_identifiable.
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "freerun/coefficients.hpp"
#include "identification/captive_record.hpp"
#include "identification/prime_record.hpp"
#include "identification/term_selection.hpp"

namespace freerun::identification {

enum class Loss { none, huber, cauchy };

struct FitOptions {
  std::vector<std::string> add_terms;   ///< terms fitted even if not chosen
  std::vector<std::string> drop_terms;  ///< terms never fitted
  Loss loss = Loss::none;
  /// Robust-loss scale in units of the block's noise level sigma_ka (Huber 1.345 and
  /// Cauchy 2.385 give 95 % efficiency on Gaussian noise).
  double loss_scale = 0.0;              ///< 0: the default of the loss
  int reweight_passes = 2;              ///< FGLS passes after the first
  PlaneSet planes;                      ///< the vehicle's planes: core plane terms
  /// Terms the records do not excite are taken from this set, if it has them, instead of
  /// failing (marked "not identified" in the output); nullptr: none.
  const CoefficientSet* base = nullptr;
  /// A term is excited by a record when the RMS of its prime regressor exceeds this.
  double excitation_threshold = 1e-9;
  /// An eigenvalue of the column-normalised weighted Gram matrix of an axis below this is
  /// a collinearity (the fit is refused); below `weak_threshold` a warning.
  double collinearity_threshold = 1e-9;
  double weak_threshold = 1e-5;
  int max_iterations = 50;
  /// Without a robust loss, hand each record-axis block to Ceres QR-compressed (R c - Q^T b,
  /// p residuals instead of n: the same cost up to a constant, the same gradient and
  /// Gauss-Newton matrix, so the same solution and covariance); false gives Ceres every
  /// sample (the benchmark compares the two).
  bool compress_blocks = true;

  bool IsValid(std::string* error) const;
};

enum class FitStatus { converged, not_identifiable, no_convergence, covariance_failed };
std::string_view fit_status_name(FitStatus s);

struct IdentifiabilityIssue {
  enum class Kind { not_excited, collinear } kind = Kind::not_excited;
  std::vector<std::size_t> terms;  ///< term-table indices
  std::string advice;              ///< the test that would fix it
  std::string message;             ///< "N'r and Y'r are not excited: add ..."
};

struct TermEstimate {
  std::size_t term = 0;            ///< term-table index
  double value = 0.0;              ///< prime
  double std_error = 0.0;          ///< prime
  std::vector<std::string> records;  ///< records that excite it
};

struct RecordResidual {
  std::string record;
  TestType type = TestType::straight_tow;
  std::size_t samples = 0;
  std::array<double, 6> rms_prime{};   ///< residual RMS, prime
  std::array<double, 6> rms_si{};      ///< residual RMS, N or N m
  std::array<double, 6> force_rms_si{};///< RMS of the measured force, N or N m
  std::array<double, 6> sigma_prime{}; ///< weight 1/sigma used in the last pass
};

struct FitResult {
  FitStatus status = FitStatus::converged;
  std::string message;
  std::vector<TermEstimate> estimates;     ///< structure terms, term-table order
  Eigen::MatrixXd covariance;              ///< of the estimates, prime
  Eigen::MatrixXd correlation;
  std::vector<std::size_t> from_base;      ///< unexcited terms taken from the base set
  std::vector<IdentifiabilityIssue> issues;
  std::vector<std::string> warnings;
  std::vector<RecordResidual> residuals;
  std::array<double, 6> residual_variance{};  ///< chi^2_a / (m_a - p_a) of the weighted problem
  std::array<double, 6> min_eigenvalue{};     ///< of each axis' normalised Gram matrix
  std::size_t samples = 0;
  int reweight_passes = 0;                    ///< FGLS passes after the force-level pass
  std::size_t residual_count = 0;
  std::string ceres_report;                ///< BriefReport of the last solve
  int iterations = 0;
  double solve_seconds = 0.0, covariance_seconds = 0.0, total_seconds = 0.0;

  /// Measured and fitted prime forces per record (fitted samples), for plots.
  struct Series {
    std::vector<double> t;
    std::array<std::vector<double>, 6> measured, fitted;
  };
  std::vector<Series> series;

  bool ok() const { return status == FitStatus::converged; }
  const TermEstimate* estimate(std::string_view term_name) const;
};

/// Fit the records jointly. Records must share vehicle and reference length (InputError
/// otherwise). Failure to identify or converge is a status, not an exception.
FitResult fit_coefficients(const std::vector<CaptiveRecord>& records, const FitOptions& o = {});

/// The numerical uncertainty of the captive data (for example a CFD grid study's GCI) carried
/// into the fit's covariance. Each record's six force channels are taken to be uncertain by
/// `relative` of their value, systematically within the record (as a discretisation error
/// is) and independently between records and channels: `refits` refits of the records with
/// channel c of record r scaled by (1 + relative eps_rc), eps_rc ~ N(0, 1) (seeded), and the
/// sample covariance of the refitted estimates is added to the fit's (statistical)
/// covariance; standard errors and correlation follow. Refits that fail, or that fit
/// another set of terms, are left out and counted. Returns what was done, for provenance.
struct NumericalUncertainty {
  double relative = 0.0;  ///< of each force channel of each record
  int refits = 200;
  std::uint64_t seed = 1;
};
nlohmann::json add_numerical_uncertainty(FitResult& fit, const std::vector<CaptiveRecord>& records, const FitOptions& o,
                                         const NumericalUncertainty& u);

/// The fitted set as a coefficient file's content: value, standard error, source and
/// records of each fitted term; terms from the base set marked as such; the correlation
/// matrix and the fit summary under provenance.
CoefficientSet fitted_coefficients(const FitResult& fit, const std::vector<CaptiveRecord>& records,
                                   const FitOptions& o);

nlohmann::json fit_summary_json(const FitResult& fit);

}  // namespace freerun::identification
