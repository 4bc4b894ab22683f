#pragma once
// PD autopilot of the seed (section 5.2.1, Overpelt et al. 2015; physics.md section 4):
//
//   delta_s = Pz e_z + Dz de_z/dt + Ptheta e_theta + Dtheta de_theta/dt      (depth, pitch)
//   delta_r = Py e_y + Dy de_y/dt + Ppsi e_psi + Dpsi de_psi/dt              (track, course)
//
// with e = desired - current. The seed's eqs (5-7)/(5-8) print the two loops under the
// wrong plane (a typesetting swap, physics.md section 4); here the sternplanes hold depth
// and pitch and the rudder holds course and track. With the plane sign convention of
// control_planes.hpp (delta_s > 0 bow up, delta_r > 0 to starboard) the gains of Table 5-4
// are stable as printed: Pz < 0 because depth z is positive down.
//
// The error rates are supplied by the caller: the reduced model passes the exact
// rates from the state (-z_dot, -theta_dot, -psi_dot, -y_dot of the track), the CFD a
// backward difference over its time step, as the seed does; both are the same law.
// The cross-track error is measured from the track line through the manoeuvre start
// point along the desired heading, positive to starboard.
#include "freerun/kinematics.hpp"

namespace freerun {

/// Gains in SI (rad per m, rad per m/s, rad per rad, s).
struct AutopilotGains {
  double Py = 0, Dy = 0;
  double Pz = 0, Dz = 0;
  double Ptheta = 0, Dtheta = 0;
  double Ppsi = 0, Dpsi = 0;
};

/// The loops that are closed, and their set points.
struct AutopilotTargets {
  bool hold_depth = true;
  bool hold_pitch = true;
  bool hold_heading = false;
  bool hold_track = false;
  double depth = 0.0;    ///< m, positive down
  double pitch = 0.0;    ///< rad
  double heading = 0.0;  ///< rad
  Vec3 track_origin = Vec3::Zero();  ///< earth axes, m
};

/// Errors e = desired - current and their rates.
struct AutopilotErrors {
  double e_z = 0, de_z = 0;
  double e_theta = 0, de_theta = 0;
  double e_psi = 0, de_psi = 0;
  double e_y = 0, de_y = 0;
};

/// Errors from position, attitude and their rates. psi need not be wrapped.
AutopilotErrors autopilot_errors(const AutopilotTargets& t, const Vec3& p_N, const Vec3& p_dot_N,
                                 const EulerAngles& e, const Vec3& euler_dot);

/// Effective sternplane command from the closed depth and pitch loops.
double sternplane_command(const AutopilotGains& g, const AutopilotTargets& t,
                          const AutopilotErrors& e);
/// Effective rudder command from the closed course and track loops.
double rudder_command(const AutopilotGains& g, const AutopilotTargets& t,
                      const AutopilotErrors& e);

}  // namespace freerun
