// The time-stepped free-running coupling of issue 6, driven by a stand-in flow that
// returns the fast model's hydrodynamic force for the prescribed motion (including the
// added-mass reaction -M_A nu_dot of the imposed acceleration, as a URANS pressure field
// would): it converges to the fast model's CVODE trajectory as the step shrinks, the
// added-mass stabilisation is what makes a light body's coupling converge, and a resumed
// checkpoint continues on the same trajectory.
#include "freerun/coupled_stepper.hpp"

#include <gtest/gtest.h>

#include "rom/simulator.hpp"

using namespace freerun;
using namespace freerun::rom;

namespace {
std::string src(const std::string& p) { return std::string(FREERUN_SOURCE_DIR) + "/" + p; }

class RomFlow final : public CoupledFlow {
 public:
  RomFlow(const Vehicle& v, const CoefficientForceModel& m, const PropulsionModel& p) : v_(v), m_(m), p_(p) {}
  Vec6 advance(const BodyMotion& mo) override {
    ++calls;
    if (steps.empty() || mo.t0 != last_t0_) steps.push_back(mo.t1 - mo.t0);
    last_t0_ = mo.t0;
    const EffectiveAngles d = v_.planes.unmix(mo.planes);
    MotionVariables<double> x;
    x.u = mo.end.nu(0), x.v = mo.end.nu(1), x.w = mo.end.nu(2), x.p = mo.end.nu(3), x.q = mo.end.nu(4), x.r = mo.end.nu(5);
    x.udot = mo.nu_dot(0), x.vdot = mo.nu_dot(1), x.wdot = mo.nu_dot(2);
    x.pdot = mo.nu_dot(3), x.qdot = mo.nu_dot(4), x.rdot = mo.nu_dot(5);
    x.dr = d.delta_r, x.ds = d.delta_s, x.db = d.delta_b;
    x.eta = p_.eta(v_, mo.end.nu);
    return m_.wrench(x);
  }
  void accept() override {}
  /// As the URANS solver: a flow that advances only with its own constant step.
  bool fixed_step() const override { return fixed; }
  bool fixed = false;
  std::vector<double> steps;  ///< length of every step asked for
  long calls = 0;

 private:
  double last_t0_ = -1;
  const Vehicle& v_;
  const CoefficientForceModel& m_;
  const PropulsionModel& p_;
};

struct Case {
  Vehicle v = load_vehicle(src("cases/bb2/vehicle.json"));
  CoefficientSet c = load_coefficients(src("cases/bb2/coefficients-provisional.json"));
  Manoeuvre m;
  Case(double duration) {
    auto j = load_json_file(src("cases/bb2/manoeuvres/turn-port-20.json"));
    j["duration_s"] = duration;
    j["execute_time_s"] = 2.0;
    Diagnostics d;
    m = parse_manoeuvre(j, "turn", d);
  }
};

double max_position_error(const Trajectory& a, const Trajectory& b) {
  double e = 0;
  for (std::size_t i = 0; i < std::min(a.samples.size(), b.samples.size()); ++i) {
    EXPECT_NEAR(a.samples[i].t, b.samples[i].t, 1e-9);
    e = std::max(e, (a.samples[i].p_N - b.samples[i].p_N).norm());
  }
  return e;
}
}  // namespace

TEST(CoupledStepper, ConvergesToTheFastModelAsTheStepShrinks) {
  Case s(30.0);
  const CoefficientForceModel model(s.c, s.v.density, s.v.reference_length);
  const PropulsionModel prop = resolve_propulsion(s.v, s.m, [&](double u) { return model.resistance(u); });
  SimulationSettings tight;
  tight.integrator.rtol = 1e-10;
  const auto ref = simulate(s.v, s.c, s.m, tight).trajectory;
  std::vector<double> err;
  for (double dt : {0.02, 0.01, 0.005}) {
    CouplingSettings cs;
    cs.dt = dt;
    cs.added_mass_estimate = model.added_mass();
    cs.tolerance = 1e-10;
    CoupledStepper st(s.v, s.m, prop, cs);
    st.start();
    RomFlow flow(s.v, model, prop);
    const auto rep = st.run(flow);
    ASSERT_EQ(rep.status, StepStatus::ok) << rep.message;
    err.push_back(max_position_error(st.trajectory(), ref));
  }
  // first order (zero-order hold of the commands, backward-difference autopilot rates)
  EXPECT_GT(err[0] / err[1], 1.6);
  EXPECT_GT(err[1] / err[2], 1.6);
  EXPECT_LT(err[2] / s.v.reference_length, 2e-3) << err[2];
}

