// Wageningen B-series against the check values of reference.md section 5.2 (B4-70,
// P/D = 1.0), monotone cubic interpolation, and the self-propulsion root.
#include "freerun/propulsion.hpp"

#include <gtest/gtest.h>

using namespace freerun;

TEST(Propulsion, WageningenB4_70MatchesReferenceValues) {
  WageningenBCurves b(4, 1.0, 0.70);
  const double J[] = {0.0, 0.5, 0.8};
  const double KT[] = {0.4547, 0.2710, 0.1297};
  const double KQ[] = {0.06754, 0.04343, 0.02397};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b.KT(J[i]), KT[i], 5e-5) << "J = " << J[i];
    EXPECT_NEAR(b.KQ(J[i]), KQ[i], 5e-6) << "J = " << J[i];
  }
  ASSERT_TRUE(b.zero_thrust_J().has_value());
  EXPECT_NEAR(b.KT(*b.zero_thrust_J()), 0.0, 1e-10);
}

TEST(Propulsion, TableInterpolationIsExactAtNodesAndMonotone) {
  std::vector<double> J = {0, 0.2, 0.4, 0.6, 0.8, 1.0}, KT = {0.45, 0.40, 0.33, 0.25, 0.15, 0.04},
                      KQ = {0.065, 0.06, 0.052, 0.043, 0.032, 0.018};
  TablePropellerCurves t(J, KT, KQ, "test");
  for (std::size_t i = 0; i < J.size(); ++i) {
    EXPECT_DOUBLE_EQ(t.KT(J[i]), KT[i]);
    EXPECT_DOUBLE_EQ(t.KQ(J[i]), KQ[i]);
  }
  double prev = 1e9;
  for (double x = 0; x <= 1.0; x += 0.001) {
    EXPECT_LE(t.KT(x), prev + 1e-15);
    prev = t.KT(x);
  }
  // a cubic's values are reproduced closely by the C1 interpolant away from the ends
  std::vector<double> Jc, Kc;
  for (int i = 0; i <= 20; ++i) {
    Jc.push_back(i * 0.05);
    Kc.push_back(0.5 - 0.3 * Jc.back() - 0.1 * Jc.back() * Jc.back());
  }
  TablePropellerCurves q(Jc, Kc, Kc, "quadratic");
  EXPECT_NEAR(q.KT(0.525), 0.5 - 0.3 * 0.525 - 0.1 * 0.525 * 0.525, 1e-4);
}

TEST(Propulsion, SelfPropulsionBalancesResistance) {
  Propeller p;
  p.diameter = 0.25;
  p.wake_fraction = 0.25;
  p.thrust_deduction = 0.15;
  p.curves = std::make_shared<WageningenBCurves>(5, 1.2, 0.75);
  const double rho = 1000, u = 1.19, R = 17.7;
  const auto n = self_propulsion_rps(p, rho, u, R);
  ASSERT_TRUE(n.has_value());
  Vec6 nu = Vec6::Zero();
  nu(0) = u;
  const auto f = p.force(*n, nu, rho);
  EXPECT_NEAR(f.wrench_on_hull(0), R, 1e-9);
  EXPECT_NEAR(f.thrust * (1 - 0.15), R, 1e-9);
  EXPECT_NEAR(f.J, u * 0.75 / (*n * 0.25), 1e-12);
  EXPECT_NEAR(f.wrench_on_hull(3), -f.torque, 1e-12) << "right-handed: roll reaction -Q";
}
