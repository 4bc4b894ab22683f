#pragma once
// Virtual captive runs on the fast model: a captive programme (identification/
// captive_programme.hpp) run with the coefficient force model instead of a towing tank or
// the CFD solver. Each run's prescribed motion (identification/captive_test.hpp) gives nu,
// nu_dot and the plane angles at every sample; the record holds the hydrodynamic wrench of
// the term table about the reference point,
//
//   tau = f(nu, delta, eta) - M_A nu_dot          (CoefficientForceModel::wrench)
//
// i.e. what a tank balance reads after the inertia and weight tare: rigid-body inertia
// and hydrostatics are not in the record, the hydrodynamic inertia -M_A nu_dot is. No
// propeller runs (rpm 0); the term table's propulsion-ratio terms act through eta.
//
// Optional measurement noise, Gaussian, independent from sample to sample and channel to
// channel, seeded (std::mt19937_64, so a seed gives the same records on every run):
//   reference "programme" (default): sigma_a = fraction x RMS over every sample of every
//     record of the true channel a (X, Y, Z in N; K, M, N in N m): a balance whose noise
//     is a fixed fraction of the campaign's load range on each channel;
//   reference "record": sigma_ka = fraction x RMS of channel a over record k alone. A
//     channel that carries no load in a test (Y in a straight tow) then has no noise and
//     pins the terms it sees, which makes that definition unsuitable for checking the
//     fit's uncertainty; it is offered for comparison.
#include <cstdint>
#include <string>
#include <vector>

#include "freerun/coefficients.hpp"
#include "identification/captive_programme.hpp"
#include "identification/captive_record.hpp"

namespace freerun::rom {

struct CaptiveNoise {
  enum class Reference { programme, record };
  double fraction = 0.0;          ///< sigma / RMS force; 0: no noise
  Reference reference = Reference::programme;
  std::uint64_t seed = 1;
  bool IsValid(std::string* error) const;
};

/// Run every test of the programme; records named after the runs. The coefficient set's
/// reference length must be the programme's (InputError otherwise).
std::vector<identification::CaptiveRecord> run_virtual_captive(
    const identification::CaptiveProgramme& programme, const CoefficientSet& coefficients,
    const CaptiveNoise& noise = {}, const std::string& coefficients_file = "");

/// Description of the noise model, for sidecars and reports.
nlohmann::json to_json(const CaptiveNoise& n);

}  // namespace freerun::rom
