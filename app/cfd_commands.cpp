// `freerun mesh` and `freerun cfd ...`: owned by the cfd/ work (issue 4 onwards).
//   freerun mesh MESH_SPEC --level L -o DIR      body-of-revolution mesh -> polyMesh + VTK + quality;
//                                                an appended hull's snappyHexMesh spec
//                                                ("openfoam_snappy_mesh") -> blockMesh, snappyHexMesh,
//                                                checkMesh -> polyMesh + freerun's quality
//   freerun cfd run CASE [--restart]             SIMPLE/PIMPLE run (exit 3 if it diverged)
//   freerun cfd gci --h H1 H2 H3 --f F1 F2 F3     grid convergence index (Celik et al. 2008)
//   freerun cfd gci --runs FINE MEDIUM COARSE [-o uncertainty.json]
//                                                the grid uncertainty of every metric of three
//                                                runs (metrics.json, mesh_cells of trajectory.json)
//   freerun cfd captive ... / cfd simulate ...    captive programmes, free runs (own files)
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/commands.hpp"
#include "freerun/input_error.hpp"
#include "freerun/json_input.hpp"
#include "freerun/output_dir.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/version.hpp"

#ifdef FREERUN_HAVE_CFD
#include "cfd/drivers/cfd_run.hpp"
#include "cfd/drivers/gci.hpp"
#include "cfd/mesh/mesh_io.hpp"
#include "cfd/mesh/mesh_quality.hpp"
#include "cfd/mesh/revolution_mesher.hpp"
#endif
#ifdef FREERUN_HAVE_OPENFOAM
#include <chrono>
#include <nlohmann/json.hpp>

#include "cfd/openfoam/foam_environment.hpp"
#include "cfd/openfoam/snappy_mesh.hpp"
#endif

