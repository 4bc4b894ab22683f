#pragma once
// Steady turning equilibrium of the full six-degree-of-freedom coefficient model: the
// body velocities, attitude and sternplane trim at which, for a fixed effective rudder,
// the body accelerations vanish and the depth stays constant. In a steady turn at
// constant roll phi and pitch theta with heading rate psi_dot,
//
//   omega_B = psi_dot (-sin theta, cos theta sin phi, cos theta cos phi),
//
// and the unknowns (u, v, w, psi_dot, phi, theta, delta_s) solve nu_dot = 0 (six
// equations) with z_dot = 0. Newton's method with a finite-difference Jacobian, damped
// by step halving. It finds the equilibrium whether or not it is stable, which is what
// linear theory describes; simulate() shows whether the vehicle settles there.
#include "freerun/coefficients.hpp"
#include "freerun/free_running.hpp"
#include "freerun/vehicle.hpp"

namespace freerun::rom {

struct SteadyTurnState {
  double u = 0, v = 0, w = 0, psi_dot = 0, phi = 0, theta = 0, delta_s = 0;
  bool converged = false;
  int iterations = 0;
  double residual = 0;  ///< max |nu_dot| (SI) and |z_dot| at the solution
  Vec6 nu() const;
};

SteadyTurnState solve_steady_turn(const Vehicle& v, const CoefficientSet& c,
                                  const PropulsionModel& propulsion, double delta_r,
                                  SteadyTurnState guess);

}  // namespace freerun::rom
