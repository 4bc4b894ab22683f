#include "identification/captive_record.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "freerun/input_files.hpp"
#include "freerun/json_input.hpp"
#include "freerun/output_dir.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/units.hpp"
#include "freerun/vehicle.hpp"
#include "freerun/version.hpp"

namespace freerun::identification {
namespace {

namespace fs = std::filesystem;

enum class Kind {
  time, velocity, angular_rate, acceleration, angular_acceleration, angle, rotation,
  dimensionless, force, moment
};

// Slots of a sample: 0 t, 1..6 nu, 7..12 nu_dot, 13..15 planes, 16 rps, 17 eta, 18..23 tau.
constexpr int slot_count = 24;
struct ColumnSpec {
  std::string_view stem;
  Kind kind;
  int slot;
  bool required;
};
constexpr ColumnSpec specs[] = {
    {"t", Kind::time, 0, true},
    {"u", Kind::velocity, 1, true}, {"v", Kind::velocity, 2, true}, {"w", Kind::velocity, 3, true},
    {"p", Kind::angular_rate, 4, true}, {"q", Kind::angular_rate, 5, true},
    {"r", Kind::angular_rate, 6, true},
    {"udot", Kind::acceleration, 7, true}, {"vdot", Kind::acceleration, 8, true},
    {"wdot", Kind::acceleration, 9, true},
    {"pdot", Kind::angular_acceleration, 10, true}, {"qdot", Kind::angular_acceleration, 11, true},
    {"rdot", Kind::angular_acceleration, 12, true},
    {"delta_r", Kind::angle, 13, true}, {"delta_s", Kind::angle, 14, true},
    {"delta_b", Kind::angle, 15, false},
    {"n", Kind::rotation, 16, false},
    {"X", Kind::force, 18, true}, {"Y", Kind::force, 19, true}, {"Z", Kind::force, 20, true},
    {"K", Kind::moment, 21, true}, {"M", Kind::moment, 22, true}, {"N", Kind::moment, 23, true},
};

std::string kind_text(Kind k) {
  switch (k) {
    case Kind::time: return "time in s";
    case Kind::velocity: return "velocity in " + accepted_units(Dimension::velocity);
    case Kind::angular_rate: return "angular rate in " + accepted_units(Dimension::angular_rate);
    case Kind::acceleration: return "acceleration in " + accepted_units(Dimension::acceleration);
    case Kind::angular_acceleration: return "angular acceleration in degps2, radps2";
    case Kind::angle: return "angle in " + accepted_units(Dimension::angle);
    case Kind::rotation: return "rotational speed in rpm, rps";
    case Kind::dimensionless: return "a dimensionless number";
    case Kind::force: return "force in " + accepted_units(Dimension::force);
    case Kind::moment: return "moment in " + accepted_units(Dimension::moment);
  }
  return "?";
}

/// SI factor of a unit suffix for a column kind, and its angle / force system.
struct ColumnUnit {
  double to_si = 1.0;
  std::string angle_system;  ///< "deg" or "rad" for angular columns
  std::string force_system;  ///< "N", "kN" or "lbf" for forces and moments
};

std::optional<ColumnUnit> column_unit(Kind k, std::string_view suffix) {
  auto dim = [&]() -> std::optional<Dimension> {
    switch (k) {
      case Kind::time: return Dimension::time;
      case Kind::velocity: return Dimension::velocity;
      case Kind::angular_rate: return Dimension::angular_rate;
      case Kind::acceleration: return Dimension::acceleration;
      case Kind::angle: return Dimension::angle;
      case Kind::rotation: return Dimension::rotation_speed;
      case Kind::force: return Dimension::force;
      case Kind::moment: return Dimension::moment;
      default: return std::nullopt;
    }
  }();
  ColumnUnit cu;
  if (k == Kind::angular_acceleration) {
    if (suffix == "degps2") cu.to_si = deg, cu.angle_system = "deg";
    else if (suffix == "radps2") cu.to_si = 1.0, cu.angle_system = "rad";
    else return std::nullopt;
    return cu;
  }
  if (!dim) return std::nullopt;
  const auto u = find_unit(suffix, *dim);
  if (!u) return std::nullopt;
  cu.to_si = u->to_si;
  if (k == Kind::angle || k == Kind::angular_rate)
    cu.angle_system = (suffix == "deg" || suffix == "degps") ? "deg" : "rad";
  if (k == Kind::force || k == Kind::moment)
    cu.force_system = (suffix == "N" || suffix == "Nm") ? "N" : (suffix[0] == 'k' ? "kN" : "lbf");
  return cu;
}

std::string line_text(std::size_t line) {
  return "line " + std::to_string(line) + " (data row " + std::to_string(line - 1) + ")";
}

std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
  return std::string(s.substr(a, b - a));
}

void split(const std::string& line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i)
    if (i == line.size() || line[i] == ',') {
      out.emplace_back(line.data() + start, i - start);
      start = i + 1;
    }
}

