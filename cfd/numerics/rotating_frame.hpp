#pragma once
// A single rotating reference frame in the relative-velocity formulation (OpenFOAM's
// SRFSimpleFoam; Ferziger & Peric 2002 sec. 1.4): the whole domain turns at the constant
// rate Omega about the axis through x_0, the unknown is the velocity relative to the
// turning mesh, U_r = U - Omega x r (r = x - x_0, U the absolute velocity in the turning
// axes), and the momentum equation gains the Coriolis and centrifugal accelerations,
//
//   div(U_r U_r) = -grad p + div(nu_eff grad U_r) - 2 Omega x U_r - Omega x (Omega x r),
//   div U_r = 0,
//
// p the static (kinematic) pressure. The fluxes are those of U_r, so the solver runs
// without a frame (IncompressibleFlow::set_frame is not used): walls turning with the frame
// (blades, hub) have U_r = 0, walls at rest in the earth frame U_r = -Omega x r, and an
// inflow given in absolute velocity U enters as U - Omega x r (relative_velocity). The
// absolute-velocity form of the same rotation is moving_frame.hpp's FrameMotion with
// w_NM_M = Omega; both are exact for a steady rotation. The sources are explicit (with the
// latest U_r), which SIMPLE's under-relaxation carries.
#include "cfd/numerics/incompressible_flow.hpp"

namespace freerun::cfd {

struct RotatingFrame {
  Vec3 omega = Vec3::Zero();       ///< rad/s, Omega (axis and rate)
  Vec3 axis_point = Vec3::Zero();  ///< m, x_0
  /// U_r = U - Omega x (x - x_0), m/s.
  Vec3 relative_velocity(const Vec3& x, const Vec3& U_absolute) const {
    return U_absolute - omega.cross(x - axis_point);
  }
  /// U = U_r + Omega x (x - x_0), m/s.
  Vec3 absolute_velocity(const Vec3& x, const Vec3& U_relative) const {
    return U_relative + omega.cross(x - axis_point);
  }
};

/// The Coriolis and centrifugal accelerations, -2 Omega x U_r - Omega x (Omega x r), as an
/// explicit momentum source per cell.
class RotatingFrameSource final : public MomentumSource {
 public:
  explicit RotatingFrameSource(RotatingFrame frame) : frame_(frame) {}
  const RotatingFrame& frame() const { return frame_; }
  void add(const Mesh& mesh, const FlowState& state, std::vector<Vec3>& su, std::vector<double>& sp) const override;

 private:
  RotatingFrame frame_;
};

}  // namespace freerun::cfd
