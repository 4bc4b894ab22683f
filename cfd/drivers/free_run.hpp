#pragma once
// `freerun cfd simulate SETTINGS VEHICLE MANOEUVRE -o DIR`: a 6-DOF free run with the URANS
// solver as the flow (issue 6). The vehicle, the manoeuvre and everything that acts on the
// body besides the flow (manoeuvre logic, autopilot, mixing, actuators, propulsion,
// hydrostatics, rigid-body equations) are the shared core library's through
// CoupledStepper, so the manoeuvre file is the one `freerun simulate` runs with the fast
// model; CfdFreeRunningFlow supplies the hydrodynamic wrench.
//
// Settings file ("freerun": "cfd_freerun"), every numerically important value stated:
//   {"freerun": "cfd_freerun",
//    "case": "cfd-freerun-coarse.json",       a transient cfd_case; its time step is the
//                                              coupling step, its force reference point
//                                              the body origin in mesh coordinates
//    "coupling": {"tolerance": 1e-6,           on nu_dot, non-dimensional (U^2/L, U^2/L^2)
//                 "max_subiterations": 20, "relaxation": 1.0, "divergence_window": 3,
//                 "added_mass_estimate_kg": [m11, m22, m33],       diagonal of M_est
//                 "added_inertia_estimate_kgm2": [m44, m55, m66]},
//    "planes": {"hinge_fraction": 0.25, "thickness_m": 0.02, "aspect_ratio_factor": 2.0,
//               "cd0": 0.008, "oswald": 0.9, "alpha_stall_deg": 18, "alpha_width_deg": 4,
//               "strips": 8, "omit": ["sail_stbd", "sail_port"]},
//                                              the vehicle's control planes as actuator
//                                              surfaces (required when it has planes;
//                                              geometry from the vehicle file)
//    "sail": {"carried": true, "thickness_m": 0.25, "strips": 4},
//                                              required when the vehicle has a sail: its
//                                              fixed sail as one more actuator surface
//                                              (deflection 0, the planes' section model,
//                                              its own slab; force columns sail_*), or
//                                              {"carried": false}
//    "steady_start": {"case": "steady.json"},  optional: the steady flow at the initial
//                                              speed first (a steady case on the same
//                                              mesh), carried into the moving frame
//        "self_propulsion": {"tolerance": 0.005, "update_interval_iterations": 20}
//                                              required for a manoeuvre with
//                                              "rpm_for_speed": the steady start then
//                                              finds the self-propulsion rpm (the disk's
//                                              thrust balances the towed vehicle's axial
//                                              force to this fraction of the thrust;
//                                              CfdFreeRunningFlow::start_steady) and the
//                                              run holds it, as the fast model holds its
//                                              own self-propulsion rpm
//    "run_up_s": 1.0,                          captive run-up at the initial velocity
//    "checkpoint_interval_steps": 50,
//    "snapshots_s": [20, 40]}                  optional: field snapshots for ParaView at
//                                              the first step end at or after each time
//                                              (snapshots/t<time>s.vtk)
//
// Output (DIR): trajectory.csv and trajectory.json (the fast model's format: the same
// metric extraction and comparison apply), metrics.json, forces.csv (per force patch:
// pressure and viscous force and moment, body axes, every step, with sub-iterations and
// residual), checkpoint.json + checkpoint.bin (coupling state and flow state, written to
// temporary files and renamed every checkpoint_interval_steps; `restart` continues from
// them on the same trajectory). Progress: simulated time, speed, heading, sub-iterations
// and estimated time left. Field snapshots (snapshots_s): U, U relative to the mesh, p,
// k, omega, nu_t as legacy VTK in snapshots/, listed in trajectory.json.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cfd/drivers/cfd_case.hpp"
#include "cfd/drivers/free_running_flow.hpp"
#include "freerun/coupled_stepper.hpp"

namespace freerun::cfd {

struct CfdFreeRunSettings {
  std::string file;
  CfdCase flow_case;
  CouplingSettings coupling;  ///< dt = the case's time step
  bool have_steady_start = false;
  CfdCase steady_case;        ///< the steady start's numerics
  bool have_self_propulsion = false;  ///< steady_start.self_propulsion given
  double self_propulsion_tolerance = 0;
  int self_propulsion_interval = 0;
  double self_propulsion_flow_force_tolerance = 0;  ///< optional; 0: the steady case's force tolerance
  bool have_planes = false;
  PlaneSurfaceModel planes;
  double run_up = 0;          ///< s
  int checkpoint_interval = 0;
  std::vector<double> snapshots;  ///< s, increasing
  nlohmann::json resolved;
};

/// Read a "cfd_freerun" file and its case; InputError naming the file and key.
CfdFreeRunSettings read_cfd_free_run_settings(const std::string& file);

/// Generate the mesh of the flow case (and of the steady start) from the body-of-revolution
/// spec `spec` ("cfd_mesh") at `level` (coarse | medium | fine) instead of the case's own
/// generated mesh; `resolved` records it. InputError (naming `where`, the file and key that
/// asked for it) when the spec does not read, the level is unknown, or a case imports its
/// mesh (polymesh or gmsh) rather than generating it.
void use_generated_mesh(CfdFreeRunSettings& s, const std::string& spec, const std::string& level,
                        const std::string& where_file, const std::string& where_path);

/// The files a free run's result depends on besides the vehicle and the manoeuvre: the
/// settings, the flow case, the steady start's case and the mesh input of each.
std::vector<std::string> free_run_input_files(const CfdFreeRunSettings& s);

/// The checks run_cfd_free_run makes before it builds the flow: the manoeuvre fits the
/// vehicle, a vehicle with control planes has the planes' section model in the settings,
/// the propulsion is one a CFD free run can fly (rpm_for_speed needs the actuator disk and
/// the steady start's self-propulsion search). InputError.
void check_cfd_free_run(const CfdFreeRunSettings& s, const Vehicle& v, const Manoeuvre& m);

struct CfdFreeRunOptions {
  std::string output_dir;
  bool restart = false;
  bool quiet = false;
  int stop_after_steps = -1;  ///< stop (checkpointed) after this many steps (tests)
  int threads = 0;            ///< OpenMP threads of the flow solver (0: OpenMP's default)
};

struct CfdFreeRunSummary {
  StepReport last;            ///< status of the last step
  std::optional<SelfPropulsionPoint> self_propulsion;  ///< found by the steady start (rpm_for_speed)
  bool finished = false;      ///< reached the manoeuvre's duration
  int steps = 0;
  double wall_time_s = 0;
  nlohmann::json metrics;
};

CfdFreeRunSummary run_cfd_free_run(const CfdFreeRunSettings& s, const Vehicle& v, const Manoeuvre& m,
                                   const CfdFreeRunOptions& o);

}  // namespace freerun::cfd
