// The PMM path in the carriage frame reproduces the run's body-axis motion.
#include "cfd/openfoam/captive_path.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "freerun/units.hpp"

namespace freerun::cfd::openfoam {
namespace {

using identification::CaptiveRun;
using identification::TestType;

CaptiveRun yaw_run() {
  CaptiveRun r;
  r.type = TestType::pmm_pure_yaw;
  r.reference_length = 1.5;
  r.speed = 1.2;
  r.amplitude = 10 * deg;
  r.frequency = 0.8;
  r.cycles = 2;
  r.sample_interval = 0.025;
  return r;
}

TEST(CaptivePath, PureYawHeadingIsTheIntegralOfR) {
  const CaptiveRun r = yaw_run();
  const CaptivePath p(r, 2.5, 500);
  for (double t : {0.1, 0.37, 1.0, 2.2}) {
    EXPECT_NEAR(p.pose(t).Theta.psi, r.amplitude * std::sin(r.omega() * t), 1e-9) << t;
    EXPECT_NEAR(p.pose(t).Theta.phi, 0, 1e-15);
    EXPECT_NEAR(p.pose(t).Theta.theta, 0, 1e-15);
  }
}

TEST(CaptivePath, PureYawSwayIsTheQuadratureOfUSinPsi) {
  // independent check: Simpson's rule on y_dot = U sin psi, x_dot = U (cos psi - 1)
  const CaptiveRun r = yaw_run();
  const CaptivePath p(r, 2.5, 500);
  const double t = 1.9;
  const int n = 20000;
  double sx = 0, sy = 0;
  for (int i = 0; i <= n; ++i) {
    const double ti = t * i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    const double psi = r.amplitude * std::sin(r.omega() * ti);
    sx += w * r.speed * (std::cos(psi) - 1);
    sy += w * r.speed * std::sin(psi);
  }
  sx *= t / n / 3, sy *= t / n / 3;
  EXPECT_NEAR(p.pose(t).X_C.x(), sx, 1e-9);
  EXPECT_NEAR(p.pose(t).X_C.y(), sy, 1e-9);
  EXPECT_LT(sx, 0);  // the slow drift aft of the carriage, -U (1 - cos psi), is kept
}

TEST(CaptivePath, BodyAxisVelocityIsThePrescribedOne) {
  // differentiate the pose numerically: R_CB^T (X_C_dot + (U, 0, 0)) must be (u, v, w)
  for (TestType type : {TestType::pmm_pure_yaw, TestType::pmm_pure_sway, TestType::pmm_pure_pitch}) {
    CaptiveRun r = yaw_run();
    r.type = type;
    if (type == TestType::pmm_pure_sway) r.amplitude = 0.05;
    const CaptivePath p(r, 2.5, 500);
    for (double t : {0.3, 1.1, 2.0}) {
      const double h = 1e-5;
      const Vec3 Xd = (p.pose(t + h).X_C - p.pose(t - h).X_C) / (2 * h);
      const Vec3 nu = p.pose(t).R_CB().transpose() * (Xd + Vec3(r.speed, 0, 0));
      const auto m = identification::prescribed_motion(r, t);
      EXPECT_NEAR((nu - m.nu.head<3>()).norm(), 0, 1e-7) << identification::test_type_name(type) << " t " << t;
    }
  }
}

}  // namespace
}  // namespace freerun::cfd::openfoam
