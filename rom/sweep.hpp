#pragma once
// Sweeps with the fast model (what-if studies): a grid of values for JSON pointers into
// the base manoeuvre file (e.g. "/turning_circle/rudder_deg", "/jam/angle_deg") or, with
// the prefix "vehicle:", into the vehicle file (e.g. "vehicle:/autopilot/Pz_degpm");
// every combination is a case, and the cases run in parallel on a pool of threads. Each
// run owns its integrator and reads only const models, so runs share nothing mutable.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rom/simulator.hpp"

namespace freerun::rom {

struct SweepParameter {
  std::string key;              ///< as written: "/turning_circle/rudder_deg" or "vehicle:/..."
  bool vehicle = false;         ///< patches the vehicle file
  std::string pointer;          ///< JSON pointer
  std::vector<double> values;
};

struct SweepDefinition {
  std::string file;
  std::string vehicle_file, coefficients_file, manoeuvre_file;
  std::vector<SweepParameter> parameters;
  nlohmann::json base_vehicle, base_manoeuvre;
};

SweepDefinition load_sweep(const std::string& path);

struct SweepCase {
  Vehicle vehicle;
  Manoeuvre manoeuvre;
  std::vector<double> values;  ///< one per parameter
};

/// Every combination of the parameter values, validated (InputError lists every problem).
std::vector<SweepCase> sweep_cases(const SweepDefinition& d);

/// Run manoeuvres of one vehicle in parallel on `threads` threads (0: all cores).
std::vector<SimulationResult> run_parallel(const Vehicle& v, const CoefficientSet& c,
                                           const std::vector<Manoeuvre>& cases,
                                           const SimulationSettings& s, unsigned threads);
/// Run sweep cases in parallel.
std::vector<SimulationResult> run_parallel(const std::vector<SweepCase>& cases, const CoefficientSet& c,
                                           const SimulationSettings& s, unsigned threads);

}  // namespace freerun::rom
