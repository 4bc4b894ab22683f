// Pressure-equation linear solvers on the SUBOFF medium case (issue 4): the same SIMPLE
// run (cases/suboff/cfd-resistance-5.92kn.json, medium wedge mesh, p at its case
// tolerance rel_tol 0.01) with the p solver swapped, timed in one process, so that the
// figures are ratios against the first (PCG + DIC) run of the same command (wall and
// process CPU time; CPU time is the steadier on a loaded machine), never absolute timings. Each run starts from the same potential-flow field and does N iterations; the
// drag after N iterations is printed to show the solvers reach the same state.
//   build/bench/bench_cfd_pressure [N=300] [solver...]   (solvers: pcg eigen_cg amg)
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cfd/drivers/cfd_case.hpp"
#include "cfd/drivers/cfd_run.hpp"

using namespace freerun::cfd;

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 300;
  std::vector<std::string> solvers;
  for (int i = 2; i < argc; ++i) solvers.push_back(argv[i]);
  if (solvers.empty()) solvers = {"pcg", "eigen_cg"};
  if (solvers.size() == 2 && solvers[0] == "pcg") {
    for (const auto& t : linear_solver_types())
      if (t == "amg") solvers.push_back("amg");
  }
  CfdCase base = read_cfd_case(std::string(FREERUN_SOURCE_DIR) + "/cases/suboff/cfd-resistance-5.92kn.json");
  double t0 = 0, c0 = 0;
  std::printf("SUBOFF medium, 5.92 kn, %d SIMPLE iterations, p rel_tol %g; ratios to the first solver\n", n,
              base.flow.p_solver.rel_tol);
  std::printf("%-10s %10s %8s %10s %8s %14s\n", "p solver", "wall s", "ratio", "cpu s", "ratio", "drag N");
  for (const auto& s : solvers) {
    CfdCase c = base;
    c.flow.p_solver.type = s;
    c.output_dir = (std::filesystem::temp_directory_path() / ("freerun-bench-p-" + s)).string();
    c.checkpoint_interval = 1000000;
    c.write_vtk = false;
    RunOptions o;
    o.quiet = true;
    o.max_iterations_override = n;
    const auto a = std::chrono::steady_clock::now();
    const std::clock_t ca = std::clock();
    const RunSummary r = run_case(c, o);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
    const double cpu = double(std::clock() - ca) / CLOCKS_PER_SEC;
    if (t0 == 0) t0 = t, c0 = cpu;
    double X = 0;
    for (const auto& f : r.forces) X += f.total_N().x();
    std::printf("%-10s %10.2f %8.3f %10.2f %8.3f %14.4f\n", s.c_str(), t, t / t0, cpu, cpu / c0, -X);
    std::filesystem::remove_all(c.output_dir);
  }
  return 0;
}
