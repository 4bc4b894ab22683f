#include "rom/steady_turn.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "rom/coefficient_force_model.hpp"

namespace freerun::rom {

Vec6 SteadyTurnState::nu() const {
  Vec6 n;
  n << u, v, w, -psi_dot * std::sin(theta), psi_dot * std::cos(theta) * std::sin(phi),
      psi_dot * std::cos(theta) * std::cos(phi);
  return n;
}

SteadyTurnState solve_steady_turn(const Vehicle& veh, const CoefficientSet& c,
                                  const PropulsionModel& prop, double delta_r,
                                  SteadyTurnState x0) {
  const CoefficientForceModel model(c, veh.density, veh.reference_length);
  Eigen::PartialPivLU<Mat6> lu(rigid_body_mass_matrix(veh.mass) + model.added_mass());
  const Hydrostatics hs = veh.hydrostatics();
  using Vec7 = Eigen::Matrix<double, 7, 1>;
  auto pack = [](const SteadyTurnState& s) {
    Vec7 x;
    x << s.u, s.v, s.w, s.psi_dot, s.phi, s.theta, s.delta_s;
    return x;
  };
  auto unpack = [](const Vec7& x) {
    SteadyTurnState s;
    s.u = x(0), s.v = x(1), s.w = x(2), s.psi_dot = x(3), s.phi = x(4), s.theta = x(5), s.delta_s = x(6);
    return s;
  };
  auto residual = [&](const Vec7& x) {
    const SteadyTurnState s = unpack(x);
    const Vec6 nu = s.nu();
    const EffectiveAngles d = veh.planes.unmix(veh.planes.mix({delta_r, s.delta_s, 0.0}));
    MotionVariables<double> mv;
    mv.u = nu(0), mv.v = nu(1), mv.w = nu(2), mv.p = nu(3), mv.q = nu(4), mv.r = nu(5);
    mv.dr = d.delta_r, mv.ds = d.delta_s, mv.db = d.delta_b;
    mv.eta = prop.eta(veh, nu);
    const Mat3 R = rotation_NB(s.phi, s.theta, 0.0);
    const Vec6 tau = model.velocity_wrench(mv) + hs.wrench(R) + prop.wrench(veh, nu);
    const Vec6 a = body_acceleration(lu, veh.mass, nu, tau);
    Vec7 r;
    r.head<6>() = a;
    r(6) = (R * nu.head<3>()).z();
    // scale: accelerations by U^2/L, z_dot by U
    const double U = std::max(1e-3, nu.head<3>().norm()), L = veh.reference_length;
    r.head<3>() *= L / (U * U);
    r.segment<3>(3) *= L * L / (U * U);
    r(6) /= U;
    return r;
  };
  Vec7 x = pack(x0);
  Vec7 r = residual(x);
  SteadyTurnState out;
  for (int it = 0; it < 100 && r.norm() > 1e-13; ++it) {
    Eigen::Matrix<double, 7, 7> J;
    for (int k = 0; k < 7; ++k) {
      Vec7 xp = x;
      const double h = 1e-7 * std::max(1.0, std::abs(x(k)));
      xp(k) += h;
      Vec7 xm = x;
      xm(k) -= h;
      J.col(k) = (residual(xp) - residual(xm)) / (2 * h);
    }
    const Vec7 step = J.fullPivLu().solve(-r);
    double lambda = 1.0;
    Vec7 xn = x + step, rn = residual(xn);
    while (rn.norm() > r.norm() && lambda > 1e-4) {
      lambda *= 0.5;
      xn = x + lambda * step;
      rn = residual(xn);
    }
    x = xn;
    r = rn;
    out.iterations = it + 1;
  }
  const int its = out.iterations;
  out = unpack(x);
  out.iterations = its;
  out.residual = r.cwiseAbs().maxCoeff();
  out.converged = r.norm() < 1e-10;
  return out;
}

}  // namespace freerun::rom