std::optional<double> parse_number(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

constexpr std::size_t max_errors = 20;

struct CsvData {
  std::vector<CaptiveSample> samples;
  std::size_t last_line = 0;
};

CsvData read_csv(const std::string& path, Diagnostics& diag) {
  CsvData out;
  std::ifstream in(path);
  if (!in) {
    diag.add(path, "", "a readable captive-record CSV", "no such file or unreadable");
    return out;
  }
  std::string line;
  if (!std::getline(in, line)) {
    diag.add(path, "line 1", "a header line of column names with units", "an empty file");
    return out;
  }
  std::vector<std::string_view> fields;
  split(line, fields);
  std::vector<std::string> header;
  for (auto f : fields) header.push_back(trim(f));

  struct Bound {
    int slot = -1;
    double to_si = 1.0;
  };
  std::vector<Bound> bound(header.size());
  std::array<int, slot_count> slot_column;
  slot_column.fill(-1);
  std::string angle_system, angle_column, force_system, force_column;
  const std::size_t errors_before = diag.size();
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string& h = header[c];
    const std::string where = "line 1, column " + std::to_string(c + 1) + " '" + h + "'";
    const ColumnSpec* spec = nullptr;
    std::string suffix;
    ColumnUnit unit;
    if (h == "rpm") {
      static constexpr ColumnSpec rpm{"rpm", Kind::rotation, 16, false};
      spec = &rpm;
      unit.to_si = 1.0 / 60.0;
    } else if (h == "eta") {
      static constexpr ColumnSpec eta{"eta", Kind::dimensionless, 17, false};
      spec = &eta;
    } else {
      for (const auto& s : specs) {
        const std::string prefix = std::string(s.stem) + "_";
        if (h.size() > prefix.size() && h.compare(0, prefix.size(), prefix) == 0 &&
            h.substr(prefix.size()).find('_') == std::string::npos &&
            (!spec || s.stem.size() > spec->stem.size())) {
          spec = &s;
          suffix = h.substr(prefix.size());
        }
      }
      if (!spec) {
        diag.add(path, where,
                 "a captive-record column (" + std::string("t_s, u_mps, ..., udot_mps2, ..., ") +
                     "pdot_degps2, ..., delta_r_deg, delta_s_deg, delta_b_deg, rpm, eta, X_N, ..., N_Nm)",
                 "unknown column '" + h + "'");
        continue;
      }
      const auto u = column_unit(spec->kind, suffix);
      if (!u) {
        const auto other = find_unit(suffix);
        diag.add(path, where, kind_text(spec->kind),
                 other ? "'" + suffix + "', a unit of " + std::string(dimension_name(other->dimension))
                       : "unknown unit '" + suffix + "'");
        continue;
      }
      unit = *u;
    }
    if (!unit.angle_system.empty()) {
      if (angle_system.empty()) {
        angle_system = unit.angle_system;
        angle_column = h;
      } else if (unit.angle_system != angle_system) {
        diag.add(path, where,
                 "one angle unit in a record (column '" + angle_column + "' is in " + angle_system + ")",
                 "'" + h + "' in " + unit.angle_system + " (mixed units)");
        continue;
      }
    }
    if (!unit.force_system.empty()) {
      if (force_system.empty()) {
        force_system = unit.force_system;
        force_column = h;
      } else if (unit.force_system != force_system) {
        diag.add(path, where,
                 "one force unit system in a record (column '" + force_column + "' is in " +
                     force_system + ")",
                 "'" + h + "' in " + unit.force_system + " (mixed units)");
        continue;
      }
    }
    if (slot_column[spec->slot] >= 0) {
      diag.add(path, where, "each quantity once",
               "'" + std::string(spec->stem) + "' also in column '" + header[slot_column[spec->slot]] + "'");
      continue;
    }
    slot_column[spec->slot] = static_cast<int>(c);
    bound[c] = {spec->slot, unit.to_si};
  }
  for (const auto& s : specs)
    if (s.required && slot_column[s.slot] < 0)
      diag.add(path, "line 1", "a column '" + std::string(s.stem) + "_<unit>' (" + kind_text(s.kind) + ")",
               "no such column");
  if (diag.size() > errors_before) return out;

  std::size_t line_no = 1;
  std::size_t row_errors = 0;
  double t_prev = -INFINITY;
  std::array<double, slot_count> x;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    if (row_errors >= max_errors) break;
    split(line, fields);
    if (fields.size() != header.size()) {
      diag.add(path, line_text(line_no), std::to_string(header.size()) + " fields like the header",
               std::to_string(fields.size()));
      ++row_errors;
      continue;
    }
    x.fill(0.0);
    x[17] = 1.0;
    bool ok = true;
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const auto v = parse_number(fields[c]);
      if (!v || !std::isfinite(*v)) {
        diag.add(path, line_text(line_no) + ", column " + header[c], "a finite number",
                 "'" + trim(fields[c]) + "'");
        ++row_errors;
        ok = false;
        break;
      }
      x[bound[c].slot] = *v * bound[c].to_si;
    }
    if (!ok) continue;
    if (!(x[0] > t_prev)) {
      std::ostringstream f;
      f << "t = " << x[0] << " s after t = " << t_prev << " s";
      diag.add(path, line_text(line_no) + ", column " + header[slot_column[0]],
               "time increasing from row to row", f.str());
      ++row_errors;
    }
    t_prev = x[0];
    CaptiveSample s;
    s.t = x[0];
    for (int i = 0; i < 6; ++i) {
      s.nu(i) = x[1 + i];
      s.nu_dot(i) = x[7 + i];
      s.tau(i) = x[18 + i];
    }
    s.delta_r = x[13];
    s.delta_s = x[14];
    s.delta_b = x[15];
    s.rps = x[16];
    s.eta = x[17];
    out.samples.push_back(s);
    out.last_line = line_no;
  }
  if (row_errors >= max_errors)
    diag.add(path, line_text(line_no), "a readable record", "more errors (only the first " +
                                                                std::to_string(max_errors) + " shown)");
  if (diag.size() == errors_before && out.samples.size() < 2)
    diag.add(path, "", "at least two data rows", std::to_string(out.samples.size()));
  return out;
}

