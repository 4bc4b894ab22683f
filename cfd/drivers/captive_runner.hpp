#pragma once
// Captive CFD campaign, native engine (issue 5): every run of a captive programme
// (identification/captive_programme.hpp, the programme file of `freerun captive --model
// rom`) solved by the URANS solver around the vehicle in its prescribed motion
// (identification::prescribed_motion, the one definition of each test's motion, and
// cfd/numerics/moving_frame.hpp), one identification-ready record per run
// (identification/captive_record.hpp, the format of rom/virtual_captive.hpp).
//
// The wrench of a record is the pressure and viscous force and moment on the case's force
// patches about the programme's reference point, in body axes: hydrodynamic only, as the
// records require (no gravity in the solver, no rigid-body inertia), including the
// hydrodynamic inertia of accelerated runs.
//
//  static tests (straight tow, drift, incidence, rotating arm, plane sweeps): the motion is
//    constant in the body frame, so the run is a steady SIMPLE solution in the moving frame
//    to the case's convergence criteria (residuals or force change over a window); every
//    sample of the record holds that wrench (the settled value of a tank run). A run that
//    reaches the iteration limit unconverged, or diverges, writes no record.
//  initial field: the case's "initial_field": "uniform" (fluid at rest) or "potential" (the
//    potential flow round the vehicle in its motion at t = 0, solved in the frame-relative
//    velocity; IncompressibleFlow::potential_initialise).
//  PMM tests: PIMPLE from the initial field (an impulsive start at t = 0), or with
//    pmm.steady_start_iterations > 0 from the steady flow of the motion at t = 0 (SIMPLE
//    with the case's steady numerics in the frame frozen at t = 0: u = U and the
//    oscillating velocity at its amplitude, every PMM acceleration being zero then), through
//    the record's settling time and duration with dt = period / steps_per_period; the wrench
//    after every step, record samples by linear interpolation in time (exact when
//    steps_per_period is a multiple of the samples per period; the t = 0 sample takes the
//    first step's value). The first-harmonic amplitude of every channel over each recorded
//    cycle is in the sidecar (producer.cycles), with the relative change between the last
//    two cycles, to show whether the last cycles repeat.
//
// Campaign bookkeeping in the output directory:
//   <name>.csv, <name>.json  the record, written (atomically) once the run is complete;
//   runs/<name>/checkpoint.bin  complete solver state plus the wrench history so far,
//                            every checkpoint_interval iterations or steps (written to a
//                            temporary file and renamed); removed when the record is written;
//   runs/<name>/history.csv  wrench (and residuals) of every iteration or step;
//   campaign.json            resolved settings, freerun version, per-run status and times.
// Each run has a key (content hash of the resolved case, the mesh input, the PMM numerics
// and the run's programme entry): a run whose record carries the same key is skipped, a run
// with a checkpoint of the same key resumes from it (bit for bit the run that was
// interrupted), anything else starts afresh. Runs go side by side on `parallel_runs`
// threads, each with `threads_per_run` OpenMP threads; progress of the whole campaign
// (runs done, time per run, time left) is printed as runs finish.
//
// Settings file ("freerun": "cfd_captive"):
//   {"freerun": "cfd_captive",
//    "case": "cfd-captive-case.json",          a cfd_case (cfd_case.hpp): mesh, fluid,
//                                              turbulence, boundaries, schemes (ddt
//                                              steady), solvers, simple controls, forces;
//                                              its flow speed and direction and its output
//                                              block are not used (each run has its own)
//    "pmm": {"ddt": "bdf2", "steps_per_period": 96, "outer_correctors": 3,
//            "pressure_correctors": 2, "relaxation_U": 0.9, "relaxation_p": 0.5,
//            "relaxation_turbulence": 0.9,    (relaxation of the non-final outer iterations)
//            "steady_start_iterations": 600}}  (optional; absent or 0: impulsive start)
//   optional "planes": control planes as actuator surfaces (cfd/models/actuator_surface.hpp), each
//    {"name", "root_m": [x, y, z] (hinge root, body axes from the reference point),
//     "spanwise_direction": [..], "span_m", "root_chord_m", "tip_chord_m", "hinge_fraction",
//     "thickness_m", "aspect_ratio_factor", "cd0", "oswald", "alpha_stall_deg",
//     "alpha_width_deg", "strips", "mixing": {"rudder": a, "sternplane": b, "sailplane": c}}
//    with the plane's deflection a delta_r + b delta_s + c delta_b from the run's effective
//    angles (an X stern: physics.md 4; a cruciform stern: one coefficient +-1). The planes'
//    loads are updated from the flow before every iteration or step (explicit, lagged by
//    one iteration or step), their force and moment about the reference point are added to
//    the record's wrench, and each plane's force is reported (history.csv columns
//    <plane>_X_N ..., sidecar producer.planes).
//   optional "propeller": the body-force propeller (cfd/models/actuator_disk.hpp) at a fixed rpm in
//    every run: {"position_m": [x, y, z] (disk centre, body axes from the reference point),
//    "diameter_m", "hub_radius_m", "disk_thickness_m", "rotation": "right" | "left",
//    "inflow_offset_m" (0: 0.1 D), "rpm", "curves": {as a vehicle's propeller curves}};
//    thrust along body +x. T and Q from K_T(J), K_Q(J) with J from the mean inflow relative
//    to the vehicle on the plane ahead of the disk, updated before every iteration or step;
//    the thrust and the torque reaction (-Q about the axis for a right-handed propeller) are
//    added to the wrench (a tank balance on a self-propelled model reads them too) and the
//    record's rpm column holds the rpm; producer.propeller has T, Q, J of the last iteration
//    or step. No self-propulsion-point search in the runner.
// The case's force reference point must be the programme's (for mesh_axes x_aft, a mesh
// with the nose at x = 0: x = aft of nose, y = offset y, z = -offset z); its density must
// be the programme's water density; the mesh must be a full 3-D mesh (no wedge).
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cfd/models/actuator_disk.hpp"
#include "cfd/models/actuator_surface.hpp"
#include "cfd/drivers/captive_options.hpp"
#include "cfd/drivers/cfd_case.hpp"
#include "cfd/numerics/moving_frame.hpp"
#include "identification/captive_programme.hpp"
#include "identification/captive_test.hpp"

