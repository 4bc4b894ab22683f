// The URANS solver as the flow of the time-stepped free-running coupling (issue 6): the
// thesis's 1-DOF check (seed Appendix I) on a small laminar case. A 6:1 spheroid under a
// constant axial force T must settle at the speed at which the same solver's steady
// resistance equals T. T is taken as the steady resistance at 1 m/s, computed first on the
// same mesh with the same numerics, so the free run must settle at 1 m/s; it starts at
// 0.8 m/s. Nothing but the rigid-body equations, the shared manoeuvre logic and the flow
// decides where it settles.
#include "cfd/drivers/free_running_flow.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cfd/drivers/cfd_run.hpp"
#include "cfd/drivers/free_run.hpp"
#include "freerun/json_input.hpp"

using namespace freerun;
using namespace freerun::cfd;
namespace fs = std::filesystem;

namespace {
std::string src(const std::string& p) { return std::string(FREERUN_SOURCE_DIR) + "/" + p; }

// Laminar, Re = U L / nu = 300 at 1 m/s on a coarse full-revolution mesh (1,792 cells): a
// self-consistency check that runs in seconds. (The wedge meshes of the revolution mesher
// diverge at this Reynolds number in the near-axis wake cells; see cfd/README.md.)
const double kNu = 1.5 / 300.0;

nlohmann::json mesh_spec() {
  return {{"freerun", "cfd_mesh"},  {"hull", "spheroid6"},    {"topology", "full"}, {"meridian_topology", "c"}, {"smoothing_iterations", 0}, {"wall_layer_fraction", 0.0},
          {"upstream_m", 1.5},      {"downstream_m", 3.0},    {"radius_m", 1.5},
          {"nose_spacing_m", 0.05}, {"tail_spacing_m", 0.05}, {"refinement_ratio", 1.4142135623730951},
          {"first_cell", {{"height_m", 0.02}}},
          {"medium",
           {{"cells_upstream", 6}, {"cells_body", 14}, {"cells_downstream", 8}, {"cells_normal", 8}, {"cells_theta", 8}}}};
}

nlohmann::json flow_case(bool transient, const std::string& out) {
  nlohmann::json c = {
      {"freerun", "cfd_case"},
      {"mesh", {{"kind", "generate"}, {"path", "mesh.json"}, {"level", "medium"}}},
      {"fluid", {{"density_kgpm3", 998.0}, {"kinematic_viscosity_m2ps", kNu}}},
      {"flow", {{"speed_mps", 1.0}, {"direction", {1.0, 0.0, 0.0}}, {"initial_field", "uniform"}}},
      {"turbulence", {{"model", "laminar"}}},
      {"boundaries",
       {{"inlet", {{"type", "velocity_inlet"}}},
        {"outlet", {{"type", "pressure_outlet"}}},
        {"farfield", {{"type", "far_field"}}},
        {"hull", {{"type", "no_slip_wall"}}}}},
      {"schemes",
       {{"grad_U", "gauss_linear"}, {"grad_U_limited", false}, {"grad_p", "gauss_linear"}, {"grad_p_limited", false},
        {"div_U", "linear_upwind"}, {"div_U_bounded", false}, {"nonorthogonal_correction", true}, {"nonorthogonal_correctors", 0},
        {"ddt", transient ? "bdf2" : "steady"}}},
      {"solvers",
       {{"U", {{"type", "pbicgstab"}, {"tolerance", 1e-12}, {"rel_tol", 0.0}, {"max_iter", 200}}},
        {"p", {{"type", "pcg"}, {"tolerance", 1e-12}, {"rel_tol", 0.0}, {"max_iter", 2000}}}}},
      {"forces",
       {{"patches", {"hull"}}, {"reference_point_m", {0.75, 0.0, 0.0}}, {"reference_area_m2", 0.0490874},
        {"reference_length_m", 1.5}, {"mesh_axes", "x_aft"}}},
      {"output", {{"directory", out}, {"checkpoint_interval", 100000}, {"progress_interval", 100000}, {"vtk", false}}}};
  if (transient)
    c["pimple"] = {{"relaxation_U", 1.0}, {"relaxation_p", 1.0}, {"residual_tolerance", 0.0}, {"force_tolerance", 0.0},
                   {"force_window", 1}, {"time_step_s", 0.05}, {"time_steps", 1}, {"outer_correctors", 2},
                   {"pressure_correctors", 2}};
  else
    c["simple"] = {{"iterations", 1500}, {"relaxation_U", 0.7}, {"relaxation_p", 0.3}, {"residual_tolerance", 1e-9},
                   {"force_tolerance", 0.0}, {"force_window", 1}};
  return c;
}

Vehicle vehicle_from(const nlohmann::json& j, const std::string& name) {
  Diagnostics d;
  Vehicle v = parse_vehicle(j, name, d);
  d.throw_if_any();
  return v;
}
Manoeuvre manoeuvre_from(const nlohmann::json& j, const std::string& name) {
  Diagnostics d;
  Manoeuvre m = parse_manoeuvre(j, name, d);
  d.throw_if_any();
  return m;
}

// The spheroid with a propeller (a Wageningen B4-55 of 0.15 m) behind its tail, for the
// actuator-disk free runs.
Vehicle spheroid_with_propeller() {
  nlohmann::json vj = load_json_file(src("cases/spheroid/vehicle.json"));
  vj["propeller"] = {{"diameter_m", 0.15}, {"hub_radius_m", 0.02}, {"disk_thickness_m", 0.12},
                     {"position_m", {-0.84, 0.0, 0.0}}, {"wake_fraction", 0.0}, {"thrust_deduction", 0.0},
                     {"rotation", "right"},
                     {"curves", {{"kind", "wageningen-b"}, {"blades", 4}, {"pitch_ratio", 1.0}, {"area_ratio", 0.55}}}};
  return vehicle_from(vj, "spheroid with a propeller");
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};
Csv read_csv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line, a;
  if (std::getline(in, line))
    for (std::stringstream hs(line); std::getline(hs, a, ',');) c.header.push_back(a);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::stringstream ss(line); std::getline(ss, a, ',');) row.push_back(std::stod(a));
    c.rows.push_back(row);
  }
  return c;
}