void append_number(std::string& s, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v + 0.0);  // + 0.0: no "-0"
  s.append(buf, r.ptr);
}

}  // namespace

std::size_t CaptiveRecord::first_fitted() const {
  if (samples.empty()) return 0;
  const double t0 = samples.front().t + run.settle - 1e-9 * std::max(1.0, run.settle);
  std::size_t i = 0;
  while (i < samples.size() && samples[i].t < t0) ++i;
  return i;
}

CaptiveRecord record_for(const CaptiveProgramme& prog, const CaptiveRun& run) {
  CaptiveRecord r;
  r.name = run.name;
  r.vehicle = prog.vehicle;
  r.programme = prog.name;
  r.run = run;
  r.reference_length = prog.reference_length;
  r.speed = run.speed;
  r.density = prog.density;
  r.reference_point = prog.reference_point;
  return r;
}

std::vector<std::string> record_columns() {
  return {"t_s",        "u_mps",       "v_mps",       "w_mps",       "p_degps",     "q_degps",
          "r_degps",    "udot_mps2",   "vdot_mps2",   "wdot_mps2",   "pdot_degps2", "qdot_degps2",
          "rdot_degps2", "delta_r_deg", "delta_s_deg", "delta_b_deg", "rpm",        "eta",
          "X_N",        "Y_N",         "Z_N",         "K_Nm",        "M_Nm",        "N_Nm"};
}

