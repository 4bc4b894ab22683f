#include "freerun/trajectory.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "freerun/input_error.hpp"
#include "freerun/units.hpp"

namespace freerun {

std::vector<std::string> trajectory_columns(const std::vector<std::string>& plane_names) {
  std::vector<std::string> c = {"t_s",      "x_m",      "y_m",      "z_m",      "phi_deg",
                                "theta_deg", "psi_deg", "u_mps",    "v_mps",    "w_mps",
                                "p_degps",  "q_degps",  "r_degps",  "U_mps",    "beta_deg",
                                "delta_r_cmd_deg", "delta_s_cmd_deg", "delta_b_cmd_deg",
                                "delta_r_deg", "delta_s_deg", "delta_b_deg"};
  for (const auto& p : plane_names) c.push_back("delta_" + p + "_deg");
  c.insert(c.end(), {"rpm", "thrust_N", "torque_Nm"});
  return c;
}

void write_text_atomic(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << text;
    if (!out) throw std::runtime_error("write failed: " + tmp);
  }
  fs::rename(tmp, path);
}

void write_json_atomic(const std::string& path, const nlohmann::json& j) {
  write_text_atomic(path, j.dump(2) + "\n");
}

void write_trajectory_csv(const std::string& path, const Trajectory& tr) {
  std::ostringstream s;
  s.precision(10);
  const auto cols = trajectory_columns(tr.plane_names);
  for (std::size_t i = 0; i < cols.size(); ++i) s << (i ? "," : "") << cols[i];
  s << "\n";
  for (const auto& x : tr.samples) {
    const double U = x.nu.head<3>().norm();
    const double beta = std::atan2(-x.nu(1), x.nu(0));  // drift angle, ITTC: beta = atan(-v/u)
    s << x.t << "," << x.p_N.x() << "," << x.p_N.y() << "," << x.p_N.z() << ","
      << to_deg(x.euler.phi) << "," << to_deg(x.euler.theta) << "," << to_deg(x.euler.psi) << ","
      << x.nu(0) << "," << x.nu(1) << "," << x.nu(2) << "," << to_deg(x.nu(3)) << ","
      << to_deg(x.nu(4)) << "," << to_deg(x.nu(5)) << "," << U << "," << to_deg(beta) << ","
      << to_deg(x.commanded.delta_r) << "," << to_deg(x.commanded.delta_s) << ","
      << to_deg(x.commanded.delta_b) << "," << to_deg(x.actual.delta_r) << ","
      << to_deg(x.actual.delta_s) << "," << to_deg(x.actual.delta_b);
    for (double a : x.planes) s << "," << to_deg(a);
    s << "," << x.rps * 60.0 << "," << x.thrust << "," << x.torque << "\n";
  }
  write_text_atomic(path, s.str());
}

namespace {
std::string format_time_pair(double a, double b) {
  std::ostringstream s;
  s << "t = " << a << " s followed by t = " << b << " s";
  return s.str();
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}
}  // namespace

Trajectory read_trajectory_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "a readable trajectory CSV", "no such file or unreadable");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "line 1", "a header line", "an empty file");
  const auto header = split(line);
  // expected columns and the SI factor of their unit
  struct Col {
    const char* name;
    double to_si;
    bool required;
  };
  const std::vector<Col> known = {
      {"t_s", 1, true},          {"x_m", 1, true},          {"y_m", 1, true},
      {"z_m", 1, false},         {"phi_deg", deg, false},   {"theta_deg", deg, false},
      {"psi_deg", deg, true},    {"u_mps", 1, false},       {"v_mps", 1, false},
      {"w_mps", 1, false},       {"p_degps", deg, false},   {"q_degps", deg, false},
      {"r_degps", deg, false},   {"delta_r_deg", deg, false}, {"delta_s_deg", deg, false},
      {"delta_r_cmd_deg", deg, false}, {"delta_s_cmd_deg", deg, false}, {"rpm", 1.0 / 60, false},
      {"thrust_N", 1, false},    {"torque_Nm", 1, false}};
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < header.size(); ++i) index[header[i]] = i;
  for (const auto& k : known) {
    if (k.required && !index.count(k.name)) {
      // a column of the same quantity in another unit is a unit error, not a missing column
      const std::string stem = std::string(k.name).substr(0, std::string(k.name).find('_') + 1);
      std::string other;
      for (const auto& h : header)
        if (h.rfind(stem, 0) == 0) other = h;
      throw InputError(path, "line 1", "a column '" + std::string(k.name) + "'",
                       other.empty() ? "no such column" : "'" + other + "' (another unit)");
    }
  }
  Trajectory tr;
  std::size_t row = 1;
  auto get = [&](const std::vector<std::string>& f, const char* name, double to_si,
                 double fallback) {
    auto it = index.find(name);
    if (it == index.end()) return fallback;
    const std::string& s = f.at(it->second);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || !std::isfinite(v))
      throw InputError(path, "row " + std::to_string(row) + ", column " + name, "a finite number",
                       "'" + s + "'");
    return v * to_si;
  };
  double t_prev = -1e300;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    const auto f = split(line);
    if (f.size() != header.size())
      throw InputError(path, "row " + std::to_string(row),
                       std::to_string(header.size()) + " fields like the header",
                       std::to_string(f.size()));
    TrajectorySample x;
    x.t = get(f, "t_s", 1, 0);
    if (!(x.t > t_prev))
      throw InputError(path, "row " + std::to_string(row) + ", column t_s",
                       "time increasing from row to row", format_time_pair(t_prev, x.t));
    t_prev = x.t;
    x.p_N = Vec3(get(f, "x_m", 1, 0), get(f, "y_m", 1, 0), get(f, "z_m", 1, 0));
    x.euler = {get(f, "phi_deg", deg, 0), get(f, "theta_deg", deg, 0), get(f, "psi_deg", deg, 0)};
    x.nu << get(f, "u_mps", 1, 0), get(f, "v_mps", 1, 0), get(f, "w_mps", 1, 0),
        get(f, "p_degps", deg, 0), get(f, "q_degps", deg, 0), get(f, "r_degps", deg, 0);
    x.actual.delta_r = get(f, "delta_r_deg", deg, 0);
    x.actual.delta_s = get(f, "delta_s_deg", deg, 0);
    x.commanded.delta_r = get(f, "delta_r_cmd_deg", deg, x.actual.delta_r);
    x.commanded.delta_s = get(f, "delta_s_cmd_deg", deg, x.actual.delta_s);
    x.rps = get(f, "rpm", 1.0 / 60, 0);
    x.thrust = get(f, "thrust_N", 1, 0);
    x.torque = get(f, "torque_Nm", 1, 0);
    tr.samples.push_back(x);
  }
  if (tr.samples.size() < 2)
    throw InputError(path, "", "at least two data rows", std::to_string(tr.samples.size()));
  return tr;
}

long first_non_finite(const Trajectory& tr) {
  for (std::size_t i = 0; i < tr.samples.size(); ++i) {
    const auto& x = tr.samples[i];
    if (!x.p_N.allFinite() || !x.nu.allFinite() || !std::isfinite(x.euler.phi) ||
        !std::isfinite(x.euler.theta) || !std::isfinite(x.euler.psi) || !std::isfinite(x.thrust))
      return static_cast<long>(i);
  }
  return -1;
}

}  // namespace freerun
