#include "cfd/openfoam/captive_path.hpp"

#include <algorithm>
#include <cmath>

namespace freerun::cfd::openfoam {

CaptivePath::State CaptivePath::rate(double t, const State& y) const {
  const auto m = identification::prescribed_motion(run_, t);
  const EulerAngles e{y(3), y(4), y(5)};
  State d;
  d.head<3>() = rotation_NB(e) * m.nu.head<3>() - Vec3(run_.speed, 0, 0);
  d.tail<3>() = euler_rates(e, m.nu.tail<3>());
  return d;
}

CaptivePath::CaptivePath(const identification::CaptiveRun& run, double t_end, int steps_per_period)
    : run_(run) {
  const double T = run.period() > 0 ? run.period() : 1.0;
  const int n = std::max(1, static_cast<int>(std::ceil(t_end / T * steps_per_period)));
  const double h = t_end / n;
  State y = State::Zero();
  t_.reserve(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double t = i * h;
    t_.push_back(t);
    y_.push_back(y);
    dy_.push_back(rate(t, y));
    if (i == n) break;
    const State k1 = dy_.back();
    const State k2 = rate(t + h / 2, y + h / 2 * k1);
    const State k3 = rate(t + h / 2, y + h / 2 * k2);
    const State k4 = rate(t + h, y + h * k3);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
}

CarriagePose CaptivePath::pose(double t) const {
  t = std::clamp(t, t_.front(), t_.back());
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - t_.begin()), 1, t_.size() - 1);
  const double h = t_[k] - t_[k - 1], s = (t - t_[k - 1]) / h;
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
  const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
  const State y = h00 * y_[k - 1] + h10 * h * dy_[k - 1] + h01 * y_[k] + h11 * h * dy_[k];
  CarriagePose p;
  p.X_C = y.head<3>();
  p.Theta = {y(3), y(4), y(5)};
  return p;
}

}  // namespace freerun::cfd::openfoam
