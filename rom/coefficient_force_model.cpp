#include "rom/coefficient_force_model.hpp"

#include <cmath>

namespace freerun::rom {

CoefficientForceModel::CoefficientForceModel(const CoefficientSet& c, double density, double L)
    : rho_(density), L_(L) {
  const auto table = hydrodynamic_terms();
  const auto values = c.values();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (values[i] == 0.0) continue;
    const auto& t = table[i];
    const double scale = values[i] * 0.5 * rho_ * std::pow(L_, t.L_power);
    const int acc = t.acceleration();
    if (acc >= 0) {
      added_mass_(static_cast<int>(t.axis), acc) -= scale;
      continue;
    }
    Compiled k{static_cast<std::uint8_t>(t.axis), static_cast<std::uint8_t>(t.n_factors), {}, scale};
    for (int j = 0; j < t.n_factors; ++j) k.f[j] = static_cast<std::uint8_t>(t.factors[j]);
    terms_.push_back(k);
  }
}

Vec6 CoefficientForceModel::velocity_wrench(const MotionVariables<double>& m) const {
  const auto f = factor_values(m);
  double tau[6] = {0, 0, 0, 0, 0, 0};
  for (const auto& k : terms_) {
    double x = k.scale * f[k.f[0]];
    for (int j = 1; j < k.n; ++j) x *= f[k.f[j]];
    tau[k.axis] += x;
  }
  Vec6 out;
  out << tau[0], tau[1], tau[2], tau[3], tau[4], tau[5];
  return out;
}

Vec6 CoefficientForceModel::wrench(const MotionVariables<double>& m) const {
  Vec6 acc;
  acc << m.udot, m.vdot, m.wdot, m.pdot, m.qdot, m.rdot;
  return velocity_wrench(m) - added_mass_ * acc;
}

double CoefficientForceModel::resistance(double u) const {
  MotionVariables<double> m;
  m.u = u;
  return -velocity_wrench(m)(0);
}

}  // namespace freerun::rom
