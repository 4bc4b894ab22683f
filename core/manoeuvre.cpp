#include "freerun/manoeuvre.hpp"

#include <cmath>

#include "freerun/json_input.hpp"
#include "freerun/vehicle.hpp"

namespace freerun {

std::string_view manoeuvre_type_name(ManoeuvreType t) {
  switch (t) {
    case ManoeuvreType::straight_line: return "straight_line";
    case ManoeuvreType::turning_circle: return "turning_circle";
    case ManoeuvreType::zigzag: return "zigzag";
    case ManoeuvreType::vertical_zigzag: return "vertical_zigzag";
    case ManoeuvreType::scripted: return "scripted";
  }
  return "?";
}

namespace {

std::vector<double> channel(JsonObjectReader& r, const char* name, std::size_t n) {
  const std::string key = std::string(name) + "_deg";
  const auto* raw = r.raw(key);
  if (!raw || raw->is_null()) return {};
  std::vector<double> out;
  if (!raw->is_array() || raw->size() != n) {
    r.error(key, "an array of " + std::to_string(n) + " angles (one per time) or null",
            json_excerpt(*raw));
    return {};
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(*raw)[i].is_number()) {
      r.diagnostics().add(r.file(), r.path_of(key) + "/" + std::to_string(i), "a number",
                          json_excerpt((*raw)[i]));
      return {};
    }
    out.push_back((*raw)[i].get<double>() * deg);
  }
  return out;
}

}  // namespace

Manoeuvre parse_manoeuvre(const nlohmann::json& j, const std::string& file, Diagnostics& diag) {
  Manoeuvre m;
  m.file = file;
  JsonObjectReader r(j, file, "", diag);
  if (!r.valid()) return m;
  const std::string tag = r.string("freerun", "");
  r.require(tag == "manoeuvre", "freerun", "\"manoeuvre\" (the file type)", "\"" + tag + "\"");
  m.name = r.string("name", "");
  r.require(!m.name.empty() || !r.has("name"), "name", "a non-empty name (the manoeuvre's output folder)", "\"\"");
  const std::string type =
      r.choice("type", {"straight_line", "turning_circle", "zigzag", "vertical_zigzag", "scripted"});
  if (type == "straight_line") m.type = ManoeuvreType::straight_line;
  if (type == "turning_circle") m.type = ManoeuvreType::turning_circle;
  if (type == "zigzag") m.type = ManoeuvreType::zigzag;
  if (type == "vertical_zigzag") m.type = ManoeuvreType::vertical_zigzag;
  if (type == "scripted") m.type = ManoeuvreType::scripted;

  {
    auto ini = r.object("initial");
    m.initial_speed = ini.quantity("speed", Dimension::velocity, 1.0);
    m.initial_depth = ini.quantity("depth", Dimension::length, 0.0);
    m.initial_heading = ini.optional_quantity("heading", Dimension::angle).value_or(0.0);
    if (auto d = ini.optional_object("disturbance")) {
      m.initial_disturbance(0) = d->optional_quantity("surge", Dimension::velocity).value_or(0);
      m.initial_disturbance(1) = d->optional_quantity("sway", Dimension::velocity).value_or(0);
      m.initial_disturbance(2) = d->optional_quantity("heave", Dimension::velocity).value_or(0);
      m.initial_disturbance(3) = d->optional_quantity("roll_rate", Dimension::angular_rate).value_or(0);
      m.initial_disturbance(4) = d->optional_quantity("pitch_rate", Dimension::angular_rate).value_or(0);
      m.initial_disturbance(5) = d->optional_quantity("yaw_rate", Dimension::angular_rate).value_or(0);
      d->finish();
    }
    ini.finish();
  }
  {
    auto p = r.object("propulsion");
    const std::string mode = p.choice("mode", {"rpm_for_speed", "fixed_rpm", "thrust", "none"});
    if (mode == "rpm_for_speed") m.propulsion.mode = PropulsionMode::rpm_for_speed;
    if (mode == "fixed_rpm") {
      m.propulsion.mode = PropulsionMode::fixed_rpm;
      m.propulsion.rps = p.quantity("speed", Dimension::rotation_speed, 1.0);
    }
    if (mode == "thrust") {
      m.propulsion.mode = PropulsionMode::thrust;
      m.propulsion.thrust = p.quantity("thrust", Dimension::force, 0.0);
      m.propulsion.roll_moment = p.optional_quantity("roll_moment", Dimension::moment).value_or(0.0);
    }
    if (mode == "none") m.propulsion.mode = PropulsionMode::none;
    p.finish();
  }
  m.execute_time = r.quantity("execute_time", Dimension::time, 0.0);
  m.duration = r.quantity("duration", Dimension::time, 1.0);
  m.output_interval = r.quantity("output_interval", Dimension::time, 0.1);
  r.require(m.duration > m.execute_time, "duration_s", "a duration longer than execute_time_s",
            format_number(m.duration));
  r.require(m.output_interval > 0 && m.output_interval <= m.duration, "output_interval_s",
            "a positive interval no longer than the duration", format_number(m.output_interval));

  auto direction = [&](JsonObjectReader& s, const std::vector<std::string>& names) {
    const std::string d = s.choice("direction", names);
    return d == names[0] ? -1 : 1;
  };
  if (m.type == ManoeuvreType::turning_circle) {
    auto s = r.object("turning_circle");
    const double a = s.quantity("rudder", Dimension::angle, 0.0);
    m.rudder = direction(s, {"port", "starboard"}) * a;
    s.finish();
  } else if (m.type == ManoeuvreType::zigzag || m.type == ManoeuvreType::vertical_zigzag) {
    const bool horizontal = m.type == ManoeuvreType::zigzag;
    auto s = r.object(horizontal ? "zigzag" : "vertical_zigzag");
    m.zigzag_angle = s.quantity(horizontal ? "rudder" : "sternplane", Dimension::angle, 0.0);
    m.zigzag_change = s.quantity(horizontal ? "heading_change" : "pitch_change", Dimension::angle, 0.0);
    m.first_sign = horizontal ? direction(s, {"port", "starboard"}) : -direction(s, {"rise", "dive"});
    m.max_reversals = s.optional_integer("reversals").value_or(0);
    s.finish();
  } else if (m.type == ManoeuvreType::scripted) {
    auto s = r.object("scripted");
    m.script.t = s.quantity_array("t", Dimension::time);
    const auto n = m.script.t.size();
    for (std::size_t i = 1; i < n; ++i)
      if (!(m.script.t[i] > m.script.t[i - 1]))
        s.error("t_s", "strictly increasing times", "t[" + std::to_string(i) + "] = " +
                                                        format_number(m.script.t[i]));
    s.require(n >= 1, "t_s", "at least one time", "none");
    m.script.delta_r = channel(s, "delta_r", n);
    m.script.delta_s = channel(s, "delta_s", n);
    m.script.delta_b = channel(s, "delta_b", n);
    m.script.linear = s.choice("interpolation", {"hold", "linear"}) == "linear";
    s.finish();
  }
  if (auto jr = r.optional_object("jam")) {
    PlaneJam jm;
    jm.plane = jr->string("plane", "");
    jm.angle = jr->quantity("angle", Dimension::angle, 0.0);
    jm.time = jr->quantity("time", Dimension::time, 0.0);
    jr->finish();
    m.jam = jm;
  }
  if (auto a = r.optional_object("autopilot")) {
    m.autopilot = a->optional_boolean("enabled").value_or(true);
    m.hold_track = a->optional_boolean("hold_track").value_or(false);
    m.desired_depth = a->optional_quantity("depth", Dimension::length);
    m.desired_pitch = a->optional_quantity("pitch", Dimension::angle);
    a->finish();
  }
  r.finish();

  nlohmann::json res = j;
  res["file"] = file;
  m.resolved = res;
  return m;
}

