// Mixing of the seed's eqs (5-1..5-6): round trip, the inverse is exactly (5-5)/(5-6),
// the angle and rate limits hold, and the sign convention (thumb-out right-hand rule)
// gives delta_r > 0 -> starboard yaw moment and delta_s > 0 -> bow-up pitch moment.
#include "freerun/control_planes.hpp"

#include <gtest/gtest.h>

#include <random>

#include "freerun/units.hpp"

using namespace freerun;

namespace {
ControlPlanes make(SternConfiguration c) {
  ControlPlanes p;
  p.stern = c;
  p.planes = standard_stern_planes(c);
  return p;
}
}  // namespace

TEST(ControlPlanes, XSternMixingIsTheSeedsEquations) {
  const auto p = make(SternConfiguration::x_stern);
  const double dr = 0.1, ds = -0.03;
  const auto a = p.mix({dr, ds, 0});
  EXPECT_DOUBLE_EQ(a[0], dr + ds);    // up port (5-1)
  EXPECT_DOUBLE_EQ(a[1], dr - ds);    // up starboard (5-2)
  EXPECT_DOUBLE_EQ(a[2], -dr - ds);   // down starboard (5-3)
  EXPECT_DOUBLE_EQ(a[3], -dr + ds);   // down port (5-4)
}

TEST(ControlPlanes, InverseRoundTripsAndEqualsEquations5_5And5_6) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (auto cfg : {SternConfiguration::x_stern, SternConfiguration::cruciform}) {
    const auto p = make(cfg);
    for (int i = 0; i < 100; ++i) {
      const EffectiveAngles e{u(rng), u(rng), 0};
      const EffectiveAngles back = p.unmix(p.mix(e));
      EXPECT_NEAR(back.delta_r, e.delta_r, 1e-15);
      EXPECT_NEAR(back.delta_s, e.delta_s, 1e-15);
    }
  }
  // arbitrary (not mixable) X-stern plane angles: the seed's explicit inverse
  const auto p = make(SternConfiguration::x_stern);
  PlaneAngles a(4);
  a[0] = 0.11, a[1] = -0.07, a[2] = 0.02, a[3] = 0.3;  // up_port, up_stbd, down_stbd, down_port
  const auto e = p.unmix(a);
  EXPECT_NEAR(e.delta_r, (a[0] - a[3] + a[1] - a[2]) / 4, 1e-15);
  EXPECT_NEAR(e.delta_s, (a[0] + a[3] - a[1] - a[2]) / 4, 1e-15);
}

TEST(ControlPlanes, AngleLimitHoldsForEveryPlane) {
  auto p = make(SternConfiguration::x_stern);
  const auto c = p.limited_commands({25 * deg, 15 * deg, 0});  // up_port would be 40 deg
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_LE(std::abs(c[i]), 30 * deg + 1e-15);
  EXPECT_NEAR(c[0], 30 * deg, 1e-15);
  EXPECT_NEAR(c[1], 10 * deg, 1e-15);
  EXPECT_NEAR(p.max_effective_rudder(), 30 * deg, 1e-15);
}

TEST(ControlPlanes, RateLimitHolds) {
  auto p = make(SternConfiguration::x_stern);
  PlaneAngles cmd(4, 30 * deg), act(4, 0.0), rate(4);
  p.actuator_rates(cmd.data(), act.data(), rate.data());
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(rate[i], 30.46 * deg, 1e-15);
  act = PlaneAngles(4, 29.999 * deg);  // close to the command: servo, below the limit
  p.actuator_rates(cmd.data(), act.data(), rate.data());
  EXPECT_NEAR(rate[0], 0.001 * deg / p.servo_time_constant, 1e-12);
}

// Each plane's normal force for a positive deflection, from the geometry alone: the plane
// spans along a = (0, cos d, -sin d); rotating it by +delta about a (right-hand rule,
// thumb outward) moves the trailing edge along n = x_hat x a, so the lift on the plane is
// along -n. With the mixing rows, delta_r > 0 must give N > 0 and delta_s > 0 M > 0.
TEST(ControlPlanes, SignConventionGivesStarboardTurnAndBowUp) {
  for (auto cfg : {SternConfiguration::x_stern, SternConfiguration::cruciform}) {
    const auto p = make(cfg);
    for (int which = 0; which < 2; ++which) {
      const EffectiveAngles e = which == 0 ? EffectiveAngles{0.1, 0, 0} : EffectiveAngles{0, 0.1, 0};
      const auto a = p.mix(e);
      Vec3 moment = Vec3::Zero();
      for (std::size_t i = 0; i < a.size(); ++i) {
        const double d = p.planes[i].dihedral;
        const Vec3 span(0, std::cos(d), -std::sin(d));
        const Vec3 n = Vec3::UnitX().cross(span);
        const Vec3 force = -a[i] * n;                 // lift ~ -delta n
        const Vec3 r = Vec3(-1.5, 0, 0) + 0.2 * span;  // plane behind the origin
        moment += r.cross(force);
      }
      if (which == 0) {
        EXPECT_GT(moment.z(), 0) << "delta_r > 0 must yaw to starboard";
        EXPECT_NEAR(moment.y(), 0, 1e-12);
      } else {
        EXPECT_GT(moment.y(), 0) << "delta_s > 0 must pitch the bow up";
        EXPECT_NEAR(moment.z(), 0, 1e-12);
      }
      EXPECT_NEAR(moment.x(), 0, 1e-12) << "no roll from symmetric mixing";
    }
  }
}
