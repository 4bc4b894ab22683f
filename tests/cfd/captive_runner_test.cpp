// Captive CFD campaign runner (cfd/drivers/captive_runner.hpp) on a small laminar 6:1 spheroid
// (full revolution, 1,792 cells, Re_L = 300): records that read back as captive records,
// mirror symmetry of drift and rotating-arm runs (Y, N, K odd in beta and r', X even), the
// horizontal and vertical planes the same turned by 90 deg (incidence = drift, q' = r'),
// skipping of runs already done, a PMM run interrupted and resumed from its checkpoint
// identical to the uninterrupted run, and the time-step dependence of a PMM force
// amplitude with the GCI tool.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cfd/drivers/captive_runner.hpp"
#include "cfd/drivers/gci.hpp"
#include "identification/captive_record.hpp"

using namespace freerun;
using namespace freerun::cfd;
namespace fs = std::filesystem;

namespace {

const double kU = 1.0, kL = 1.5, kNu = kU * kL / 300.0;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("freerun-captive-test-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const nlohmann::json& j) { std::ofstream(p) << j.dump(2) << '\n'; }

/// Settings (mesh, case, PMM numerics) for the spheroid, in `dir`.
CaptiveCfdSettings spheroid_settings(const fs::path& dir, int steps_per_period, int steady_start_iterations = 0) {
  write(dir / "mesh.json", {{"freerun", "cfd_mesh"}, {"hull", "spheroid6"}, {"topology", "full"}, {"meridian_topology", "c"}, {"smoothing_iterations", 0}, {"wall_layer_fraction", 0.0}, {"upstream_m", 1.5},
                            {"downstream_m", 3.0}, {"radius_m", 1.5}, {"nose_spacing_m", 0.05}, {"tail_spacing_m", 0.05},
                            {"refinement_ratio", 1.4142135623730951},
                            {"first_cell", {{"height_m", 0.02}}},
                            {"medium", {{"cells_upstream", 6}, {"cells_body", 14}, {"cells_downstream", 8}, {"cells_normal", 8}, {"cells_theta", 8}}}});
  const nlohmann::json solver = {{"type", "pbicgstab"}, {"tolerance", 1e-13}, {"rel_tol", 0.01}, {"max_iter", 200}};
  const nlohmann::json psolver = {{"type", "pcg"}, {"tolerance", 1e-13}, {"rel_tol", 0.01}, {"max_iter", 1000}};
  write(dir / "case.json",
        {{"freerun", "cfd_case"},
         {"mesh", {{"kind", "generate"}, {"path", "mesh.json"}, {"level", "medium"}}},
         {"fluid", {{"density_kgpm3", 1000.0}, {"kinematic_viscosity_m2ps", kNu}}},
         {"flow", {{"speed_mps", kU}, {"direction", {1.0, 0.0, 0.0}}, {"initial_field", "uniform"}}},
         {"turbulence", {{"model", "laminar"}}},
         {"boundaries", {{"inlet", {{"type", "velocity_inlet"}}}, {"outlet", {{"type", "pressure_outlet"}}},
                         {"farfield", {{"type", "far_field"}}}, {"hull", {{"type", "no_slip_wall"}}}}},
         {"schemes", {{"grad_U", "least_squares"}, {"grad_U_limited", false}, {"grad_p", "least_squares"}, {"grad_p_limited", false},
                      {"div_U", "linear_upwind"}, {"div_U_bounded", false}, {"nonorthogonal_correction", true}, {"nonorthogonal_correctors", 0}, {"ddt", "steady"}}},
         {"solvers", {{"U", solver}, {"p", psolver}}},
         {"simple", {{"iterations", 2000}, {"relaxation_U", 0.7}, {"relaxation_p", 0.3}, {"residual_tolerance", 1e-9},
                     {"force_tolerance", 0.0}, {"force_window", 0}}},
         {"forces", {{"patches", {"hull"}}, {"reference_point_m", {0.75, 0.0, 0.0}}, {"reference_area_m2", kL * kL},
                     {"reference_length_m", kL}, {"mesh_axes", "x_aft"}}},
         {"output", {{"directory", "unused"}, {"checkpoint_interval", 10}, {"progress_interval", 0}, {"vtk", false}}}});
  write(dir / "captive.json", {{"freerun", "cfd_captive"}, {"case", "case.json"},
                               {"pmm", {{"ddt", "bdf2"}, {"steps_per_period", steps_per_period}, {"outer_correctors", 3},
                                        {"pressure_correctors", 2}, {"relaxation_U", 0.9}, {"relaxation_p", 0.5},
                                        {"relaxation_turbulence", 0.9}, {"steady_start_iterations", steady_start_iterations}}}});
  return read_captive_cfd_settings((dir / "captive.json").string());
}

identification::CaptiveProgramme programme(const fs::path& dir, const nlohmann::json& tests) {
  write(dir / "programme.json", {{"freerun", "captive_programme"}, {"name", "spheroid-test"}, {"description", "test"},
                                 {"vehicle", "spheroid"}, {"reference_length_m", kL}, {"water_density_kgpm3", 1000.0},
                                 {"reference_point_aft_of_nose_m", 0.75}, {"reference_point_offset_m", {0.0, 0.0}},
                                 {"sample_rate_Hz", 10.0}, {"tests", tests}});
  return identification::load_programme((dir / "programme.json").string());
}

const identification::CaptiveSample& last(const identification::CaptiveRecord& r) { return r.samples.back(); }

}  // namespace

TEST(CaptiveRunner, StaticRunsGiveMirrorSymmetricRecordsAndAreSkippedWhenDone) {
  const fs::path dir = scratch("static");
  const auto settings = spheroid_settings(dir, 16);
  const auto prog = programme(dir, nlohmann::json::array(
      {{{"type", "static_drift"}, {"name", "drift"}, {"speed_mps", kU}, {"drift_deg", {-6, 6}}, {"duration_s", 1.0}, {"settle_s", 0.5}},
       {{"type", "rotating_arm"}, {"name", "arm"}, {"speed_mps", kU}, {"r_prime", {-0.3, 0.3}}, {"duration_s", 1.0}, {"settle_s", 0.5}},
       {{"type", "static_incidence"}, {"name", "inc"}, {"speed_mps", kU}, {"incidence_deg", 6}, {"duration_s", 1.0}, {"settle_s", 0.5}},
       {{"type", "rotating_arm"}, {"name", "varm"}, {"speed_mps", kU}, {"q_prime", 0.3}, {"duration_s", 1.0}, {"settle_s", 0.5}}}));
  ASSERT_EQ(prog.runs.size(), 6u);
  CaptiveRunOptions o;
  o.output_dir = (dir / "out").string();
  o.parallel_runs = 2;
  o.quiet = true;
  const auto sum = run_captive_programme(prog, settings, o);
  ASSERT_EQ(sum.count(CaptiveRunStatus::done), 6) << sum.runs[0].message;
  std::vector<identification::CaptiveRecord> rec;
  for (const auto& r : sum.runs) rec.push_back(identification::read_record(r.record));
  for (const auto& r : rec) {
    const auto& t = last(r).tau;
    std::printf("%-14s u %.4f v %+.4f r %+.4f  X %+.6e Y %+.6e Z %+.2e K %+.2e M %+.2e N %+.6e\n", r.name.c_str(),
                last(r).nu[0], last(r).nu[1], last(r).nu[5], t[0], t[1], t[2], t[3], t[4], t[5]);
  }
  // records: drift -6, drift +6, arm -0.3, arm +0.3 (programme order)
  for (int pair = 0; pair < 2; ++pair) {
    const auto& a = last(rec[2 * pair]).tau;
    const auto& b = last(rec[2 * pair + 1]).tau;
    const double F = std::abs(a[0]) + std::abs(a[1]), M = std::abs(a[5]);
    EXPECT_NEAR(a[0], b[0], 1e-6 * F);   // X even
    EXPECT_NEAR(a[1], -b[1], 1e-6 * F);  // Y odd
    EXPECT_NEAR(a[5], -b[5], 1e-6 * M);  // N odd
    EXPECT_LT(std::abs(a[2]), 1e-6 * F); // no vertical force in a horizontal motion
    EXPECT_GT(std::abs(a[1]), 0.05 * std::abs(a[0]));
  }
  // a body of revolution (and this mesh, 8 sectors) is the same turned by 90 deg about x:
  // incidence alpha (w = U sin alpha) is drift -alpha (v = U sin alpha) with Z = Y, M = -N;
  // the vertical arm q' is the horizontal arm r' with Z = -Y, M = N
  {
    const auto& d = last(rec[0]).tau;  // drift -6 deg
    const auto& i = last(rec[4]).tau;  // incidence 6 deg
    const auto& r = last(rec[3]).tau;  // arm r' = 0.3
    const auto& q = last(rec[5]).tau;  // vertical arm q' = 0.3
    EXPECT_NEAR(i[2], d[1], 1e-6 * std::abs(d[1]));
    EXPECT_NEAR(i[4], -d[5], 1e-6 * std::abs(d[5]));
    EXPECT_NEAR(i[0], d[0], 1e-6 * std::abs(d[0]));
    EXPECT_NEAR(q[2], -r[1], 1e-6 * std::abs(r[1]));
    EXPECT_NEAR(q[4], r[5], 1e-6 * std::abs(r[5]));
  }
  // the side force opposes the sway velocity: drift +6 deg is v < 0, Y > 0
  EXPECT_LT(last(rec[1]).nu[1], 0.0);
  EXPECT_GT(last(rec[1]).tau[1], 0.0);
  // static records hold one wrench at every sample
  EXPECT_EQ(rec[0].samples.front().tau, rec[0].samples.back().tau);
  EXPECT_EQ(rec[0].samples.size(), 16u);

  // rerun: everything skipped, records untouched
  const auto t_before = fs::last_write_time(sum.runs[0].record);
  const auto again = run_captive_programme(prog, settings, o);
  EXPECT_EQ(again.count(CaptiveRunStatus::skipped), 6);
  EXPECT_EQ(fs::last_write_time(sum.runs[0].record), t_before);
  // a changed setting (viscosity) is a different key: the run is redone
  auto changed = settings;
  changed.flow_case.resolved["fluid"]["kinematic_viscosity_m2ps"] = 2 * kNu;
  changed.flow_case.nu = 2 * kNu;
  o.only = {rec[0].name};
  const auto redo = run_captive_programme(prog, changed, o);
  EXPECT_EQ(redo.count(CaptiveRunStatus::done), 1);
}

TEST(CaptiveRunner, InterruptedPmmRunResumesFromItsCheckpointBitForBit) {
  const fs::path dir = scratch("restart");
  const auto settings = spheroid_settings(dir, 16);
  const auto prog = programme(dir, nlohmann::json::array(
      {{{"type", "pmm_pure_sway"}, {"name", "sway"}, {"speed_mps", kU}, {"amplitude_m", 0.05}, {"frequency_Hz", 0.5},
        {"cycles", 1}, {"settle_s", 1.0}}}));
  CaptiveRunOptions o;
  o.quiet = true;
  o.output_dir = (dir / "full").string();
  const auto full = run_captive_programme(prog, settings, o);
  ASSERT_EQ(full.count(CaptiveRunStatus::done), 1) << full.runs[0].message;
  o.output_dir = (dir / "interrupted").string();
  o.stop_after = 13;
  const auto part = run_captive_programme(prog, settings, o);
  ASSERT_EQ(part.count(CaptiveRunStatus::stopped), 1);
  EXPECT_TRUE(fs::exists(dir / "interrupted" / "runs" / prog.runs[0].name / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(dir / "interrupted" / (prog.runs[0].name + ".json")));
  o.stop_after = -1;
  const auto rest = run_captive_programme(prog, settings, o);
  ASSERT_EQ(rest.count(CaptiveRunStatus::done), 1);
  EXPECT_TRUE(rest.runs[0].resumed);
  const auto a = identification::read_record(full.runs[0].record);
  const auto b = identification::read_record(rest.runs[0].record);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  double worst = 0, scale = 0;
  for (std::size_t i = 0; i < a.samples.size(); ++i)
    for (int k = 0; k < 6; ++k) {
      worst = std::max(worst, std::abs(a.samples[i].tau[k] - b.samples[i].tau[k]));
      scale = std::max(scale, std::abs(a.samples[i].tau[k]));
    }
  std::printf("resumed PMM record vs uninterrupted: max difference %.3e (max |tau| %.3e)\n", worst, scale);
  // the CSV holds 12 significant digits
  EXPECT_LE(worst, 1e-10 * scale);
  EXPECT_TRUE(a.producer.contains("cycles"));
}

TEST(CaptiveRunner, PmmSwayForceAmplitudeConvergesWithTheTimeStep) {
  // pure sway, a = 0.05 m, f = 0.5 Hz (omega' = 4.7), two cycles after a one-period
  // settle; the first-harmonic amplitude of Y over the last cycle at 12, 24 and 48 steps
  // per period; BDF2 should converge at about second order
  const fs::path dir = scratch("dt");
  const auto base = programme(dir, nlohmann::json::array(
      {{{"type", "pmm_pure_sway"}, {"name", "sway"}, {"speed_mps", kU}, {"amplitude_m", 0.05}, {"frequency_Hz", 0.5},
        {"cycles", 2}, {"settle_s", 2.0}}}));
  std::vector<double> amp, repeat;
  for (int n : {12, 24, 48}) {
    const fs::path d = dir / std::to_string(n);
    fs::create_directories(d);
    const auto settings = spheroid_settings(d, n);
    CaptiveRunOptions o;
    o.quiet = true;
    o.output_dir = (d / "out").string();
    const auto sum = run_captive_programme(base, settings, o);
    ASSERT_EQ(sum.count(CaptiveRunStatus::done), 1) << sum.runs[0].message;
    const auto rec = identification::read_record(sum.runs[0].record);
    const auto& cyc = rec.producer.at("cycles");
    const auto& y = cyc.at("first_harmonic_amplitude_per_cycle").at("Y_N");
    amp.push_back(y.back().get<double>());
    repeat.push_back(cyc.at("last_two_cycles_max_relative_change").get<double>());
    std::printf("steps per period %2d: Y amplitude per cycle", n);
    for (const auto& v : y) std::printf(" %.6e", v.get<double>());
    std::printf(" N; last-two-cycle change %.2e; %.1f s\n", repeat.back(), sum.wall_time_s);
  }
  const GciResult g = grid_convergence_index(1.0, 2.0, 4.0, amp[2], amp[1], amp[0]);
  std::printf("time-step GCI of the Y amplitude: order %.2f, extrapolated %.6e N, GCI_fine %.2e%s\n", g.p, g.f_ext, g.gci_fine,
              g.oscillatory ? " (oscillatory)" : "");
  EXPECT_FALSE(g.oscillatory);
  EXPECT_GT(g.p, 1.5);
  EXPECT_LT(g.p, 3.0);
  EXPECT_LT(g.gci_fine, 0.01);
  // the last cycles repeat
  EXPECT_LT(repeat.back(), 0.01);
}

TEST(CaptiveRunner, ActuatorSurfaceRudderForcesAreReportedAndTurnTheVehicleToStarboard) {
  // one top rudder near the spheroid's tail (span up, -z body), rudder sweep +-10 deg at
  // zero drift: the plane force enters the wrench and is reported per plane; a positive
  // rudder pushes the stern to port (plane Y < 0) and yaws the bow to starboard (N > 0);
  // Y and N odd in the deflection
  const fs::path dir = scratch("planes");
  auto settings = spheroid_settings(dir, 16);
  auto j = nlohmann::json::parse(std::ifstream(dir / "captive.json"));
  j["planes"] = nlohmann::json::array({{{"name", "rudder"}, {"root_m", {-0.55, 0.0, -0.07}}, {"spanwise_direction", {0.0, 0.0, -1.0}},
                                        {"span_m", 0.2}, {"root_chord_m", 0.2}, {"tip_chord_m", 0.15}, {"hinge_fraction", 0.25},
                                        {"thickness_m", 0.2}, {"aspect_ratio_factor", 2.0}, {"cd0", 0.01}, {"oswald", 0.9},
                                        {"alpha_stall_deg", 20.0}, {"alpha_width_deg", 2.0}, {"strips", 2},
                                        {"mixing", {{"rudder", 1.0}}}}});
  write(dir / "captive.json", j);
  settings = read_captive_cfd_settings((dir / "captive.json").string());
  ASSERT_EQ(settings.planes.size(), 1u);
  const auto prog = programme(dir, nlohmann::json::array(
      {{{"type", "plane_sweep"}, {"name", "rudder"}, {"speed_mps", kU}, {"rudder_deg", {-10, 10}}, {"duration_s", 1.0}, {"settle_s", 0.5}}}));
  CaptiveRunOptions o;
  o.quiet = true;
  o.output_dir = (dir / "out").string();
  const auto sum = run_captive_programme(prog, settings, o);
  ASSERT_EQ(sum.count(CaptiveRunStatus::done), 2) << sum.runs[0].message;
  const auto neg = identification::read_record(sum.runs[0].record), pos = identification::read_record(sum.runs[1].record);
  const auto& pl = pos.producer.at("planes").at(0);
  const double plane_Y = pl.at("force_N").at(1).get<double>(), plane_N = pl.at("moment_Nm").at(2).get<double>();
  std::printf("rudder +10 deg: plane Y %.4e N, N %.4e N m, mean alpha %.2f deg; total Y %.4e N, N %.4e N m\n", plane_Y, plane_N,
              pl.at("mean_alpha_deg").get<double>(), last(pos).tau[1], last(pos).tau[5]);
  std::printf("rudder -10 deg: total Y %.4e N, N %.4e N m\n", last(neg).tau[1], last(neg).tau[5]);
  EXPECT_LT(plane_Y, 0.0);
  EXPECT_GT(plane_N, 0.0);
  EXPECT_GT(last(pos).tau[5], 0.0);
  EXPECT_NEAR(last(pos).tau[1], -last(neg).tau[1], 1e-6 * std::abs(last(pos).tau[0]));
  EXPECT_NEAR(last(pos).tau[5], -last(neg).tau[5], 1e-6 * std::abs(last(pos).tau[5]));
  // the plane's force is a sizeable part of the side force
  EXPECT_GT(std::abs(plane_Y), 0.2 * std::abs(last(pos).tau[1]));
  EXPECT_TRUE(fs::exists(dir / "out" / "runs" / pos.name / "history.csv"));
}

TEST(CaptiveRunner, BodyForcePropellerAddsItsThrustAndTorqueAndSucksOnTheHull) {
  // an actuator disk behind the spheroid's tail at 600 rpm in a straight tow: the record's
  // X is the hull's plus the thrust, the roll moment is the torque reaction (right-handed:
  // -Q), the rpm column holds the rpm, and the disk's suction raises the hull's drag
  // (thrust deduction t > 0)
  const fs::path dir = scratch("propeller");
  spheroid_settings(dir, 16);
  auto j = nlohmann::json::parse(std::ifstream(dir / "captive.json"));
  const auto bare = read_captive_cfd_settings((dir / "captive.json").string());
  j["propeller"] = {{"position_m", {-0.80, 0.0, 0.0}}, {"diameter_m", 0.2}, {"hub_radius_m", 0.01}, {"disk_thickness_m", 0.06},
                    {"rotation", "right"}, {"inflow_offset_m", 0.0}, {"rpm", 600.0},
                    {"curves", {{"kind", "wageningen-b"}, {"blades", 4}, {"pitch_ratio", 1.0}, {"area_ratio", 0.55}}}};
  write(dir / "captive.json", j);
  const auto prop = read_captive_cfd_settings((dir / "captive.json").string());
  ASSERT_TRUE(prop.propeller.has_value());
  const auto prog = programme(dir, nlohmann::json::array(
      {{{"type", "straight_tow"}, {"name", "tow"}, {"speed_mps", kU}, {"duration_s", 1.0}, {"settle_s", 0.5}}}));
  CaptiveRunOptions o;
  o.quiet = true;
  o.output_dir = (dir / "bare").string();
  const auto a = run_captive_programme(prog, bare, o);
  o.output_dir = (dir / "prop").string();
  const auto b = run_captive_programme(prog, prop, o);
  ASSERT_EQ(a.count(CaptiveRunStatus::done), 1) << a.runs[0].message;
  ASSERT_EQ(b.count(CaptiveRunStatus::done), 1) << b.runs[0].message;
  const auto ra = identification::read_record(a.runs[0].record), rb = identification::read_record(b.runs[0].record);
  const auto& P = rb.producer.at("propeller");
  const double T = P.at("thrust_N").get<double>(), Q = P.at("torque_Nm").get<double>(), J = P.at("J").get<double>();
  const double X0 = last(ra).tau[0], X1 = last(rb).tau[0];
  const double t = -(X1 - T - X0) / T;
  std::printf("propeller 600 rpm: J %.3f, T %.4f N, Q %.5f N m; bare hull X %.4f N, with propeller X %.4f N (hull %.4f N): "
              "thrust deduction t = %.3f; K %.5f N m\n", J, T, Q, X0, X1, X1 - T, t, last(rb).tau[3]);
  EXPECT_GT(T, 0.0);
  EXPECT_GT(Q, 0.0);
  EXPECT_NEAR(last(rb).rps * 60.0, 600.0, 1e-9);
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 0.5);
  EXPECT_LT(last(rb).tau[3], 0.0);
  EXPECT_NEAR(last(rb).tau[3], -Q, 0.2 * Q);
}

// The steady start of a PMM run is the steady flow of its motion at t = 0: for pure yaw
// (r = a omega cos omega t) that is u = U with r = a omega and no acceleration, the motion of
// a rotating arm at r' = a omega L / U. Its wrench must be the rotating-arm run's.
TEST(CaptiveRunner, SteadyStartOfAPureYawRunIsTheRotatingArmAtTheSameRate) {
  const fs::path dir = scratch("steady-start");
  const auto settings = spheroid_settings(dir, 8, 2000);
  const double a = 5.0, f = 0.25, w = 2 * M_PI * f;
  const double r_prime = a * M_PI / 180 * w * kL / kU;
  const auto prog = programme(dir, nlohmann::json::array(
      {{{"type", "pmm_pure_yaw"}, {"name", "yaw"}, {"speed_mps", kU}, {"amplitude_deg", a}, {"frequency_Hz", f}, {"cycles", 1}},
       {{"type", "rotating_arm"}, {"name", "arm"}, {"speed_mps", kU}, {"r_prime", r_prime}, {"duration_s", 1.0}}}));
  CaptiveRunOptions o;
  o.output_dir = (dir / "out").string();
  o.quiet = true;
  const auto sum = run_captive_programme(prog, settings, o);
  ASSERT_EQ(sum.count(CaptiveRunStatus::done), 2) << sum.runs[0].message << " / " << sum.runs[1].message;
  const auto yaw = identification::read_record(sum.runs[0].record);
  const auto arm = identification::read_record(sum.runs[1].record);
  ASSERT_TRUE(yaw.producer.contains("steady_start_wrench")) << yaw.producer.dump();
  EXPECT_NE(yaw.producer["solution"].get<std::string>().find("from the steady flow of the motion at t = 0"), std::string::npos);
  const auto& t = last(arm).tau;
  const double F = std::abs(t[0]) + std::abs(t[1]), M = std::abs(t[5]);
  const auto& s0 = yaw.producer["steady_start_wrench"];
  EXPECT_NEAR(s0[0].get<double>(), t[0], 1e-6 * F);
  EXPECT_NEAR(s0[1].get<double>(), t[1], 1e-6 * F);
  EXPECT_NEAR(s0[5].get<double>(), t[5], 1e-6 * M);
  EXPECT_GT(std::abs(t[5]), 1e-3 * M + 1e-12);
}