TEST(CoupledStepper, AddedMassStabilisationIsWhatMakesALightBodyConverge) {
  Case s(5.0);
  // a light body: BB2's sway and heave added mass scaled to 3 times its mass
  const double k = 3.0 * s.v.mass.mass / (-0.5 * s.v.density * std::pow(s.v.reference_length, 3) * s.c.value("Yvdot"));
  for (const char* t : {"Yvdot", "Zwdot"}) s.c.entries[*term_index(t)]->value *= k;
  const CoefficientForceModel model(s.c, s.v.density, s.v.reference_length);
  const PropulsionModel prop = resolve_propulsion(s.v, s.m, [&](double u) { return model.resistance(u); });
  s.m.initial_disturbance(1) = 0.05;  // a sway transient to excite the added mass
  CouplingSettings plain;
  plain.dt = 0.01;
  plain.max_subiterations = 40;
  CoupledStepper a(s.v, s.m, prop, plain);
  a.start();
  RomFlow fa(s.v, model, prop);
  const auto ra = a.run(fa);
  EXPECT_EQ(ra.status, StepStatus::diverged);
  EXPECT_NE(ra.message.find("added_mass_estimate"), std::string::npos) << ra.message;
  CouplingSettings stab = plain;
  stab.added_mass_estimate = 0.8 * model.added_mass();  // an estimate, 20 % off
  CoupledStepper b(s.v, s.m, prop, stab);
  b.start();
  RomFlow fb(s.v, model, prop);
  const auto rb = b.run(fb);
  EXPECT_EQ(rb.status, StepStatus::ok) << rb.message;
  EXPECT_LT(static_cast<double>(fb.calls) / (5.0 / 0.01), 12.0);  // a few sub-iterations a step
}

TEST(CoupledStepper, ResumedCheckpointGivesTheSameTrajectory) {
  Case s(12.0);
  const CoefficientForceModel model(s.c, s.v.density, s.v.reference_length);
  const PropulsionModel prop = resolve_propulsion(s.v, s.m, [&](double u) { return model.resistance(u); });
  CouplingSettings cs;
  cs.dt = 0.02;
  cs.added_mass_estimate = model.added_mass();
  CoupledStepper full(s.v, s.m, prop, cs);
  full.start();
  RomFlow f1(s.v, model, prop);
  full.run(f1);
  CoupledStepper first(s.v, s.m, prop, cs);
  first.start();
  RomFlow f2(s.v, model, prop);
  nlohmann::json saved;
  while (first.time() < 6.0 - 1e-9) first.step(f2);
  saved = nlohmann::json::parse(first.checkpoint().dump());  // through text, as on disk
  CoupledStepper resumed(s.v, s.m, prop, cs);
  resumed.restore(saved);
  resumed.run(f2);
  ASSERT_EQ(resumed.trajectory().samples.size(), full.trajectory().samples.size());
  for (std::size_t i = 0; i < full.trajectory().samples.size(); ++i) {
    EXPECT_EQ(resumed.trajectory().samples[i].p_N, full.trajectory().samples[i].p_N) << i;
    EXPECT_EQ(resumed.trajectory().samples[i].nu, full.trajectory().samples[i].nu) << i;
  }
}

