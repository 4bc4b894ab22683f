#pragma once
// Six-DOF rigid-body dynamics about a body reference point O that need not be the CG
// (Fossen 1994 eq. 2.92-2.103; Gertler & Hagen 1967, left-hand sides):
//
//   m (v_dot + w x v + w_dot x r_G + w x (w x r_G))        = F
//   I_O w_dot + w x (I_O w) + m r_G x (v_dot + w x v)       = M_O
//
// written M_RB nu_dot + c_RB(nu) = tau, with nu = (v, w) in body axes.
#include "freerun/kinematics.hpp"

namespace freerun {

struct MassProperties {
  double mass = 0.0;          ///< kg
  Vec3 r_G = Vec3::Zero();    ///< CG relative to the body origin, body axes, m
  Mat3 I_O = Mat3::Zero();    ///< inertia tensor about the body origin, body axes, kg m^2
};

/// Inertia about the origin from the inertia about the CG (parallel-axis theorem).
Mat3 inertia_about_origin(const Mat3& I_G, double mass, const Vec3& r_G);

/// M_RB, the 6x6 rigid-body mass matrix about the origin.
Mat6 rigid_body_mass_matrix(const MassProperties& mp);

/// c_RB(nu): the Coriolis and centripetal terms of the left-hand side.
Vec6 rigid_body_coriolis(const MassProperties& mp, const Vec6& nu);

/// Kinetic energy 1/2 nu^T M nu.
double kinetic_energy(const Mat6& M, const Vec6& nu);

/// Linear and angular momentum about the origin, expressed in body axes: M_RB nu.
inline Vec6 body_momentum(const Mat6& M, const Vec6& nu) { return M * nu; }

}  // namespace freerun
