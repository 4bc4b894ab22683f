#pragma once
// The fast free-running simulator: the shared framework (free_running.hpp) with the
// coefficient force model, integrated by CVODE with root finding for the manoeuvre
// events, sampled on a fixed output interval. A run is a pure function of (vehicle,
// coefficients, manoeuvre, settings): the same inputs give the same numbers.
//
// ODE state: earth position (3), attitude (quaternion, 4, plus the unwrapped heading; or
// Z-Y-X Euler angles, 3), body velocities (6), plane angles (one per plane).
#include <string>

#include "freerun/coefficients.hpp"
#include "freerun/free_running.hpp"
#include "freerun/metrics.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/vehicle.hpp"
#include "rom/coefficient_force_model.hpp"
#include "rom/integrator.hpp"

namespace freerun::rom {

enum class Attitude { quaternion, euler };

struct SimulationSettings {
  IntegratorSettings integrator;
  Attitude attitude = Attitude::quaternion;
  double runaway_speed_factor = 20.0;  ///< |nu_linear| above this times U0 is a runaway
  bool IsValid(std::string* error) const { return integrator.IsValid(error); }
};

enum class RunStatus { completed, diverged, integrator_failure };

struct RunSummary {
  RunStatus status = RunStatus::completed;
  std::string message;
  long steps = 0;
  long rhs_evaluations = 0;
  double propeller_rps = 0.0;
};

struct SimulationResult {
  Trajectory trajectory;
  RunSummary summary;
  nlohmann::json metrics;
};

/// Run one manoeuvre. Bad combinations of inputs throw InputError before any step.
SimulationResult simulate(const Vehicle& v, const CoefficientSet& c, const Manoeuvre& m,
                          const SimulationSettings& s = {});

/// Write a run: `<dir>/trajectory.csv`, `trajectory.json` (sidecar: resolved vehicle,
/// manoeuvre, coefficient file, settings, events, version) and `metrics.json`.
void write_simulation(const std::string& dir, const SimulationResult& r, const CoefficientSet& c);

/// JSON of the settings, for sidecars.
nlohmann::json to_json(const SimulationSettings& s);

}  // namespace freerun::rom
