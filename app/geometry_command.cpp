// `freerun geometry GEOMETRY -o DIR [--resolution M] [--deflection NAME=DEG ...]`: the
// surfaces of a "body_geometry" file (cfd/mesh/body_geometry.hpp), one closed ASCII STL
// solid per part in DIR/<part>.stl, for snappyHexMesh and gmsh; DIR/offsets.json holds
// the revolution mesher's tabulated offsets and DIR/geometry_summary.json the enclosed
// volume and wetted area of the assembly with the resolved options and the version.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "freerun/input_error.hpp"
#include "freerun/json_input.hpp"
#include "freerun/output_dir.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/version.hpp"

#ifdef FREERUN_HAVE_CFD
#include "cfd/mesh/body_geometry.hpp"
#endif

namespace freerun::cli {

void add_geometry_command(CLI::App& app) {
#ifdef FREERUN_HAVE_CFD
  auto* cmd = app.add_subcommand("geometry", "Write the closed part surfaces (ASCII STL) and mesher offsets of a geometry file");
  const auto [file, out] = add_file_to_folder(cmd, "GEOMETRY", "geometry file (\"freerun\": \"body_geometry\")",
                                              "output directory (DIR/<part>.stl)");
  auto resolution = std::make_shared<double>(0.01);
  auto deflections = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--resolution", *resolution, "target edge length along the surfaces, m (generated scale; default 0.01)");
  cmd->add_option("--deflection", *deflections, "plane deflection NAME=DEG (repeatable; e.g. down_stbd=10)");
  set_action(cmd, [file, out, resolution, deflections] {
    using namespace freerun::cfd;
    const BodyGeometry g = read_body_geometry(*file);
    Diagnostics d;
    if (!(*resolution > 0) || !std::isfinite(*resolution))
      d.add("(command line)", "--resolution", "a positive length in m", format_number(*resolution));
    BodySurfaceOptions o;
    o.resolution = *resolution;
    const auto names = body_part_names(g);
    for (const auto& a : *deflections) {
      const auto eq = a.find('=');
      const std::string name = eq == std::string::npos ? a : a.substr(0, eq);
      const bool plane = std::find(names.begin(), names.end(), name) != names.end() && name != "hull" &&
                         name != "hub" && name != "sail" && name.rfind("fairing_", 0) != 0;
      double deg = 0;
      bool number = false;
      if (eq != std::string::npos) {
        try {
          std::size_t used = 0;
          deg = std::stod(a.substr(eq + 1), &used);
          number = used == a.size() - eq - 1 && std::isfinite(deg);
        } catch (const std::exception&) {
        }
      }
      if (!plane) d.add("(command line)", "--deflection " + a, "NAME=DEG with NAME a plane of " + *file, "'" + name + "'");
      else if (!number) d.add("(command line)", "--deflection " + a, "NAME=DEG with DEG a number", "'" + a + "'");
      else o.deflection[name] = deg * 3.14159265358979323846 / 180.0;
    }
    d.throw_if_any();
    OutputDir dir(*out, OutputDir::Mode::staged);
    const auto solids = make_body_surfaces(g, o);
    const auto table = revolution_offset_table(g);
    const auto m = measure_assembly(solids, std::max(0.2 * *resolution, 5e-4));
    nlohmann::json summary;
    summary["freerun_version"] = version();
    summary["geometry"] = *file;
    summary["resolution_m"] = *resolution;
    summary["deflection_deg"] = nlohmann::json::object();
    for (const auto& [n, v] : o.deflection) summary["deflection_deg"][n] = v * 180 / 3.14159265358979323846;
    summary["volume_m3"] = m.volume;
    summary["wetted_area_m2"] = m.wetted_area;
    summary["rays"] = m.rays;
    summary["odd_rays"] = m.odd_rays;
    std::cout << "geometry " << *file << " (scale 1:" << g.scale_ratio << "), resolution " << *resolution << " m\n";
    for (const auto& s : solids) {
      write_stl_ascii({s}, dir.path() + "/" + s.name + ".stl");
      const auto e = check_edges(s);
      summary["parts"][s.name] = {{"triangles", s.triangles.size()},
                                  {"enclosed_volume_m3", m.part_volume.at(s.name)},
                                  {"wetted_area_m2", m.part_wetted_area.at(s.name)},
                                  {"open_edges", e.open_or_nonmanifold},
                                  {"misoriented_edges", e.misoriented}};
      std::printf("  %-16s %7zu triangles  volume %.6f m^3  wetted %.5f m^2\n", s.name.c_str(), s.triangles.size(),
                  m.part_volume.at(s.name), m.part_wetted_area.at(s.name));
    }
    std::printf("  assembly: volume %.6f m^3 (union), wetted area %.4f m^2\n", m.volume, m.wetted_area);
    write_text_atomic(dir.path() + "/geometry_summary.json", summary.dump(2) + "\n");
    nlohmann::json off;
    off["freerun_version"] = version();
    off["geometry"] = *file;
    off["note"] = "the revolution mesher's hull profile (hull and hub), x from the nose tip, m";
    off["offsets"] = {{"x_m", table.x}, {"r_m", table.r}};
    write_text_atomic(dir.path() + "/offsets.json", off.dump(1) + "\n");
    dir.commit();
  });
#else
  (void)app;
#endif
}

}  // namespace freerun::cli
