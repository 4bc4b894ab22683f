#pragma once
// The free-running framework shared by both force models (DESIGN.md, "One free-running
// framework, two force models"): the body state, the manoeuvre logic and its events, the
// autopilot and mixing that turn them into plane commands, the actuator servos, the
// propulsion and hydrostatic forces, and the rigid-body equations. The reduced model
// (rom/) adds the coefficient force and integrates with CVODE; the CFD adds the flow
// force and advances with its time step. Neither re-implements anything here.
//
// Events are root functions g_i(t, state) that cross zero upwards: the execute time,
// a zig-zag reversal (heading or pitch reaching the threshold), a scripted breakpoint,
// and heading-change marks every 90 deg of a turn (recorded only).
#include <Eigen/LU>
#include <functional>
#include <string>
#include <vector>

#include "freerun/manoeuvre.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/vehicle.hpp"

namespace freerun {

/// State of the vehicle as the framework sees it.
struct BodyState {
  double t = 0.0;
  Vec3 p_N = Vec3::Zero();                                  ///< origin position, earth axes
  Eigen::Quaterniond q_NB = Eigen::Quaterniond::Identity();  ///< attitude
  double psi = 0.0;                                         ///< heading, not wrapped
  Vec6 nu = Vec6::Zero();                                   ///< body velocities
  PlaneAngles planes;                                       ///< plane angles, rad
  EulerAngles euler_state;   ///< the integrated Euler angles when the attitude is Euler's

  /// Euler angles with the unwrapped heading.
  EulerAngles euler() const;
};

/// Attitude and rates of a state, computed once per evaluation: the rotation R_NB, the
/// Euler angles (unwrapped heading), the earth-frame velocity and the Euler-angle rates.
struct BodyRates {
  Mat3 R_NB = Mat3::Identity();
  EulerAngles euler;
  Vec3 p_dot_N = Vec3::Zero();
  Vec3 euler_dot = Vec3::Zero();
};
BodyRates body_rates(const BodyState& s);

/// The discrete state of the manoeuvre logic.
struct ManoeuvrePhase {
  bool executed = false;
  int reversals = 0;
  int sign = 1;               ///< current side of a zig-zag
  std::size_t segment = 0;    ///< scripted: index of the current breakpoint
  int heading_marks = 0;      ///< 90-deg marks passed in a turn
  bool finished = false;      ///< zig-zag: reversal count reached
  bool jammed = false;        ///< the jammed plane has stuck
  Vec3 p0 = Vec3::Zero();     ///< position at execute
  double psi0 = 0.0, theta0 = 0.0;
};

struct ControlCommands {
  EffectiveAngles effective;    ///< commanded effective angles (before limits)
  PlaneAngles planes;           ///< per-plane commands, limited
};

enum class ManoeuvreEvent : int { execute = 0, reversal = 1, breakpoint = 2, heading_mark = 3, jam = 4 };
constexpr int manoeuvre_event_count = 5;

class ManoeuvreLogic {
 public:
  ManoeuvreLogic(const Vehicle& v, const Manoeuvre& m);

  /// Initial state: straight and level at the initial speed and depth, planes at zero.
  BodyState initial_state() const;
  ManoeuvrePhase initial_phase(const BodyState& s0) const;
  AutopilotTargets targets() const { return targets_; }

  /// Plane commands from the open-loop manoeuvre and the closed autopilot loops.
  ControlCommands commands(const BodyState& s, const BodyRates& rates,
                           const ManoeuvrePhase& phase) const;
  /// Event functions g[manoeuvre_event_count]; inactive ones are +1 or -1 constants.
  void event_functions(const BodyState& s, const ManoeuvrePhase& phase, double* g) const;
  /// Apply an event; returns the new phase.
  ManoeuvrePhase on_event(ManoeuvreEvent e, const BodyState& s, ManoeuvrePhase phase) const;
  /// Whether an event changes the equations (a restart for an ODE integrator).
  static bool changes_dynamics(ManoeuvreEvent e) { return e != ManoeuvreEvent::heading_mark; }
  std::string event_label(ManoeuvreEvent e, const ManoeuvrePhase& after) const;

  const Vehicle& vehicle() const { return v_; }
  const Manoeuvre& manoeuvre() const { return m_; }

 private:
  double scripted_value(const std::vector<double>& ch, double t, std::size_t seg) const;
  const Vehicle& v_;
  const Manoeuvre& m_;
  AutopilotTargets targets_;
  int jam_index_ = -1;
};

/// Propulsion: a resolved rotational speed (or prescribed thrust) and the resulting wrench.
struct PropulsionModel {
  PropulsionSetting setting;  ///< mode resolved: rpm_for_speed becomes fixed_rpm
  double rps = 0.0;
  double self_propulsion_J = 0.0;  ///< J at the self-propulsion point, for eta = J_sp / J

  Vec6 wrench(const Vehicle& v, const Vec6& nu, PropellerForce* out = nullptr) const;
  /// Command-speed ratio eta = u_c / u = J_sp / J (1 without a propeller).
  double eta(const Vehicle& v, const Vec6& nu) const;
};

/// Resolve the propulsion of a manoeuvre. `resistance(u)` gives the straight-ahead
/// resistance (N, positive) of the force model at speed u, for rpm_for_speed.
PropulsionModel resolve_propulsion(const Vehicle& v, const Manoeuvre& m,
                                   const std::function<double(double)>& resistance);

/// Body accelerations from (M_RB + M_A) nu_dot = tau - c_RB(nu); `mass_lu` factorises
/// M_RB + M_A.
Vec6 body_acceleration(const Eigen::PartialPivLU<Mat6>& mass_lu, const MassProperties& mp,
                       const Vec6& nu, const Vec6& tau);

/// A trajectory sample of a state (for every producer).
TrajectorySample make_sample(const Vehicle& v, const BodyState& s, const ControlCommands& c,
                             double rps, const PropellerForce& pf);
/// The same with the Euler angles already computed (body_rates(s).euler).
TrajectorySample make_sample(const Vehicle& v, const BodyState& s, const EulerAngles& euler,
                             const ControlCommands& c, double rps, const PropellerForce& pf);

}  // namespace freerun
