// A flow that advances only with its own constant step (CoupledFlow::fixed_step, the URANS
// solver): an event inside a step does not shorten the step; it is recorded at its
// interpolated time and state and applies from the end of the step. Stand-in flow: the
// fast model's force for the prescribed motion, as in coupled_stepper_test.cpp.
#include "freerun/coupled_stepper.hpp"

#include <gtest/gtest.h>

#include "rom/simulator.hpp"

using namespace freerun;
using namespace freerun::rom;

namespace {
std::string src(const std::string& p) { return std::string(FREERUN_SOURCE_DIR) + "/" + p; }

class FixedStepRomFlow final : public CoupledFlow {
 public:
  FixedStepRomFlow(const Vehicle& v, const CoefficientForceModel& m, const PropulsionModel& p) : v_(v), m_(m), p_(p) {}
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
  bool fixed_step() const override { return true; }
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

}  // namespace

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
  FixedStepRomFlow f(s.v, model, prop);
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
  FixedStepRomFlow f(s.v, model, prop);
  ASSERT_EQ(st.run(f).status, StepStatus::ok);
  EXPECT_TRUE(st.finished());
  EXPECT_EQ(f.steps.size(), 750u);
  for (double h : f.steps) EXPECT_NEAR(h, 0.04, 1e-12);
  EXPECT_NEAR(st.time(), 30.0, 1e-9);
}
