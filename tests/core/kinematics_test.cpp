// Euler-angle and quaternion attitude agree: rotation matrices, and the attitude
// integrated from the same body rates by both kinematic equations.
#include "freerun/kinematics.hpp"
#include "freerun/units.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace freerun;

TEST(Kinematics, QuaternionAndEulerGiveTheSameRotation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> a(-3.1, 3.1), b(-1.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    EulerAngles e{a(rng), b(rng), a(rng)};
    const Mat3 R1 = rotation_NB(e);
    const Mat3 R2 = quaternion_from_euler(e).toRotationMatrix();
    EXPECT_LT((R1 - R2).norm(), 1e-13);
    const EulerAngles back = euler_from_quaternion(quaternion_from_euler(e));
    EXPECT_NEAR(back.phi, e.phi, 1e-11);
    EXPECT_NEAR(back.theta, e.theta, 1e-11);
    EXPECT_NEAR(back.psi, e.psi, 1e-11);
    EXPECT_NEAR((R1.transpose() * R1 - Mat3::Identity()).norm(), 0.0, 1e-13);
  }
}

// Integrate Theta_dot = T(Theta) w and q_dot = q (x) w / 2 with RK4 for a tumbling
// body-rate history and compare the attitudes at the end.
TEST(Kinematics, EulerRatesAndQuaternionRatesIntegrateToTheSameAttitude) {
  auto omega = [](double t) {
    return Vec3(0.3 * std::sin(1.3 * t), 0.2 * std::cos(0.7 * t) + 0.05, 0.4 * std::sin(0.5 * t + 1));
  };
  EulerAngles e{0.1, -0.2, 0.3};
  Eigen::Vector4d q;
  {
    auto q0 = quaternion_from_euler(e);
    q << q0.w(), q0.x(), q0.y(), q0.z();
  }
  auto qrate = [&](double t, const Eigen::Vector4d& y) {
    Eigen::Quaterniond qq(y(0), y(1), y(2), y(3));
    return quaternion_rate(qq, omega(t));
  };
  auto erate = [&](double t, const Vec3& y) {
    return euler_rates(EulerAngles{y(0), y(1), y(2)}, omega(t));
  };
  Vec3 ey(e.phi, e.theta, e.psi);
  const double h = 1e-3;
  for (int i = 0; i < 10000; ++i) {
    const double t = i * h;
    auto k1 = qrate(t, q), k2 = qrate(t + h / 2, q + h / 2 * k1), k3 = qrate(t + h / 2, q + h / 2 * k2),
         k4 = qrate(t + h, q + h * k3);
    q += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    auto l1 = erate(t, ey), l2 = erate(t + h / 2, ey + h / 2 * l1), l3 = erate(t + h / 2, ey + h / 2 * l2),
         l4 = erate(t + h, ey + h * l3);
    ey += h / 6 * (l1 + 2 * l2 + 2 * l3 + l4);
  }
  const Mat3 Rq = Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized().toRotationMatrix();
  const Mat3 Re = rotation_NB(ey(0), ey(1), ey(2));
  EXPECT_LT((Rq - Re).norm(), 1e-10);
  EXPECT_NEAR(q.norm(), 1.0, 1e-10);
}

TEST(Kinematics, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * pi / 2), -pi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(-3 * pi / 2), pi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(0.3), 0.3, 1e-15);
}