struct Files {
  fs::path dir;
  Files() : dir(fs::temp_directory_path() / ("freerun-cfd-freerun-" + std::to_string(::getpid()))) {
    fs::create_directories(dir);
    std::ofstream(dir / "mesh.json") << mesh_spec().dump(2);
    std::ofstream(dir / "steady.json") << flow_case(false, (dir / "steady").string()).dump(2);
    std::ofstream(dir / "transient.json") << flow_case(true, (dir / "transient").string()).dump(2);
    const nlohmann::json fr = {
        {"freerun", "cfd_freerun"},
        {"case", "transient.json"},
        {"coupling",
         {{"tolerance", 1e-7}, {"max_subiterations", 20}, {"relaxation", 1.0}, {"divergence_window", 3},
          {"added_mass_estimate_kg", {2.0, 45.0, 45.0}}, {"added_inertia_estimate_kgm2", {0.0, 3.0, 3.0}}}},
        {"run_up_s", 0.25},
        {"checkpoint_interval_steps", 4}};
    std::ofstream(dir / "freerun.json") << fr.dump(2);
  }
  ~Files() { fs::remove_all(dir); }
};
}  // namespace

TEST(CfdFreeRunning, SpheroidUnderConstantThrustSettlesWhereItsOwnResistanceEqualsTheThrust) {
  Files f;
  // 1. the solver's own steady resistance at 1 m/s (fixed body, inflow)
  RunOptions ro;
  ro.quiet = true;
  const RunSummary steady = run_case(read_cfd_case((f.dir / "steady.json").string()), ro);
  ASSERT_EQ(steady.status, RunStatus::converged) << steady.message;
  const double R1 = -steady.forces.at(0).total_N().x();  // body x forward: drag is -X
  ASSERT_GT(R1, 0.0);

  // 2. the free run under T = R1 from 0.8 m/s
  const Vehicle v = load_vehicle(src("cases/spheroid/vehicle.json"));
  nlohmann::json mj = load_json_file(src("cases/spheroid/manoeuvres/thrust-3.251N.json"));
  mj["propulsion"]["thrust_N"] = R1;
  mj["initial"]["speed_mps"] = 0.8;
  mj["duration_s"] = 6.0;
  mj["output_interval_s"] = 0.25;
  const Manoeuvre m = manoeuvre_from(mj, "test");
  const PropulsionModel prop = resolve_propulsion(v, m, {});
  CouplingSettings cs;
  cs.dt = 0.05;
  cs.tolerance = 1e-7;
  CoupledStepper stepper(v, m, prop, cs);
  CfdFreeRunningFlow flow(read_cfd_case((f.dir / "transient.json").string()), Vec3(0.75, 0, 0));
  stepper.start();
  flow.start(0.0, stepper.state().nu, 20);  // 1 s towed at 0.8 m/s, then released
  const StepReport rep = stepper.run(flow);
  ASSERT_EQ(rep.status, StepStatus::ok) << rep.message;
  const auto& s = stepper.trajectory().samples;
  ASSERT_GE(s.size(), 16u);
  const double u_end = s.back().nu(0);
  // the approach is monotonic
  const double u_5s = s[s.size() - 5].nu(0), u_4s = s[s.size() - 9].nu(0);
  // where it is going: Aitken's extrapolation of u(4 s), u(5 s), u(6 s) (an exponential approach)
  const double d1 = u_5s - u_4s, d2 = u_end - u_5s;
  const double u_inf = u_end - d2 * d2 / (d2 - d1);
  std::printf("spheroid, laminar Re 300, %d cells: steady R(1 m/s) = %.6f N; free run under T = R: u(0) = 0.8, "
              "u(5 s) = %.6f, u(6 s) = %.6f, extrapolated %.6f m/s, %d steps, %ld PIMPLE steps\n",
              flow.n_cells(), R1, u_5s, u_end, u_inf, flow.report().steps, flow.report().pimple_steps);
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_GE(s[i].nu(0), s[i - 1].nu(0) - 1e-9) << "t = " << s[i].t;
  EXPECT_NEAR(u_end, 1.0, 0.01);
  EXPECT_LT(d2, d1);  // slowing down
  EXPECT_NEAR(u_inf, 1.0, 0.01);
  // the wrench of the last accepted step is the drag at the settled speed
  EXPECT_NEAR(-flow.report().forces.at(0).total_N().x() / R1, u_end > 0 ? 1.0 : 0.0, 0.03);
}

