// Benchmark of the fast model (issue 2): a 200 s BB2 turning circle with output every
// 0.1 s, repeated; turning circles per second per core for each integrator setting, with
// its accuracy against a reference run at rtol 1e-12 (largest relative error of the
// turning metrics, largest position error over the run), so speed is read beside what it
// buys; and a sweep of rudder angles on 1..N threads (the scaling is the ratio to one
// thread, measured in the same process). Not part of the CI test step.
//
//   build/bench/bench_rom [--repeats N] [--json out.json] [--only METHOD] [--rtol R --atol A]
//                         [--no-sweep]
#include <algorithm>
#include <chrono>
#include <cmath>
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
  std::string json_out, only;
  double only_rtol = 0, only_atol = 0;
  bool sweep = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--rtol") && i + 1 < argc) only_rtol = std::atof(argv[++i]);
    if (!std::strcmp(argv[i], "--atol") && i + 1 < argc) only_atol = std::atof(argv[++i]);
    if (!std::strcmp(argv[i], "--no-sweep")) sweep = false;
    if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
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
  // Work against precision: every setting is compared with a reference run at rtol 1e-12,
  // by the largest relative error of the turning metrics and the largest position error.
  SimulationSettings ref_settings;
  ref_settings.integrator.rtol = 1e-12;
  ref_settings.integrator.atol = 1e-15;
  const SimulationResult ref = simulate(v, c, m, ref_settings);
  const std::vector<std::string> metric_keys{"advance_L", "transfer_L", "tactical_diameter_L", "turning_radius_L",
                                             "time_to_90_s", "time_to_180_s", "steady_speed_mps", "steady_yaw_rate_degps"};
  struct Setting {
    std::string method;
    double rtol, atol;
  };
  const std::vector<Setting> settings{
      {"cvode-bdf", 1e-8, 1e-11}, {"cvode-bdf", 1e-6, 1e-9}, {"cvode-bdf", 1e-6, 1e-6}, {"cvode-bdf", 1e-4, 1e-7},
      {"cvode-bdf", 1e-4, 1e-4}, {"cvode-diag", 1e-8, 1e-11}, {"cvode-diag", 1e-6, 1e-9}, {"cvode-adams", 1e-8, 1e-11},
      {"cvode-adams", 1e-6, 1e-9}, {"arkode-dp5", 1e-8, 1e-11}, {"arkode-dp5", 1e-6, 1e-9}, {"arkode-dp5", 1e-4, 1e-7},
      {"arkode-bs3", 1e-6, 1e-9}, {"arkode-bs3", 1e-4, 1e-7}, {"exprk4", 1e-8, 1e-11}, {"exprk4", 1e-6, 1e-9},
      {"exprk4", 1e-6, 1e-6}, {"exprk4", 1e-4, 1e-7}, {"exprk4", 1e-4, 1e-4}, {"rk4", 0, 0}};
  for (const auto& [method, rtol, atol] : settings) {
    if (!only.empty() && method != only) continue;
    if ((only_rtol > 0 && rtol != only_rtol) || (only_atol > 0 && atol != only_atol)) continue;
    SimulationSettings s;
    s.integrator.method = method;
    s.integrator.rtol = rtol > 0 ? rtol : 1e-8;
    s.integrator.atol = atol > 0 ? atol : 1e-11;
    s.integrator.rk4_step = 2e-3;
    const int n = method == "rk4" ? std::max(1, repeats / 20) : repeats;
    SimulationResult r;
    const auto t0 = clock_type::now();
    for (int i = 0; i < n; ++i) r = simulate(v, c, m, s);
    const double dt = std::chrono::duration<double>(clock_type::now() - t0).count() / n;
    const std::string label = method == "rk4" ? method + " h=2ms"
                                              : method + " rtol=" + format_number(rtol) + " atol=" + format_number(atol);
    if (r.summary.status != RunStatus::completed) {
      std::cout << "  " << label << ": failed: " << r.summary.message << "\n";
      out["integrators"].push_back({{"method", method}, {"rtol", rtol}, {"atol", atol}, {"failed", r.summary.message}});
      continue;
    }
    double metric_error = 0.0, position_error = 0.0;
    for (const auto& k : metric_keys)
      metric_error = std::max(metric_error, std::abs(r.metrics[k].get<double>() / ref.metrics[k].get<double>() - 1.0));
    for (std::size_t i = 0; i < std::min(r.trajectory.samples.size(), ref.trajectory.samples.size()); ++i)
      position_error = std::max(position_error, (r.trajectory.samples[i].p_N - ref.trajectory.samples[i].p_N).norm());
    position_error /= v.reference_length;
    std::cout << "  " << label << ": " << dt * 1e3 << " ms per turn, " << 1.0 / dt << " turns/s/core, "
              << r.summary.steps << " steps, " << r.summary.rhs_evaluations << " rhs evaluations, metric error "
              << metric_error << ", position error " << position_error << " L\n";
    out["integrators"].push_back({{"method", method}, {"rtol", rtol}, {"atol", atol}, {"ms_per_turn", dt * 1e3},
                                  {"turns_per_s", 1.0 / dt}, {"steps", r.summary.steps},
                                  {"rhs_evaluations", r.summary.rhs_evaluations},
                                  {"max_relative_metric_error", metric_error},
                                  {"max_position_error_L", position_error},
                                  {"tactical_diameter_L", r.metrics["tactical_diameter_L"]}});
  }
  // sweep scaling: 512 rudder angles on 1..hardware threads, with the fast setting
  // (exprk4 at rtol = atol = 1e-4)
  std::vector<Manoeuvre> cases;
  const int n_sweep = 512;  // about half a second per thread: long enough to time
  for (int i = 0; i < n_sweep; ++i) {
    Manoeuvre k = m;
    k.rudder = -(5.0 + 25.0 * i / (n_sweep - 1.0)) * deg;
    cases.push_back(k);
  }
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  double t1 = 0;
  for (unsigned th = 1; sweep && th <= hw; th *= 2) {
    const auto t0 = clock_type::now();
    SimulationSettings fast;
    fast.integrator.method = "exprk4";
    fast.integrator.rtol = fast.integrator.atol = 1e-4;
    run_parallel(v, c, cases, fast, th);
    const double dt = std::chrono::duration<double>(clock_type::now() - t0).count();
    if (th == 1) t1 = dt;
    std::cout << "  sweep of " << n_sweep << " turns (exprk4 1e-4) on " << th << " thread(s): " << dt << " s, speed-up " << t1 / dt << "\n";
    out["sweep"].push_back({{"threads", th}, {"seconds", dt}, {"speedup", t1 / dt}});
  }
  if (!json_out.empty()) std::ofstream(json_out) << out.dump(2) << "\n";
  return 0;
}
