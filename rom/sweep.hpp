#pragma once
// Sweeps over manoeuvre parameters with the fast model: a grid of values for JSON
// pointers into a base manoeuvre file (e.g. "/turning_circle/rudder_deg"), every
// combination a case, the cases run in parallel on a pool of threads. The model is
// const and each run owns its integrator, so runs share nothing mutable.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rom/simulator.hpp"

namespace freerun::rom {

struct SweepParameter {
  std::string pointer;          ///< JSON pointer into the manoeuvre file
  std::vector<double> values;
};

struct SweepDefinition {
  std::string file;
  std::string vehicle_file, coefficients_file, manoeuvre_file;
  std::vector<SweepParameter> parameters;
  nlohmann::json base_manoeuvre;
};

SweepDefinition load_sweep(const std::string& path);

/// Every combination of the parameter values, as manoeuvres (validated).
std::vector<Manoeuvre> sweep_cases(const SweepDefinition& d, std::vector<std::vector<double>>* values);

/// Run manoeuvres in parallel on `threads` threads (0: hardware concurrency).
std::vector<SimulationResult> run_parallel(const Vehicle& v, const CoefficientSet& c,
                                           const std::vector<Manoeuvre>& cases,
                                           const SimulationSettings& s, unsigned threads);

}  // namespace freerun::rom
