#pragma once
// Forces and moments on boundary patches: pressure force sum p_f S_f rho and viscous
// (wall shear) force sum rho nu_eff,f (U_P - U_f)_t |S_f| / y_P, with S_f pointing out of
// the fluid (into the body); moments about a reference point; in body axes through the
// rotation R_BN (mesh axes -> body axes; identity when the mesh is built in body axes) and
// as coefficients F / (q A), M / (q A L), q = rho U^2 / 2.
#include <string>
#include <vector>

#include "cfd/numerics/fv_operators.hpp"
#include "cfd/numerics/incompressible_flow.hpp"
#include "cfd/numerics/moving_frame.hpp"

namespace freerun::cfd {

struct PatchForces {
  std::string patch;
  Vec3 pressure_N = Vec3::Zero(), viscous_N = Vec3::Zero();
  Vec3 pressure_moment_Nm = Vec3::Zero(), viscous_moment_Nm = Vec3::Zero();
  Vec3 total_N() const { return pressure_N + viscous_N; }
  Vec3 total_moment_Nm() const { return pressure_moment_Nm + viscous_moment_Nm; }
};

struct ForceReference {
  double rho = 1000;          ///< kg/m^3
  double speed = 1;           ///< m/s
  double area = 1;            ///< m^2
  double length = 1;          ///< m
  Vec3 point = Vec3::Zero();  ///< moment reference point, mesh axes, m
  Eigen::Matrix3d R_BM = Eigen::Matrix3d::Identity();  ///< mesh axes -> body axes
  /// Scale applied to the integrated force (a wedge of angle a: 2 pi / a).
  double scale = 1;
};

/// `frame` (may be null): the flow is solved in this moving frame (moving_frame.hpp, U the
/// earth-frame velocity) and the patch is a wall moving with it (the vehicle); the wall shear
/// then uses the velocity relative to the wall, U - u_frame(x), so that the wall's rigid
/// rotation adds no stress. Leave it null for a wall at rest in the earth frame.
PatchForces patch_forces(const FvMesh& fm, const FlowState& s, const std::vector<double>& nu_eff_faces, int patch,
                         const ForceReference& ref, const FrameState* frame = nullptr);

}  // namespace freerun::cfd
