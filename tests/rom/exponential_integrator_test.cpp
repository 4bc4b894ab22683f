// "exprk4", the exponential Runge-Kutta integrator of the fast model: exact on a
// first-order lag, its order of accuracy, and agreement with CVODE on BB2's turn and
// zig-zag with steps beyond what an explicit method could take.
#include <gtest/gtest.h>

#include <cmath>

#include "freerun/units.hpp"
#include "rom/integrator.hpp"
#include "rom/simulator.hpp"

using namespace freerun;
using namespace freerun::rom;

namespace {
std::string src(const std::string& p) { return std::string(FREERUN_SOURCE_DIR) + "/" + p; }

/// A servo-like lag driven by a slow variable, and the slow variable driven by the lag:
/// y0' = (c(y1) - y0) / tau, y1' = y0.
struct LagSystem final : OdeSystem {
  double tau = 0.05;
  bool nonlinear = true;
  double c = 0.7;
  std::size_t size() const override { return 2; }
  double command(double y1) const { return nonlinear ? std::sin(y1) + 0.5 : c; }
  void rhs(double, const double* y, double* ydot) override {
    ydot[0] = (command(y[1]) - y[0]) / tau;
    ydot[1] = y[0];
  }
  void stiff_diagonal(double, const double*, const double*, double* L) override {
    L[0] = -1.0 / tau;
    L[1] = 0.0;
  }
};

std::vector<double> integrate(LagSystem& sys, IntegratorSettings s, double t_end) {
  s.method = "exprk4";
  auto integ = make_integrator(sys, s);
  std::vector<double> y{0.0, 0.0};
  integ->restart(0.0, y.data());
  const AdvanceResult r = integ->advance(t_end, y.data());
  EXPECT_EQ(r.status, AdvanceStatus::reached) << r.message;
  return y;
}
}  // namespace

// A lag towards a constant command, y0' = (c - y0) / tau: the lag row is integrated
// exactly (its nonlinear part is constant). The driven row y1' = y0 is RK4 on the decay,
// so the steps stay short until the transient is below the tolerance; then nothing limits
// them (explicit RK4 would be unstable beyond h = 2.785 tau: 1,300 steps from 20 to 200 s).
TEST(ExponentialRk4, LagTowardsAConstantCommandIsExactAndStepsAreNotLimitedByStability) {
  LagSystem sys;
  sys.nonlinear = false;
  IntegratorSettings s;
  s.method = "exprk4";
  s.rtol = 1e-10;
  s.atol = 1e-12;
  auto integ = make_integrator(sys, s);
  std::vector<double> y{0.0, 0.0};
  integ->restart(0.0, y.data());
  for (double t : {20.0, 200.0}) {
    const long before = integ->steps();
    ASSERT_EQ(integ->advance(t, y.data()).status, AdvanceStatus::reached);
    const double e = std::exp(-t / sys.tau);
    EXPECT_NEAR(y[0], sys.c * (1 - e), 1e-13);
    EXPECT_NEAR(y[1], sys.c * t - sys.c * sys.tau * (1 - e), 1e-9 * t);
    std::cout << "to t = " << t << " s: " << integ->steps() - before << " steps\n";
    if (t > 100) EXPECT_LT(integ->steps() - before, 20);
  }
}

// Fixed steps (max_step, tolerance that never rejects) on the coupled nonlinear lag
// (h / tau from 2 down to 1/8): the error at t = 4 s falls by about 2^4 per halving of
// the step. The reference is the same integrator at 1/16 of the finest step.
TEST(ExponentialRk4, FourthOrderOnTheNonlinearLag) {
  LagSystem sys;
  auto run = [&](double h) {
    IntegratorSettings s;
    s.rtol = 1e6;
    s.atol = 1e6;
    s.max_step = h;
    return integrate(sys, s, 4.0);
  };
  const auto ref = run(0.00625 / 16);
  std::vector<double> err;
  for (double h : {0.1, 0.05, 0.025, 0.0125, 0.00625}) {
    const auto y = run(h);
    err.push_back(std::hypot(y[0] - ref[0], y[1] - ref[1]));
  }
  for (std::size_t i = 0; i + 1 < err.size(); ++i)
    std::cout << "h = " << 0.1 / (1 << i) << ": error " << err[i] << ", order " << std::log2(err[i] / err[i + 1]) << "\n";
  // the steps start small and grow, and t = 4 s is interpolated, so single ratios scatter
  // (3.5 to 4.0 here): the mean over the four halvings
  const double p = std::log2(err.front() / err.back()) / static_cast<double>(err.size() - 1);
  EXPECT_GT(p, 3.6);
  EXPECT_LT(p, 4.4);
}