namespace freerun::cfd {

struct CaptivePmmNumerics {
  DdtScheme ddt = DdtScheme::bdf2;
  int steps_per_period = 0;
  int outer_correctors = 0, pressure_correctors = 0;
  double alpha_U = 0, alpha_p = 0, alpha_turbulence = 0;  ///< non-final outer iterations
  /// SIMPLE iterations of the steady start (0: the time steps start from the case's
  /// initial field, an impulsive start)
  int steady_start_iterations = 0;
};

/// A control plane and its share of the effective angles.
struct CaptivePlane {
  LiftingPlane plane;                       ///< body axes about the reference point
  double rudder = 0, sternplane = 0, sailplane = 0;  ///< deflection = rudder delta_r + ...
};

/// A propeller running at fixed rpm in every run.
struct CaptivePropeller {
  ActuatorDiskGeometry disk;  ///< centre in body axes about the reference point, axis +x body
  double diameter = 0, rpm = 0;
  std::shared_ptr<const PropellerCurves> curves;
};

struct CaptiveCfdSettings {
  std::string file;        ///< the settings file ("" when built in memory)
  CfdCase flow_case;       ///< mesh and numerics
  CaptivePmmNumerics pmm;
  std::vector<CaptivePlane> planes;  ///< actuator-surface control planes
  std::optional<CaptivePropeller> propeller;
  nlohmann::json resolved; ///< the settings as read, with the case resolved
};

/// Read a "cfd_captive" settings file and its case; InputError naming file and key.
CaptiveCfdSettings read_captive_cfd_settings(const std::string& file);

struct CaptiveRunOptions {
  std::string output_dir;
  int parallel_runs = 1;             ///< runs side by side
  int threads_per_run = 1;           ///< OpenMP threads of each run
  std::vector<std::string> only;     ///< run names to run (empty: every run)
  bool quiet = false;                ///< no progress lines
  int stop_after = -1;               ///< stop each run after this many iterations/steps, checkpointed (interruption tests)
  /// Mesh override (the engine-neutral CLI options): a body-of-revolution mesh spec
  /// ("cfd_mesh") at `mesh_level`, made a full revolution of `cells_theta` sectors (at the
  /// medium level) if it is a wedge; "" = the case's mesh.
  std::string mesh_spec, mesh_level = "medium";
  int cells_theta = 24;
  bool IsValid(std::string* error) const;
};

enum class CaptiveRunStatus { done, skipped, stopped, failed };
std::string to_string(CaptiveRunStatus s);

struct CaptiveRunReport {
  std::string name;
  CaptiveRunStatus status = CaptiveRunStatus::failed;
  std::string message;
  double wall_time_s = 0;  ///< wall time of the run in this process
  int iterations = 0;      ///< SIMPLE iterations or PIMPLE steps at the end
  bool resumed = false;    ///< continued from a checkpoint
  std::string record;      ///< sidecar path (done or skipped)
};

struct CaptiveCampaignSummary {
  std::vector<CaptiveRunReport> runs;
  double wall_time_s = 0;
  int count(CaptiveRunStatus s) const;
};

/// The mesh-frame motion of a prescribed body motion: nu = (u, v, w, p, q, r) of the
/// reference point in body axes, R_BM mesh -> body axes, x_ref_M the reference point in
/// mesh coordinates.
FrameState frame_of_motion(const identification::PrescribedMotion& m, const Eigen::Matrix3d& R_BM, const Vec3& x_ref_M);

/// The checks run_captive_programme makes before it meshes: valid options, the settings fit
/// the programme (water density, reference point), `only` names runs of it, PMM time steps,
/// the mesh spec reads at the level. Throws InputError naming the file and key.
void check_captive_settings(const identification::CaptiveProgramme& programme, const CaptiveCfdSettings& settings,
                            const CaptiveRunOptions& options);

/// Run the programme (every run, or `only`). Throws InputError for settings that do not fit
/// the programme (check_captive_settings); a run that fails is reported in the summary and
/// the campaign goes on.
CaptiveCampaignSummary run_captive_programme(const identification::CaptiveProgramme& programme,
                                             const CaptiveCfdSettings& settings, const CaptiveRunOptions& options);

/// A native campaign read and checked, ready for run_captive_programme.
struct NativeCaptiveSetup {
  identification::CaptiveProgramme programme;
  CaptiveCfdSettings settings;
  CaptiveRunOptions options;
  /// The files the campaign's result depends on besides the vehicle: the programme, the
  /// settings, their case and the mesh input (the spec used, or the case's own mesh).
  std::vector<std::string> input_files() const;
};

/// Everything `run_native_captive` does before it runs (options mapped, files read, vehicle
/// and settings checked against the programme; see below). InputError on bad input.
NativeCaptiveSetup prepare_native_captive(const CaptiveCfdOptions& o);

/// `freerun cfd captive PROGRAMME --engine native`: the engine-neutral options mapped onto
/// run_captive_programme. Settings: `settings` ("freerun": "cfd_captive") or cfd-captive.json
/// beside the vehicle. Mesh:
/// `mesh` (a body-of-revolution spec) or, when the settings' case generates its mesh, that
/// spec; at `level`, a full revolution of `cells_theta` sectors if the spec is a wedge. `np`
/// is the OpenMP threads of each run, `parallel_runs` the runs side by side. The vehicle's name and
/// reference length must be the programme's. --write-only and --collect are OpenFOAM-only
/// (InputError).
CaptiveCampaignSummary run_native_captive(const CaptiveCfdOptions& o);

}  // namespace freerun::cfd