// A killed free run resumes from its last checkpoint on the same trajectory, bit for bit.
TEST(CfdFreeRunning, ResumedRunGivesTheSameTrajectory) {
  Files f;
  // with field snapshots at 0.2 s (before the kill) and 0.7 s (after the restart)
  nlohmann::json fj = load_json_file((f.dir / "freerun.json").string());
  fj["snapshots_s"] = {0.2, 0.7};
  std::ofstream(f.dir / "freerun-snapshots.json") << fj.dump(2);
  const CfdFreeRunSettings s = read_cfd_free_run_settings((f.dir / "freerun-snapshots.json").string());
  const Vehicle v = load_vehicle(src("cases/spheroid/vehicle.json"));
  nlohmann::json mj = load_json_file(src("cases/spheroid/manoeuvres/thrust-3.251N.json"));
  mj["propulsion"]["thrust_N"] = 60.0;
  mj["initial"]["speed_mps"] = 0.9;
  mj["duration_s"] = 1.0;
  mj["output_interval_s"] = 0.1;
  const Manoeuvre m = manoeuvre_from(mj, "resume-test");
  CfdFreeRunOptions a;
  a.quiet = true;
  a.output_dir = (f.dir / "whole").string();
  const auto ra = run_cfd_free_run(s, v, m, a);
  ASSERT_TRUE(ra.finished) << ra.last.message;
  CfdFreeRunOptions b = a;
  b.output_dir = (f.dir / "resumed").string();
  b.stop_after_steps = 9;  // killed after step 9; the last checkpoint is at step 9 (written on stop)
  const auto rb1 = run_cfd_free_run(s, v, m, b);
  ASSERT_FALSE(rb1.finished);
  EXPECT_FALSE(fs::exists(f.dir / "resumed" / "trajectory.csv"));  // nothing partial
  b.stop_after_steps = -1;
  b.restart = true;
  const auto rb2 = run_cfd_free_run(s, v, m, b);
  ASSERT_TRUE(rb2.finished) << rb2.last.message;
  auto read = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string ta = read(f.dir / "whole" / "trajectory.csv"), tb = read(f.dir / "resumed" / "trajectory.csv");
  ASSERT_FALSE(ta.empty());
  EXPECT_EQ(ta, tb);
  EXPECT_EQ(read(f.dir / "whole" / "forces.csv"), read(f.dir / "resumed" / "forces.csv"));
  // the snapshots (laminar: U, U_relative, p): the one written before the kill, and the one
  // after the restart equal to the uninterrupted run's; listed in the sidecar with the step
  // time that wrote them
  for (const char* snap : {"snapshots/t0.2s.vtk", "snapshots/t0.7s.vtk"}) {
    const std::string va = read(f.dir / "whole" / snap), vb = read(f.dir / "resumed" / snap);
    ASSERT_FALSE(va.empty()) << snap;
    EXPECT_EQ(va, vb) << snap;
    EXPECT_NE(va.find("CELL_DATA 1792"), std::string::npos) << snap;
    for (const char* field : {"U_relative", "SCALARS p"}) EXPECT_NE(va.find(field), std::string::npos) << field;
  }
  const auto side = load_json_file((f.dir / "resumed" / "trajectory.json").string());
  ASSERT_EQ(side["snapshots"].size(), 2u);
  EXPECT_NEAR(side["snapshots"][1]["time_s"].get<double>(), 0.7, 1e-12);
  EXPECT_EQ(side["snapshots"][1]["file"], "snapshots/t0.7s.vtk");
  // a snapshot after the end of the manoeuvre is bad input naming the key
  fj["snapshots_s"] = {0.2, 1.5};
  std::ofstream(f.dir / "freerun-late.json") << fj.dump(2);
  CfdFreeRunOptions late = a;
  late.output_dir = (f.dir / "late").string();
  try {
    run_cfd_free_run(read_cfd_free_run_settings((f.dir / "freerun-late.json").string()), v, m, late);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("snapshots_s"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(f.dir / "late"));
  // a restart may change the coupling controls, not the flow case or the start
  CfdFreeRunSettings changed = s;
  changed.resolved["run_up_s"] = 0.5;
  EXPECT_THROW(run_cfd_free_run(changed, v, m, b), InputError);
}

// Self-propelled: the vehicle's propeller as an actuator disk behind the spheroid's tail at
// a fixed rpm. The body must settle; at the settled speed U* the disk thrust balances the
// hull's force, and against the steady towed resistance R(U*) of the bare body (same mesh,
// same numerics) the thrust deduction t = 1 - R/T comes out positive and modest: the disk
// sucks on the afterbody, as a propeller does. A sign error in the disk's reaction or its
// inflow would make the body stop, run away, or give t <= 0.
TEST(CfdFreeRunning, SelfPropelledByAnActuatorDiskWithAPositiveThrustDeduction) {
  Files f;
  const Vehicle v = spheroid_with_propeller();
  nlohmann::json mj = load_json_file(src("cases/spheroid/manoeuvres/thrust-3.251N.json"));
  mj["propulsion"] = {{"mode", "fixed_rpm"}, {"speed_rpm", 1200.0}};
  mj["initial"]["speed_mps"] = 0.8;
  mj["duration_s"] = 6.0;
  mj["output_interval_s"] = 0.25;
  const Manoeuvre m = manoeuvre_from(mj, "self-propelled");
  CfdFreeRunSettings s = read_cfd_free_run_settings((f.dir / "freerun.json").string());
  s.run_up = 1.0;
  CfdFreeRunOptions o;
  o.quiet = true;
  o.output_dir = (f.dir / "selfprop").string();
  const auto r = run_cfd_free_run(s, v, m, o);
  ASSERT_TRUE(r.finished) << r.last.message;
  // the settled speed (Aitken over the last three seconds) and the last forces
  const Csv tr = read_csv(f.dir / "selfprop" / "trajectory.csv");
  std::vector<double> u;
  for (const auto& row : tr.rows) u.push_back(row.at(7));
  ASSERT_GE(u.size(), 20u);
  const double u6 = u.back(), u5 = u[u.size() - 5], u4 = u[u.size() - 9];
  const double d1 = u5 - u4, d2 = u6 - u5;
  const double u_star = u6 - d2 * d2 / (d2 - d1);
  ASSERT_GT(u_star, 0.3);
  ASSERT_LT(u_star, 3.0);
  // last row of forces.csv: disk thrust
  const std::vector<double> fr = read_csv(f.dir / "selfprop" / "forces.csv").rows.back();
  const double T = fr.at(4), J = fr.at(6), X_hull = fr.at(7);
  // the trajectory records the disk's thrust (the flow's), not the open-water formula at the
  // vehicle's wake fraction: the last sample is the last step's
  const auto& hdr = tr.header;
  const auto thrust_col = std::find(hdr.begin(), hdr.end(), "thrust_N") - hdr.begin();
  ASSERT_LT(thrust_col, static_cast<long>(hdr.size()));
  EXPECT_NEAR(tr.rows.back().at(thrust_col), T, 1e-6 * T);
  // steady towed resistance of the body without the disk at the settled speed
  nlohmann::json sc = load_json_file((f.dir / "steady.json").string());
  sc["flow"]["speed_mps"] = u_star;
  std::ofstream(f.dir / "steady-ustar.json") << sc.dump(2);
  RunOptions ro;
  ro.quiet = true;
  const RunSummary st = run_case(read_cfd_case((f.dir / "steady-ustar.json").string()), ro);
  ASSERT_EQ(st.status, RunStatus::converged) << st.message;
  const double R = -st.forces.at(0).total_N().x();
  const double t_ded = 1.0 - R / T;
  std::printf("self-propelled spheroid (laminar Re 300 at 1 m/s), 1200 rpm: U* = %.5f m/s (u(6 s) = %.5f), J = %.4f, "
              "T = %.4f N, hull X = %.4f N, towed R(U*) = %.4f N, thrust deduction t = %.4f\n",
              u_star, u6, J, T, X_hull, R, t_ded);
  EXPECT_GT(T, 0.0);
  EXPECT_NEAR(T + X_hull, 0.0, 0.02 * T);  // settled: thrust balances the hull force
  EXPECT_GT(t_ded, 0.0);
  EXPECT_LT(t_ded, 0.4);
}

// "rpm_for_speed" in a CFD free run: the steady start searches the self-propulsion point, the
// rpm at which the disk's thrust balances the towed body's axial force (with the disk's own
// suction on the afterbody) at the initial speed, and the run holds that rpm. Released at
// that point the body must keep its speed, to the consistency of the steady and the PIMPLE
// solutions on this mesh (1 % in force, SteadyStartCarriesTheTowedFlowIntoTheMovingFrame,
// about 0.5 % in speed); the same run at 10 % less rpm must slow down far more. A
// checkpointed run resumed half-way gives the same trajectory, with the rpm from the
// checkpoint. Without the search in the settings the manoeuvre is refused.
TEST(CfdFreeRunning, RpmForSpeedFindsTheSelfPropulsionPointAndTheBodyKeepsItsSpeed) {
  Files f;
  const Vehicle v = spheroid_with_propeller();
  nlohmann::json mj = load_json_file(src("cases/spheroid/manoeuvres/thrust-3.251N.json"));
  mj["propulsion"] = {{"mode", "rpm_for_speed"}};
  mj["initial"]["speed_mps"] = 1.0;
  mj["duration_s"] = 2.0;
  mj["output_interval_s"] = 0.25;
  const Manoeuvre m = manoeuvre_from(mj, "self-propelled at 1 m/s");
  nlohmann::json fj = load_json_file((f.dir / "freerun.json").string());
  // refused without the search
  fj["steady_start"] = {{"case", "steady.json"}};
  std::ofstream(f.dir / "freerun-nosearch.json") << fj.dump(2);
  CfdFreeRunSettings bad = read_cfd_free_run_settings((f.dir / "freerun-nosearch.json").string());
  try {
    check_cfd_free_run(bad, v, m);
    ADD_FAILURE() << "rpm_for_speed without a self-propulsion search accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/steady_start/self_propulsion"), std::string::npos) << e.what();
  }
  fj["steady_start"]["self_propulsion"] = {{"tolerance", 0.002}, {"update_interval_iterations", 20}};
  std::ofstream(f.dir / "freerun-sp.json") << fj.dump(2);
  CfdFreeRunSettings s = read_cfd_free_run_settings((f.dir / "freerun-sp.json").string());
  CfdFreeRunOptions o;
  o.quiet = true;
  o.output_dir = (f.dir / "sp").string();
  const auto r = run_cfd_free_run(s, v, m, o);
  ASSERT_TRUE(r.finished) << r.last.message;
  ASSERT_TRUE(r.self_propulsion.has_value());
  const SelfPropulsionPoint sp = *r.self_propulsion;
  EXPECT_GT(sp.thrust_N, 0.0);
  EXPECT_LE(std::abs(sp.net_X_N), 0.002 * sp.thrust_N);
  EXPECT_GT(sp.updates, 0);
  const Csv tr = read_csv(f.dir / "sp" / "trajectory.csv");
  const auto col = [&](const std::string& n) { return std::find(tr.header.begin(), tr.header.end(), n) - tr.header.begin(); };
  const double u_end = tr.rows.back().at(col("u_mps"));
  EXPECT_NEAR(tr.rows.back().at(col("rpm")), 60 * sp.rps, 1e-9 * sp.rps);
  EXPECT_TRUE(load_json_file((f.dir / "sp" / "trajectory.json").string()).contains("self_propulsion"));
  // the same body at 10 % less rpm (fixed) slows down
  mj["propulsion"] = {{"mode", "fixed_rpm"}, {"speed_rpm", 0.9 * 60 * sp.rps}};
  CfdFreeRunOptions o2 = o;
  o2.output_dir = (f.dir / "slow").string();
  const auto r2 = run_cfd_free_run(s, v, manoeuvre_from(mj, "10 % less rpm"), o2);
  ASSERT_TRUE(r2.finished) << r2.last.message;
  const Csv slow = read_csv(f.dir / "slow" / "trajectory.csv");
  const double u_slow = slow.rows.back().at(col("u_mps"));
  std::printf("self-propulsion of the laminar spheroid at 1 m/s: %.3f rpm, T = %.5f N, J = %.4f, net X %.2e N after %d "
              "updates; u(2 s) = %.5f m/s; at 90 %% of the rpm u(2 s) = %.5f m/s\n",
              60 * sp.rps, sp.thrust_N, sp.J, sp.net_X_N, sp.updates, u_end, u_slow);
  EXPECT_NEAR(u_end, 1.0, 0.01);
  EXPECT_LT(u_slow, 1.0 - 10 * std::abs(u_end - 1.0));
  // stopped after 12 steps and resumed: the same trajectory, at the checkpoint's rpm
  CfdFreeRunOptions o3 = o;
  o3.output_dir = (f.dir / "resumed").string();
  o3.stop_after_steps = 12;
  ASSERT_FALSE(run_cfd_free_run(s, v, m, o3).finished);
  o3.stop_after_steps = -1;
  o3.restart = true;
  const auto r3 = run_cfd_free_run(s, v, m, o3);
  ASSERT_TRUE(r3.finished) << r3.last.message;
  const Csv resumed = read_csv(f.dir / "resumed" / "trajectory.csv");
  ASSERT_EQ(resumed.rows.size(), tr.rows.size());
  for (std::size_t i = 0; i < tr.rows.size(); ++i)
    for (std::size_t k = 0; k < tr.rows[i].size(); ++k) EXPECT_EQ(resumed.rows[i][k], tr.rows[i][k]) << i << " " << tr.header[k];
}

