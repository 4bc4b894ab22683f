#include "identification/prime_record.hpp"

namespace freerun::identification {

MotionVariables<double> prime_motion(const CaptiveSample& s, double U, double L) {
  MotionVariables<double> m;
  const double v1 = 1.0 / U, w1 = L / U, a1 = L / (U * U), b1 = L * L / (U * U);
  m.u = s.nu(0) * v1; m.v = s.nu(1) * v1; m.w = s.nu(2) * v1;
  m.p = s.nu(3) * w1; m.q = s.nu(4) * w1; m.r = s.nu(5) * w1;
  m.udot = s.nu_dot(0) * a1; m.vdot = s.nu_dot(1) * a1; m.wdot = s.nu_dot(2) * a1;
  m.pdot = s.nu_dot(3) * b1; m.qdot = s.nu_dot(4) * b1; m.rdot = s.nu_dot(5) * b1;
  m.dr = s.delta_r; m.ds = s.delta_s; m.db = s.delta_b;
  m.eta = s.eta;
  return m;
}

PrimeRecord to_prime(const CaptiveRecord& r) {
  PrimeRecord p;
  p.record = &r;
  const double U = r.speed, L = r.reference_length;
  p.force_scale = 0.5 * r.density * L * L * U * U;
  p.moment_scale = p.force_scale * L;
  const std::size_t i0 = r.first_fitted();
  const std::size_t n = r.samples.size() - std::min(i0, r.samples.size());
  p.t.reserve(n);
  p.motion.reserve(n);
  p.force.reserve(n);
  for (std::size_t i = i0; i < r.samples.size(); ++i) {
    const auto& s = r.samples[i];
    p.t.push_back(s.t);
    p.motion.push_back(prime_motion(s, U, L));
    std::array<double, 6> f;
    for (int a = 0; a < 6; ++a) f[a] = s.tau(a) / p.axis_scale(a);
    p.force.push_back(f);
  }
  return p;
}

}  // namespace freerun::identification
