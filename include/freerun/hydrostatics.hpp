#pragma once
// Hydrostatic restoring force and moment of a fully submerged body (Fossen 1994 eq. 2.168;
// Gertler & Hagen 1967): weight W = m g acts at the CG r_G, buoyancy B = rho g Vol at the
// CB r_B, both vertical in the earth frame. In body axes, with k_B = R_NB^T e_z,
//
//   F = (W - B) k_B,      M = r_G x (W k_B) - r_B x (B k_B).
#include "freerun/kinematics.hpp"

namespace freerun {

struct Hydrostatics {
  double weight = 0.0;       ///< W, N
  double buoyancy = 0.0;     ///< B, N
  Vec3 r_G = Vec3::Zero();   ///< m, body axes
  Vec3 r_B = Vec3::Zero();   ///< m, body axes

  /// Restoring wrench (X, Y, Z, K, M, N) in body axes for attitude R_NB.
  Vec6 wrench(const Mat3& R_NB) const {
    const Vec3 k_B = R_NB.transpose() * Vec3::UnitZ();
    Vec6 tau;
    tau.head<3>() = (weight - buoyancy) * k_B;
    tau.tail<3>() = r_G.cross(weight * k_B) - r_B.cross(buoyancy * k_B);
    return tau;
  }
};

}  // namespace freerun
