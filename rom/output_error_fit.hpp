#pragma once
// Hybrid refinement (issue 7): output-error identification through the fast model. The
// coefficients of the fast model are adjusted so that its simulation of one or more
// manoeuvres reproduces given trajectories (the CFD free runs), with the captive fit as a
// Gaussian prior:
//
//   min_c  sum_k sum_i |W (y_k(t_i; c) - y*_k(t_i))|^2 + sum_j ((c_j - c_j^prior) / s_j)^2
//
// y = (x/L, y/L, z/L, psi, u/U0, v/U0, r L/U0, p L/U0, phi) at the target's sample times
// after execute, W per channel (weights = 1 / expected error), s_j the prior standard
// error (or a relative width when the prior has none). Ceres Levenberg-Marquardt with
// central-difference Jacobians (each a pair of simulations per coefficient, run in
// parallel); posterior standard errors from the Gauss-Newton matrix at the solution.
#include <string>
#include <vector>

#include "freerun/trajectory.hpp"
#include "rom/simulator.hpp"

namespace freerun::rom {

struct RefinementTarget {
  Manoeuvre manoeuvre;       ///< the manoeuvre the target trajectory flew
  Trajectory trajectory;     ///< the target (CFD free run, experiment)
};

struct RefinementOptions {
  std::vector<std::string> terms;     ///< coefficients to refine
  double prior_relative_width = 0.3;  ///< prior s_j / |c_j| when the prior has no standard error
  double position_error_L = 0.01;     ///< expected misfit per channel: x/L, y/L, z/L
  double heading_error_deg = 1.0;     ///< psi, phi
  double velocity_error = 0.01;       ///< u/U0, v/U0, r L/U0, p L/U0
  double sample_interval = 1.0;       ///< s, thinning of the target samples
  int max_iterations = 60;
  unsigned threads = 0;
  SimulationSettings simulation;
  bool IsValid(std::string* error) const;
};

struct RefinedTerm {
  std::string name;
  double prior = 0, prior_std_error = 0, refined = 0, posterior_std_error = 0;
  double shift_in_prior_sigmas() const { return (refined - prior) / prior_std_error; }
};

struct RefinementResult {
  bool converged = false;
  std::string message;               ///< Ceres' brief report
  CoefficientSet refined;
  std::vector<RefinedTerm> terms;
  double initial_cost = 0, final_cost = 0;
  double initial_rms = 0, final_rms = 0;  ///< weighted trajectory misfit, per residual
  int iterations = 0;
};

RefinementResult refine_coefficients(const Vehicle& v, const CoefficientSet& prior,
                                     const std::vector<RefinementTarget>& targets, const RefinementOptions& o);

}  // namespace freerun::rom
