#pragma once
// Forces and moments on boundary patches: pressure force sum p_f S_f rho and viscous
// (wall shear) force sum rho nu_eff,f (U_P - U_f)_t |S_f| / y_P, with S_f pointing out of
// the fluid (into the body); moments about a reference point; in body axes through the
// rotation R_BN (mesh axes -> body axes; identity when the mesh is built in body axes) and
// as coefficients F / (q A), M / (q A L), q = rho U^2 / 2.
//
// On a wedge mesh (one sector of an axisymmetric flow) the forces are those of the full
// revolution: the sector's force and moment summed over every sector of the turn, which
// keeps N times the component along the axis and cancels the rest (Sum_k R_k = N a a^T
// for the rotations R_k by the sector angle about the axis a). So the axial force and the
// rolling moment about the axis survive; the sector's radial force (which, multiplied by
// N, read as a side force of about 1.5 kN on the straight-ahead SUBOFF) and the moments it
// makes do not. Moments about a reference point off the axis take the full body's axial
// force at the axis.
#include <optional>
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

/// One sector of a body of revolution: the axis (the wedge planes' intersection) and the
/// number of sectors in a full turn (2 pi / wedge angle).
struct WedgeSector {
  Vec3 axis_point = Vec3::Zero(), axis = Vec3::UnitX();
  double sectors = 1;
  /// The full revolution's force and moment (about `ref_point`) from the sector's (mesh axes).
  void revolve(const Vec3& ref_point, Vec3& force, Vec3& moment) const;
};
/// The sector of a mesh with two wedge patches; none otherwise.
std::optional<WedgeSector> wedge_sector(const Mesh& m);

struct ForceReference {
  double rho = 1000;          ///< kg/m^3
  double speed = 1;           ///< m/s
  double area = 1;            ///< m^2
  double length = 1;          ///< m
  Vec3 point = Vec3::Zero();  ///< moment reference point, mesh axes, m
  Eigen::Matrix3d R_BM = Eigen::Matrix3d::Identity();  ///< mesh axes -> body axes
  /// A wedge mesh: forces and moments are reported for the full revolution (see above).
  std::optional<WedgeSector> wedge;
};

/// `frame` (may be null): the flow is solved in this moving frame (moving_frame.hpp, U the
/// earth-frame velocity) and the patch is a wall moving with it (the vehicle); the wall shear
/// then uses the velocity relative to the wall, U - u_frame(x), so that the wall's rigid
/// rotation adds no stress. Leave it null for a wall at rest in the earth frame.
PatchForces patch_forces(const FvMesh& fm, const FlowState& s, const std::vector<double>& nu_eff_faces, int patch,
                         const ForceReference& ref, const FrameState* frame = nullptr);

/// Thrust and torque of one patch of a propeller (a blade, the hub), for the whole wheel:
/// with the passage of one blade of Z (cyclic sides), the patch forces are those of
/// `ForceReference::wedge` with sectors = Z (the axial force and the moment about the axis
/// times Z). Thrust T = F . e_T, e_T the direction the propeller pushes (against the
/// inflow); torque Q = -M . e_Omega about the axis, e_Omega the rotation's direction: the
/// torque the shaft supplies, positive for a propeller working.
struct PropellerLoads {
  std::string patch;
  double thrust_N = 0, torque_Nm = 0;
  double viscous_thrust_N = 0, viscous_torque_Nm = 0;  ///< the friction parts
};
/// `forces` from patch_forces with the moment reference point on the axis.
PropellerLoads propeller_loads(const PatchForces& forces, const Vec3& thrust_direction, const Vec3& rotation_axis);

/// Open-water coefficients K_T = T / (rho n^2 D^4), K_Q = Q / (rho n^2 D^5), advance ratio
/// J = V_A / (n D) and efficiency eta_0 = J K_T / (2 pi K_Q).
struct OpenWaterPoint {
  double J = 0, KT = 0, KQ = 0, eta0 = 0;
};
OpenWaterPoint open_water_point(double thrust_N, double torque_Nm, double rho, double n_rps, double D_m,
                                double V_A_m_s);

}  // namespace freerun::cfd
