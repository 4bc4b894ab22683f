#pragma once
// One captive run as a complete OpenFOAM v1912 case (issue 8; openfoam-debian12.md):
//
//   constant/polyMesh        freerun's body-of-revolution mesh (cfd/revolution_mesher,
//                            written by cfd/mesh_io), mesh axes x aft from the nose, y
//                            starboard, z up: body axes are R_BM = diag(-1, 1, -1) of them
//   initial/                 U p k omega nut (copied to 0/ by run.sh before each run)
//   constant/                transportProperties, turbulenceProperties (kOmegaSST with
//                            wall functions valid at any y+, or laminar),
//                            dynamicMeshDict + motion.dat (PMM only), SRFProperties
//                            (rotating arm only)
//   system/                  controlDict with the `forces` function object about the
//                            reference point, fvSchemes, fvSolution, decomposeParDict
//   run.sh                   cleans the outputs of an earlier run, runs (serial, or
//                            decomposePar + mpirun -np N), writes freerun-status
//   case.json                the resolved configuration of the case and its id
//
// Static tests (straight tow, drift, incidence) are steady simpleFoam runs with the
// inflow at the drift and incidence angle: the fluid moves at -nu_lin past the body, in
// mesh axes U = (u, -v, w). PMM tests are pimpleFoam runs on a mesh moved as a solid body
// (solidBody motion solver, tabulated6DoFMotion: the pose of captive_path.hpp tabulated in
// motion.dat, rotation about the reference point) through a uniform stream U along the
// mesh x axis: the carriage frame. Rotating-arm tests are steady SRFSimpleFoam runs in
// the frame that turns with the arm (constant/SRFProperties: origin at the centre of the
// turn, axis and rpm from the body's angular velocity): the solved velocity is the
// relative one (Urel), the water far from the body is at rest in the earth frame
// (SRFFreestreamVelocity with UInf = 0, p = 0), and the hull is a wall at rest in the
// turning frame. Every number in the dictionaries is a literal (this build cannot run
// #codeStream). Plane deflections need the appended geometry of snappy_mesh.hpp
// (checked by unsupported_reason()).
#include <nlohmann/json.hpp>
#include <string>

#include "cfd/mesh/mesh.hpp"
#include "cfd/openfoam/snappy_mesh.hpp"
#include "identification/captive_test.hpp"