Manoeuvre load_manoeuvre(const std::string& path) {
  return load_checked(path, parse_manoeuvre);
}

void check_manoeuvre_against_vehicle(const Manoeuvre& m, const Vehicle& v, Diagnostics& diag) {
  const double max_r = v.planes.max_effective_rudder();
  const bool needs_rudder = m.type == ManoeuvreType::turning_circle || m.type == ManoeuvreType::zigzag ||
                            (m.type == ManoeuvreType::scripted && !m.script.delta_r.empty());
  if (needs_rudder && !std::isfinite(max_r))
    diag.add(m.file, "/type", "a vehicle with rudder planes for this manoeuvre (" + v.file + " has none)",
             "\"" + std::string(manoeuvre_type_name(m.type)) + "\"");
  auto check_angle = [&](double a, const std::string& path, const char* what) {
    if (std::abs(a) > max_r * (1 + 1e-12))
      diag.add(m.file, path,
               std::string(what) + " within the plane limit of " + v.name + " (" +
                   format_number(to_deg(max_r)) + " deg)",
               format_number(to_deg(std::abs(a))) + " deg");
  };
  if (m.type == ManoeuvreType::turning_circle) check_angle(m.rudder, "/turning_circle/rudder_deg", "a rudder angle");
  if (m.type == ManoeuvreType::zigzag) check_angle(m.zigzag_angle, "/zigzag/rudder_deg", "a rudder angle");
  if (m.type == ManoeuvreType::vertical_zigzag)
    check_angle(m.zigzag_angle, "/vertical_zigzag/sternplane_deg", "a sternplane angle");
  if (m.type == ManoeuvreType::scripted) {
    for (std::size_t i = 0; i < m.script.delta_r.size(); ++i)
      check_angle(m.script.delta_r[i], "/scripted/delta_r_deg/" + std::to_string(i), "a rudder angle");
    for (std::size_t i = 0; i < m.script.delta_s.size(); ++i)
      check_angle(m.script.delta_s[i], "/scripted/delta_s_deg/" + std::to_string(i), "a sternplane angle");
  }
  if (m.jam) {
    const int i = v.plane_index(m.jam->plane);
    if (i < 0) {
      std::string names;
      for (const auto& p : v.planes.planes) names += (names.empty() ? "" : ", ") + p.name;
      diag.add(m.file, "/jam/plane", "a plane of " + v.name + " (" + names + ")", "\"" + m.jam->plane + "\"");
    } else if (std::abs(m.jam->angle) > v.planes.planes[i].angle_limit * (1 + 1e-12)) {
      diag.add(m.file, "/jam/angle_deg", "an angle within the plane's limit of " +
               format_number(to_deg(v.planes.planes[i].angle_limit)) + " deg",
               format_number(to_deg(m.jam->angle)) + " deg");
    }
  }
  const bool needs_prop = m.propulsion.mode == PropulsionMode::rpm_for_speed ||
                          m.propulsion.mode == PropulsionMode::fixed_rpm;
  if (needs_prop && !(v.propeller && v.propeller->curves))
    diag.add(m.file, "/propulsion/mode", "a vehicle with a propeller (" + v.file + " has none)",
             std::string(m.propulsion.mode == PropulsionMode::fixed_rpm ? "\"fixed_rpm\"" : "\"rpm_for_speed\""));
}

}  // namespace freerun
