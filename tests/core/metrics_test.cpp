// Metric extraction on trajectories with known answers: an ideal circle (advance,
// transfer, tactical diameter and radius are exact), and a sinusoidal heading history
// (overshoots and reversal times are analytic).
#include "freerun/metrics.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "freerun/units.hpp"

using namespace freerun;

namespace {
// Straight north at U for t < t0, then a circle of radius R to starboard (or port).
Trajectory circle_run(double U, double R, double t0, int side, double dt, double T) {
  Trajectory tr;
  for (double t = 0; t <= T + 1e-9; t += dt) {
    TrajectorySample s;
    s.t = t;
    if (t <= t0) {
      s.p_N = Vec3(U * t, 0, 5);
      s.euler.psi = 0;
    } else {
      const double a = U * (t - t0) / R;
      s.p_N = Vec3(U * t0 + R * std::sin(a), side * R * (1 - std::cos(a)), 5);
      s.euler.psi = side * a;
      s.nu(5) = side * U / R;
    }
    s.nu(0) = U;
    tr.samples.push_back(s);
  }
  return tr;
}
}  // namespace

TEST(Metrics, IdealCircleGivesExactTurningMetrics) {
  for (int side : {-1, 1}) {
    const double L = 4.0, R = 6.0;
    const auto tr = circle_run(1.5, R, 10.0, side, 0.1, 200.0);
    MetricsRequest q;
    q.type = ManoeuvreType::turning_circle;
    q.execute_time = 10.0;
    q.direction = side;
    q.reference_length = L;
    const auto m = compute_metrics(tr, q);
    EXPECT_NEAR(m["advance_L"].get<double>(), R / L, 1e-6);
    EXPECT_NEAR(m["transfer_L"].get<double>(), R / L, 1e-6);
    EXPECT_NEAR(m["tactical_diameter_L"].get<double>(), 2 * R / L, 1e-6);
    EXPECT_NEAR(m["turning_radius_L"].get<double>(), R / L, 1e-9);
    EXPECT_NEAR(m["radius_at_180_L"].get<double>(), R / L, 1e-3);
    EXPECT_NEAR(m["time_to_90_s"].get<double>(), 0.5 * pi * R / 1.5, 1e-6);
  }
}

TEST(Metrics, SinusoidalZigzagGivesAnalyticOvershoots) {
  // psi = -A sin(w t') after execute: first swing to port; threshold b
  const double A = 30 * deg, b = 20 * deg, w = 0.25, t0 = 5;
  Trajectory tr;
  for (double t = 0; t <= 100; t += 0.05) {
    TrajectorySample s;
    s.t = t;
    const double tp = std::max(0.0, t - t0);
    s.euler.psi = -A * std::sin(w * tp);
    s.p_N = Vec3(t, 0, 0);
    s.nu(0) = 1.0;
    s.nu(5) = -A * w * std::cos(w * tp) * (t > t0);
    tr.samples.push_back(s);
  }
  MetricsRequest q;
  q.type = ManoeuvreType::zigzag;
  q.execute_time = t0;
  q.direction = -1;
  q.zigzag_change = b;
  q.reference_length = 3.0;
  const auto m = compute_metrics(tr, q);
  const double t_first = std::asin(b / A) / w;
  EXPECT_NEAR(m["time_to_execute_s"].get<double>(), t_first, 1e-5);
  EXPECT_NEAR(m["overshoot1_deg"].get<double>(), to_deg(A - b), 1e-3);
  EXPECT_NEAR(m["overshoot2_deg"].get<double>(), to_deg(A - b), 1e-3);
  EXPECT_NEAR(m["period_s"].get<double>(), 2 * pi / w, 1e-4);
}

TEST(Metrics, CircleFitRecoversCentreAndRadius) {
  std::vector<double> x, y;
  for (int i = 0; i < 50; ++i) {
    const double a = 0.1 * i;
    x.push_back(3 + 7 * std::cos(a));
    y.push_back(-2 + 7 * std::sin(a));
  }
  const auto c = fit_circle(x, y);
  EXPECT_NEAR(c.xc, 3, 1e-10);
  EXPECT_NEAR(c.yc, -2, 1e-10);
  EXPECT_NEAR(c.R, 7, 1e-10);
}

TEST(Trajectory, CsvRoundTripAndErrors) {
  const auto tr = circle_run(1.0, 5.0, 2.0, 1, 0.5, 10.0);
  const std::string path = testing::TempDir() + "/tr.csv";
  write_trajectory_csv(path, tr);
  const auto back = read_trajectory_csv(path);
  ASSERT_EQ(back.samples.size(), tr.samples.size());
  for (std::size_t i = 0; i < tr.samples.size(); ++i) {
    EXPECT_NEAR(back.samples[i].p_N.y(), tr.samples[i].p_N.y(), 1e-8);
    EXPECT_NEAR(back.samples[i].euler.psi, tr.samples[i].euler.psi, 1e-9);
  }
  {
    std::ofstream(path) << "t_s,x_m,y_m,psi_rad\n0,0,0,0\n1,1,0,0\n";
  }
  EXPECT_THROW(read_trajectory_csv(path), InputError);  // psi in another unit
  {
    std::ofstream(path) << "t_s,x_m,y_m,psi_deg\n0,0,0,0\n1,1,0,nan\n";
  }
  try {
    read_trajectory_csv(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics()[0].path, "row 3, column psi_deg");
  }
}
