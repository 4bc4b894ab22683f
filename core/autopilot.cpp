#include "freerun/autopilot.hpp"

#include <cmath>

namespace freerun {

AutopilotErrors autopilot_errors(const AutopilotTargets& t, const Vec3& p_N, const Vec3& p_dot_N,
                                 const EulerAngles& e, const Vec3& euler_dot) {
  AutopilotErrors err;
  err.e_z = t.depth - p_N.z();
  err.de_z = -p_dot_N.z();
  err.e_theta = t.pitch - e.theta;
  err.de_theta = -euler_dot.y();
  err.e_psi = wrap_angle(t.heading - e.psi);
  err.de_psi = -euler_dot.z();
  if (!t.hold_track) return err;
  // cross-track distance, positive to starboard of the track line
  const double c = std::cos(t.heading), s = std::sin(t.heading);
  const Vec3 d = p_N - t.track_origin;
  const double y_track = -s * d.x() + c * d.y();
  const double y_track_dot = -s * p_dot_N.x() + c * p_dot_N.y();
  err.e_y = -y_track;
  err.de_y = -y_track_dot;
  return err;
}

double sternplane_command(const AutopilotGains& g, const AutopilotTargets& t,
                          const AutopilotErrors& e) {
  double d = 0.0;
  if (t.hold_depth) d += g.Pz * e.e_z + g.Dz * e.de_z;
  if (t.hold_pitch) d += g.Ptheta * e.e_theta + g.Dtheta * e.de_theta;
  return d;
}

double rudder_command(const AutopilotGains& g, const AutopilotTargets& t,
                      const AutopilotErrors& e) {
  double d = 0.0;
  if (t.hold_track) d += g.Py * e.e_y + g.Dy * e.de_y;
  if (t.hold_heading || t.hold_track) d += g.Ppsi * e.e_psi + g.Dpsi * e.de_psi;
  return d;
}

}  // namespace freerun
