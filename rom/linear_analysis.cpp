#include "rom/linear_analysis.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace freerun::rom {

SwayYawModel sway_yaw_model(const Vehicle& v, const CoefficientSet& c) {
  const double L = v.reference_length, q = 0.5 * v.density;
  SwayYawModel s;
  s.m = v.mass.mass / (q * L * L * L);
  s.xG = v.mass.r_G.x() / L;
  s.Iz = v.mass.I_O(2, 2) / (q * std::pow(L, 5));
  s.Yv = c.value("Yv"), s.Yr = c.value("Yr"), s.Yvdot = c.value("Yvdot"), s.Yrdot = c.value("Yrdot");
  s.Ydr = c.value("Ydr");
  s.Nv = c.value("Nv"), s.Nr = c.value("Nr"), s.Nvdot = c.value("Nvdot"), s.Nrdot = c.value("Nrdot");
  s.Ndr = c.value("Ndr");
  return s;
}

SteadyTurn linear_steady_turn(const SwayYawModel& s, double dr) {
  Eigen::Matrix2d A;
  A << s.Yv, s.Yr - s.m, s.Nv, s.Nr - s.m * s.xG;
  const Eigen::Vector2d b(-s.Ydr * dr, -s.Ndr * dr);
  const Eigen::Vector2d x = A.partialPivLu().solve(b);
  SteadyTurn t;
  t.v_prime = x(0);
  t.r_prime = x(1);
  t.drift = std::atan(-x(0));
  return t;
}

double stability_index_Gh(const SwayYawModel& s) {
  return 1.0 - s.Nv * (s.Yr - s.m) / (s.Yv * (s.Nr - s.m * s.xG));
}

std::array<std::complex<double>, 2> sway_yaw_eigenvalues(const SwayYawModel& s) {
  Eigen::Matrix2d M, D;
  M << s.m - s.Yvdot, s.m * s.xG - s.Yrdot, s.m * s.xG - s.Nvdot, s.Iz - s.Nrdot;
  D << s.Yv, s.Yr - s.m, s.Nv, s.Nr - s.m * s.xG;
  const Eigen::Matrix2d A = M.inverse() * D;
  Eigen::EigenSolver<Eigen::Matrix2d> es(A);
  return {es.eigenvalues()(0), es.eigenvalues()(1)};
}

}  // namespace freerun::rom
