#pragma once
// Linearised horizontal-plane (sway-yaw) analysis of a coefficient set (Gertler & Hagen
// 1967; Feldman 1995; Renilson 2015 ch. 4): about straight-ahead motion at speed u,
//
//   (m' - Y'vdot) v' + (m'x'G - Y'rdot) r'  = Y'v v' + (Y'r - m') r' + Y'dr dr     (dots: d/dt')
//   (m'x'G - N'vdot) v' + (I'z - N'rdot) r' = N'v v' + (N'r - m'x'G) r' + N'dr dr
//
// with v' = v/u, r' = r L/u. The steady turn solves the right-hand sides for zero; the
// straight-line (dynamic) stability index is
//
//   G_h = 1 - N'v (Y'r - m') / (Y'v (N'r - m'x'G)),
//
// positive for a directionally stable vehicle (the determinant of the damping matrix has
// the sign of G_h when Y'v < 0 and N'r - m'x'G < 0).
#include <array>
#include <complex>

#include "freerun/coefficients.hpp"
#include "freerun/vehicle.hpp"

namespace freerun::rom {

struct SwayYawModel {
  double m = 0, xG = 0, Iz = 0;  ///< prime mass, CG position, inertia
  double Yv = 0, Yr = 0, Yvdot = 0, Yrdot = 0, Ydr = 0;
  double Nv = 0, Nr = 0, Nvdot = 0, Nrdot = 0, Ndr = 0;
};

SwayYawModel sway_yaw_model(const Vehicle& v, const CoefficientSet& c);

struct SteadyTurn {
  double v_prime = 0, r_prime = 0;  ///< v/u and r L/u
  double drift = 0;                 ///< beta = atan(-v/u), rad
};

SteadyTurn linear_steady_turn(const SwayYawModel& s, double delta_r);
double stability_index_Gh(const SwayYawModel& s);
/// Eigenvalues (per unit non-dimensional time L/u) of the free sway-yaw motion.
std::array<std::complex<double>, 2> sway_yaw_eigenvalues(const SwayYawModel& s);

}  // namespace freerun::rom
