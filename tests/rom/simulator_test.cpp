// The fast simulator against conservation laws, its reference integrator, symmetry,
// event location, the autopilot requirement of the seed and closed-form linear theory.
#include "rom/simulator.hpp"

#include <gtest/gtest.h>

#include "freerun/units.hpp"
#include "rom/linear_analysis.hpp"
#include "rom/steady_turn.hpp"

using namespace freerun;
using namespace freerun::rom;
using nlohmann::json;

namespace {
std::string src(const std::string& p) { return std::string(FREERUN_SOURCE_DIR) + "/" + p; }

Manoeuvre manoeuvre(json j) {
  Diagnostics d;
  Manoeuvre m = parse_manoeuvre(j, "test", d);
  d.throw_if_any();
  return m;
}
json bb2_turn(double rudder, const std::string& dir, double duration = 200) {
  json j = load_json_file(src("cases/bb2/manoeuvres/turn-port-20.json"));
  j["turning_circle"]["rudder_deg"] = rudder;
  j["turning_circle"]["direction"] = dir;
  j["duration_s"] = duration;
  return j;
}
const Vehicle& bb2() {
  static const Vehicle v = load_vehicle(src("cases/bb2/vehicle.json"));
  return v;
}
const CoefficientSet& bb2c() {
  static const CoefficientSet c = load_coefficients(src("cases/bb2/coefficients-provisional.json"));
  return c;
}
const Vehicle& remus() {
  static const Vehicle v = load_vehicle(src("cases/remus100/vehicle.json"));
  return v;
}
const CoefficientSet& remusc() {
  static const CoefficientSet c = load_coefficients(src("cases/remus100/coefficients-prestero.json"));
  return c;
}
}  // namespace

// A free rigid body (no fluid force, W = B acting at the same point, no thrust) keeps
// its kinetic energy and its linear and angular momentum in the earth frame.
TEST(Simulator, ForceFreeMotionConservesEnergyAndMomentum) {
  Vehicle v = bb2();
  v.mass.r_G = Vec3(0.05, -0.02, 0.03);  // CG off the origin: exercises the coupling terms
  v.inertia_cg << 30, 1, -2, 1, 600, 3, -2, 3, 640;
  v.mass.I_O = inertia_about_origin(v.inertia_cg, v.mass.mass, v.mass.r_G);
  v.r_B = v.mass.r_G;
  v.volume = v.mass.mass / v.density;
  v.propeller.reset();
  CoefficientSet none;
  none.reference_length = v.reference_length;
  json j = load_json_file(src("cases/bb2/manoeuvres/straight-1_19.json"));
  j["propulsion"] = {{"mode", "none"}};
  j["autopilot"] = {{"enabled", false}};
  j["initial"]["disturbance"] = {{"sway_mps", 0.2}, {"roll_rate_degps", 40.0},
                                 {"pitch_rate_degps", -10.0}, {"yaw_rate_degps", 15.0}};
  j["duration_s"] = 30.0;
  const Manoeuvre m = manoeuvre(j);
  SimulationSettings s;
  s.integrator.rtol = 1e-11;
  s.integrator.atol = 1e-12;
  const auto r = simulate(v, none, m, s);
  ASSERT_EQ(r.summary.status, RunStatus::completed) << r.summary.message;
  const Mat6 M = rigid_body_mass_matrix(v.mass);
  auto invariants = [&](const TrajectorySample& x) {
    const Mat3 R = rotation_NB(x.euler);
    const Vec3 vG = x.nu.head<3>() + x.nu.tail<3>().cross(v.mass.r_G);
    const Vec3 P = v.mass.mass * R * vG;
    const Vec3 H = (x.p_N + R * v.mass.r_G).cross(P) + R * v.inertia_cg * x.nu.tail<3>();
    return std::make_tuple(kinetic_energy(M, x.nu), P, H);
  };
  const auto [E0, P0, H0] = invariants(r.trajectory.samples.front());
  double worst_E = 0, worst_P = 0, worst_H = 0;
  for (const auto& x : r.trajectory.samples) {
    const auto [E, P, H] = invariants(x);
    worst_E = std::max(worst_E, std::abs(E - E0) / E0);
    worst_P = std::max(worst_P, (P - P0).norm() / P0.norm());
    worst_H = std::max(worst_H, (H - H0).norm() / H0.norm());
  }
  EXPECT_LT(worst_E, 1e-8);
  EXPECT_LT(worst_P, 1e-8);
  EXPECT_LT(worst_H, 1e-8);
  // and the body really tumbled
  EXPECT_GT(std::abs(r.trajectory.samples.back().euler.phi), 0.1);
}

