#pragma once
// A captive record in the Gertler & Hagen (1967) prime system (physics.md section 1), the
// form the fit works in. With U the record's speed (constant over the record: the carriage
// speed) and L its reference length:
//
//   u' = u/U, v' = v/U, w' = w/U           p' = p L/U, q' = q L/U, r' = r L/U
//   u_dot' = u_dot L/U^2 (v, w likewise)    p_dot' = p_dot L^2/U^2 (q, r likewise)
//   X' = X / ((rho/2) L^2 U^2) (Y, Z)       K' = K / ((rho/2) L^3 U^2) (M, N)
//
// Because every regressor of the term table is of degree 2 in speed, the prime force is
// exactly sum_i c_i regressor_i(prime variables) for ANY constant U, whatever the
// instantaneous total speed: using the record's nominal U keeps the fit linear in c and
// exact (hydrodynamic_terms.hpp).
#include <array>
#include <vector>

#include "freerun/hydrodynamic_terms.hpp"
#include "identification/captive_record.hpp"

namespace freerun::identification {

struct PrimeRecord {
  const CaptiveRecord* record = nullptr;
  std::vector<double> t;                         ///< s, fitted samples only
  std::vector<MotionVariables<double>> motion;   ///< prime
  std::vector<std::array<double, 6>> force;      ///< prime X'..N'
  double force_scale = 1.0;   ///< (rho/2) L^2 U^2, N per unit X'
  double moment_scale = 1.0;  ///< (rho/2) L^3 U^2, N m per unit K'
  double axis_scale(int axis) const { return axis < 3 ? force_scale : moment_scale; }
  std::size_t size() const { return t.size(); }
};

MotionVariables<double> prime_motion(const CaptiveSample& s, double U, double L);

/// The fitted samples (after the settling time) of a record, in prime form.
PrimeRecord to_prime(const CaptiveRecord& r);

}  // namespace freerun::identification
