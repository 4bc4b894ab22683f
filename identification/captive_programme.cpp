#include "identification/captive_programme.hpp"
#include "freerun/input_files.hpp"

#include <cmath>
#include <filesystem>
#include <functional>
#include <set>
#include <sstream>

#include "freerun/json_input.hpp"
#include "freerun/units.hpp"

namespace freerun::identification {
namespace {

/// The key `name_<unit>` present in the object, or "".
std::string quantity_key(const JsonObjectReader& r, std::string_view name) {
  const std::string prefix = std::string(name) + "_";
  for (const auto& k : r.keys())
    if (k.size() > prefix.size() && k.compare(0, prefix.size(), prefix) == 0 &&
        k.substr(prefix.size()).find('_') == std::string::npos)
      return k;
  return "";
}

/// A quantity given as one number or as an array of numbers (a sweep). Empty if absent.
std::vector<double> quantity_values(JsonObjectReader& r, std::string_view name, Dimension d,
                                    bool required) {
  const std::string key = quantity_key(r, name);
  if (key.empty()) {
    if (required) r.quantity(name, d);  // records the "missing" diagnostic
    return {};
  }
  const nlohmann::json* raw = r.raw(key);
  std::vector<double> v = raw && raw->is_array() ? r.quantity_array(name, d)
                                                 : std::vector<double>{r.quantity(name, d)};
  if (v.empty()) r.error(key, "at least one value", "an empty array");
  return v;
}

/// A dimensionless number or array of numbers. Empty if absent.
std::vector<double> number_values(JsonObjectReader& r, std::string_view key, bool required) {
  if (!r.has(key)) {
    if (required) r.number(key);
    return {};
  }
  const nlohmann::json* raw = r.raw(key);
  std::vector<double> v = raw->is_array() ? r.number_array(key) : std::vector<double>{r.number(key)};
  if (v.empty()) r.error(key, "at least one value", "an empty array");
  return v;
}

std::string tag(const char* prefix, double v, int precision = 4) {
  std::ostringstream s;
  s.precision(precision);
  s << prefix << v;
  return s.str();
}

/// One swept parameter of a test entry: its values and how a run takes one.
struct Sweep {
  std::string key;
  std::vector<double> values;
  std::function<void(CaptiveRun&, double)> apply;
  std::function<std::string(double)> label;
};

void parse_test(JsonObjectReader& t, double reference_length, double default_rate,
                std::vector<CaptiveRun>& runs, std::set<std::string>& names) {
  const std::string type_name = t.string("type", "");
  const auto type = parse_test_type(type_name);
  if (!type) {
    t.error("type", "a captive test type (" + test_type_list() + ")", "\"" + type_name + "\"");
    return;
  }
  const std::string prefix = t.optional_string("name").value_or(type_name);
  const double rate = t.optional_number("sample_rate_Hz").value_or(default_rate);
  t.require(rate > 0, "sample_rate_Hz", "a positive sample rate", format_number(rate));
  const double settle = t.optional_quantity("settle", Dimension::time).value_or(0.0);
  t.require(settle >= 0, "settle_s", "a non-negative settling time", format_number(settle));

  CaptiveRun base;
  base.type = *type;
  base.reference_length = reference_length;
  base.settle = settle;
  std::vector<Sweep> sweeps;
  auto add = [&](std::string key, std::vector<double> values, auto apply, auto label) {
    if (!values.empty()) sweeps.push_back({std::move(key), std::move(values), apply, label});
  };
  const auto angle_label = [](const char* p) {
    return [p](double v) { return tag(p, to_deg(v)); };
  };

  add("speed", quantity_values(t, "speed", Dimension::velocity, true),
      [](CaptiveRun& r, double v) { r.speed = v; }, [](double v) { return tag("U", v); });
  add("eta", number_values(t, "eta", false), [](CaptiveRun& r, double v) { r.eta = v; },
      [](double v) { return tag("eta", v); });

  const bool pmm = is_pmm(*type);
  if (pmm) {
    const bool angular = *type == TestType::pmm_pure_yaw || *type == TestType::pmm_pure_pitch ||
                         *type == TestType::pmm_pure_roll;
    add("amplitude",
        quantity_values(t, "amplitude", angular ? Dimension::angle : Dimension::length, true),
        [](CaptiveRun& r, double v) { r.amplitude = v; },
        angular ? std::function<std::string(double)>([](double v) { return tag("a", to_deg(v)) + "deg"; })
                : std::function<std::string(double)>([](double v) { return tag("a", v) + "m"; }));
    add("frequency_Hz", number_values(t, "frequency_Hz", true),
        [](CaptiveRun& r, double v) { r.frequency = v; },
        [](double v) { return tag("f", v) + "Hz"; });
    base.cycles = t.optional_integer("cycles").value_or(3);
    t.require(base.cycles >= 1, "cycles", "at least one cycle", std::to_string(base.cycles));
  } else {
    base.duration = t.optional_quantity("duration", Dimension::time).value_or(5.0);
    t.require(base.duration > 0, "duration_s", "a positive duration", format_number(base.duration));
    const bool drift_ok = *type == TestType::static_drift || *type == TestType::rotating_arm ||
                          *type == TestType::drift_and_deflection;
    const bool incidence_ok = *type == TestType::static_incidence ||
                              *type == TestType::rotating_arm ||
                              *type == TestType::drift_and_deflection;
    const bool planes_ok = *type == TestType::plane_sweep || *type == TestType::rotating_arm ||
                           *type == TestType::drift_and_deflection;
    std::vector<double> drift, incidence, rp, qp, dr, ds, db;
    if (drift_ok) drift = quantity_values(t, "drift", Dimension::angle, *type == TestType::static_drift);
    if (incidence_ok)
      incidence = quantity_values(t, "incidence", Dimension::angle, *type == TestType::static_incidence);
    if (*type == TestType::rotating_arm) {
      rp = number_values(t, "r_prime", false);
      qp = number_values(t, "q_prime", false);
      if (rp.empty() == qp.empty())
        t.error("r_prime", "exactly one of 'r_prime' (horizontal arm) and 'q_prime' (vertical arm)",
                rp.empty() ? "neither" : "both");
      for (double x : rp) t.require(x != 0, "r_prime", "a non-zero arm rate", "0");
      for (double x : qp) t.require(x != 0, "q_prime", "a non-zero arm rate", "0");
    }
    if (planes_ok) {
      dr = quantity_values(t, "rudder", Dimension::angle, false);
      ds = quantity_values(t, "sternplane", Dimension::angle, false);
      db = quantity_values(t, "sailplane", Dimension::angle, false);
    }
    const int n_planes = !dr.empty() + !ds.empty() + !db.empty();
    if (*type == TestType::plane_sweep && n_planes != 1)
      t.error("rudder_deg", "exactly one of 'rudder_deg', 'sternplane_deg', 'sailplane_deg'",
              std::to_string(n_planes) + " of them");
    if (*type == TestType::drift_and_deflection) {
      if (drift.empty() && incidence.empty())
        t.error("drift_deg", "'drift_deg' or 'incidence_deg'", "neither");
      if (n_planes == 0)
        t.error("rudder_deg", "a deflection: 'rudder_deg', 'sternplane_deg' or 'sailplane_deg'",
                "none");
    }
    for (double x : drift)
      t.require(std::abs(x) < 80 * deg, "drift_deg", "|drift| < 80 deg", format_number(to_deg(x)));
    for (double x : incidence)
      t.require(std::abs(x) < 80 * deg, "incidence_deg", "|incidence| < 80 deg",
                format_number(to_deg(x)));
    add("r_prime", rp, [](CaptiveRun& r, double v) { r.r_prime = v; },
        [](double v) { return tag("r", v); });
    add("q_prime", qp, [](CaptiveRun& r, double v) { r.q_prime = v; },
        [](double v) { return tag("q", v); });
    add("drift", drift, [](CaptiveRun& r, double v) { r.drift = v; }, angle_label("b"));
    add("incidence", incidence, [](CaptiveRun& r, double v) { r.incidence = v; }, angle_label("al"));
    add("rudder", dr, [](CaptiveRun& r, double v) { r.delta_r = v; }, angle_label("dr"));
    add("sternplane", ds, [](CaptiveRun& r, double v) { r.delta_s = v; }, angle_label("ds"));
    add("sailplane", db, [](CaptiveRun& r, double v) { r.delta_b = v; }, angle_label("db"));
  }
  for (const auto& s : sweeps)
    for (double v : s.values) {
      if (s.key == "speed") t.require(v > 0, "speed_mps", "a positive speed", format_number(v));
      if (s.key == "amplitude")
        t.require(v > 0, quantity_key(t, "amplitude"), "a positive amplitude", format_number(v));
      if (s.key == "frequency_Hz")
        t.require(v > 0, "frequency_Hz", "a positive frequency", format_number(v));
      if (s.key == "eta") t.require(v > 0, "eta", "a positive command-speed ratio", format_number(v));
    }
  t.finish();
  if (!t.diagnostics().empty()) return;

  // every combination of the swept values
  std::vector<std::size_t> idx(sweeps.size(), 0);
  while (true) {
    CaptiveRun r = base;
    std::string name = prefix;
    for (std::size_t i = 0; i < sweeps.size(); ++i) {
      sweeps[i].apply(r, sweeps[i].values[idx[i]]);
      if (sweeps[i].values.size() > 1 || sweeps[i].key != "speed")
      {
        name += '_';
        name += sweeps[i].label(sweeps[i].values[idx[i]]);
      }
    }
    if (pmm) {
      const auto per = static_cast<long>(std::max(8.0, std::round(rate / r.frequency)));
      r.sample_interval = 1.0 / (r.frequency * static_cast<double>(per));
      r.duration = r.cycles / r.frequency;
    } else {
      r.sample_interval = 1.0 / rate;
      r.duration = std::max(r.sample_interval, std::round(r.duration / r.sample_interval) * r.sample_interval);
    }
    r.settle = std::round(r.settle / r.sample_interval) * r.sample_interval;
    r.name = name;
    if (!names.insert(name).second)
      t.error("type", "runs with distinct parameters (record names must be unique)",
              "a second run named '" + name + "'");
    else
      runs.push_back(r);
    std::size_t i = 0;
    for (; i < sweeps.size(); ++i) {
      if (++idx[i] < sweeps[i].values.size()) break;
      idx[i] = 0;
    }
    if (i == sweeps.size()) break;
  }
}

// "extends": "BASE.json" (relative to the file): the base programme's keys, overridden by
// this file's, with this file's tests appended to the base's. Bases may extend in turn.
nlohmann::json resolve_extends(const nlohmann::json& j, const std::string& file, Diagnostics& diag, int depth,
                               std::vector<std::string>& files) {
  if (!j.is_object() || !j.contains("extends")) return j;
  const auto& e = j.at("extends");
  if (!e.is_string()) {
    diag.add(file, "/extends", "the file name of the base programme (a string)", json_type_name(e));
    return j;
  }
  const std::filesystem::path base_path = std::filesystem::path(file).parent_path() / e.get<std::string>();
  for (const auto& f : files)
    if (std::filesystem::weakly_canonical(f) == std::filesystem::weakly_canonical(base_path)) {
      diag.add(file, "/extends", "a base programme that does not extend this one again", "a cycle through " + f);
      return j;
    }
  if (depth >= 8) {
    diag.add(file, "/extends", "a chain of at most 8 base programmes", "more");
    return j;
  }
  if (const auto problem = file_problem(base_path.string())) {
    diag.add(file, "/extends", "a readable base programme",
             "\"" + e.get<std::string>() + "\" (" + base_path.string() + "): " + *problem);
    return j;
  }
  files.push_back(base_path.string());
  const nlohmann::json base = load_json_file(base_path.string());
  if (!base.is_object() || base.value("freerun", "") != "captive_programme") {
    diag.add(base_path.string(), "/freerun", "\"captive_programme\" (the base that " + file + " extends)",
             base.is_object() ? json_excerpt(base.value("freerun", nlohmann::json())) : json_type_name(base));
    return j;
  }
  nlohmann::json merged = resolve_extends(base, base_path.string(), diag, depth + 1, files);
  for (const auto& [k, v] : j.items()) {
    if (k == "extends") continue;
    if (k == "tests" && merged.contains("tests") && merged["tests"].is_array() && v.is_array())
      for (const auto& t : v) merged["tests"].push_back(t);
    else
      merged[k] = v;
  }
  return merged;
}

}  // namespace

CaptiveProgramme parse_programme(const nlohmann::json& j_in, const std::string& file,
                                 Diagnostics& diag) {
  CaptiveProgramme p;
  p.file = file;
  p.files = {file};
  const nlohmann::json j = resolve_extends(j_in, file, diag, 0, p.files);
  p.resolved = j;
  JsonObjectReader r(j, file, "", diag);
  if (!r.valid()) return p;
  const std::string tag = r.string("freerun", "");
  r.require(tag == "captive_programme", "freerun", "\"captive_programme\" (the file type)",
            "\"" + tag + "\"");
  p.name = r.string("name", "");
  p.description = r.optional_string("description").value_or("");
  p.vehicle = r.string("vehicle", "");
  p.reference_length = r.quantity("reference_length", Dimension::length, 1.0);
  r.require(p.reference_length > 0, "reference_length_m", "a positive length",
            format_number(p.reference_length));
  p.density = r.quantity("water_density", Dimension::density, 1000.0);
  r.require(p.density > 0, "water_density_kgpm3", "a positive density", format_number(p.density));
  p.reference_point.aft_of_nose = r.quantity("reference_point_aft_of_nose", Dimension::length, 0.0);
  if (r.has_quantity("reference_point_offset")) {
    const auto off = r.quantity_array("reference_point_offset", Dimension::length);
    if (r.require(off.size() == 2, quantity_key(r, "reference_point_offset"),
                  "[y, z]: offsets starboard and down from the body x axis",
                  std::to_string(off.size()) + " values")) {
      p.reference_point.y = off[0];
      p.reference_point.z = off[1];
    }
  }
  p.sample_rate = r.optional_number("sample_rate_Hz").value_or(50.0);
  r.require(p.sample_rate > 0, "sample_rate_Hz", "a positive sample rate", format_number(p.sample_rate));
  std::set<std::string> names;
  auto tests = r.object_array("tests");
  if (tests.empty()) r.error("tests", "a non-empty array of captive tests", "none");
  for (auto& t : tests) parse_test(t, p.reference_length, p.sample_rate, p.runs, names);
  r.finish();
  return p;
}

CaptiveRun parse_single_run(const nlohmann::json& test, const std::string& file,
                            const std::string& path, double reference_length, Diagnostics& diag) {
  JsonObjectReader t(test, file, path, diag);
  std::vector<CaptiveRun> runs;
  std::set<std::string> names;
  if (t.valid()) parse_test(t, reference_length, 50.0, runs, names);
  if (runs.size() > 1)
    diag.add(file, path, "the parameters of one run (single values, no arrays)",
             std::to_string(runs.size()) + " runs");
  return runs.empty() ? CaptiveRun{} : runs.front();
}

nlohmann::json test_entry(const CaptiveRun& run) {
  nlohmann::json j = run.parameters();
  j["type"] = std::string(test_type_name(run.type));
  return j;
}

CaptiveProgramme load_programme(const std::string& path) {
  return load_checked(path, parse_programme);
}

void check_programme_against_vehicle(const CaptiveProgramme& prog, const Vehicle& v, Diagnostics& diag) {
  constexpr double deg = 180.0 / 3.14159265358979323846;
  for (const auto& run : prog.runs) {
    if (run.delta_r == 0 && run.delta_s == 0 && run.delta_b == 0) continue;
    const PlaneAngles a = v.planes.mix(EffectiveAngles{run.delta_r, run.delta_s, run.delta_b});
    for (std::size_t i = 0; i < v.planes.size() && i < a.n; ++i) {
      const auto& plane = v.planes.planes[i];
      if (std::abs(a.a[i]) <= plane.angle_limit * (1 + 1e-9)) continue;
      diag.add(prog.file, "/tests (run " + run.name + ")",
               "plane angles within the limits of " + v.file + " (" + plane.name + " +/- " +
                   format_number(plane.angle_limit * deg) + " deg)",
               plane.name + " at " + format_number(a.a[i] * deg) + " deg (delta_r " + format_number(run.delta_r * deg) +
                   ", delta_s " + format_number(run.delta_s * deg) + ", delta_b " + format_number(run.delta_b * deg) +
                   " deg)");
      break;
    }
  }
}

}  // namespace freerun::identification