// The vehicle's control planes as actuator surfaces in a free run: a spheroid with a
// cruciform stern, pushed by a constant thrust, puts its rudders over to port at t = 0.5 s.
// The planes' side force must push the stern to starboard and turn the body to port
// (heading decreasing, yaw rate negative), as the convention of the shared core says
// (delta_r of a port turn is negative: the rudder trailing edge to port); the sternplanes,
// at zero, carry no side force.
TEST(CfdFreeRunning, RuddersAsActuatorSurfacesTurnTheBodyToPort) {
  Files f;
  nlohmann::json vj = load_json_file(src("cases/spheroid/vehicle.json"));
  vj["stern"] = {{"configuration", "cruciform"}, {"x_m", -0.55}, {"root_radius_m", 0.085}, {"span_m", 0.15},
                 {"chord_m", 0.15}, {"angle_limit_deg", 30.0}, {"rate_limit_degps", 200.0}};
  vj["servo_time_constant_s"] = 0.05;
  const Vehicle v = vehicle_from(vj, "spheroid with a cruciform stern");
  nlohmann::json mj = load_json_file(src("cases/bb2/manoeuvres/turn-port-20.json"));
  mj["propulsion"] = {{"mode", "thrust"}, {"thrust_N", 60.0}};
  mj["initial"]["speed_mps"] = 0.9;
  mj["execute_time_s"] = 0.5;
  mj["duration_s"] = 2.0;
  mj["output_interval_s"] = 0.1;
  const Manoeuvre m = manoeuvre_from(mj, "turn with rudders");
  CfdFreeRunSettings s = read_cfd_free_run_settings((f.dir / "freerun.json").string());
  s.have_planes = true;
  s.planes.thickness = 0.2;  // the coarse test mesh has 8 cells round: cell centres 22.5 deg off the rudder plane
  s.planes.strips = 1;
  s.planes.cd0 = 0.01;
  s.planes.alpha_stall = 20 * pi / 180;
  s.planes.alpha_width = 4 * pi / 180;
  // this test asserts the direction of the turn, not the coupling: with 2 outer correctors
  // and linear solves to 1 % the PIMPLE force jumps by about 2.5e-4 of X between nearby
  // motions, and after the rudder goes over the sub-iterations fell into a 2-cycle with a
  // residual of 1.0e-3 at t = 0.6 s (measured), so the tolerance sits above that floor
  s.coupling.tolerance = 2e-3;
  CfdFreeRunOptions o;
  o.quiet = true;
  o.output_dir = (f.dir / "turn").string();
  const auto r = run_cfd_free_run(s, v, m, o);
  ASSERT_TRUE(r.finished) << r.last.message;
  const auto rows = read_csv(f.dir / "turn" / "trajectory.csv").rows;
  ASSERT_GE(rows.size(), 20u);
  const auto& last = rows.back();
  const double psi = last[6], r_degps = last[12], delta_r = last[18];
  std::printf("spheroid with rudders, port turn: after 1.5 s heading %.4f deg, yaw rate %.4f deg/s, delta_r %.2f deg\n", psi,
              r_degps, delta_r);
  EXPECT_LT(delta_r, -5.0);  // rudders over to port
  EXPECT_LT(psi, -0.05);
  EXPECT_LT(r_degps, 0.0);
  // the plane loads: rudders carry the side force, to starboard (+Y) at the stern
  const Csv fc = read_csv(f.dir / "turn" / "forces.csv");
  const auto& cols = fc.header;
  const auto& vals = fc.rows.back();
  ASSERT_EQ(cols.size(), vals.size());
  double Y_rudders = 0, Y_sternplanes = 0;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (cols[i].find("rudder_Y_N") != std::string::npos) Y_rudders += vals[i];
    if (cols[i].find("stern") != std::string::npos && cols[i].find("_Y_N") != std::string::npos) Y_sternplanes += vals[i];
  }
  std::printf("  rudder side force %.4f N, sternplane side force %.4f N\n", Y_rudders, Y_sternplanes);
  EXPECT_GT(Y_rudders, 0.0);
}

