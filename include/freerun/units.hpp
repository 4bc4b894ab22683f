#pragma once
// Units at the edges, SI inside (STYLE.md practice 4; JSBSim's convention). A quantity in
// a case file carries its unit in the key name: `mass_kg`, `length_ft`, `rudder_limit_deg`;
// CSV columns do the same (`X_N`, `u_mps`). This header maps a unit suffix to the factor
// that converts it to SI. Propeller rotational speed is held in revolutions per second
// (the unit of n in J = V_A/(nD)); all other angles and rates in radians.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace freerun {

enum class Dimension {
  dimensionless,
  length,
  area,
  volume,
  mass,
  time,
  angle,
  velocity,
  angular_rate,
  rotation_speed,  // propeller revolutions: SI-side unit rev/s
  acceleration,
  force,
  moment,
  inertia,
  density,
  angle_per_length,    // autopilot gains, e.g. deg/m
  angle_per_velocity,  // deg/(m/s)
  angle_per_angle,     // deg/deg
  angle_per_angular_rate,  // deg/(deg/s) == s
};

struct Unit {
  std::string_view suffix;  ///< as written in a key: "deg", "kn", "kgm2"
  Dimension dimension;
  double to_si;  ///< SI value = given value * to_si
  std::string_view label;   ///< human form: "deg", "kn", "kg m^2"
};

std::string_view dimension_name(Dimension d);

/// The unit for a suffix, if it is known for that dimension.
std::optional<Unit> find_unit(std::string_view suffix, Dimension d);
/// Any unit with that suffix (for CSV headers whose dimension comes from the name).
std::optional<Unit> find_unit(std::string_view suffix);
/// The suffixes accepted for a dimension, "m, mm, cm, ft, in".
std::string accepted_units(Dimension d);

constexpr double pi = 3.14159265358979323846;
constexpr double deg = pi / 180.0;  ///< multiply degrees by this to get radians
inline double to_deg(double rad) { return rad / deg; }

}  // namespace freerun
