#include "cfd/drivers/open_water.hpp"

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cfd/drivers/cfd_run.hpp"
#include "freerun/input_error.hpp"
#include "freerun/json_input.hpp"
#include "freerun/version.hpp"

namespace freerun::cfd {

namespace fs = std::filesystem;

namespace {
constexpr double pi = 3.14159265358979323846;

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

/// The template with the open-water point's keys put in.
nlohmann::json point_case(const nlohmann::json& tmpl, const PropellerDefinition& p, const std::string& mesh,
                          double V_A, double n_rps, const std::string& out) {
  nlohmann::json c = tmpl;
  const double sense = p.rotation == Handedness::right ? -1.0 : 1.0;  // right-handed: Omega along -x
  if (!c.contains("flow") || !c["flow"].is_object()) c["flow"] = nlohmann::json::object();
  c["mesh"] = {{"kind", "gmsh"}, {"path", fs::absolute(mesh).string()}};
  if (tmpl.contains("mesh") && tmpl["mesh"].is_object())
    for (const char* k : {"max_non_orthogonality_deg", "max_skewness", "max_boundary_skewness"})
      if (tmpl["mesh"].contains(k)) c["mesh"][k] = tmpl["mesh"][k];
  c["flow"].erase("speed_kn");
  c["flow"]["speed_mps"] = V_A;
  c["flow"]["direction"] = {1, 0, 0};
  c["flow"]["initial_field"] = "uniform";
  c["rotating_frame"] = {{"axis", {sense, 0, 0}}, {"axis_point_m", {0, 0, 0}}, {"rpm", 60 * n_rps}};
  c["cyclic"] = {{"patch_a", "side_a"}, {"patch_b", "side_b"}, {"axis", {1, 0, 0}}, {"axis_point_m", {0, 0, 0}},
                 {"sectors", p.blades}};
  c["boundaries"] = {{"inlet", {{"type", "velocity_inlet"}}}, {"outlet", {{"type", "pressure_outlet"}}},
                     {"outer", {{"type", "slip"}}},           {"blade", {{"type", "no_slip_wall"}}},
                     {"hub", {{"type", "no_slip_wall"}}},     {"side_a", {{"type", "cyclic"}}},
                     {"side_b", {{"type", "cyclic"}}}};
  const double R = p.radius();
  c["forces"] = {{"patches", {"blade", "hub"}},
                 {"reference_point_m", {0, 0, 0}},
                 {"reference_area_m2", pi * R * R},
                 {"reference_length_m", p.diameter},
                 {"mesh_axes", "body"}};
  if (!c.contains("flow") || !c["flow"].is_object()) c["flow"] = nlohmann::json::object();
  if (!c.contains("output") || !c["output"].is_object()) c["output"] = nlohmann::json::object();
  c["output"]["directory"] = fs::absolute(out).string();
  return c;
}

void write_json(const std::string& path, const nlohmann::json& j) { std::ofstream(path) << j.dump(2) << '\n'; }
}  // namespace

std::string mesh_passage(const PropellerDefinition& p, const PassageMeshSpec& s, const std::string& work_dir,
                         const std::string& gmsh) {
  fs::create_directories(work_dir);
  const std::string geo = work_dir + "/passage.geo", msh = work_dir + "/passage.msh", log = work_dir + "/gmsh.log";
  std::ofstream(geo) << passage_geo(p, s);
  // a mesher that hangs (gmsh 4.8 can loop on a surface it cannot mesh) fails after 30 minutes
  const std::string cmd = "timeout 1800 " + shell_quote(gmsh) + " -3 -nt 1 -format msh41 -o " + shell_quote(msh) + " " + shell_quote(geo) +
                          " > " + shell_quote(log) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0 || !fs::exists(msh) || fs::file_size(msh) == 0) {
    std::string last;
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);)
      if (line.find("Error") != std::string::npos) last = line;
    throw std::runtime_error("passage mesh: step 'gmsh -3 " + geo + "' failed (exit status " + std::to_string(rc) + ")" +
                             (last.empty() ? "" : ": " + last) + "; log " + log);
  }
  return msh;
}

