// The steady solver's speed and memory on an unstructured polyMesh against the structured
// hull mesh (issue 23, "Speed and memory"): one command runs N SIMPLE iterations of
//   1. the structured SUBOFF hull mesh with its own numerics (cases/suboff/cfd-captive-case.json
//      at the medium level of cfd-captive-mesh.json unless STRUCT_CASE is given),
//   2. the same structured mesh with the polyMesh case's numerics (schemes, face corrections,
//      non-orthogonal correctors, linear solvers, relaxation), which separates the mesh's
//      share of the cost from the numerics' share,
//   3. the polyMesh case itself (e.g. results/appended-meshes/appended-tow-coarse.json with its
//      mesh path pointing at the coarse appended SUBOFF from `freerun mesh`),
// each in a child process of its own, and prints cell-iterations per CPU second of the
// iterations alone (RunSummary::iterations_cpu_s: no mesh, setup or potential start), their
// ratio to run 1, and the peak resident memory of the child per cell. Ratios within one
// command on the shared machine, never absolute timings; CPU time is the steadier figure.
//   build/bench/bench_cfd_polymesh POLY_CASE [N=20] [STRUCT_CASE]
// OMP_NUM_THREADS=1 for the per-core rate.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "cfd/drivers/cfd_case.hpp"
#include "cfd/drivers/cfd_run.hpp"

using namespace freerun::cfd;

namespace {

struct Measured {
  int cells = 0, iterations = 0;
  double faces_per_cell = 0;
  double cpu_s = 0, wall_s = 0, X_N = 0;
  long peak_rss_kB = 0;
  bool ok = false;
};

// Run the case in a child process (its peak RSS is then its own) and read back the figures.
Measured run_in_child(const CfdCase& c, int n) {
  int fd[2];
  if (pipe(fd) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    Measured m;
    try {
      RunOptions o;
      o.quiet = true;
      o.max_iterations_override = n;
      const RunSummary r = run_case(c, o);
      m.cells = r.n_cells;
      m.iterations = r.iterations;
      m.cpu_s = r.iterations_cpu_s;
      m.wall_s = r.wall_time_s;
      for (const auto& f : r.forces) m.X_N += f.total_N().x();
      const Mesh mesh = load_case_mesh(c);  // after the run: not in its peak memory
      m.faces_per_cell = double(mesh.cell_faces.size()) / std::max(mesh.n_cells, 1);
      m.ok = r.status != RunStatus::diverged;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", c.file.c_str(), e.what());
    }
    const ssize_t w = write(fd[1], &m, sizeof m);
    _exit(w == static_cast<ssize_t>(sizeof m) ? 0 : 1);
  }
  close(fd[1]);
  Measured m;
  const ssize_t got = read(fd[0], &m, sizeof m);
  close(fd[0]);
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  if (got != static_cast<ssize_t>(sizeof m)) return {};
  m.peak_rss_kB = ru.ru_maxrss;
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_cfd_polymesh POLY_CASE [N=20] [STRUCT_CASE]\n");
    return 2;
  }
  const int n = argc > 2 ? std::atoi(argv[2]) : 20;
  const CfdCase poly = read_cfd_case(argv[1]);
  CfdCase structured;
  if (argc > 3) {
    structured = read_cfd_case(argv[3]);
  } else {
    structured = read_cfd_case(std::string(FREERUN_SOURCE_DIR) + "/cases/suboff/cfd-captive-case.json");
    structured.mesh_level = "medium";
    structured.speed = poly.speed;
  }
  CfdCase structured_poly_numerics = structured;
  structured_poly_numerics.flow = poly.flow;
  structured_poly_numerics.div_turbulence = poly.div_turbulence;
  structured_poly_numerics.grad_turbulence = poly.grad_turbulence;
  structured_poly_numerics.turbulence_solver = poly.turbulence_solver;
  structured_poly_numerics.alpha_turbulence = poly.alpha_turbulence;
  struct Row {
    const char* name;
    CfdCase c;
  } rows[] = {{"structured", structured}, {"structured, polyMesh numerics", structured_poly_numerics}, {"polyMesh", poly}};
  std::printf("%d SIMPLE iterations each, one child process per run; rate: cell-iterations per CPU second of the "
              "iterations; ratios to the first row\n",
              n);
  std::printf("%-30s %8s %8s %9s %10s %7s %9s %8s %12s\n", "mesh", "cells", "faces/c", "cpu s", "rate", "ratio",
              "peak MB", "kB/cell", "X N");
  double rate0 = 0;
  int i = 0;
  for (auto& row : rows) {
    row.c.output_dir = (std::filesystem::temp_directory_path() / ("freerun-bench-polymesh-" + std::to_string(i++))).string();
    row.c.checkpoint_interval = 1000000;
    row.c.write_vtk = false;
    const Measured m = run_in_child(row.c, n);
    std::filesystem::remove_all(row.c.output_dir);
    if (!m.ok) {
      std::printf("%-30s failed\n", row.name);
      continue;
    }
    const double rate = double(m.cells) * m.iterations / std::max(m.cpu_s, 1e-9);
    if (rate0 == 0) rate0 = rate;
    std::printf("%-30s %8d %8.2f %9.2f %10.3e %7.3f %9.1f %8.2f %12.6g\n", row.name, m.cells,
                m.faces_per_cell, m.cpu_s, rate, rate0 / rate, m.peak_rss_kB / 1024.0,
                double(m.peak_rss_kB) * 1.024 / m.cells, m.X_N);
  }
  std::printf("ratio: the first row's rate over the row's (cost per cell-iteration relative to the structured mesh)\n");
  return 0;
}
