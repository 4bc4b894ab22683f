#pragma once
// A captive programme: the test matrix of one campaign (physics.md section 7), read from a
// JSON file ("freerun": "captive_programme") that drives both the fast model's virtual
// captive runs and the CFD captive runs. Each entry of "tests" is one test type with its
// parameters; a parameter given as an array is swept, and the runs of an entry are every
// combination of its arrays (e.g. pure sway at 2 amplitudes x 2 frequencies = 4 runs),
// each run one record. Parameters carry their unit in the key (`drift_deg`,
// `amplitude_m`, `frequency_Hz`); prime rates (`r_prime`) are non-dimensional.
//
//   {"type": "static_drift", "speed_mps": 1.19, "drift_deg": [-8, -4, 4, 8], "duration_s": 4}
//   {"type": "rotating_arm", "speed_mps": 1.19, "r_prime": [0.2, 0.4], "drift_deg": [0, 5]}
//   {"type": "pmm_pure_yaw", "speed_mps": 1.19, "amplitude_deg": [4, 8], "frequency_Hz": 0.1,
//    "cycles": 3}
//
// Keys a test type does not take are errors, as are unknown keys.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "freerun/input_error.hpp"
#include "freerun/vehicle.hpp"
#include "identification/captive_test.hpp"

namespace freerun::identification {

/// The force and moment reference point of a record: the body-axis origin of the motion
/// and moments. Stated as a tank states it: distance aft of the nose along the body x
/// axis, and the offsets (y starboard, z down) from the vehicle's body x axis.
struct ReferencePoint {
  double aft_of_nose = 0.0;  ///< m
  double y = 0.0, z = 0.0;   ///< m
};

struct CaptiveProgramme {
  std::string name;
  std::string file;
  std::string description;
  std::string vehicle;            ///< vehicle name, as in its vehicle file
  double reference_length = 0.0;  ///< L, m
  double density = 0.0;           ///< rho, kg/m^3
  ReferencePoint reference_point;
  double sample_rate = 50.0;      ///< Hz, default for every test
  std::vector<CaptiveRun> runs;
  nlohmann::json resolved;        ///< the programme as read, for sidecars
  std::vector<std::string> files; ///< the file and every base it extends (the inputs of a stage key)
};

/// Read a programme. A file may name a base programme, "extends": "BASE.json" (relative to
/// the file): the base's keys, overridden by the file's, and the base's tests followed by
/// the file's; `resolved` holds the merged programme, `files` the file and its bases. An
/// error in a base's test is reported under this file's name, at the test's index in the
/// merged list (the base's tests come first, so it is the index in the base).
CaptiveProgramme load_programme(const std::string& path);
CaptiveProgramme parse_programme(const nlohmann::json& j, const std::string& file,
                                 Diagnostics& diag);

/// A test entry ({"type": ..., parameters with single values}) that describes exactly one
/// run: the "test" object of a record's sidecar.
CaptiveRun parse_single_run(const nlohmann::json& test, const std::string& file,
                            const std::string& path, double reference_length, Diagnostics& diag);
/// The test entry of one run (type and parameters): parse_single_run's inverse.
nlohmann::json test_entry(const CaptiveRun& run);

/// The programme flown by vehicle `v`: every run's effective plane angles, mixed onto the
/// vehicle's planes, within each plane's angle limit (a captive rig cannot set a plane
/// beyond its stop). One error per offending run, naming the programme, the run, the
/// plane, its limit and the angle found.
void check_programme_against_vehicle(const CaptiveProgramme& prog, const Vehicle& v, Diagnostics& diag);

}  // namespace freerun::identification