std::string write_record(const std::string& dir, const CaptiveRecord& r) {
  std::string csv;
  csv.reserve(r.samples.size() * 24 * 14 + 256);
  const auto cols = record_columns();
  for (std::size_t i = 0; i < cols.size(); ++i) csv += (i ? "," : "") + cols[i];
  csv += "\n";
  for (const auto& s : r.samples) {
    const double v[24] = {s.t,
                          s.nu(0), s.nu(1), s.nu(2), to_deg(s.nu(3)), to_deg(s.nu(4)), to_deg(s.nu(5)),
                          s.nu_dot(0), s.nu_dot(1), s.nu_dot(2), to_deg(s.nu_dot(3)),
                          to_deg(s.nu_dot(4)), to_deg(s.nu_dot(5)),
                          to_deg(s.delta_r), to_deg(s.delta_s), to_deg(s.delta_b), s.rps * 60.0, s.eta,
                          s.tau(0), s.tau(1), s.tau(2), s.tau(3), s.tau(4), s.tau(5)};
    for (int i = 0; i < 24; ++i) {
      if (i) csv += ',';
      append_number(csv, v[i]);
    }
    csv += '\n';
  }
  const std::string base = (fs::path(dir) / r.name).string();
  write_text_atomic(base + ".csv", csv);
  nlohmann::json j;
  j["freerun"] = "captive_record";
  j["name"] = r.name;
  j["csv"] = r.name + ".csv";
  j["vehicle"] = r.vehicle;
  j["programme"] = r.programme;
  j["test"] = test_entry(r.run);
  j["reference_length_m"] = r.reference_length;
  j["speed_mps"] = r.speed;
  j["water_density_kgpm3"] = r.density;
  j["reference_point_aft_of_nose_m"] = r.reference_point.aft_of_nose;
  j["reference_point_offset_m"] = {r.reference_point.y, r.reference_point.z};
  j["note_forces"] =
      "X..N: body-axis hydrodynamic force and moment about the reference point, after the "
      "inertia and weight tare (rigid-body inertia and hydrostatics removed, hydrodynamic "
      "inertia -M_A nu_dot kept)";
  j["producer"] = r.producer;
  j["freerun_version"] = version();
  j["columns"] = cols;
  write_json_atomic(base + ".json", j);
  return base + ".json";
}

CaptiveRecord read_record(const std::string& path_in) {
  CaptiveRecord r;
  std::string path = path_in;
  if (fs::path(path).extension() == ".csv") path = fs::path(path).replace_extension(".json").string();
  Diagnostics diag;
  nlohmann::json j;
  try {
    j = load_json_file(path);
  } catch (const InputError& e) {
    if (!fs::exists(path))
      throw InputError(path, "", "the JSON sidecar of a captive record", "no such file");
    throw;
  }
  r.file = path;
  JsonObjectReader s(j, path, "", diag);
  if (s.valid()) {
    const std::string tag = s.string("freerun", "");
    s.require(tag == "captive_record", "freerun", "\"captive_record\" (the file type)", "\"" + tag + "\"");
    r.name = s.string("name", fs::path(path).stem().string());
    const std::string csv = s.string("csv", "");
    r.csv_file = resolve_relative(path, csv);
    if (!csv.empty()) check_file_reference(s, "csv", r.csv_file, csv, "the record's readable CSV file");
    r.vehicle = s.string("vehicle", "");
    r.programme = s.optional_string("programme").value_or("");
    r.reference_length = s.quantity("reference_length", Dimension::length, 1.0);
    s.require(r.reference_length > 0, "reference_length_m", "a positive length",
              format_number(r.reference_length));
    r.speed = s.quantity("speed", Dimension::velocity, 1.0);
    s.require(r.speed > 0, "speed_mps", "a positive speed (the prime system's U)", format_number(r.speed));
    r.density = s.quantity("water_density", Dimension::density, 1000.0);
    s.require(r.density > 0, "water_density_kgpm3", "a positive density", format_number(r.density));
    r.reference_point.aft_of_nose = s.quantity("reference_point_aft_of_nose", Dimension::length, 0.0);
    if (s.has_quantity("reference_point_offset")) {
      const auto off = s.quantity_array("reference_point_offset", Dimension::length);
      if (off.size() == 2) {
        r.reference_point.y = off[0];
        r.reference_point.z = off[1];
      } else {
        s.error("reference_point_offset_m", "[y, z]", std::to_string(off.size()) + " values");
      }
    }
    if (const auto* p = s.raw("producer")) r.producer = *p;
    s.raw("freerun_version");
    s.raw("columns");
    if (const auto* t = s.raw("test"))
      r.run = parse_single_run(*t, path, "/test", r.reference_length, diag);
    else
      s.error("test", "the test type and parameters of the run", "it missing");
    s.finish();
    if (r.run.speed > 0 && std::abs(r.run.speed - r.speed) > 1e-9 * r.speed)
      diag.add(path, "/speed_mps", "the speed of the test (/test/speed_mps = " + format_number(r.run.speed) + ")",
               format_number(r.speed));
  }
  if (!diag.empty()) throw InputError(diag.items());
  r.run.name = r.name;
  const auto data = read_csv(r.csv_file, diag);
  r.samples = data.samples;
  if (diag.empty() && is_pmm(r.run.type)) {
    // the fitted part must hold at least one whole period
    const std::size_t i0 = r.first_fitted();
    const double dt = (r.samples.back().t - r.samples.front().t) / static_cast<double>(r.samples.size() - 1);
    const double span = i0 < r.samples.size() ? r.samples.back().t - r.samples[i0].t + dt : 0.0;
    const double T = r.run.period();
    if (span < T * (1 - 1e-6)) {
      std::ostringstream e, f;
      e << "a " << test_type_name(r.run.type) << " record of at least one period (" << T << " s at "
        << r.run.frequency << " Hz) after the settling time " << r.run.settle << " s";
      f << span << " s of data ending at t = " << r.samples.back().t << " s";
      diag.add(r.csv_file, line_text(data.last_line) + ", column t_s", e.str(), f.str());
    }
  }
  diag.throw_if_any();
  return r;
}