OpenWaterResult run_open_water(const OpenWaterRequest& r, const std::string& work_dir, bool quiet) {
  const auto p = read_propeller_definition(r.propeller_file);
  if (!p.open_water)
    throw InputError(r.propeller_file, "/open_water", "an open-water series (J, J_min, J_max, reynolds_07R)", "none");
  const auto& ow = *p.open_water;
  std::vector<double> J = r.J.empty() ? ow.J : r.J;
  for (std::size_t i = 0; i < J.size(); ++i)
    if (!(J[i] >= ow.J_min && J[i] <= ow.J_max))
      throw InputError("", "--J", "advance ratios within the case's range [" + format_number(ow.J_min) + ", " +
                                      format_number(ow.J_max) + "] (" + r.propeller_file + ", /open_water)",
                       format_number(J[i]) + " (entry " + std::to_string(i) + ")");
  const nlohmann::json tmpl = load_json_file(r.cfd_template);
  if (!tmpl.is_object()) throw InputError(r.cfd_template, "", "a cfd_case object", "another JSON value");
  // n from the Reynolds number at 0.7 R with the template's viscosity
  const double nu = tmpl.contains("fluid") && tmpl["fluid"].is_object() && tmpl["fluid"].contains("kinematic_viscosity_m2ps") &&
                            tmpl["fluid"]["kinematic_viscosity_m2ps"].is_number()
                        ? tmpl["fluid"]["kinematic_viscosity_m2ps"].get<double>()
                        : 0.0;
  if (!(nu > 0)) throw InputError(r.cfd_template, "/fluid/kinematic_viscosity_m2ps", "a positive viscosity", "none or not positive");
  const double D = p.diameter, c07 = BladeDistribution(p).at(0.7).chord_over_D * D;
  auto n_of = [&](double j) { return ow.reynolds_07R * nu / (c07 * D * std::hypot(j, 0.7 * pi)); };

  OpenWaterResult res;
  // the template checked before the mesher runs: the first point's case on a stand-in mesh path
  fs::create_directories(work_dir);
  {
    const std::string probe = work_dir + "/case-check.json";
    write_json(probe, point_case(tmpl, p, r.propeller_file, J.front() * n_of(J.front()) * D, n_of(J.front()), work_dir));
    try {
      (void)read_cfd_case(probe);
    } catch (const InputError& e) {
      throw InputError(r.cfd_template, "", "a cfd_case template that, with the open-water keys, reads",
                       std::string(e.what()));
    }
    fs::remove(probe);
  }
  const double t_mesh = cpu_seconds();
  const std::string msh = mesh_passage(p, r.mesh, work_dir + "/mesh", r.gmsh);
  res.mesh_cpu_s = cpu_seconds() - t_mesh;

  res.configuration["freerun_version"] = version();
  res.configuration["propeller"] = to_json(p);
  res.configuration["propeller_file"] = r.propeller_file;
  res.configuration["cfd_template_file"] = r.cfd_template;
  res.configuration["cfd_template"] = tmpl;
  res.configuration["mesh"] = {{"generator", "gmsh (cfd/mesh/passage_mesh.hpp)"},
                               {"level", r.mesh.level},
                               {"upstream_over_D", r.mesh.upstream_over_D},
                               {"downstream_over_D", r.mesh.downstream_over_D},
                               {"outer_radius_over_D", r.mesh.outer_radius_over_D},
                               {"blade_size_m", passage_blade_size(p, r.mesh)},
                               {"rings", {{"chordwise", r.mesh.rings.chordwise}, {"spanwise", r.mesh.rings.spanwise}}},
                               {"prism_layers", "none (gmsh 4.8 has no 3-D boundary-layer field)"}};
  res.configuration["reynolds_07R"] = ow.reynolds_07R;
  res.configuration["chord_07R_m"] = c07;
  const Vec3 e_T(-1, 0, 0), e_Omega(p.rotation == Handedness::right ? -1.0 : 1.0, 0, 0);
  for (double j : J) {
    const double n = n_of(j), V_A = j * n * D;
    std::ostringstream name;
    name << "J" << format_number(j);
    const std::string dir = work_dir + "/" + name.str();
    fs::create_directories(dir);
    const auto cj = point_case(tmpl, p, msh, V_A, n, dir);
    write_json(dir + "/case.json", cj);
    const CfdCase c = read_cfd_case(dir + "/case.json");
    RunOptions o;
    o.quiet = quiet;
    o.max_iterations_override = r.max_iterations;
    const double t0 = cpu_seconds();
    const RunSummary s = run_case(c, o);
    OpenWaterRow row;
    row.cpu_s = cpu_seconds() - t0;
    row.J = j, row.n_rps = n, row.V_A = V_A;
    row.iterations = s.iterations;
    row.status = s.status == RunStatus::converged ? "converged" : s.status == RunStatus::diverged ? "diverged" : "iteration limit";
    res.cells = s.n_cells;
    if (s.status == RunStatus::diverged) throw std::runtime_error("open water J = " + format_number(j) + ": " + s.message);
    for (const auto& f : s.forces) {
      const auto l = propeller_loads(f, e_T, e_Omega);
      (f.patch == "hub" ? row.hub_thrust_N : row.blade_thrust_N) += l.thrust_N;
      (f.patch == "hub" ? row.hub_torque_Nm : row.blade_torque_Nm) += l.torque_Nm;
      row.viscous_thrust_N += l.viscous_thrust_N;
      row.viscous_torque_Nm += l.viscous_torque_Nm;
    }
    row.thrust_N = row.blade_thrust_N + row.hub_thrust_N;
    row.torque_Nm = row.blade_torque_Nm + row.hub_torque_Nm;
    const auto w = open_water_point(row.thrust_N, row.torque_Nm, c.rho, n, D, V_A);
    row.KT = w.KT, row.KQ = w.KQ, row.eta0 = w.eta0;
    res.configuration["points"].push_back({{"J", j}, {"case", cj}});
    res.rows.push_back(row);
  }
  return res;
}

}  // namespace freerun::cfd
