#pragma once
// Time-stepped free running for force models that advance with a time step (the URANS
// solver, issue 6): the same manoeuvre logic, autopilot, mixing, actuators, propulsion,
// hydrostatics and rigid-body equations as the fast model (free_running.hpp), coupled to a
// flow that returns the hydrodynamic wrench for a prescribed body motion over the step.
//
// Each step t_n -> t_n+1 (Gauss-Seidel coupling with sub-iterations):
//   1. commands at t_n from the manoeuvre and the PD autopilot, the error rates by backward
//      difference over the last step as in the seed; actuators advance with their rate
//      limits;
//   2. predictor: nu_dot^0 = nu_dot_n;
//   3. sub-iteration k: nu^k = nu_n + dt/2 (nu_dot_n + nu_dot^k) (trapezoidal), the pose by
//      the midpoint rule; the flow advances (again) from t_n with that motion and returns
//      F^k; then
//        (M_RB + M_est) nu_dot^(k+1) = F^k + M_est nu_dot^k + tau_hs + tau_prop - c_RB(nu^k)
//      with relaxation omega on nu_dot. M_est, an estimate of the added mass moved to the
//      left-hand side, is the stabilisation: the plain iteration (M_est = 0) converges
//      only while the added mass is below about twice the body's own mass (the motion
//      depends on the mean acceleration over the step, half of it the new iterate's) and
//      diverges beyond; with M_est near the true added mass it converges in a few
//      iterations, and the converged result does not depend on M_est (the M_est terms
//      cancel);
//   4. converged when max |nu_dot^(k+1) - nu_dot^k| (scaled by U^2/L and U^2/L^2) is below
//      the tolerance; a sub-iteration residual that grows for `divergence_window`
//      iterations stops the run with a message naming the setting to change;
//   5. events (execute, reversals, breakpoints, jams) by sign change of the same event
//      functions over the step, located by linear interpolation; the step is then redone
//      to end at the event, and the new command applies from there (for a flow with a
//      fixed step, CoupledFlow::fixed_step, from the end of the step).
//
// A checkpoint (to_json/from_json of the stepper state) holds everything needed to
// continue, so a killed run resumes on the same trajectory.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "freerun/free_running.hpp"

namespace freerun {

/// Motion of the body over one step, for the flow.
struct BodyMotion {
  double t0 = 0, t1 = 0;
  BodyState start, end;      ///< pose and velocities at both ends
  Vec6 nu_dot = Vec6::Zero();  ///< mean body acceleration over the step
  PlaneAngles planes;        ///< plane angles at the end
  double rps = 0.0;          ///< propeller rotational speed, rev/s (for an actuator disk)
};

/// The flow side: returns the hydrodynamic wrench on the body (body axes, about the body
/// origin; hydrostatics and the propeller's thrust on the hull excluded) at the end of a
/// step with the given motion. Called repeatedly for the same step during sub-iterations:
/// it must restart the step from its state at t0 each time; accept() commits it.
class CoupledFlow {
 public:
  virtual ~CoupledFlow() = default;
  virtual Vec6 advance(const BodyMotion& m) = 0;
  virtual void accept() = 0;
  /// The propeller's thrust acts through the flow (an actuator disk) rather than as a
  /// body force: then the stepper does not add the propulsion wrench's force part.
  virtual bool resolves_propeller() const { return false; }
  /// The flow advances only with its own constant step (a URANS solver with a fixed time
  /// step and BDF2 history). Then an event inside a step does not shorten the step: the
  /// step ends at t_n + dt, the event is recorded at its interpolated time and state, and
  /// it takes effect from the end of the step (a command change is late by less than one
  /// step; heading marks of a turning circle change no command).
  virtual bool fixed_step() const { return false; }
  /// The propeller's thrust, torque and J as the flow resolved them over the last accepted
  /// step (an actuator disk); false when the flow does not resolve the propeller. The
  /// trajectory then records these instead of the open-water formula at the vehicle's
  /// wake fraction.
  virtual bool propeller_force(PropellerForce* pf) const {
    (void)pf;
    return false;
  }
};

struct CouplingSettings {
  double dt = 0.0;                 ///< s
  int max_subiterations = 20;
  double tolerance = 1e-6;         ///< on nu_dot, non-dimensional (U^2/L, U^2/L^2)
  double relaxation = 1.0;         ///< omega in (0, 1]
  Mat6 added_mass_estimate = Mat6::Zero();  ///< M_est
  int divergence_window = 3;
  /// Only whole steps of dt (a flow with a fixed step, CoupledFlow::fixed_step): the run
  /// ends with the last whole step that fits in the manoeuvre's duration instead of a
  /// shortened one.
  bool whole_steps = false;
  bool IsValid(std::string* error) const;
};

enum class StepStatus { ok, diverged, not_converged };

struct StepReport {
  StepStatus status = StepStatus::ok;
  int subiterations = 0;
  double residual = 0.0;
  std::string message;
};

class CoupledStepper {
 public:
  CoupledStepper(const Vehicle& v, const Manoeuvre& m, const PropulsionModel& prop, const CouplingSettings& s);
  /// Start at the manoeuvre's initial state.
  void start();
  StepReport step(CoupledFlow& flow);
  /// Run to the end of the manoeuvre, sampling at its output interval; stops at the first
  /// failed step (the report says why).
  StepReport run(CoupledFlow& flow, const std::function<void(const CoupledStepper&)>& after_step = {});

  const BodyState& state() const { return s_; }
  const Vec6& acceleration() const { return nu_dot_; }
  const ManoeuvrePhase& phase() const { return phase_; }
  const Trajectory& trajectory() const { return traj_; }
  double time() const { return s_.t; }
  /// Reached the manoeuvre's duration; with whole_steps, the last whole step before it.
  bool finished() const {
    const double end = set_.whole_steps ? m_.duration - set_.dt * (1 - 1e-9) : m_.duration - 1e-9 * m_.duration;
    return s_.t >= end;
  }

  nlohmann::json checkpoint() const;
  void restore(const nlohmann::json& j);

 private:
  void sample();
  /// Sub-iterate one step of length dt from the current state with fixed commands.
  StepReport solve_step(CoupledFlow& flow, const ControlCommands& cmd, double dt, BodyState& end, Vec6& a_k);
  const Vehicle& v_;
  const Manoeuvre& m_;
  ManoeuvreLogic logic_;
  PropulsionModel prop_;
  CouplingSettings set_;
  Eigen::PartialPivLU<Mat6> lu_;
  BodyState s_, prev_;
  bool have_prev_ = false;
  Vec6 nu_dot_ = Vec6::Zero();
  ManoeuvrePhase phase_;
  Trajectory traj_;
  double next_output_ = 0.0;
  long steps_ = 0;
  bool have_flow_propeller_ = false;  ///< the flow's propeller force of the last step
  PropellerForce flow_propeller_;
  PropellerForce propeller_force(const Vec6& nu) const;
};

}  // namespace freerun