RecordPaths find_record_paths(const std::vector<std::string>& args) {
  RecordPaths out;
  for (const auto& a : args) {
    if (!fs::is_directory(a)) {
      out.paths.push_back(a);
      continue;
    }
    try {
      require_complete(a, "a folder of captive records");
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) out.problems.push_back(d);
      continue;
    }
    std::vector<std::string> found;
    std::set<std::string> sidecar_stems, csv_stems;
    std::vector<std::string> listed;
    std::string campaign;
    for (const auto& e : fs::directory_iterator(a)) {
      const std::string name = e.path().filename().string();
      if (name.empty() || name[0] == '.' || !e.is_regular_file()) continue;
      if (e.path().extension() == ".csv") {
        csv_stems.insert(e.path().stem().string());
        continue;
      }
      if (e.path().extension() != ".json") continue;
      nlohmann::json j;
      try {
        j = load_json_file(e.path().string());
      } catch (const InputError& err) {
        for (const auto& d : err.diagnostics()) out.problems.push_back(d);
        continue;
      }
      if (!j.is_object()) {
        out.problems.push_back({e.path().string(), "", "a JSON object (a captive-record sidecar)", json_type_name(j)});
        continue;
      }
      const std::string tag = j.value("freerun", std::string());
      if (tag == "captive_record") {
        found.push_back(e.path().string());
        sidecar_stems.insert(e.path().stem().string());
      } else if (tag == "captive_campaign" && j.contains("records") && j["records"].is_array()) {
        campaign = e.path().string();
        for (const auto& r : j["records"])
          if (r.is_string()) listed.push_back(r.get<std::string>());
      }
    }
    for (const auto& stem : csv_stems)
      if (!sidecar_stems.count(stem))
        out.problems.push_back({(fs::path(a) / (stem + ".csv")).string(), "",
                                "a captive record with its JSON sidecar " + stem + ".json beside it",
                                "no sidecar (or a sidecar that is not a captive record)"});
    for (const auto& name : listed)
      if (!sidecar_stems.count(name))
        out.problems.push_back({campaign, "/records", "the record '" + name + "' it lists, " +
                                (fs::path(a) / (name + ".json")).string(), "no such record"});
    if (found.empty() && out.problems.empty())
      out.problems.push_back({a, "", "a directory holding captive-record sidecars", "none"});
    std::sort(found.begin(), found.end());
    out.paths.insert(out.paths.end(), found.begin(), found.end());
  }
  return out;
}

std::vector<std::string> expand_record_paths(const std::vector<std::string>& args) {
  RecordPaths r = find_record_paths(args);
  if (!r.problems.empty()) throw InputError(r.problems);
  return r.paths;
}

void check_record_against_vehicle(const CaptiveRecord& r, const Vehicle& v, Diagnostics& diag) {
  const std::string f = r.label();
  if (r.vehicle != v.name)
    diag.add(f, "/vehicle", "a record of the vehicle '" + v.name + "' (" + v.file + ")", "'" + r.vehicle + "'");
  if (std::abs(r.reference_length - v.reference_length) > 1e-9 * v.reference_length)
    diag.add(f, "/reference_length_m",
             "the reference length of " + v.file + " (" + format_number(v.reference_length) + " m)",
             format_number(r.reference_length) + " m");
  const double tol = 1e-6 * v.reference_length;
  if (std::abs(r.reference_point.aft_of_nose - v.nose_x) > tol)
    diag.add(f, "/reference_point_aft_of_nose_m",
             "moments about the body-axis origin of " + v.file + ", " + format_number(v.nose_x) +
                 " m aft of the nose",
             format_number(r.reference_point.aft_of_nose) + " m aft of the nose");
  if (std::abs(r.reference_point.y) > tol || std::abs(r.reference_point.z) > tol)
    diag.add(f, "/reference_point_offset_m", "a reference point on the body x axis of " + v.file + " ([0, 0])",
             "[" + format_number(r.reference_point.y) + ", " + format_number(r.reference_point.z) + "] m");
}

}  // namespace freerun::identification