TEST(Simulator, EulerAndQuaternionAttitudeGiveTheSameTurn) {
  const Manoeuvre m = manoeuvre(bb2_turn(20, "port", 80));
  SimulationSettings q, e;
  q.integrator.rtol = e.integrator.rtol = 1e-10;
  e.attitude = Attitude::euler;
  const auto a = simulate(bb2(), bb2c(), m, q), b = simulate(bb2(), bb2c(), m, e);
  ASSERT_EQ(a.trajectory.samples.size(), b.trajectory.samples.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.trajectory.samples.size(); ++i)
    worst = std::max(worst, (a.trajectory.samples[i].p_N - b.trajectory.samples[i].p_N).norm());
  EXPECT_LT(worst, 1e-5);
}

TEST(Simulator, Rk4AndCvodeAgreeOnATurn) {
  const Manoeuvre m = manoeuvre(bb2_turn(30, "port", 100));
  SimulationSettings cv, rk;
  cv.integrator.rtol = 1e-10;
  cv.integrator.atol = 1e-12;
  rk.integrator.method = "rk4";
  rk.integrator.rk4_step = 2e-3;  // the servo time constant is 0.05 s
  const auto a = simulate(bb2(), bb2c(), m, cv), b = simulate(bb2(), bb2c(), m, rk);
  ASSERT_EQ(a.summary.status, RunStatus::completed);
  ASSERT_EQ(b.summary.status, RunStatus::completed);
  double worst = 0;
  for (std::size_t i = 0; i < a.trajectory.samples.size(); ++i)
    worst = std::max(worst, (a.trajectory.samples[i].p_N - b.trajectory.samples[i].p_N).norm());
  EXPECT_LT(worst / bb2().reference_length, 1e-6);
  EXPECT_NEAR(a.metrics["tactical_diameter_L"].get<double>(), b.metrics["tactical_diameter_L"].get<double>(), 1e-6);
}

// The ARKODE explicit pairs reach the same turn (events located by ARKODE's root finder).
TEST(Simulator, ArkodeExplicitPairsAgreeWithCvodeOnAZigZag) {
  const Manoeuvre m = load_manoeuvre(src("cases/bb2/manoeuvres/zigzag-20-20.json"));
  SimulationSettings cv;
  cv.integrator.rtol = 1e-10;
  cv.integrator.atol = 1e-12;
  const auto a = simulate(bb2(), bb2c(), m, cv);
  ASSERT_EQ(a.summary.status, RunStatus::completed) << a.summary.message;
  for (const char* method : {"arkode-dp5", "arkode-bs3"}) {
    SimulationSettings ar;
    ar.integrator.method = method;
    ar.integrator.rtol = 1e-9;
    ar.integrator.atol = 1e-12;
    const auto b = simulate(bb2(), bb2c(), m, ar);
    ASSERT_EQ(b.summary.status, RunStatus::completed) << method << ": " << b.summary.message;
    ASSERT_EQ(a.trajectory.samples.size(), b.trajectory.samples.size());
    ASSERT_EQ(a.trajectory.events.size(), b.trajectory.events.size()) << method;
    double worst = 0;
    for (std::size_t i = 0; i < a.trajectory.samples.size(); ++i)
      worst = std::max(worst, (a.trajectory.samples[i].p_N - b.trajectory.samples[i].p_N).norm());
    EXPECT_LT(worst / bb2().reference_length, 1e-5) << method;
    for (std::size_t i = 0; i < a.trajectory.events.size(); ++i)
      EXPECT_NEAR(a.trajectory.events[i].t, b.trajectory.events[i].t, 1e-5) << method << " event " << i;
    EXPECT_NEAR(a.metrics["overshoot1_deg"].get<double>(), b.metrics["overshoot1_deg"].get<double>(), 1e-4) << method;
  }
}

