// `freerun propeller ...`: propellers from a radial blade table.
//   freerun propeller geometry CASE -o DIR [--chordwise N] [--spanwise M]
//       closed named blade and hub surfaces (DIR/propeller.stl, one ASCII STL solid per
//       blade and one for the hub) and DIR/propeller.json: the resolved definition, the
//       resolution, the freerun version, each solid's triangles, closure and volume, the
//       sections measured back from the surface against the table, and the area ratios.
//   freerun propeller open-water CASE --cfd TEMPLATE -o DIR [--J J1 J2 ...] [--level L]
//       the one-blade passage meshed by gmsh and a steady run in the turning frame per J
//       (cfd/drivers/open_water.hpp): DIR/open_water.csv (J, K_T, 10 K_Q, eta_0, thrust and
//       torque of blades and hub, iterations, CPU time) and DIR/open_water.json (the same
//       rows, the resolved configuration and the freerun version), the mesh and each J's
//       case and run below DIR. Exit 2 for bad input, 3 when the mesher fails (naming the
//       step and its log).
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "freerun/input_error.hpp"
#include "freerun/json_input.hpp"
#include "freerun/output_dir.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/version.hpp"

#ifdef FREERUN_HAVE_CFD
#include "cfd/drivers/open_water.hpp"
#include "cfd/mesh/propeller_geometry.hpp"
#endif

