// Benchmark of the fast model (issue 2): a 200 s BB2 turning circle with output every
// 0.1 s, repeated; turning circles per second per core for each integrator, and a sweep
// of rudder angles on 1..N threads (the scaling is the ratio to one thread, measured in
// the same process). Not part of the CI test step.
//
//   build/bench/bench_rom [--repeats N] [--json out.json]
#include <chrono>
#include <cstring>
#include <fstream>
#include <iostream>
#include <thread>

#include "freerun/version.hpp"
#include "rom/simulator.hpp"
#include "rom/sweep.hpp"

using namespace freerun;
using namespace freerun::rom;
using clock_type = std::chrono::steady_clock;

int main(int argc, char** argv) {
  int repeats = 200;
  std::string json_out;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc) repeats = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--json") && i + 1 < argc) json_out = argv[++i];
  }
  const std::string dir = std::string(FREERUN_SOURCE_DIR) + "/cases/bb2/";
  const Vehicle v = load_vehicle(dir + "vehicle.json");
  const CoefficientSet c = load_coefficients(dir + "coefficients-provisional.json");
  const Manoeuvre m = load_manoeuvre(dir + "manoeuvres/turn-port-20.json");
  nlohmann::json out;
  out["freerun_version"] = version();
  out["case"] = "BB2 turn-port-20, 200 s, output every 0.1 s";
  std::cout << "freerun " << version() << ": " << out["case"].get<std::string>() << "\n";
  for (const auto& [method, rtol] : std::vector<std::pair<std::string, double>>{
           {"cvode-bdf", 1e-8}, {"cvode-bdf", 1e-6}, {"cvode-diag", 1e-8}, {"cvode-diag", 1e-6}, {"cvode-adams", 1e-8}, {"cvode-adams", 1e-6},
           {"arkode-dp5", 1e-8}, {"arkode-dp5", 1e-6}, {"arkode-bs3", 1e-6}, {"rk4", 0}}) {
    SimulationSettings s;
    s.integrator.method = method;
    s.integrator.rtol = rtol > 0 ? rtol : 1e-8;
    s.integrator.atol = 1e-3 * s.integrator.rtol;
    s.integrator.rk4_step = 2e-3;
    const int n = method == "rk4" ? std::max(1, repeats / 20) : repeats;
    SimulationResult r;
    const auto t0 = clock_type::now();
    for (int i = 0; i < n; ++i) r = simulate(v, c, m, s);
    const double dt = std::chrono::duration<double>(clock_type::now() - t0).count() / n;
    if (r.summary.status != RunStatus::completed) {
      std::cout << "  " << method << " rtol=" << format_number(rtol) << ": failed: " << r.summary.message << "\n";
      out["integrators"].push_back({{"method", method}, {"rtol", rtol}, {"failed", r.summary.message}});
      continue;
    }
    std::cout << "  " << method << (method == "rk4" ? " h=2ms" : " rtol=" + format_number(rtol))
              << ": " << dt * 1e3 << " ms per turn, " << 1.0 / dt << " turns/s/core, "
              << r.summary.steps << " steps, " << r.summary.rhs_evaluations << " rhs evaluations, TD "
              << r.metrics["tactical_diameter_L"].get<double>() << " L\n";
    out["integrators"].push_back({{"method", method}, {"rtol", rtol}, {"ms_per_turn", dt * 1e3},
                                  {"turns_per_s", 1.0 / dt}, {"steps", r.summary.steps},
                                  {"rhs_evaluations", r.summary.rhs_evaluations},
                                  {"tactical_diameter_L", r.metrics["tactical_diameter_L"]}});
  }
  // sweep scaling: 64 rudder angles on 1..hardware threads
  std::vector<Manoeuvre> cases;
  for (int i = 0; i < 64; ++i) {
    Manoeuvre k = m;
    k.rudder = -(5.0 + 25.0 * i / 63.0) * deg;
    cases.push_back(k);
  }
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  double t1 = 0;
  for (unsigned th = 1; th <= hw; th *= 2) {
    const auto t0 = clock_type::now();
    run_parallel(v, c, cases, SimulationSettings{}, th);
    const double dt = std::chrono::duration<double>(clock_type::now() - t0).count();
    if (th == 1) t1 = dt;
    std::cout << "  sweep of 64 turns on " << th << " thread(s): " << dt << " s, speed-up " << t1 / dt << "\n";
    out["sweep"].push_back({{"threads", th}, {"seconds", dt}, {"speedup", t1 / dt}});
  }
  if (!json_out.empty()) std::ofstream(json_out) << out.dump(2) << "\n";
  return 0;
}
