// Benchmark of the captive CFD (issue 5) on a 6:1 spheroid, laminar, Re_L = 300, full
// revolution (1,792 cells; --cells 2 gives a finer 8,064-cell mesh via BM_*/1). Compare
// within one run (ratios, not absolute times):
//   BM_DriftFixedFrame    50 SIMPLE iterations of a 10 deg drift as an inclined inflow
//                         (the baseline)
//   BM_DriftMovingFrame   the same 50 iterations as a moving body (frame terms, grid flux,
//                         moving walls): the moving-frame overhead is the time ratio
//   BM_SwayPimpleMoving   10 PIMPLE steps (BDF2, 3 outer, 2 pressure correctors) of PMM
//                         pure sway as a moving body
//   BM_CaptiveRunnerStatic  the captive runner end to end for one static drift run
//                         (mesh, steady solve to 1e-9, record): wall time per test
//
//   OMP_NUM_THREADS=1 build/bench/bench_cfd
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cfd/drivers/captive_runner.hpp"
#include "cfd/numerics/forces.hpp"
#include "cfd/numerics/incompressible_flow.hpp"
#include "cfd/mesh/revolution_mesher.hpp"

namespace {

using namespace freerun::cfd;
constexpr double kPi = 3.14159265358979323846;

Mesh spheroid(int level) {
  RevolutionMeshSpec s;
  s.hull = "spheroid6";
  s.topology = "full";
  s.upstream = 1.5;
  s.downstream = 3.0;
  s.radius = 1.5;
  s.cells_upstream = 6 * level;
  s.cells_body = 14 * level;
  s.cells_downstream = 8 * level;
  s.cells_normal = 8 * level;
  s.cells_theta = 8 * level;
  s.nose_spacing = 0.05 / level;
  s.tail_spacing = 0.05 / level;
  s.first_cell_height = 0.02 / level;
  return make_revolution_mesh(s);
}

LinearSolverSettings solver(const std::string& type) {
  LinearSolverSettings s;
  s.type = type;
  s.tolerance = 1e-13;
  s.rel_tol = 0.01;
  s.max_iter = type == "pcg" ? 1000 : 200;
  return s;
}

FlowSettings settings(DdtScheme ddt, double dt) {
  FlowSettings fs;
  fs.grad_U = fs.grad_p = GradientSettings{GradScheme::least_squares, false};
  fs.div_U = ConvectionScheme::linear_upwind;
  fs.ddt = ddt;
  fs.dt = dt;
  fs.outer_correctors = 3;
  fs.pressure_correctors = 2;
  fs.U_solver = solver("pbicgstab");
  fs.p_solver = solver("pcg");
  return fs;
}

struct Problem {
  Mesh m;
  std::unique_ptr<FvMesh> fm;
  FlowState st;
  int hull = -1;
};

Problem setup(int level, bool moving, const Vec3& v) {
  Problem P{spheroid(level), nullptr, {}, -1};
  P.fm = std::make_unique<FvMesh>(P.m);
  const Vec3 Uinf = moving ? Vec3::Zero() : Vec3(-v);
  P.st.U = VectorField("U", P.m, Uinf);
  P.st.p = ScalarField("p", P.m, 0.0);
  const int ni = P.m.n_internal_faces();
  for (std::size_t p = 0; p < P.m.patches.size(); ++p) {
    const auto& n = P.m.patches[p].name;
    if (n == "hull") P.hull = static_cast<int>(p);
    P.st.U.patch_bc[p] = n == "hull" || n == "inlet" ? BcKind::fixed_value : BcKind::inlet_outlet;
    P.st.p.patch_bc[p] = n == "hull" || n == "inlet" ? BcKind::zero_gradient : BcKind::fixed_value;
    for (int f = P.m.patches[p].start; f < P.m.patches[p].start + P.m.patches[p].size; ++f)
      P.st.U.fixed[f - ni] = n == "hull" ? Vec3::Zero() : Uinf;
  }
  return P;
}

const Vec3 kDrift(-std::cos(10 * kPi / 180), std::sin(10 * kPi / 180), 0.0);

void drift(benchmark::State& state, bool moving) {
  const int level = static_cast<int>(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    Problem P = setup(level, moving, kDrift);
    LaminarModel lam(P.m, 1.5 / 300);
    IncompressibleFlow flow(*P.fm, settings(DdtScheme::steady, 0), lam);
    SteadyFrameMotion frame({kDrift, Vec3::Zero(), Vec3::Zero()});
    if (moving) flow.set_frame(&frame, {P.hull});
    flow.initialise(P.st);
    state.ResumeTiming();
    for (int it = 0; it < 50; ++it) flow.simple_iteration(P.st);
    benchmark::DoNotOptimize(P.st.U.c.data());
  }
  state.counters["cells"] = spheroid(level).n_cells;
}

void BM_DriftFixedFrame(benchmark::State& state) { drift(state, false); }
void BM_DriftMovingFrame(benchmark::State& state) { drift(state, true); }

void BM_SwayPimpleMoving(benchmark::State& state) {
  const int level = static_cast<int>(state.range(0));
  const double om = 2 * kPi * 0.5;
  for (auto _ : state) {
    state.PauseTiming();
    Problem P = setup(level, true, Vec3(-1, 0, 0));
    LaminarModel lam(P.m, 1.5 / 300);
    IncompressibleFlow flow(*P.fm, settings(DdtScheme::bdf2, 2.0 / 32), lam);
    FunctionFrameMotion frame([om](double t) { return FrameState{Vec3(-1, -0.1 * std::cos(om * t), 0), Vec3::Zero(), Vec3::Zero()}; });
    flow.set_frame(&frame, {P.hull});
    flow.initialise(P.st);
    state.ResumeTiming();
    for (int n = 0; n < 10; ++n) flow.pimple_step(P.st);
    benchmark::DoNotOptimize(P.st.U.c.data());
  }
}

void BM_CaptiveRunnerStatic(benchmark::State& state) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "freerun-bench-captive";
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto write = [&](const char* name, const nlohmann::json& j) { std::ofstream(dir / name) << j.dump(); };
  write("mesh.json", {{"freerun", "cfd_mesh"}, {"hull", "spheroid6"}, {"topology", "full"}, {"upstream_m", 1.5},
                      {"downstream_m", 3.0}, {"radius_m", 1.5}, {"nose_spacing_m", 0.05}, {"tail_spacing_m", 0.05},
                      {"refinement_ratio", 1.4142135623730951}, {"meridian_topology", "c"}, {"smoothing_iterations", 0}, {"wall_layer_fraction", 0.0},
                      {"first_cell", {{"height_m", 0.02}}},
                      {"medium", {{"cells_upstream", 6}, {"cells_body", 14}, {"cells_downstream", 8}, {"cells_normal", 8}, {"cells_theta", 8}}}});
  const nlohmann::json us = {{"type", "pbicgstab"}, {"tolerance", 1e-13}, {"rel_tol", 0.01}, {"max_iter", 200}};
  const nlohmann::json ps = {{"type", "pcg"}, {"tolerance", 1e-13}, {"rel_tol", 0.01}, {"max_iter", 1000}};
  write("case.json", {{"freerun", "cfd_case"}, {"mesh", {{"kind", "generate"}, {"path", "mesh.json"}, {"level", "medium"}}},
                      {"fluid", {{"density_kgpm3", 1000.0}, {"kinematic_viscosity_m2ps", 0.005}}},
                      {"flow", {{"speed_mps", 1.0}, {"direction", {1.0, 0.0, 0.0}}, {"initial_field", "uniform"}}}, {"turbulence", {{"model", "laminar"}}},
                      {"boundaries", {{"inlet", {{"type", "velocity_inlet"}}}, {"outlet", {{"type", "pressure_outlet"}}},
                                      {"farfield", {{"type", "far_field"}}}, {"hull", {{"type", "no_slip_wall"}}}}},
                      {"schemes", {{"grad_U", "least_squares"}, {"grad_U_limited", false}, {"grad_p", "least_squares"},
                                   {"grad_p_limited", false}, {"div_U", "linear_upwind"}, {"div_U_bounded", false}, {"nonorthogonal_correction", true},
                                   {"nonorthogonal_correctors", 0}, {"ddt", "steady"}}},
                      {"solvers", {{"U", us}, {"p", ps}}},
                      {"simple", {{"iterations", 2000}, {"relaxation_U", 0.7}, {"relaxation_p", 0.3}, {"residual_tolerance", 1e-9},
                                  {"force_tolerance", 0.0}, {"force_window", 0}}},
                      {"forces", {{"patches", {"hull"}}, {"reference_point_m", {0.75, 0.0, 0.0}}, {"reference_area_m2", 2.25},
                                  {"reference_length_m", 1.5}, {"mesh_axes", "x_aft"}}},
                      {"output", {{"directory", "unused"}, {"checkpoint_interval", 0}, {"progress_interval", 0}, {"vtk", false}}}});
  write("captive.json", {{"freerun", "cfd_captive"}, {"case", "case.json"},
                         {"pmm", {{"ddt", "bdf2"}, {"steps_per_period", 32}, {"outer_correctors", 3}, {"pressure_correctors", 2},
                                  {"relaxation_U", 0.9}, {"relaxation_p", 0.5}, {"relaxation_turbulence", 0.9}}}});
  write("programme.json", {{"freerun", "captive_programme"}, {"name", "bench"}, {"description", "bench"}, {"vehicle", "spheroid"},
                           {"reference_length_m", 1.5}, {"water_density_kgpm3", 1000.0}, {"reference_point_aft_of_nose_m", 0.75},
                           {"reference_point_offset_m", {0.0, 0.0}}, {"sample_rate_Hz", 10.0},
                           {"tests", nlohmann::json::array({{{"type", "static_drift"}, {"name", "drift"}, {"speed_mps", 1.0},
                                                             {"drift_deg", 10}, {"duration_s", 1.0}, {"settle_s", 0.5}}})}});
  const auto prog = freerun::identification::load_programme((dir / "programme.json").string());
  const auto captive = read_captive_cfd_settings((dir / "captive.json").string());
  CaptiveRunOptions o;
  o.quiet = true;
  int iterations = 0;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(dir / "out");
    o.output_dir = (dir / "out").string();
    state.ResumeTiming();
    const auto sum = run_captive_programme(prog, captive, o);
    iterations = sum.runs[0].iterations;
  }
  state.counters["iterations"] = iterations;
}

}  // namespace

BENCHMARK(BM_DriftFixedFrame)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DriftMovingFrame)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwayPimpleMoving)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CaptiveRunnerStatic)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
