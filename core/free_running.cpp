#include "freerun/free_running.hpp"

#include <Eigen/LU>
#include <cmath>

namespace freerun {

EulerAngles BodyState::euler() const {
  EulerAngles e = euler_from_quaternion(q_NB);
  e.psi = psi;  // unwrapped heading, kept consistent with the quaternion's yaw
  return e;
}

BodyRates body_rates(const BodyState& s) {
  BodyRates r;
  r.R_NB = s.q_NB.normalized().toRotationMatrix();
  const Mat3& R = r.R_NB;
  r.p_dot_N = R * s.nu.head<3>();
  // Z-Y-X angles from R with one asin and one atan2; their sines and cosines from R
  const double sth = std::clamp(-R(2, 0), -1.0, 1.0), cth = std::sqrt(1.0 - sth * sth);
  r.euler.theta = std::asin(sth);
  r.euler.psi = s.psi;
  if (cth > 1e-12) {
    r.euler.phi = std::atan2(R(2, 1), R(2, 2));
    const double sphi = R(2, 1) / cth, cphi = R(2, 2) / cth;
    const double p = s.nu(3), q = s.nu(4), rr = s.nu(5);
    const double a = q * sphi + rr * cphi;
    r.euler_dot = Vec3(p + a * sth / cth, q * cphi - rr * sphi, a / cth);
  } else {  // pitch +-90 deg: the Euler rates are undefined; keep the roll at zero
    r.euler.phi = 0.0;
    r.euler_dot = Vec3(s.nu(3), s.nu(4), 0.0);
  }
  return r;
}

ManoeuvreLogic::ManoeuvreLogic(const Vehicle& v, const Manoeuvre& m) : v_(v), m_(m) {
  targets_.hold_depth = m.autopilot;
  targets_.hold_pitch = m.autopilot;
  targets_.hold_heading = m.autopilot;
  targets_.hold_track = m.autopilot && m.hold_track;
  targets_.depth = m.desired_depth.value_or(m.initial_depth);
  targets_.pitch = m.desired_pitch.value_or(0.0);
  targets_.heading = m.initial_heading;
  targets_.track_origin = Vec3(0, 0, m.initial_depth);
  if (m.jam) jam_index_ = v.plane_index(m.jam->plane);
}

BodyState ManoeuvreLogic::initial_state() const {
  BodyState s;
  s.t = 0.0;
  s.p_N = Vec3(0, 0, m_.initial_depth);
  s.psi = m_.initial_heading;
  s.q_NB = quaternion_from_euler({0.0, 0.0, m_.initial_heading});
  s.nu = Vec6::Zero();
  s.nu(0) = m_.initial_speed;
  s.nu += m_.initial_disturbance;
  s.planes = PlaneAngles(v_.planes.size());
  return s;
}

ManoeuvrePhase ManoeuvreLogic::initial_phase(const BodyState& s0) const {
  ManoeuvrePhase ph;
  ph.p0 = s0.p_N;
  ph.psi0 = s0.psi;
  ph.sign = m_.first_sign;
  if (m_.type == ManoeuvreType::turning_circle) ph.sign = m_.rudder < 0 ? -1 : 1;
  return ph;
}

double ManoeuvreLogic::scripted_value(const std::vector<double>& ch, double t,
                                      std::size_t seg) const {
  const auto& T = m_.script.t;
  if (t < T.front()) return 0.0;
  const std::size_t i = std::min(seg, T.size() - 1);
  if (!m_.script.linear || i + 1 >= T.size()) return ch[i];
  const double s = std::clamp((t - T[i]) / (T[i + 1] - T[i]), 0.0, 1.0);
  return ch[i] + s * (ch[i + 1] - ch[i]);
}

ControlCommands ManoeuvreLogic::commands(const BodyState& s, const BodyRates& rates,
                                         const ManoeuvrePhase& ph) const {
  const AutopilotErrors err = autopilot_errors(targets_, s.p_N, rates.p_dot_N, rates.euler, rates.euler_dot);
  const double auto_r = rudder_command(v_.autopilot, targets_, err);
  const double auto_s = sternplane_command(v_.autopilot, targets_, err);
  ControlCommands c;
  c.effective.delta_r = auto_r;
  c.effective.delta_s = auto_s;
  c.effective.delta_b = 0.0;  // sail planes held at zero unless scripted (seed section 5.2.1)
  if (ph.executed) {
    switch (m_.type) {
      case ManoeuvreType::straight_line: break;
      case ManoeuvreType::turning_circle: c.effective.delta_r = m_.rudder; break;
      case ManoeuvreType::zigzag: c.effective.delta_r = ph.sign * m_.zigzag_angle; break;
      case ManoeuvreType::vertical_zigzag: c.effective.delta_s = ph.sign * m_.zigzag_angle; break;
      case ManoeuvreType::scripted: {
        if (!m_.script.delta_r.empty()) c.effective.delta_r = scripted_value(m_.script.delta_r, s.t, ph.segment);
        if (!m_.script.delta_s.empty()) c.effective.delta_s = scripted_value(m_.script.delta_s, s.t, ph.segment);
        if (!m_.script.delta_b.empty()) c.effective.delta_b = scripted_value(m_.script.delta_b, s.t, ph.segment);
        break;
      }
    }
  }
  c.planes = v_.planes.limited_commands(c.effective);
  if (ph.jammed && jam_index_ >= 0) c.planes[jam_index_] = m_.jam->angle;
  return c;
}

void ManoeuvreLogic::event_functions(const BodyState& s, const ManoeuvrePhase& ph, double* g) const {
  g[0] = ph.executed ? 1.0 : s.t - m_.execute_time;
  g[1] = -1.0;
  g[2] = -1.0;
  g[3] = -1.0;
  g[4] = (m_.jam && !ph.jammed) ? s.t - m_.jam->time : -1.0;
  if (!ph.executed) return;
  if (!ph.finished && m_.type == ManoeuvreType::zigzag)
    g[1] = ph.sign * (s.psi - ph.psi0) - m_.zigzag_change;
  if (!ph.finished && m_.type == ManoeuvreType::vertical_zigzag)
    g[1] = ph.sign * (s.euler().theta - ph.theta0) - m_.zigzag_change;
  if (m_.type == ManoeuvreType::scripted && ph.segment + 1 < m_.script.t.size())
    g[2] = s.t - m_.script.t[ph.segment + 1];
  if (m_.type == ManoeuvreType::turning_circle)
    g[3] = ph.sign * (s.psi - ph.psi0) - (ph.heading_marks + 1) * (pi / 2);
}

ManoeuvrePhase ManoeuvreLogic::on_event(ManoeuvreEvent ev, const BodyState& s, ManoeuvrePhase ph) const {
  switch (ev) {
    case ManoeuvreEvent::execute:
      ph.executed = true;
      ph.p0 = s.p_N;
      ph.psi0 = s.psi;
      ph.theta0 = s.euler().theta;
      if (m_.type == ManoeuvreType::vertical_zigzag) ph.theta0 = 0.0;
      ph.segment = 0;
      if (m_.type == ManoeuvreType::scripted) {
        while (ph.segment + 1 < m_.script.t.size() && m_.script.t[ph.segment + 1] <= s.t) ++ph.segment;
      }
      break;
    case ManoeuvreEvent::reversal:
      ++ph.reversals;
      ph.sign = -ph.sign;
      if (m_.max_reversals > 0 && ph.reversals >= m_.max_reversals) ph.finished = true;
      break;
    case ManoeuvreEvent::breakpoint: ++ph.segment; break;
    case ManoeuvreEvent::heading_mark: ++ph.heading_marks; break;
    case ManoeuvreEvent::jam: ph.jammed = true; break;
  }
  return ph;
}

std::string ManoeuvreLogic::event_label(ManoeuvreEvent ev, const ManoeuvrePhase& after) const {
  switch (ev) {
    case ManoeuvreEvent::execute: return "execute";
    case ManoeuvreEvent::reversal: return "reversal " + std::to_string(after.reversals);
    case ManoeuvreEvent::breakpoint: return "breakpoint " + std::to_string(after.segment);
    case ManoeuvreEvent::heading_mark:
      return "heading change " + std::to_string(90 * after.heading_marks) + " deg";
    case ManoeuvreEvent::jam: return "jam of " + m_.jam->plane;
  }
  return "?";
}

Vec6 PropulsionModel::wrench(const Vehicle& v, const Vec6& nu, PropellerForce* out) const {
  PropellerForce pf;
  Vec6 tau = Vec6::Zero();
  if (setting.mode == PropulsionMode::thrust) {
    tau(0) = setting.thrust;
    tau(3) = setting.roll_moment;
    pf.thrust = setting.thrust;
    pf.torque = -setting.roll_moment;
    pf.wrench_on_hull = tau;
  } else if (rps > 0 && v.propeller && v.propeller->curves) {
    pf = v.propeller->force(rps, nu, v.density);
    tau = pf.wrench_on_hull;
  }
  if (out) *out = pf;
  return tau;
}

double PropulsionModel::eta(const Vehicle& v, const Vec6& nu) const {
  if (!(rps > 0 && v.propeller && self_propulsion_J > 0)) return 1.0;
  const double VA = v.propeller->axial_velocity(nu) * (1.0 - v.propeller->wake_fraction);
  if (!(VA > 1e-9)) return 1.0;
  const double J = VA / (rps * v.propeller->diameter);
  return self_propulsion_J / J;
}

PropulsionModel resolve_propulsion(const Vehicle& v, const Manoeuvre& m,
                                   const std::function<double(double)>& resistance) {
  PropulsionModel p;
  p.setting = m.propulsion;
  const bool has_prop = v.propeller && v.propeller->curves;
  double n_sp = 0.0;
  if (has_prop && resistance) {
    const double R = resistance(m.initial_speed);
    if (R > 0)
      if (auto n = self_propulsion_rps(*v.propeller, v.density, m.initial_speed, R)) n_sp = *n;
  }
  if (m.propulsion.mode == PropulsionMode::rpm_for_speed) {
    if (!(n_sp > 0))
      throw InputError(m.file, "/propulsion/mode",
                       "a speed at which the propeller of " + v.name + " can balance the resistance",
                       "no rpm self-propels at " + format_number(m.initial_speed) + " m/s (resistance " +
                           format_number(resistance ? resistance(m.initial_speed) : 0.0) +
                           " N from the coefficients)");
    p.rps = n_sp;
    p.setting.mode = PropulsionMode::fixed_rpm;
    p.setting.rps = n_sp;
  } else if (m.propulsion.mode == PropulsionMode::fixed_rpm) {
    p.rps = m.propulsion.rps;
  }
  if (n_sp > 0)
    p.self_propulsion_J = m.initial_speed * (1.0 - v.propeller->wake_fraction) / (n_sp * v.propeller->diameter);
  return p;
}

Vec6 body_acceleration(const Eigen::PartialPivLU<Mat6>& mass_lu, const MassProperties& mp,
                       const Vec6& nu, const Vec6& tau) {
  return mass_lu.solve(tau - rigid_body_coriolis(mp, nu));
}

TrajectorySample make_sample(const Vehicle& v, const BodyState& s, const ControlCommands& c,
                             double rps, const PropellerForce& pf) {
  return make_sample(v, s, s.euler(), c, rps, pf);
}

TrajectorySample make_sample(const Vehicle& v, const BodyState& s, const EulerAngles& euler,
                             const ControlCommands& c, double rps, const PropellerForce& pf) {
  TrajectorySample x;
  x.t = s.t;
  x.p_N = s.p_N;
  x.euler = euler;
  x.nu = s.nu;
  x.commanded = c.effective;
  x.planes.assign(s.planes.begin(), s.planes.end());
  x.actual = v.planes.unmix(s.planes);
  x.rps = rps;
  x.thrust = pf.thrust;
  x.torque = pf.torque;
  return x;
}

}  // namespace freerun