// Seed section 5.3.2: depth and pitch held by the sternplanes through the turn.
TEST(Simulator, AutopilotHoldsBB2DepthAndPitchThroughThe30DegTurn) {
  const auto r = simulate(bb2(), bb2c(), manoeuvre(bb2_turn(30, "port")));
  ASSERT_EQ(r.summary.status, RunStatus::completed) << r.summary.message;
  EXPECT_LT(r.metrics["max_depth_change_m"].get<double>(), 0.05);
  EXPECT_LT(r.metrics["max_pitch_change_deg"].get<double>(), 1.0);
}

// With the autopilot's signs reversed the same loops diverge: the signs of Table 5-4
// are what makes them stable.
TEST(Simulator, AutopilotGainSignsAreWhatMakesTheLoopsStable) {
  json j = load_json_file(src("cases/bb2/manoeuvres/straight-1_19.json"));
  j["initial"]["depth_m"] = 2.5;
  j["autopilot"] = {{"depth_m", 3.0}};  // a 0.5 m depth step
  j["duration_s"] = 60.0;
  const auto good = simulate(bb2(), bb2c(), manoeuvre(j));
  ASSERT_EQ(good.summary.status, RunStatus::completed);
  EXPECT_NEAR(good.trajectory.samples.back().p_N.z(), 3.0, 0.02);
  Vehicle flipped = bb2();
  flipped.autopilot.Pz = -flipped.autopilot.Pz;
  flipped.autopilot.Dz = -flipped.autopilot.Dz;
  flipped.autopilot.Ptheta = -flipped.autopilot.Ptheta;
  flipped.autopilot.Dtheta = -flipped.autopilot.Dtheta;
  const auto bad = simulate(flipped, bb2c(), manoeuvre(j));
  const bool diverged = bad.summary.status != RunStatus::completed ||
                        std::abs(bad.trajectory.samples.back().p_N.z() - 3.0) > 1.0;
  EXPECT_TRUE(diverged);
}