namespace freerun::cli {

void add_cfd_commands(CLI::App& app) {
#ifdef FREERUN_HAVE_CFD
  {
    auto* cmd = app.add_subcommand(
        "mesh", "Generate a body-of-revolution mesh, or an appended hull's snappyHexMesh mesh (polyMesh, quality report)");
    const auto [spec, out] = add_file_to_folder(
        cmd, "VEHICLE",
        "mesh specification file (\"freerun\": \"cfd_mesh\", or \"openfoam_snappy_mesh\" for an appended hull)",
        "output case directory (polyMesh in DIR/constant/polyMesh)");
    auto level = std::make_shared<std::string>("medium");
    cmd->add_option("--level", *level, "coarse | medium | fine")->required();
    set_action(cmd, [spec, level, out] {
      using namespace freerun::cfd;
#ifdef FREERUN_HAVE_OPENFOAM
      if (openfoam::is_snappy_mesh_spec(*spec)) {
        const auto s = openfoam::read_snappy_mesh_spec(*spec);
        const MeshLevel l = mesh_level_from_string(*level, *spec);
        const int shift = l == MeshLevel::coarse ? -1 : l == MeshLevel::fine ? 1 : 0;
        const auto t0 = std::chrono::steady_clock::now();
        // in place: the logs of a failed step stay for reading (with the incomplete marker)
        OutputDir dir(*out, OutputDir::Mode::in_place);
        try {
          openfoam::mesh_with_snappy(s, shift, dir.path());
        } catch (const openfoam::FoamError& e) {
          throw RunFailure(std::string("meshing ") + *spec + " at level " + *level + ": " + e.what());
        }
        const double t_mesh = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        Mesh m = read_polymesh(dir.path() + "/constant/polyMesh");
        validate_mesh(m, dir.path() + "/constant/polyMesh");
        const auto q = mesh_quality(m);
        const std::string qt = q.text();
        write_text_atomic(dir.path() + "/mesh_quality.txt", "freerun " + std::string(version()) + "\n" + qt);
        nlohmann::json sum;
        sum["freerun_version"] = version();
        sum["spec"] = *spec;
        sum["level"] = *level;
        sum["cells"] = m.n_cells;
        sum["faces"] = m.n_faces();
        sum["meshing_wall_time_s"] = t_mesh;
        sum["refinement_ratio"] = s.refinement_ratio > 0 ? s.refinement_ratio : 2.0;
        if (s.layer_yplus > 0) sum["layer_target_yplus_medium"] = s.layer_yplus;
        sum["deflection_deg"] = s.deflection_deg;
        for (const auto& [name, n] : openfoam::read_boundary_faces(dir.path())) sum["patch_faces"][name] = n;
        sum["quality"] = qt;
        write_text_atomic(dir.path() + "/mesh_summary.json", sum.dump(2) + "\n");
        dir.commit();
        std::printf("mesh %s level %s: %d cells, meshed in %.1f s (blockMesh, snappyHexMesh, checkMesh; logs in %s)\n",
                    spec->c_str(), level->c_str(), m.n_cells, t_mesh, dir.path().c_str());
        std::cout << qt;
        return;
      }
#endif
      const auto s = at_level(read_revolution_mesh_spec(*spec), mesh_level_from_string(*level, *spec));
      check_revolution_mesh_memory(s, *spec, false);
      OutputDir dir(*out, OutputDir::Mode::staged);
      Mesh m = make_revolution_mesh(s);
      validate_mesh(m, *spec);
      write_polymesh(m, dir.path() + "/constant/polyMesh");
      write_vtk(m, dir.path() + "/mesh.vtk", {});
      const auto q = mesh_quality(m);
      write_text_atomic(dir.path() + "/mesh_quality.txt", "freerun " + std::string(version()) + "\n" + q.text());
      dir.commit();
      std::cout << "mesh " << *spec << " level " << *level << ": first cell height " << s.first_cell_height
                << " m\n" << q.text();
    });
  }
  auto* cfd = app.add_subcommand("cfd", "URANS finite-volume solver");
  cfd->require_subcommand(1);
  add_cfd_captive_command(*cfd);
  add_cfd_freerun_command(*cfd);
  {
    auto* cmd = cfd->add_subcommand("run", "Run a CFD case (steady SIMPLE or transient PIMPLE)");
    auto file = std::make_shared<std::string>();
    auto restart = std::make_shared<bool>(false);
    cmd->add_option("CASE", *file, "case file (\"freerun\": \"cfd_case\")")->required();
    cmd->add_flag("--restart", *restart, "continue from OUTPUT/checkpoint.bin");
    set_action(cmd, [file, restart] {
      using namespace freerun::cfd;
      const CfdCase c = read_cfd_case(*file);
      RunOptions o;
      o.restart = *restart;
      if (c.mesh_kind == "generate")  // the memory estimate before the output folder is made
        check_revolution_mesh_memory(at_level(read_revolution_mesh_spec(c.mesh_path), mesh_level_from_string(c.mesh_level, c.file)),
                                     c.mesh_path, true);
      OutputDir dir(c.output_dir, OutputDir::Mode::in_place, "/output/directory of " + *file);
      const RunSummary s = run_case(c, o);
      if (s.status != RunStatus::diverged) dir.commit();
      for (const auto& f : s.forces)
        std::printf("%s: X %.6g N (pressure %.6g, viscous %.6g), body axes\n", f.patch.c_str(), f.total_N().x(),
                    f.pressure_N.x(), f.viscous_N.x());
      if (s.trip_wire_N) std::printf("trip wire: X %.6g N, body axes\n", s.trip_wire_N->x());
      std::printf("%s after %d iterations, %.1f s, %d cells\n", s.message.c_str(), s.iterations, s.wall_time_s, s.n_cells);
      if (s.status == RunStatus::diverged) throw RunFailure(s.message);
    });
  }
  {
    auto* cmd = cfd->add_subcommand("gci", "Grid convergence index from coarse-medium-fine solutions");
    auto h = std::make_shared<std::vector<double>>();
    auto f = std::make_shared<std::vector<double>>();
    auto runs = std::make_shared<std::vector<std::string>>();
    auto out = std::make_shared<std::string>();
    cmd->add_option("--h", *h, "representative cell sizes h1 (fine) h2 h3 (coarse), or cell counts with --cells")
        ->expected(3);
    cmd->add_option("--f", *f, "solutions f1 (fine) f2 f3 (coarse)")->expected(3);
    cmd->add_option("--runs", *runs,
                    "instead of --h/--f: three run directories, fine medium coarse (free runs of `freerun cfd simulate` or "
                    "fast-model runs: metrics.json, and mesh_cells in trajectory.json)")
        ->expected(3);
    cmd->add_option("-o,--output", *out,
                    "with --runs: write the intervals as uncertainty.json (metric_intervals, which `freerun compare` "
                    "shows for a run whose directory holds it)");
    auto cells = std::make_shared<bool>(false);
    auto dim = std::make_shared<int>(3);
    cmd->add_flag("--cells", *cells, "--h gives cell counts N; h = N^(-1/dim)");
    cmd->add_option("--dim", *dim, "dimension for --cells and --runs (2 for a wedge, 3)");
    set_action(cmd, [h, f, runs, out, cells, dim] {
      using namespace freerun::cfd;
      if (*dim != 2 && *dim != 3) throw InputError("", "--dim", "2 or 3", std::to_string(*dim));
      if (!runs->empty()) {
        if (!h->empty() || !f->empty()) throw InputError("", "--runs", "either --runs or --h and --f", "both");
        std::array<nlohmann::json, 3> m;
        std::array<double, 3> hh{};
        std::array<long, 3> n{};
        for (int k = 0; k < 3; ++k) {
          const std::string dir = (*runs)[k];
          for (const char* file : {"metrics.json", "trajectory.json"})
            if (!std::filesystem::exists(dir + "/" + file))
              throw InputError(dir, "", std::string("a run directory with ") + file, "none");
          m[k] = load_json_file(dir + "/metrics.json");
          const auto side = load_json_file(dir + "/trajectory.json");
          if (!side.contains("mesh_cells") || !side["mesh_cells"].is_number_integer())
            throw InputError(dir + "/trajectory.json", "/mesh_cells", "the mesh's cell count (a CFD run)", "none");
          n[k] = side["mesh_cells"].get<long>();
          hh[k] = std::pow(static_cast<double>(n[k]), -1.0 / *dim);
        }
        if (!(n[0] > n[1] && n[1] > n[2]))
          throw InputError("", "--runs", "fine, medium, coarse: decreasing cell counts",
                           std::to_string(n[0]) + ", " + std::to_string(n[1]) + ", " + std::to_string(n[2]));
        const auto us = metric_grid_uncertainty(m, hh);
        nlohmann::json metrics = nlohmann::json::object(), intervals = nlohmann::json::object();
        std::printf("%-28s %12s %12s %12s  %-11s %7s %10s  %s\n", "metric", "fine", "medium", "coarse", "kind", "p", "GCI_fine",
                    "interval");
        for (const auto& u : us) {
          if (!std::isfinite(u.f[0]) || !std::isfinite(u.f[1]) || !std::isfinite(u.f[2]) || !std::isfinite(u.low) ||
              !std::isfinite(u.high)) {
            std::printf("%-28s not finite in every run; left out\n", u.name.c_str());
            continue;
          }
          const bool ordered = (u.kind == "monotone" || u.kind == "oscillatory") && std::isfinite(u.gci.p) &&
                               std::isfinite(u.gci.gci_fine) && std::isfinite(u.gci.f_ext) &&
                               std::isfinite(u.gci.gci_medium);
          char p[32] = "-", gci[32] = "-";
          if (ordered) {
            std::snprintf(p, sizeof p, "%.3g", u.gci.p);
            std::snprintf(gci, sizeof gci, "%.3g%%", 100 * u.gci.gci_fine);
          }
          std::printf("%-28s %12.6g %12.6g %12.6g  %-11s %7s %10s  [%.6g, %.6g]\n", u.name.c_str(), u.f[0], u.f[1], u.f[2],
                      u.kind.c_str(), p, gci, u.low, u.high);
          nlohmann::json e = {{"fine", u.f[0]}, {"medium", u.f[1]}, {"coarse", u.f[2]}, {"kind", u.kind},
                              {"interval", {u.low, u.high}}};
          if (ordered)
            e.update({{"p", u.gci.p}, {"f_extrapolated", u.gci.f_ext}, {"gci_fine", u.gci.gci_fine},
                      {"gci_medium", u.gci.gci_medium}});
          metrics[u.name] = e;
          intervals[u.name] = {u.low, u.high};
        }
        if (!out->empty()) {
          write_json_atomic(*out, {{"freerun", "grid_uncertainty"},
                                   {"freerun_version", version()},
                                   {"method", "Celik et al. (2008) GCI about the fine run; oscillatory: half the range of "
                                              "the three (Stern et al. 2001); diverging or no order: the range of the three"},
                                   {"runs", *runs},
                                   {"cells", n},
                                   {"dim", *dim},
                                   {"metrics", metrics},
                                   {"metric_intervals", intervals}});
          std::printf("written to %s\n", out->c_str());
        }
        return;
      }
      if (h->size() != 3 || f->size() != 3)
        throw InputError("", "--h, --f", "three cell sizes and three solutions (or --runs)", "");
      std::vector<double> hh = *h;
      if (*cells)
        for (auto& x : hh) x = std::pow(x, -1.0 / *dim);
      if (!(hh[0] < hh[1] && hh[1] < hh[2]))
        throw InputError("", "--h", "h1 < h2 < h3 (fine to coarse)", "");
      for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(hh[k]) || !(hh[k] > 0))
          throw InputError("", "--h", *cells ? "positive cell counts" : "positive cell sizes",
                           format_number((*h)[k]) + " (value " + std::to_string(k + 1) + ")");
        if (!std::isfinite((*f)[k]))
          throw InputError("", "--f", "finite solutions", format_number((*f)[k]) + " (value " + std::to_string(k + 1) + ")");
      }
      if (*dim != 2 && *dim != 3) throw InputError("", "--dim", "2 or 3", std::to_string(*dim));
      const auto g = grid_convergence_index(hh[0], hh[1], hh[2], (*f)[0], (*f)[1], (*f)[2]);
      for (double x : {g.p, g.f_ext, g.e_a21, g.e_ext21, g.gci_fine, g.gci_medium})
        if (!g.diverging && !g.equal && !std::isfinite(x))
          throw RunFailure("the grid convergence index is not defined for these solutions (p = " + format_number(g.p) +
                           ", e_a21 = " + format_number(g.e_a21) + "): " + g.note);
      if (g.diverging || g.equal) {
        if (std::isfinite(g.e_a21)) std::printf("e_a21 = %.4f %%\n", 100 * g.e_a21);
        else std::printf("e_a21 undefined (f1 = 0)\n");
        std::printf("%s\n", g.note.c_str());
        return;
      }
      std::printf("apparent order p = %.4f\nextrapolated f = %.6g\ne_a21 = %.4f %%\ne_ext21 = %.4f %%\nGCI_fine = %.4f %%\nGCI_medium = %.4f %%\n%s\n",
                  g.p, g.f_ext, 100 * g.e_a21, 100 * g.e_ext21, 100 * g.gci_fine, 100 * g.gci_medium, g.note.c_str());
    });
  }
#else
  (void)app;
#endif
}

}  // namespace freerun::cli
