#pragma once
// Trajectories: the time history every producer writes (reduced model, CFD free run,
// experiment) and the metric extraction reads. CSV with one header line of column names
// that carry their units (`t_s,x_m,...,psi_deg,...`), plus a JSON sidecar with the
// vehicle, manoeuvre, settings, events and freerun version (DESIGN.md, "Formats").
// Files are written to a temporary name and renamed, so that no partial file is left.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "freerun/control_planes.hpp"
#include "freerun/kinematics.hpp"

namespace freerun {

struct TrajectorySample {
  double t = 0.0;
  Vec3 p_N = Vec3::Zero();
  EulerAngles euler;             ///< psi not wrapped
  Vec6 nu = Vec6::Zero();
  EffectiveAngles commanded;     ///< commanded effective angles
  EffectiveAngles actual;        ///< effective angles of the actual plane positions
  std::vector<double> planes;    ///< actual plane angles
  double rps = 0.0, thrust = 0.0, torque = 0.0;
};

struct TrajectoryEvent {
  double t = 0.0;
  std::string kind;              ///< "execute", "reversal 1", "heading 90 deg", ...
  TrajectorySample state;
};

struct Trajectory {
  std::vector<std::string> plane_names;
  std::vector<TrajectorySample> samples;
  std::vector<TrajectoryEvent> events;
  nlohmann::json metadata;       ///< producer, version, configuration
};

/// Column names of the CSV, in order.
std::vector<std::string> trajectory_columns(const std::vector<std::string>& plane_names);
void write_trajectory_csv(const std::string& path, const Trajectory& tr);
/// Read a trajectory CSV written by any producer: needs t_s, x_m, y_m, psi_deg; other
/// columns are optional. Units are checked by name; errors name the file, row and column.
Trajectory read_trajectory_csv(const std::string& path);

/// Write text/JSON atomically (temporary file + rename).
void write_text_atomic(const std::string& path, const std::string& text);
void write_json_atomic(const std::string& path, const nlohmann::json& j);

/// First sample index with a non-finite value, or -1.
long first_non_finite(const Trajectory& tr);

}  // namespace freerun
