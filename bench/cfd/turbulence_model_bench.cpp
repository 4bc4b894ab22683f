// The cost of the SSG/LRR-omega Reynolds-stress model against k-omega SST on the same case
// (issue 28): one CFD case file run with each closure in one process, so that the figures are
// ratios against the SST run of the same command (wall and process CPU time; CPU time is the
// steadier on a loaded machine), never absolute timings. Each closure runs (1) a fixed N
// SIMPLE iterations, the cost per cell-iteration, and (2) to the case's own convergence
// test, the cost per converged run. The SST run takes the case's wall treatment, the
// Reynolds-stress run its only one (standard).
//   build/bench/bench_cfd_turbulence CASE [N=200]
// e.g. a TMR flat-plate case of results/tmr-flatplate/make_cases.py.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>

#include "cfd/drivers/cfd_case.hpp"
#include "cfd/drivers/cfd_run.hpp"

using namespace freerun::cfd;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_cfd_turbulence CASE [N=200]\n");
    return 2;
  }
  const int n = argc > 2 ? std::atoi(argv[2]) : 200;
  const CfdCase base = read_cfd_case(argv[1]);
  std::printf("%s: %d SIMPLE iterations, then to convergence; ratios to kOmegaSST\n", argv[1], n);
  std::printf("%-14s %6s %9s %7s %9s %7s | %7s %9s %7s %9s %7s %12s\n", "model", "N", "wall s", "ratio", "cpu s", "ratio",
              "iters", "wall s", "ratio", "cpu s", "ratio", "X N");
  double t0[2] = {0, 0}, c0[2] = {0, 0};
  for (const char* model : {"kOmegaSST", "SSGLRR-omega"}) {
    CfdCase c = base;
    c.turbulence = model;
    if (c.turbulence == "SSGLRR-omega") c.wall_treatment = "standard";
    c.output_dir = (std::filesystem::temp_directory_path() / (std::string("freerun-bench-turb-") + model)).string();
    c.checkpoint_interval = 1000000;
    c.write_vtk = false;
    double t[2], cpu[2];
    RunSummary r;
    for (int pass = 0; pass < 2; ++pass) {
      RunOptions o;
      o.quiet = true;
      if (pass == 0) o.max_iterations_override = n;
      const auto a = std::chrono::steady_clock::now();
      const std::clock_t ca = std::clock();
      r = run_case(c, o);
      t[pass] = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
      cpu[pass] = double(std::clock() - ca) / CLOCKS_PER_SEC;
      if (t0[pass] == 0) t0[pass] = t[pass], c0[pass] = cpu[pass];
    }
    double X = 0;
    for (const auto& f : r.forces) X += f.total_N().x();
    std::printf("%-14s %6d %9.2f %7.3f %9.2f %7.3f | %7d %9.2f %7.3f %9.2f %7.3f %12.6g  %s\n", model, n, t[0], t[0] / t0[0],
                cpu[0], cpu[0] / c0[0], r.iterations, t[1], t[1] / t0[1], cpu[1], cpu[1] / c0[1], X, r.message.c_str());
    std::filesystem::remove_all(c.output_dir);
  }
  return 0;
}