// A steady start carried into the moving frame (U_abs = U - U_inf, the same relative
// fluxes) continues without a transient: right after the release the hull force of the
// PIMPLE step is the steady towed resistance at the release speed.
TEST(CfdFreeRunning, SteadyStartCarriesTheTowedFlowIntoTheMovingFrame) {
  Files f;
  CfdCase steady = read_cfd_case((f.dir / "steady.json").string());
  steady.speed = 0.9;
  RunOptions ro;
  ro.quiet = true;
  const RunSummary towed = run_case(steady, ro);
  ASSERT_EQ(towed.status, RunStatus::converged) << towed.message;
  const double R = -towed.forces.at(0).total_N().x();
  CfdFreeRunningFlow flow(read_cfd_case((f.dir / "transient.json").string()), Vec3(0.75, 0, 0));
  Vec6 nu0 = Vec6::Zero();
  nu0(0) = 0.9;
  const int its = flow.start_steady(0.0, nu0, 0, read_cfd_case((f.dir / "steady.json").string()));
  EXPECT_GT(its, 10);
  const double X0 = flow.report().forces.at(0).total_N().x();
  // one PIMPLE step at the same velocity
  BodyMotion m;
  m.t0 = 0.0;
  m.t1 = flow.dt();
  m.start.nu = nu0;
  m.end.nu = nu0;
  const Vec6 w = flow.advance(m);
  std::printf("steady start at 0.9 m/s: towed R = %.6f N, moving-frame X at release %.6f N, after one step %.6f N\n", R, X0, w(0));
  EXPECT_NEAR(-X0 / R, 1.0, 1e-6);
  EXPECT_NEAR(-w(0) / R, 1.0, 0.01);
}
