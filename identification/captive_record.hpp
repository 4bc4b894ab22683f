#pragma once
// A captive record (DESIGN.md "Formats"): one run of a captive test as a CSV time history
// plus a JSON sidecar.
//
// CSV: one header line of column names with their units, then one row per sample:
//
//   t_s, u_mps, v_mps, w_mps, p_degps, q_degps, r_degps,
//   udot_mps2, vdot_mps2, wdot_mps2, pdot_degps2, qdot_degps2, rdot_degps2,
//   delta_r_deg, delta_s_deg, delta_b_deg, rpm, eta, X_N, Y_N, Z_N, K_Nm, M_Nm, N_Nm
//
// The kinematics are the prescribed body-axis motion at the reference point and its time
// derivative; the planes are freerun's effective angles (control_planes.hpp); X..N are
// the body-axis force and moment about the reference point. The forces are HYDRODYNAMIC
// ONLY, as a tank balance gives them after the inertia and weight tare: the rigid-body
// inertia (M_RB nu_dot + C_RB(nu) nu) and the hydrostatic restoring force are removed,
// the hydrodynamic inertia (-M_A nu_dot) is kept. A propeller's thrust, if one runs, is
// part of the measured force (rpm column); the fast model's virtual records have none.
//
// Other units are accepted where a column names them (u_kn, q_radps, X_kN, M_ftlbf), but
// one record uses one angle unit and one force unit system throughout: a mixture is
// reported as an error, as are unknown units, a unit of the wrong kind, a quantity given
// twice, unknown columns, NaN or non-numbers, time that does not increase, and a PMM
// record shorter than one period. Every error names the file, line and column.
//
// Sidecar ("freerun": "captive_record"): name, csv, vehicle, programme, test (the
// programme entry of this one run: type and parameters), reference_length_m, speed_mps
// (the prime system's U), water_density_kgpm3, reference_point_aft_of_nose_m,
// reference_point_offset_m [y, z], producer {name, version, ...}, freerun_version.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "freerun/input_error.hpp"
#include "freerun/kinematics.hpp"
#include "identification/captive_programme.hpp"
#include "identification/captive_test.hpp"

namespace freerun {
struct Vehicle;
}

namespace freerun::identification {

struct CaptiveSample {
  double t = 0.0;               ///< s
  Vec6 nu = Vec6::Zero();       ///< m/s, rad/s
  Vec6 nu_dot = Vec6::Zero();   ///< m/s^2, rad/s^2
  double delta_r = 0.0, delta_s = 0.0, delta_b = 0.0;  ///< rad
  double rps = 0.0;             ///< propeller rev/s
  double eta = 1.0;             ///< command-speed ratio
  Vec6 tau = Vec6::Zero();      ///< X, Y, Z (N), K, M, N (N m): hydrodynamic only
};

struct CaptiveRecord {
  std::string name;             ///< file stem, unique in a programme
  std::string file;             ///< sidecar path it was read from ("" when in memory)
  std::string csv_file;         ///< CSV path it was read from
  std::string vehicle;
  std::string programme;
  CaptiveRun run;               ///< test type and parameters
  double reference_length = 0.0;  ///< m
  double speed = 0.0;           ///< U of the prime system, m/s
  double density = 0.0;         ///< kg/m^3
  ReferencePoint reference_point;
  nlohmann::json producer;      ///< who made it: {"name", "version", ...}
  std::vector<CaptiveSample> samples;

  /// Index of the first sample after the settling time (the part that is fitted).
  std::size_t first_fitted() const;
  /// Where the record came from, for messages: the sidecar path or the name.
  std::string label() const { return file.empty() ? name : file; }
};

/// A record of `run` of the programme with its header filled (name, vehicle, programme,
/// run, reference length, speed, density, reference point) and no samples yet.
CaptiveRecord record_for(const CaptiveProgramme& prog, const CaptiveRun& run);

/// Column names of the CSV, in order.
std::vector<std::string> record_columns();

/// Write `<dir>/<name>.csv` and `<dir>/<name>.json` (atomically). Returns the sidecar path.
std::string write_record(const std::string& dir, const CaptiveRecord& r);

/// Read a record from its sidecar (.json) or its CSV (.csv, the sidecar beside it).
/// Throws InputError listing the problems (up to 20 per file).
CaptiveRecord read_record(const std::string& path);

/// The record paths named on a command line: sidecars, CSVs or directories (every
/// captive-record sidecar in it, sorted), and the problems of the directories: a JSON
/// file that is empty or not valid JSON (a damaged sidecar), a CSV without its sidecar,
/// a record that the folder's campaign.json lists but whose sidecar is missing, a folder
/// a writer has not finished (freerun/output_dir.hpp). Each problem names its file.
struct RecordPaths {
  std::vector<std::string> paths;
  std::vector<Diagnostic> problems;
};
RecordPaths find_record_paths(const std::vector<std::string>& args);

/// find_record_paths, throwing InputError with its problems.
std::vector<std::string> expand_record_paths(const std::vector<std::string>& args);

/// Checks that need the vehicle: the vehicle name, the reference length and the moment
/// reference point (the vehicle's body-axis origin) must be the record's.
void check_record_against_vehicle(const CaptiveRecord& r, const Vehicle& v, Diagnostics& diag);

}  // namespace freerun::identification