// BB2: the 20 deg turn and the 20/20 zig-zag agree with CVODE at tight tolerances; the
// zig-zag reverses at the heading threshold; at loose tolerances the mean step is beyond
// twice the stability limit of explicit RK4 on the servo eigenvalue -1/tau.
TEST(ExponentialRk4, AgreesWithCvodeOnBb2TurnAndZigzag) {
  const Vehicle v = load_vehicle(src("cases/bb2/vehicle.json"));
  const CoefficientSet c = load_coefficients(src("cases/bb2/coefficients-provisional.json"));
  SimulationSettings cv, ex;
  cv.integrator.rtol = 1e-10;
  cv.integrator.atol = 1e-12;
  ex.integrator.method = "exprk4";
  ex.integrator.rtol = 1e-8;
  ex.integrator.atol = 1e-10;
  for (const char* file : {"cases/bb2/manoeuvres/turn-port-20.json", "cases/bb2/manoeuvres/zigzag-20-20.json"}) {
    const Manoeuvre m = load_manoeuvre(src(file));
    const auto a = simulate(v, c, m, cv), b = simulate(v, c, m, ex);
    ASSERT_EQ(a.summary.status, RunStatus::completed) << a.summary.message;
    ASSERT_EQ(b.summary.status, RunStatus::completed) << b.summary.message;
    ASSERT_EQ(a.trajectory.samples.size(), b.trajectory.samples.size());
    ASSERT_EQ(a.trajectory.events.size(), b.trajectory.events.size()) << file;
    double worst = 0;
    for (std::size_t i = 0; i < a.trajectory.samples.size(); ++i)
      worst = std::max(worst, (a.trajectory.samples[i].p_N - b.trajectory.samples[i].p_N).norm());
    EXPECT_LT(worst / v.reference_length, 1e-6) << file;
    for (std::size_t i = 0; i < a.trajectory.events.size(); ++i)
      EXPECT_NEAR(a.trajectory.events[i].t, b.trajectory.events[i].t, 1e-6) << file << " event " << i;
    for (const char* k : {"advance_L", "tactical_diameter_L", "turning_radius_L", "overshoot1_deg", "overshoot2_deg"})
      if (a.metrics.contains(k) && a.metrics[k].is_number())
        EXPECT_NEAR(b.metrics[k].get<double>() / a.metrics[k].get<double>(), 1.0, 1e-6) << file << " " << k;
    double psi0 = 0;
    for (const auto& e : b.trajectory.events) {
      if (e.kind == "execute") psi0 = e.state.euler.psi;
      if (e.kind.rfind("reversal", 0) == 0)
        EXPECT_NEAR(std::abs(to_deg(e.state.euler.psi - psi0)), 20.0, 1e-6) << file << " " << e.kind;
    }
  }
  SimulationSettings loose;
  loose.integrator.method = "exprk4";
  loose.integrator.rtol = loose.integrator.atol = 1e-4;
  const Manoeuvre turn = load_manoeuvre(src("cases/bb2/manoeuvres/turn-port-20.json"));
  const auto r = simulate(v, c, turn, loose);
  ASSERT_EQ(r.summary.status, RunStatus::completed) << r.summary.message;
  const double rk4_limit = 2.785 * v.planes.servo_time_constant;
  EXPECT_GT(turn.duration / static_cast<double>(r.summary.steps), 2 * rk4_limit) << r.summary.steps << " steps";
}
