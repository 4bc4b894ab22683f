#pragma once
// The path of the body relative to the carriage under a captive run's prescribed motion
// (identification/captive_test.hpp), for moving-mesh runs of the PMM tests.
//
// Carriage frame C: moves at the run's speed U along the earth x axis, axes parallel to
// earth axes (x along the tow, y starboard, z down), origin at the reference point's
// position at t = 0. The body's pose in C is (X_C, Theta = (phi, theta, psi)):
//
//   X_C_dot   = R_NB(Theta) nu_lin(t) - (U, 0, 0)        (Fossen eq. 2.18)
//   Theta_dot = T(Theta) omega_B(t)                      (Fossen eq. 2.28)
//
// integrated from rest (X_C = 0, Theta = 0) by the classical fourth-order Runge-Kutta
// method on a fine fixed step; pose(t) interpolates the stored steps (cubic Hermite
// from the stored derivatives). The body-axis motion is thus exactly the run's
// (u = U, v = 0 and r = a omega cos(omega t) for pure yaw): the slow drift of x in C,
// -U (1 - cos psi), is kept, not removed.
#include <vector>

#include "freerun/kinematics.hpp"
#include "identification/captive_test.hpp"

namespace freerun::cfd::openfoam {

struct CarriagePose {
  Vec3 X_C = Vec3::Zero();   ///< reference point in C, m
  EulerAngles Theta;         ///< rad
  Mat3 R_CB() const { return rotation_NB(Theta); }
};

class CaptivePath {
 public:
  /// Integrate over [0, t_end] with `steps_per_period` steps per PMM period (or per
  /// second for a static run).
  CaptivePath(const identification::CaptiveRun& run, double t_end, int steps_per_period = 2000);
  CarriagePose pose(double t) const;
  double t_end() const { return t_.back(); }

 private:
  using State = Eigen::Matrix<double, 6, 1>;
  State rate(double t, const State& y) const;
  identification::CaptiveRun run_;
  std::vector<double> t_;
  std::vector<State> y_, dy_;
};

}  // namespace freerun::cfd::openfoam