// Reversals land on the threshold: the step containing the crossing is redone to end on it.
TEST(CoupledStepper, ZigzagReversesAtTheThreshold) {
  Case s(40.0);
  auto j = load_json_file(src("cases/bb2/manoeuvres/zigzag-20-20.json"));
  j["duration_s"] = 40.0;
  Diagnostics d;
  const Manoeuvre m = parse_manoeuvre(j, "zz", d);
  const CoefficientForceModel model(s.c, s.v.density, s.v.reference_length);
  const PropulsionModel prop = resolve_propulsion(s.v, m, [&](double u) { return model.resistance(u); });
  CouplingSettings cs;
  cs.dt = 0.02;
  cs.added_mass_estimate = model.added_mass();
  CoupledStepper st(s.v, m, prop, cs);
  st.start();
  RomFlow f(s.v, model, prop);
  ASSERT_EQ(st.run(f).status, StepStatus::ok);
  int n = 0;
  for (const auto& e : st.trajectory().events)
    if (e.kind.rfind("reversal", 0) == 0) {
      ++n;
      EXPECT_NEAR(std::abs(e.state.euler.psi) * 180 / 3.14159265358979323846, 20.0, 1e-3) << e.kind;
    }
  EXPECT_GE(n, 2);
}

// A flow that advances only with its own constant step (CoupledFlow::fixed_step, the URANS
// solver): an event inside a step does not shorten the step; it is recorded at its
// interpolated time and state and applies from the end of the step.
TEST(CoupledStepper, AFixedStepFlowKeepsItsStepAndRecordsEventsWhereTheyFall) {
  Case s(40.0);
  auto j = load_json_file(src("cases/bb2/manoeuvres/zigzag-20-20.json"));
  j["duration_s"] = 30.0;
  j["execute_time_s"] = 2.0;
  Diagnostics d;
  const Manoeuvre m = parse_manoeuvre(j, "zz", d);
  const CoefficientForceModel model(s.c, s.v.density, s.v.reference_length);
  const PropulsionModel prop = resolve_propulsion(s.v, m, [&](double u) { return model.resistance(u); });
  CouplingSettings cs;
  cs.dt = 0.04;
  cs.added_mass_estimate = model.added_mass();
  CoupledStepper st(s.v, m, prop, cs);
  st.start();
  RomFlow f(s.v, model, prop);
  f.fixed = true;
  ASSERT_EQ(st.run(f).status, StepStatus::ok);
  // every step the flow saw is the constant step
  ASSERT_EQ(f.steps.size(), 750u);
  for (double h : f.steps) EXPECT_NEAR(h, 0.04, 1e-12);
  int n = 0;
  for (const auto& e : st.trajectory().events)
    if (e.kind.rfind("reversal", 0) == 0) {
      ++n;
      // the event function is linear over the step: the interpolated state is on the threshold
      EXPECT_NEAR(std::abs(e.state.euler.psi) * 180 / 3.14159265358979323846, 20.0, 0.05) << e.kind;
      const double steps = e.t / 0.04;
      EXPECT_GT(std::abs(steps - std::round(steps)), 1e-6) << "recorded at its own time, not on the step grid";
    }
  EXPECT_GE(n, 2);
}

TEST(CoupledStepper, WholeStepsEndWithTheLastStepThatFits) {
  Case s(30.02);  // not a multiple of the step
  const CoefficientForceModel model(s.c, s.v.density, s.v.reference_length);
  const PropulsionModel prop = resolve_propulsion(s.v, s.m, [&](double u) { return model.resistance(u); });
  CouplingSettings cs;
  cs.dt = 0.04;
  cs.added_mass_estimate = model.added_mass();
  cs.whole_steps = true;
  CoupledStepper st(s.v, s.m, prop, cs);
  st.start();
  RomFlow f(s.v, model, prop);
  f.fixed = true;
  ASSERT_EQ(st.run(f).status, StepStatus::ok);
  EXPECT_TRUE(st.finished());
  EXPECT_EQ(f.steps.size(), 750u);
  for (double h : f.steps) EXPECT_NEAR(h, 0.04, 1e-12);
  EXPECT_NEAR(st.time(), 30.0, 1e-9);
}