namespace freerun::cfd::openfoam {

/// OpenFOAM numerics of a campaign. Defaults as listed; the values used are written to
/// every case.json and record sidecar.
struct FoamNumerics {
  int steady_iterations = 2000;        ///< simpleFoam iterations at most
  double residual_p = 1e-5;            ///< residualControl: stop when all initial residuals fall below
  double residual_U = 1e-6, residual_turbulence = 1e-6;
  int force_window = 100;              ///< steady: iterations over which the force must have settled
  double force_tolerance = 1e-3;       ///< steady: max |F_i - F_end| / |F_end| over the window
  int steps_per_sample = 2;            ///< transient: time steps per record sample
  /// transient: simpleFoam iterations of the straight tow at the run's speed (a precursor
  /// case in precursor/, mapped onto the start by mapFields) before the PMM motion; 0: an
  /// impulsive start from the uniform inflow
  int steady_start_iterations = 0;
  int outer_correctors = 2, correctors = 2;  ///< PIMPLE
  /// PIMPLE under-relaxation of the outer correctors but the last (which is never relaxed);
  /// 1: none
  double pimple_relaxation_U = 1.0, pimple_relaxation_p = 1.0, pimple_relaxation_turbulence = 1.0;
  /// simpleFoam: SIMPLEC (consistent yes, the default) or SIMPLE, and its relaxation
  /// factors; a pressure factor of 1 leaves the pressure field unrelaxed (SIMPLEC's setting)
  bool simple_consistent = true;
  double simple_relaxation_U = 0.9, simple_relaxation_p = 1.0, simple_relaxation_turbulence = 0.7;
  int nonorthogonal_correctors = 1;
  double turbulence_intensity = 0.001; ///< inflow I: k = 1.5 (I U)^2
  double viscosity_ratio = 1.0;        ///< inflow nu_t / nu: omega = k / (ratio nu)
  double kinematic_viscosity = 1.004e-6;  ///< m^2/s
  std::string turbulence_model = "kOmegaSST";  ///< kOmegaSST | laminar
  /// gradSchemes default: "Gauss linear", "leastSquares", or either limited
  /// ("cellLimited Gauss linear 1", "cellLimited leastSquares 1", Barth-Jespersen-like as
  /// the native solver's limited least squares)
  std::string grad_scheme = "Gauss linear";
  nlohmann::json to_json() const;
};

/// Read an "openfoam_settings" JSON file: any of the FoamNumerics members by name (SI;
/// kinematic_viscosity_m2ps), unknown keys are errors. Throws InputError.
FoamNumerics read_foam_numerics(const std::string& file);

struct FoamCase {
  identification::CaptiveRun run;
  double density = 0;                 ///< kg/m^3 (rhoInf of the forces)
  Vec3 reference_point_mesh = Vec3::Zero();  ///< m, mesh axes
  bool wedge = false;                 ///< axisymmetric wedge mesh
  double wedge_angle = 0;             ///< rad
  std::string mesh_label;             ///< e.g. "suboff-coarse-wedge"
  int cells = 0;
  int np = 1;
  FoamNumerics numerics;
  /// Appended geometry meshed by snappyHexMesh in run.sh (snappy_mesh.hpp), or null for
  /// freerun's revolution mesh; then the level shift of --level and the stern planes'
  /// deflections (suboff_plane_names() order, rad, from the vehicle's mixing).
  const SnappyMeshSpec* snappy = nullptr;
  int level_shift = 0;
  std::array<double, 4> plane_deflection{0, 0, 0, 0};
  /// Wall patches: "hull", or the snappy parts. Each gets a forces function object of
  /// its own (forces_<patch>) beside the total (forces).
  std::vector<std::string> walls() const { return snappy ? snappy->wall_patches() : std::vector<std::string>{"hull"}; }

  bool transient() const { return identification::is_pmm(run.type); }
  bool rotating() const { return run.type == identification::TestType::rotating_arm; }
  /// Time steps of a transient run (s) and its end time; a steady run's "time" is the iteration.
  double delta_t() const { return transient() ? run.sample_interval / numerics.steps_per_sample : 1.0; }
  double end_time() const;
  /// Freestream velocity in mesh axes, m/s.
  Vec3 inflow_mesh() const;
  std::string solver() const { return transient() ? "pimpleFoam" : rotating() ? "SRFSimpleFoam" : "simpleFoam"; }
  /// The solved velocity: U, or the velocity relative to the turning frame (Urel).
  std::string velocity_field() const { return rotating() ? "Urel" : "U"; }
  /// Rotating arm: the body's angular velocity (rad/s) and the centre of the turn (m), in
  /// mesh axes. The centre c is where the reference point P moves at nu_lin under the
  /// rotation Omega: c = P + Omega x nu_lin / |Omega|^2 (nu_lin normal to Omega).
  Vec3 arm_rotation_mesh() const;
  Vec3 arm_centre_mesh() const;
};

/// "" if the backend can run this test, else why not (plane deflections need an appended
/// snappy mesh with stern planes: `appended_planes`).
std::string unsupported_reason(const identification::CaptiveRun& run, bool appended_planes = false);
/// Whether the run needs a full-revolution mesh (anything but a straight tow without planes).
bool needs_full_mesh(const identification::CaptiveRun& run);

/// Body axes from mesh axes: R_BM = diag(-1, 1, -1) (x aft, z up in the mesh).
Mat3 R_BM();

/// Write the case into `dir` (created; the polyMesh is copied from `polymesh_dir`, or, with
/// c.snappy, the surfaces and meshing dictionaries are written and run.sh meshes).
/// Returns the case id (a hash of every file written), also stored in case.json and run.sh.
std::string write_foam_case(const FoamCase& c, const std::string& polymesh_dir, const std::string& dir,
                            const nlohmann::json& provenance);

}  // namespace freerun::cfd::openfoam
