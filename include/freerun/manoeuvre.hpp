#pragma once
// Manoeuvre definitions (physics.md section 7; ITTC 2002 manoeuvring procedures):
// a straight line with depth and course hold; a turning circle to port or starboard at a
// given effective rudder; the horizontal zig-zag a/b (rudder a until the heading has
// changed by b, then reverse); the vertical zig-zag (sternplane a until the pitch has
// changed by b); and a scripted command time series. Every manoeuvre starts from a
// straight, level run at the initial speed, holds depth and pitch with the autopilot, and
// executes its open-loop command at execute_time_s.
//
// Angles are signed in freerun's plane convention (control_planes.hpp): a port turn is a
// negative effective rudder. Files give the rudder magnitude and the direction.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "freerun/input_error.hpp"
#include "freerun/kinematics.hpp"

namespace freerun {

struct Vehicle;

enum class ManoeuvreType { straight_line, turning_circle, zigzag, vertical_zigzag, scripted };
std::string_view manoeuvre_type_name(ManoeuvreType t);

enum class PropulsionMode {
  rpm_for_speed,  ///< the rpm that self-propels at the initial speed, then fixed
  fixed_rpm,      ///< a given rpm
  thrust,         ///< a prescribed net thrust and roll moment (Prestero's REMUS, the spheroid)
  none,
};

struct PropulsionSetting {
  PropulsionMode mode = PropulsionMode::none;
  double rps = 0.0;          ///< fixed_rpm: rev/s
  double thrust = 0.0;       ///< thrust: net axial force on the hull, N
  double roll_moment = 0.0;  ///< thrust: roll moment on the hull, N m
};

/// Piecewise command histories; a channel without values is left to the autopilot.
struct ScriptedCommands {
  std::vector<double> t;  ///< s, increasing
  std::vector<double> delta_r, delta_s, delta_b;  ///< rad; empty = autopilot / zero
  bool linear = false;    ///< linear between points, else held until the next point
};

/// A plane that runs to an angle at a given time and stays there (what-if studies).
struct PlaneJam {
  std::string plane;   ///< plane name in the vehicle file
  double angle = 0.0;  ///< rad
  double time = 0.0;   ///< s
};

struct Manoeuvre {
  std::string name;
  std::string file;
  ManoeuvreType type = ManoeuvreType::straight_line;
  double initial_speed = 0.0;    ///< m/s, u at t = 0
  double initial_depth = 0.0;    ///< m
  double initial_heading = 0.0;  ///< rad
  Vec6 initial_disturbance = Vec6::Zero();  ///< added to nu at t = 0 (stability studies)
  PropulsionSetting propulsion;
  double execute_time = 0.0;     ///< s
  double duration = 0.0;         ///< s
  double output_interval = 0.0;  ///< s

  double rudder = 0.0;           ///< turning circle: signed effective rudder, rad
  double zigzag_angle = 0.0;     ///< zig-zag: |plane angle| a, rad
  double zigzag_change = 0.0;    ///< zig-zag: |heading or pitch change| b, rad
  int first_sign = 1;            ///< zig-zag: +1 starboard / rise first, -1 port / dive first
  int max_reversals = 0;         ///< stop after this many reversals (0: run the duration)
  ScriptedCommands script;

  bool autopilot = true;         ///< closed loops on; false = every loop open
  bool hold_track = false;       ///< straight line: track keeping as well as course
  std::optional<double> desired_depth;  ///< default: initial depth
  std::optional<double> desired_pitch;  ///< default: 0
  std::optional<PlaneJam> jam;   ///< a jammed plane, if any

  nlohmann::json resolved;       ///< the resolved definition, for sidecars
};

Manoeuvre load_manoeuvre(const std::string& path);
Manoeuvre parse_manoeuvre(const nlohmann::json& j, const std::string& file, Diagnostics& diag);
/// Checks that need the vehicle: rudder within what the planes can give, a propeller for
/// rpm modes, a speed for the prime system.
void check_manoeuvre_against_vehicle(const Manoeuvre& m, const Vehicle& v, Diagnostics& diag);

}  // namespace freerun