namespace freerun::cli {

bool check_propeller_file(const std::string& tag, const std::string& file) {
#ifdef FREERUN_HAVE_CFD
  if (tag == "propeller") return (void)cfd::read_propeller_definition(file), true;
#endif
  (void)tag, (void)file;
  return false;
}

#ifdef FREERUN_HAVE_CFD
namespace {

void geometry_action(const std::string& file, const std::string& out, int chordwise, int spanwise) {
  if (chordwise < 8 || chordwise > 400)
    throw InputError("", "--chordwise", "8 to 400 points per section side", std::to_string(chordwise));
  if (spanwise < 5 || spanwise > 400)
    throw InputError("", "--spanwise", "5 to 400 sections", std::to_string(spanwise));
  const auto p = cfd::read_propeller_definition(file);
  const cfd::PropellerResolution res{chordwise, spanwise};
  const auto solids = cfd::make_propeller_surface(p, res);  // InputError when the hub is too short

  nlohmann::json report;
  report["freerun_version"] = version();
  report["case"] = file;
  report["propeller"] = cfd::to_json(p);
  report["resolution"] = {{"chordwise", chordwise}, {"spanwise", spanwise}};
  std::ostringstream text;
  text << std::fixed;
  for (const auto& s : solids) {
    const auto e = cfd::check_edges(s);
    if (e.open_or_nonmanifold || e.misoriented)
      throw std::runtime_error(s.name + ": " + std::to_string(e.open_or_nonmanifold) + " open and " +
                               std::to_string(e.misoriented) + " misoriented edges");
    report["solids"].push_back({{"name", s.name},
                                {"triangles", s.triangles.size()},
                                {"open_edges", e.open_or_nonmanifold},
                                {"misoriented_edges", e.misoriented},
                                {"volume_m3", cfd::enclosed_volume(s)}});
    text << "  " << std::left << std::setw(9) << s.name << std::right << std::setw(7) << s.triangles.size()
         << " triangles, closed, outward, volume " << std::setprecision(4) << std::scientific
         << cfd::enclosed_volume(s) << " m^3\n"
         << std::fixed;
  }
  const auto rows = cfd::check_sections(p, solids);
  double worst = 0;
  text << "  sections measured back from " << solids.front().name << " (errors in % of D):\n"
       << "     r/R   chord  c dphi   pitch  thickn  camber    skew    rake\n";
  for (const auto& r : rows) {
    report["sections"].push_back({{"r_over_R", r.r_over_R},
                                  {"chord_over_D", r.measured.chord / p.diameter},
                                  {"pitch_over_D", r.measured.pitch / p.diameter},
                                  {"thickness_over_D", r.measured.thickness / p.diameter},
                                  {"camber_over_D", r.measured.camber / p.diameter},
                                  {"skew_deg", r.measured.skew * 180 / 3.14159265358979323846},
                                  {"rake_over_D", r.measured.rake / p.diameter},
                                  {"errors_percent_of_D",
                                   {{"chord", r.chord_error},
                                    {"pitch_angle_c_dphi", r.pitch_angle_error},
                                    {"pitch", r.pitch_error},
                                    {"thickness", r.thickness_error},
                                    {"camber", r.camber_error},
                                    {"skew_r_dtheta", r.skew_error},
                                    {"rake", r.rake_error}}}});
    worst = std::max(worst, r.max_error());
    text << "   " << std::setprecision(3) << r.r_over_R << std::setprecision(4);
    for (double v : {r.chord_error, r.pitch_angle_error, r.pitch_error, r.thickness_error, r.camber_error,
                     r.skew_error, r.rake_error})
      text << std::setw(8) << v;
    text << "\n";
  }
  report["max_section_error_percent_of_D"] = worst;
  const auto surf = cfd::area_ratios_from_surface(solids.front(), p);
  const auto table = cfd::area_ratios_from_table(p);
  report["area_ratios"] = {{"expanded", {{"surface", surf.expanded}, {"table", table.expanded}}},
                           {"projected", {{"surface", surf.projected}, {"table_chord_cos_phi", table.projected}}}};
  text << std::setprecision(4) << "  A_E/A_0 " << surf.expanded << " from the surface, " << table.expanded
       << " from the table's c/D\n"
       << "  A_P/A_0 " << surf.projected << " from the surface, " << table.projected
       << " from the table's c cos(phi)\n";

  OutputDir dir(out, OutputDir::Mode::staged);
  cfd::write_stl_ascii(solids, dir.path() + "/propeller.stl");
  write_json_atomic(dir.path() + "/propeller.json", report);
  dir.commit();
  std::cout << "propeller " << p.name << " (" << file << "): " << p.blades << " blades, D = " << p.diameter
            << " m, " << chordwise << " x " << spanwise << "\n"
            << text.str() << "  largest section error " << std::setprecision(4) << worst << " % of D\n"
            << "written " << out << "/propeller.stl and " << out << "/propeller.json\n";
}

void open_water_action(const std::string& file, const std::string& out, const std::string& cfd_template,
                       const std::vector<double>& J, const std::string& level, int iterations, double size_scale) {
  cfd::OpenWaterRequest r;
  r.propeller_file = file;
  r.cfd_template = cfd_template;
  r.J = J;
  r.mesh.level = cfd::passage_level_from_string(level);
  if (r.mesh.level < 0) throw InputError("", "--level", "coarse, medium or fine", "\"" + level + "\"");
  if (iterations == 0 || iterations < -1) throw InputError("", "--iterations", "a positive iteration count", std::to_string(iterations));
  if (!(size_scale > 0 && size_scale <= 100)) throw InputError("", "--size-scale", "a factor in (0, 100]", format_number(size_scale));
  r.mesh.size_scale = size_scale;
  r.max_iterations = iterations;
  OutputDir dir(out, OutputDir::Mode::staged);
  const auto res = cfd::run_open_water(r, dir.path(), false);
  std::ostringstream csv;
  csv << std::setprecision(9)
      << "J,KT,KQ10,eta0,n_rps,V_A_mps,thrust_N,torque_Nm,blade_thrust_N,blade_torque_Nm,hub_thrust_N,hub_torque_Nm,"
         "viscous_thrust_N,viscous_torque_Nm,iterations,status,cpu_s\n";
  nlohmann::json j;
  j["freerun"] = "open_water";
  j["version"] = version();
  j["level"] = level;
  j["cells"] = res.cells;
  j["mesh_cpu_s"] = res.mesh_cpu_s;
  j["configuration"] = res.configuration;
  j["columns"] = "whole wheel from the passage (x Z); thrust along -x, torque the shaft supplies; K_T = T/(rho n^2 D^4), "
                 "K_Q = Q/(rho n^2 D^5), eta_0 = J K_T/(2 pi K_Q)";
  for (const auto& w : res.rows) {
    csv << w.J << ',' << w.KT << ',' << 10 * w.KQ << ',' << w.eta0 << ',' << w.n_rps << ',' << w.V_A << ',' << w.thrust_N << ','
        << w.torque_Nm << ',' << w.blade_thrust_N << ',' << w.blade_torque_Nm << ',' << w.hub_thrust_N << ',' << w.hub_torque_Nm
        << ',' << w.viscous_thrust_N << ',' << w.viscous_torque_Nm << ',' << w.iterations << ',' << w.status << ',' << w.cpu_s
        << '\n';
    j["rows"].push_back({{"J", w.J}, {"KT", w.KT}, {"KQ10", 10 * w.KQ}, {"eta", w.eta0}, {"n_rps", w.n_rps},
                         {"V_A_mps", w.V_A}, {"thrust_N", w.thrust_N}, {"torque_Nm", w.torque_Nm},
                         {"blade_thrust_N", w.blade_thrust_N}, {"blade_torque_Nm", w.blade_torque_Nm},
                         {"hub_thrust_N", w.hub_thrust_N}, {"hub_torque_Nm", w.hub_torque_Nm},
                         {"iterations", w.iterations}, {"status", w.status}, {"cpu_s", w.cpu_s}});
  }
  write_text_atomic(dir.path() + "/open_water.csv", csv.str());
  write_json_atomic(dir.path() + "/open_water.json", j);
  dir.commit();
  std::cout << "open water (" << file << "), " << res.cells << " cells, level " << level << "\n"
            << "      J      K_T    10K_Q    eta_0  iterations  CPU s\n";
  for (const auto& w : res.rows)
    std::cout << std::fixed << std::setprecision(4) << std::setw(7) << w.J << std::setw(9) << w.KT << std::setw(9) << 10 * w.KQ
              << std::setw(9) << w.eta0 << std::setw(12) << w.iterations << std::setw(7) << std::setprecision(0) << w.cpu_s
              << "  " << w.status << "\n";
  std::cout << "written " << out << "/open_water.csv and " << out << "/open_water.json\n";
}

}  // namespace
#endif

void add_propeller_commands(CLI::App& app) {
#ifdef FREERUN_HAVE_CFD
  auto* group = app.add_subcommand("propeller", "Propellers from a radial blade table");
  group->require_subcommand(1);
  auto* cmd = group->add_subcommand("geometry", "Closed blade and hub surfaces (ASCII STL) from a propeller case");
  const auto [file, out] = add_file_to_folder(cmd, "CASE", "propeller case file (\"freerun\": \"propeller\")",
                                              "output directory");
  auto chordwise = std::make_shared<int>(40);
  auto spanwise = std::make_shared<int>(30);
  cmd->add_option("--chordwise", *chordwise, "points per section side (default 40)");
  cmd->add_option("--spanwise", *spanwise, "sections from root to tip, the table's radii added (default 30)");
  set_action(cmd, [file, out, chordwise, spanwise] { geometry_action(*file, *out, *chordwise, *spanwise); });

  auto* ow = group->add_subcommand("open-water", "K_T, 10 K_Q and eta_0 over J on a one-blade passage (gmsh, rotating frame)");
  const auto [ow_file, ow_out] = add_file_to_folder(ow, "CASE", "propeller case file with an open_water series", "output directory");
  auto tmpl = std::make_shared<std::string>();
  auto J = std::make_shared<std::vector<double>>();
  auto level = std::make_shared<std::string>("coarse");
  auto iterations = std::make_shared<int>(-1);
  auto scale = std::make_shared<double>(1.0);
  ow->add_option("--cfd", *tmpl, "cfd_case template: fluid, turbulence, schemes, solvers, simple, output intervals")->required();
  ow->add_option("--J", *J, "advance ratios to run (default: the case's series)");
  ow->add_option("--level", *level, "passage mesh level: coarse, medium or fine (default coarse)");
  ow->add_option("--iterations", *iterations, "SIMPLE iterations per J instead of the template's");
  ow->add_option("--size-scale", *scale, "all mesh sizes times this (default 1)");
  set_action(ow, [ow_file, ow_out, tmpl, J, level, iterations, scale] {
    open_water_action(*ow_file, *ow_out, *tmpl, *J, *level, *iterations, *scale);
  });
#else
  (void)app;
#endif
}

}  // namespace freerun::cli
