#include "cfd/drivers/gci.hpp"

#include <algorithm>
#include <cmath>

namespace freerun::cfd {

GciResult grid_convergence_index(double h1, double h2, double h3, double f1, double f2, double f3) {
  GciResult g;
  const double r21 = h2 / h1, r32 = h3 / h2;
  const double e21 = f2 - f1, e32 = f3 - f2;
  if (e21 == 0 || e32 == 0) {
    g.note = "solutions equal on two meshes: no order can be computed";
    g.equal = true;
    g.converged = false;
    g.e_a21 = f1 != 0 ? std::abs((f1 - f2) / f1) : 0.0;
    return g;
  }
  const double s = (e32 / e21) >= 0 ? 1.0 : -1.0;
  g.oscillatory = s < 0;
  if (s > 0 && std::abs(e32) < std::abs(e21)) {
    // |ln|e32/e21|| would give a positive order for a series that moves away on refinement
    g.diverging = true;
    g.converged = false;
    g.e_a21 = std::abs((f1 - f2) / f1);
    g.note = "monotonic divergence (|f2 - f1| > |f3 - f2|): no apparent order or GCI";
    return g;
  }
  double p = std::abs(std::log(std::abs(e32 / e21))) / std::log(r21);
  g.converged = false;
  for (int it = 0; it < 200; ++it) {
    const double q = std::log((std::pow(r21, p) - s) / (std::pow(r32, p) - s));
    const double pn = std::abs(std::log(std::abs(e32 / e21)) + q) / std::log(r21);
    if (std::abs(pn - p) < 1e-12) {
      p = pn;
      g.converged = true;
      break;
    }
    p = pn;
  }
  g.p = p;
  const double r21p = std::pow(r21, p);
  g.f_ext = (r21p * f1 - f2) / (r21p - 1);
  g.e_a21 = std::abs((f1 - f2) / f1);
  g.e_ext21 = std::abs((g.f_ext - f1) / g.f_ext);
  g.gci_fine = 1.25 * g.e_a21 / (r21p - 1);
  g.gci_medium = 1.25 * std::abs((f2 - f3) / f2) / (std::pow(r32, p) - 1);
  if (g.oscillatory) g.note = "oscillatory convergence (e32/e21 < 0)";
  return g;
}

std::vector<MetricUncertainty> metric_grid_uncertainty(const std::array<nlohmann::json, 3>& metrics,
                                                       const std::array<double, 3>& h) {
  std::vector<MetricUncertainty> out;
  if (!metrics[0].is_object()) return out;
  for (auto it = metrics[0].begin(); it != metrics[0].end(); ++it) {
    MetricUncertainty u;
    u.name = it.key();
    bool all = true;
    for (int k = 0; k < 3; ++k) {
      const auto v = metrics[k].find(u.name);
      if (v == metrics[k].end() || !v->is_number() || !std::isfinite(v->get<double>())) {
        all = false;
        break;
      }
      u.f[k] = v->get<double>();
    }
    if (!all) continue;
    const double mn = *std::min_element(u.f.begin(), u.f.end()), mx = *std::max_element(u.f.begin(), u.f.end());
    u.gci = grid_convergence_index(h[0], h[1], h[2], u.f[0], u.f[1], u.f[2]);
    if (mx - mn <= 1e-9 * std::max(std::abs(mx), std::abs(mn))) {
      u.kind = "unchanged";  // a setting, not a solution (e.g. a fixed rpm)
      u.low = mn, u.high = mx;
    } else if (u.gci.diverging) {
      u.kind = "diverging";
      u.low = mn, u.high = mx;
    } else if (!u.gci.converged || u.f[0] == 0) {
      u.kind = "no order";
      u.low = mn, u.high = mx;
    } else if (u.gci.oscillatory) {
      u.kind = "oscillatory";
      u.low = u.f[0] - 0.5 * (mx - mn), u.high = u.f[0] + 0.5 * (mx - mn);
    } else {
      u.kind = "monotone";
      const double d = u.gci.gci_fine * std::abs(u.f[0]);
      u.low = u.f[0] - d, u.high = u.f[0] + d;
    }
    out.push_back(u);
  }
  return out;
}

}  // namespace freerun::cfd