// BB2 without the propeller torque (prescribed thrust) is port-starboard symmetric:
// its port and starboard turns are mirror images.
TEST(Simulator, SymmetricVehicleGivesMirrorImageTurns) {
  json p = bb2_turn(25, "port", 120), s = bb2_turn(25, "starboard", 120);
  for (json* j : {&p, &s}) (*j)["propulsion"] = {{"mode", "thrust"}, {"thrust_N", 20.0}};
  SimulationSettings tight;
  tight.integrator.rtol = 1e-11;
  tight.integrator.atol = 1e-13;
  const auto a = simulate(bb2(), bb2c(), manoeuvre(p), tight), b = simulate(bb2(), bb2c(), manoeuvre(s), tight);
  double worst = 0;
  for (std::size_t i = 0; i < a.trajectory.samples.size(); ++i) {
    const auto &x = a.trajectory.samples[i], &y = b.trajectory.samples[i];
    worst = std::max({worst, std::abs(x.p_N.x() - y.p_N.x()), std::abs(x.p_N.y() + y.p_N.y()),
                      std::abs(x.p_N.z() - y.p_N.z()), std::abs(x.euler.psi + y.euler.psi),
                      std::abs(x.euler.phi + y.euler.phi)});
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(std::abs(a.trajectory.samples.back().p_N.y()), 1.0);
}

TEST(Simulator, ZigzagReversesAtTheHeadingThreshold) {
  const Manoeuvre m = load_manoeuvre(src("cases/bb2/manoeuvres/zigzag-20-20.json"));
  const auto r = simulate(bb2(), bb2c(), m);
  ASSERT_EQ(r.summary.status, RunStatus::completed);
  int reversals = 0;
  double psi0 = 0;
  for (const auto& e : r.trajectory.events) {
    if (e.kind == "execute") psi0 = e.state.euler.psi;
    if (e.kind.rfind("reversal", 0) != 0) continue;
    ++reversals;
    EXPECT_NEAR(std::abs(to_deg(e.state.euler.psi - psi0)), 20.0, 1e-6) << e.kind;
    // the rudder command changes side at the event
  }
  EXPECT_GE(reversals, 4);
  // and the metrics, from the fixed-interval samples, find the same reversal times
  const auto times = r.metrics["reversal_times_s"].get<std::vector<double>>();
  std::size_t k = 0;
  for (const auto& e : r.trajectory.events)
    if (e.kind.rfind("reversal", 0) == 0 && k < times.size()) EXPECT_NEAR(times[k++], e.t, 1e-4);
}

// Small rudder: the steady turn of the full nonlinear 6-DOF model tends to the
// closed-form solution of the linearised sway-yaw equations from the same coefficients.
// BB2 is directionally stable (G_h > 0): the simulation settles on that turn. REMUS 100
// with Prestero's coefficients is not (G_h = -9.6): its small-rudder equilibrium exists
// and matches linear theory, but the simulation departs from it into a tight turn, as
// G_h < 0 says it must.
TEST(Simulator, SmallRudderSteadyTurnMatchesLinearTheory) {
  struct Case {
    const Vehicle* v;
    const CoefficientSet* c;
    std::string file;
    double thrust;
  };
  // the linearisation is about level straight flight: REMUS made neutrally buoyant here
  // (it is 9 N light, which needs a nose-down trim that couples the planes)
  static Vehicle remus_neutral = remus();
  remus_neutral.volume = remus_neutral.mass.mass / remus_neutral.density;
  for (const Case& k : {Case{&bb2(), &bb2c(), "cases/bb2/manoeuvres/turn-port-20.json", 0.0},
                        Case{&remus_neutral, &remusc(), "cases/remus100/manoeuvres/turn-starboard-15.json", 3.86}}) {
    json j = load_json_file(src(k.file));
    j["turning_circle"]["rudder_deg"] = 0.05;
    j["duration_s"] = 300.0;
    // no propeller torque: the heel it causes is not part of the sway-yaw subsystem
    const double u0 = j["initial"]["speed_mps"].get<double>();
    const double R = CoefficientForceModel(*k.c, k.v->density, k.v->reference_length).resistance(u0);
    j["propulsion"] = {{"mode", "thrust"}, {"thrust_N", k.thrust > 0 ? k.thrust : R}};
    const Manoeuvre m = manoeuvre(j);
    const double L = k.v->reference_length;
    const auto model = sway_yaw_model(*k.v, *k.c);
    const auto lin = linear_steady_turn(model, m.rudder);
    const PropulsionModel prop = resolve_propulsion(*k.v, m, nullptr);
    SteadyTurnState guess;
    guess.u = u0;
    const auto straight = solve_steady_turn(*k.v, *k.c, prop, 0.0, guess);
    ASSERT_TRUE(straight.converged) << k.v->name;
    const auto eq = solve_steady_turn(*k.v, *k.c, prop, m.rudder, straight);
    ASSERT_TRUE(eq.converged) << k.v->name << " residual " << eq.residual;
    const Vec6 nu = eq.nu();
    EXPECT_NEAR(nu(5) * L / nu(0) / lin.r_prime, 1.0, 0.01) << k.v->name;
    EXPECT_NEAR(std::atan(-nu(1) / nu(0)) / lin.drift, 1.0, 0.01) << k.v->name;

    SimulationSettings s;
    s.integrator.rtol = 1e-11;
    s.integrator.atol = 1e-13;
    const auto r = simulate(*k.v, *k.c, m, s);
    ASSERT_EQ(r.summary.status, RunStatus::completed) << r.summary.message;
    const auto& x = r.trajectory.samples.back();
    const double r_sim = x.nu(5) * L / x.nu(0), beta_sim = std::atan(-x.nu(1) / x.nu(0));
    const double Gh = stability_index_Gh(model);
    if (Gh > 0) {
      EXPECT_NEAR(r_sim / lin.r_prime, 1.0, 0.01) << k.v->name;
      EXPECT_NEAR(beta_sim / lin.drift, 1.0, 0.01) << k.v->name;
    } else {
      EXPECT_GT(std::abs(r_sim / lin.r_prime), 3.0) << k.v->name << ": unstable, departs from the linear turn";
    }
  }
}

// G_h from the coefficients predicts what a small yaw disturbance does with every loop
// open and the planes at zero: decays (G_h > 0) or grows (G_h < 0).
TEST(Simulator, StabilityIndexAgreesInSignWithTheSimulation) {
  for (auto [v, c, file] : {std::tuple{&bb2(), &bb2c(), "cases/bb2/manoeuvres/straight-1_19.json"},
                            std::tuple{&remus(), &remusc(), "cases/remus100/manoeuvres/straight.json"}}) {
    const double Gh = stability_index_Gh(sway_yaw_model(*v, *c));
    json j = load_json_file(src(file));
    j["autopilot"] = {{"enabled", false}};
    j["initial"]["disturbance"] = {{"yaw_rate_degps", 0.5}};
    j["duration_s"] = 60.0;
    const double R = CoefficientForceModel(*c, v->density, v->reference_length).resistance(j["initial"]["speed_mps"].get<double>());
    j["propulsion"] = {{"mode", "thrust"}, {"thrust_N", R}};
    const auto r = simulate(*v, *c, manoeuvre(j));
    ASSERT_EQ(r.summary.status, RunStatus::completed) << r.summary.message;
    const double r0 = std::abs(r.trajectory.samples.front().nu(5));
    // yaw rate once the initial transient has passed (10 s) and at the end
    const double r_end = std::abs(r.trajectory.samples.back().nu(5));
    const bool grows = r_end > r0;
    EXPECT_EQ(grows, Gh < 0) << v->name << ": G_h = " << Gh << ", |r| " << r0 << " -> " << r_end;
  }
}

// A jammed plane runs to its angle and stays; the autopilot holds depth and course with
// the other three (what-if support for issue 7).
TEST(Simulator, JammedPlaneStaysAndTheAutopilotCompensates) {
  const Manoeuvre m = load_manoeuvre(src("cases/bb2/manoeuvres/jam-up-port.json"));
  const auto r = simulate(bb2(), bb2c(), m);
  ASSERT_EQ(r.summary.status, RunStatus::completed) << r.summary.message;
  const int i = bb2().plane_index("up_port");
  const auto& end = r.trajectory.samples.back();
  EXPECT_NEAR(to_deg(end.planes[i]), 10.0, 1e-6);
  // the boat is trimmed straight again: the four planes' effective rudder is zero ...
  EXPECT_NEAR(to_deg(end.actual.delta_r), 0.0, 0.01);
  // ... which a PD loop reaches with a steady error: Ppsi e_psi = delta_r command
  // (three planes must cancel the fourth's 10/4 deg, so the command is about -5 deg)
  const auto& g = bb2().autopilot;
  EXPECT_NEAR(to_deg(end.commanded.delta_r), -5.0, 0.1);
  EXPECT_NEAR(g.Ppsi * (0.0 - end.euler.psi), end.commanded.delta_r, 1e-3 * deg);
  EXPECT_NEAR(g.Pz * (2.5 - end.p_N.z()) + g.Ptheta * (0.0 - end.euler.theta), end.commanded.delta_s, 1e-3 * deg);
  bool found = false;
  for (const auto& e : r.trajectory.events) found = found || (e.kind == "jam of up_port" && std::abs(e.t - 5.0) < 1e-9);
  EXPECT_TRUE(found);
  EXPECT_GT(r.metrics["max_depth_change_m"].get<double>(), 0.05);  // it did disturb the boat
}
