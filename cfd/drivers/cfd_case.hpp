#pragma once
// A CFD case file ("freerun": "cfd_case"; cases/suboff/cfd-*.json): mesh, fluid, speed,
// turbulence model, boundary conditions per patch, schemes, linear solvers, SIMPLE or
// PIMPLE controls, force reference and outputs. Numerically important choices have no
// default: a missing scheme, tolerance, relaxation factor, iteration count or time step is
// an InputError naming the file and JSON path, as is an unknown scheme or a mesh patch
// without a boundary condition. Physical boundary types and what they set:
//   velocity_inlet   U = U_inf, k, omega from intensity and viscosity ratio; p zero gradient
//   pressure_outlet  p = 0; U, k, omega inlet-outlet (zero gradient on outflow)
//   far_field        as pressure_outlet with U_inf on inflow faces
//   freestream       OpenFOAM's freestreamVelocity / freestreamPressure: where the free
//                    stream (relative to the mesh) enters, U = U_inf and p zero gradient;
//                    elsewhere, tangent faces included, U zero gradient and p = 0; k and
//                    omega inlet-outlet. The switch follows the free stream, not the face
//                    flux, so it does not flip on a far-field cylinder (field.hpp)
//   no_slip_wall     U = 0; p zero gradient; k and omega by the SST wall treatment, the
//                    optional key turbulence.wall_treatment (sst_model.hpp; automatic if absent);
//                    SSGLRR-omega: R_ij = 0 and Menter's omega (ssg_lrr_model.hpp; "standard" only)
//   slip / symmetry / wedge   symmetry condition for every field
//   cyclic           the two sides of a rotationally periodic sector (one blade passage):
//                    every field coupled across the pair named by the `cyclic` block
//                    (cyclic_pairing.hpp), forces reported for the whole wheel
// An optional `rotating_frame` (axis, axis_point, rpm) solves the relative velocity of
// rotating_frame.hpp: the flow speed and direction are the absolute inflow, converted to
// U_r = U - Omega x r on every boundary face and in the initial field; walls turn with the
// frame (U_r = 0: blades and hub).
#include <optional>
#include <string>
#include <vector>

#include "cfd/numerics/fv_operators.hpp"
#include "cfd/numerics/incompressible_flow.hpp"
#include "cfd/mesh/mesh.hpp"
#include "cfd/mesh/mesh_quality.hpp"
#include "nlohmann/json.hpp"

namespace freerun::cfd {

enum class PhysicalBc { velocity_inlet, pressure_outlet, far_field, freestream, no_slip_wall, slip, symmetry, wedge, cyclic };

struct CfdCase {
  std::string file;
  nlohmann::json resolved;  ///< the case as read, with paths resolved (for sidecars)
  // mesh
  std::string mesh_kind;    ///< generate | polymesh | gmsh | plot3d
  std::string mesh_path;    ///< resolved path
  std::string mesh_level;   ///< generate only
  QualityLimits quality_limits;  ///< mesh/max_non_orthogonality_deg, max_skewness, max_boundary_skewness
  std::string mesh_layout;  ///< plot3d only: the patches (tmr_flat_plate)
  // fluid and flow
  double rho = 0, nu = 0, speed = 0;
  Vec3 flow_direction = Vec3::UnitX();  ///< mesh axes
  std::string turbulence;               ///< laminar | kOmegaSST | SSGLRR-omega (ssg_lrr_model.hpp)
  double turbulence_intensity = 0, viscosity_ratio = 0;
  /// turbulence.wall_treatment: cell_blended | standard | sublayer_corrected | automatic (sst_model.hpp)
  std::string wall_treatment = "automatic";
  std::string initial_field;  ///< uniform | potential (potentialFoam-like, see IncompressibleFlow)
  std::vector<std::pair<std::string, PhysicalBc>> boundaries;
  // numerics
  FlowSettings flow;
  ConvectionScheme div_turbulence = ConvectionScheme::upwind;
  GradientSettings grad_turbulence;
  LinearSolverSettings turbulence_solver;
  double alpha_turbulence = 0;
  bool transient = false;
  int iterations = 0;          ///< SIMPLE iterations (steady) or time steps (transient)
  double residual_tolerance = 0, force_tolerance = 0;
  int force_window = 0;
  // forces
  std::vector<std::string> force_patches;
  Vec3 reference_point = Vec3::Zero();
  double reference_area = 0, reference_length = 0;
  std::string mesh_axes;  ///< body (identity) | x_aft (x from the nose aft, body x forward)
  // boundary-layer trip wire (optional; trip_wire.hpp): the model's wire, as a momentum sink
  struct TripWireInput {
    std::string patch;
    Vec3 position = Vec3::Zero();  ///< a point of the wire's plane (normal: the flow direction), mesh axes
    double diameter = 0, drag_coefficient = 0;
  };
  std::optional<TripWireInput> trip_wire;
  // rotationally periodic sides (optional): side_b is side_a turned by 2 pi / sectors about the axis
  struct CyclicInput {
    std::string patch_a, patch_b;
    Vec3 axis = Vec3::UnitX();     ///< unit vector, mesh axes
    Vec3 axis_point = Vec3::Zero();  ///< m, mesh axes
    int sectors = 0;               ///< Z: the angle is 2 pi / Z
  };
  std::optional<CyclicInput> cyclic;
  // a rotating frame for the whole domain (optional; rotating_frame.hpp)
  struct RotatingFrameInput {
    Vec3 axis = Vec3::UnitX();     ///< unit vector of the rotation (right-hand rule), mesh axes
    Vec3 axis_point = Vec3::Zero();  ///< m
    double rpm = 0;                ///< revolutions per minute, > 0
    Vec3 omega() const { return axis * (rpm * 2 * 3.14159265358979323846 / 60); }
  };
  std::optional<RotatingFrameInput> rotating_frame;
  // output
  std::string output_dir;
  int checkpoint_interval = 0, progress_interval = 0;
  bool write_vtk = false;
};

CfdCase read_cfd_case(const std::string& file);
/// Check the case against its mesh: the mesh within the case's quality limits
/// (require_mesh_quality), every patch has a boundary condition, every named boundary
/// exists, force patches exist. Throws InputError.
void check_case_against_mesh(const CfdCase& c, const Mesh& m);
/// Load or generate the case's mesh.
Mesh load_case_mesh(const CfdCase& c);
/// The captive and free-run drivers' limits on a case (file `case_path`): no trip wire, SST or
/// laminar (their checkpoints carry SST's fields), no cyclic sides and no rotating frame.
/// InputError otherwise.
void require_moving_body_case(const std::string& case_path, const CfdCase& c);
/// Pair and couple the case's cyclic sides on `m` (couple_cyclic); nothing without /cyclic.
/// A missing patch or a face without a partner is an InputError naming the case.
void couple_case_cyclic(const CfdCase& c, Mesh& m);
/// Rotation from mesh axes to body axes for the case's mesh_axes (x_aft: x from the nose
/// aft, so body x = -mesh x, y = y, z = -z; body: identity).
Eigen::Matrix3d mesh_to_body(const CfdCase& c);

}  // namespace freerun::cfd
