#include "freerun/coupled_stepper.hpp"

#include <cmath>
#include <sstream>

#include "freerun/units.hpp"

namespace freerun {

bool CouplingSettings::IsValid(std::string* e) const {
  auto fail = [&](const std::string& m) {
    if (e) *e = m;
    return false;
  };
  if (!(dt > 0)) return fail("a positive time step");
  if (max_subiterations < 1) return fail("at least one sub-iteration");
  if (!(tolerance > 0)) return fail("a positive sub-iteration tolerance");
  if (!(relaxation > 0 && relaxation <= 1)) return fail("a relaxation factor in (0, 1]");
  if (divergence_window < 2) return fail("a divergence window of at least 2 iterations");
  return true;
}

CoupledStepper::CoupledStepper(const Vehicle& v, const Manoeuvre& m, const PropulsionModel& prop,
                               const CouplingSettings& s)
    : v_(v), m_(m), logic_(v, m), prop_(prop), set_(s) {
  std::string err;
  if (!s.IsValid(&err)) throw std::invalid_argument("coupling settings: " + err);
  lu_.compute(rigid_body_mass_matrix(v.mass) + s.added_mass_estimate);
  for (const auto& p : v.planes.planes) traj_.plane_names.push_back(p.name);
}

void CoupledStepper::start() {
  s_ = logic_.initial_state();
  phase_ = logic_.initial_phase(s_);
  have_prev_ = false;
  nu_dot_.setZero();
  traj_.samples.clear();
  traj_.events.clear();
  next_output_ = 0.0;
  steps_ = 0;
  sample();
}

PropellerForce CoupledStepper::propeller_force(const Vec6& nu) const {
  PropellerForce pf;
  prop_.wrench(v_, nu, &pf);
  if (have_flow_propeller_) {
    pf.J = flow_propeller_.J;
    pf.thrust = flow_propeller_.thrust;
    pf.torque = flow_propeller_.torque;
  }
  return pf;
}

void CoupledStepper::sample() {
  while (next_output_ <= s_.t + 1e-9 * std::max(1.0, s_.t)) {
    // the output falls on this state within round-off, or was passed: take this state
    const BodyRates rates = body_rates(s_);
    const ControlCommands c = logic_.commands(s_, rates, phase_);
    const PropellerForce pf = propeller_force(s_.nu);
    TrajectorySample x = make_sample(v_, s_, c, prop_.rps, pf);
    x.t = s_.t;
    traj_.samples.push_back(x);
    next_output_ += m_.output_interval;
  }
}

namespace {
Eigen::Quaterniond advance_attitude(const Eigen::Quaterniond& q, const Vec3& omega, double dt) {
  const double a = omega.norm() * dt;
  if (a < 1e-14) return q;
  const Eigen::Quaterniond dq(Eigen::AngleAxisd(a, omega.normalized()));
  return (q * dq).normalized();
}

BodyState interpolate(const BodyState& a, const BodyState& b, double w) {
  BodyState s = b;
  s.t = (1 - w) * a.t + w * b.t;
  s.p_N = (1 - w) * a.p_N + w * b.p_N;
  s.q_NB = a.q_NB.slerp(w, b.q_NB);
  s.psi = (1 - w) * a.psi + w * b.psi;
  s.nu = (1 - w) * a.nu + w * b.nu;
  for (std::size_t i = 0; i < s.planes.size(); ++i) s.planes[i] = (1 - w) * a.planes[i] + w * b.planes[i];
  return s;
}
}  // namespace

StepReport CoupledStepper::step(CoupledFlow& flow) {
  const double t0 = s_.t;
  double dt = std::min(set_.dt, m_.duration - t0);
  // 1. commands at t_n; the autopilot's error rates by backward difference (seed 5.2.1)
  BodyRates rates = body_rates(s_);
  if (have_prev_ && s_.t > prev_.t) {
    const double h = s_.t - prev_.t;
    rates.p_dot_N = (s_.p_N - prev_.p_N) / h;
    const EulerAngles e1 = s_.euler(), e0 = prev_.euler();
    rates.euler_dot = Vec3(wrap_angle(e1.phi - e0.phi), e1.theta - e0.theta, e1.psi - e0.psi) / h;
  }
  ControlCommands cmd = logic_.commands(s_, rates, phase_);
  BodyState end;
  Vec6 a_k;
  StepReport rep = solve_step(flow, cmd, dt, end, a_k);
  if (rep.status != StepStatus::ok) return rep;
  auto record_event = [&](ManoeuvreEvent ev, const BodyState& at) {
    TrajectoryEvent te;
    te.t = at.t;
    te.kind = logic_.event_label(ev, phase_);
    const PropellerForce pf = propeller_force(at.nu);
    te.state = make_sample(v_, at, cmd, prop_.rps, pf);
    traj_.events.push_back(te);
  };
  // an event that falls on the start of the step within round-off (a previous step ended
  // on it up to the last bits of t) applies now, before the step's commands
  {
    double g0[manoeuvre_event_count], g1[manoeuvre_event_count];
    logic_.event_functions(s_, phase_, g0);
    logic_.event_functions(end, phase_, g1);
    bool at_start = false;
    for (int i = 0; i < manoeuvre_event_count; ++i) {
      if (!(g0[i] < 0 && g1[i] >= 0) || -g0[i] / (g1[i] - g0[i]) * dt > 1e-9 * set_.dt) continue;
      const auto ev = static_cast<ManoeuvreEvent>(i);
      phase_ = logic_.on_event(ev, s_, phase_);
      record_event(ev, s_);
      at_start = true;
    }
    if (at_start) {
      cmd = logic_.commands(s_, rates, phase_);
      rep = solve_step(flow, cmd, dt, end, a_k);
      if (rep.status != StepStatus::ok) return rep;
    }
  }
  // events over the step (linear interpolation of the event functions); when one falls
  // inside the step, the step is redone to end on it, so that the new command starts at
  // the event (the flow restarts the step from t_n, as in a sub-iteration)
  double g0[manoeuvre_event_count], g1[manoeuvre_event_count];
  logic_.event_functions(s_, phase_, g0);
  logic_.event_functions(end, phase_, g1);
  double w_first = 2.0;
  for (int i = 0; i < manoeuvre_event_count; ++i)
    if (g0[i] < 0 && g1[i] >= 0) w_first = std::min(w_first, -g0[i] / (g1[i] - g0[i]));
  std::vector<int> events;
  std::vector<double> event_w;  ///< where in the step each event falls
  const bool quantised = flow.fixed_step();
  if (w_first <= 1.0) {
    for (int i = 0; i < manoeuvre_event_count; ++i) {
      if (!(g0[i] < 0 && g1[i] >= 0)) continue;
      const double w = -g0[i] / (g1[i] - g0[i]);
      if (quantised || w <= w_first * (1 + 1e-9) + 1e-12) {
        events.push_back(i);
        event_w.push_back(quantised ? w : 1.0);
      }
    }
    if (!quantised && w_first < 1.0 - 1e-9 && w_first * dt > 1e-9 * set_.dt) {
      dt *= w_first;
      rep = solve_step(flow, cmd, dt, end, a_k);
      if (rep.status != StepStatus::ok) return rep;
    }
  }
  flow.accept();
  have_flow_propeller_ = flow.propeller_force(&flow_propeller_);
  for (std::size_t k = 0; k < events.size(); ++k) {
    const auto ev = static_cast<ManoeuvreEvent>(events[k]);
    phase_ = logic_.on_event(ev, end, phase_);
    record_event(ev, event_w[k] < 1.0 ? interpolate(s_, end, event_w[k]) : end);
  }
  prev_ = s_;
  have_prev_ = true;
  // outputs inside the step
  while (next_output_ < end.t - 1e-9 * std::max(1.0, end.t)) {
    const double w = (next_output_ - s_.t) / dt;
    const BodyState at = interpolate(s_, end, w);
    const PropellerForce pf = propeller_force(at.nu);
    TrajectorySample x = make_sample(v_, at, cmd, prop_.rps, pf);
    x.t = next_output_;
    traj_.samples.push_back(x);
    next_output_ += m_.output_interval;
  }
  s_ = end;
  nu_dot_ = a_k;
  ++steps_;
  sample();
  return rep;
}

StepReport CoupledStepper::solve_step(CoupledFlow& flow, const ControlCommands& cmd, double dt, BodyState& end,
                                      Vec6& a_k) {
  StepReport rep;
  const double t0 = s_.t;
  // actuators: the exact first-order lag over the step, limited in rate
  end = s_;
  for (std::size_t i = 0; i < s_.planes.size(); ++i) {
    const auto& p = v_.planes.planes[i];
    const double lag = cmd.planes[i] + (s_.planes[i] - cmd.planes[i]) * std::exp(-dt / v_.planes.servo_time_constant);
    const double max_change = p.rate_limit * dt;
    end.planes[i] = s_.planes[i] + std::clamp(lag - s_.planes[i], -max_change, max_change);
  }
  end.t = t0 + dt;
  const Hydrostatics hs = v_.hydrostatics();
  const double L = v_.reference_length, U = std::max(m_.initial_speed, 1e-3);
  a_k = nu_dot_;  // predictor
  double prev_res = 1e300;
  int growing = 0;
  for (int k = 0; k < set_.max_subiterations; ++k) {
    // motion for this iterate: trapezoidal velocity and position, midpoint rotation
    end.nu = s_.nu + 0.5 * dt * (nu_dot_ + a_k);
    const Vec3 w_mid = 0.5 * (s_.nu.tail<3>() + end.nu.tail<3>());
    end.q_NB = advance_attitude(s_.q_NB, w_mid, dt);
    const Mat3 R0 = s_.q_NB.toRotationMatrix(), R1 = end.q_NB.toRotationMatrix();
    end.p_N = s_.p_N + 0.5 * dt * (R0 * s_.nu.head<3>() + R1 * end.nu.head<3>());
    const Vec3 ed0 = euler_rates(euler_from_quaternion(s_.q_NB), s_.nu.tail<3>());
    const Vec3 ed1 = euler_rates(euler_from_quaternion(end.q_NB), end.nu.tail<3>());
    end.psi = s_.psi + 0.5 * dt * (ed0.z() + ed1.z());
    BodyMotion motion;
    motion.t0 = t0;
    motion.t1 = end.t;
    motion.start = s_;
    motion.end = end;
    motion.nu_dot = (end.nu - s_.nu) / dt;
    motion.planes = end.planes;
    motion.rps = prop_.rps;
    const Vec6 F = flow.advance(motion);
    Vec6 tau = F + hs.wrench(R1) + set_.added_mass_estimate * a_k;
    if (!flow.resolves_propeller()) tau += prop_.wrench(v_, end.nu);
    const Vec6 a_new = body_acceleration(lu_, v_.mass, end.nu, tau);
    Vec6 diff = a_new - a_k;
    diff.head<3>() *= L / (U * U);
    diff.tail<3>() *= L * L / (U * U);
    const double res = diff.cwiseAbs().maxCoeff();
    a_k = a_k + set_.relaxation * (a_new - a_k);
    rep.subiterations = k + 1;
    rep.residual = res;
    if (!std::isfinite(res)) {
      rep.status = StepStatus::diverged;
      break;
    }
    if (res < set_.tolerance) break;
    growing = res > prev_res ? growing + 1 : 0;
    prev_res = res;
    if (growing >= set_.divergence_window) {
      rep.status = StepStatus::diverged;
      break;
    }
    if (k + 1 == set_.max_subiterations) rep.status = StepStatus::not_converged;
  }
  if (rep.status != StepStatus::ok) {
    std::ostringstream msg;
    msg << "coupling " << (rep.status == StepStatus::diverged ? "diverged" : "did not converge") << " at t = " << t0
        << " s after " << rep.subiterations << " sub-iterations (residual " << rep.residual << "): ";
    if (rep.status == StepStatus::diverged)
      msg << "the added-mass instability of a light body; set the added-mass estimate (added_mass_estimate) "
             "closer to the vehicle's added mass, or lower the relaxation factor";
    else
      msg << "raise max_subiterations, lower the time step, or improve the added-mass estimate";
    rep.message = msg.str();
    return rep;
  }
  // the state at the end of the step with the converged acceleration
  end.nu = s_.nu + 0.5 * dt * (nu_dot_ + a_k);
  return rep;
}

StepReport CoupledStepper::run(CoupledFlow& flow, const std::function<void(const CoupledStepper&)>& after) {
  StepReport last;
  while (!finished()) {
    last = step(flow);
    if (last.status != StepStatus::ok) return last;
    if (!s_.p_N.allFinite() || !s_.nu.allFinite()) {
      last.status = StepStatus::diverged;
      last.message = "non-finite state at t = " + format_number(s_.t) + " s";
      return last;
    }
    if (after) after(*this);
  }
  return last;
}

namespace {
nlohmann::json state_json(const BodyState& s) {
  return {{"t", s.t}, {"p", {s.p_N.x(), s.p_N.y(), s.p_N.z()}},
          {"q", {s.q_NB.w(), s.q_NB.x(), s.q_NB.y(), s.q_NB.z()}}, {"psi", s.psi},
          {"nu", std::vector<double>(s.nu.data(), s.nu.data() + 6)},
          {"planes", std::vector<double>(s.planes.begin(), s.planes.end())}};
}
BodyState state_from(const nlohmann::json& j) {
  BodyState s;
  s.t = j["t"];
  s.p_N = Vec3(j["p"][0], j["p"][1], j["p"][2]);
  s.q_NB = Eigen::Quaterniond(j["q"][0], j["q"][1], j["q"][2], j["q"][3]);
  s.psi = j["psi"];
  for (int i = 0; i < 6; ++i) s.nu(i) = j["nu"][i];
  const auto pl = j["planes"].get<std::vector<double>>();
  s.planes = PlaneAngles(pl.size());
  for (std::size_t i = 0; i < pl.size(); ++i) s.planes[i] = pl[i];
  return s;
}
nlohmann::json sample_json(const TrajectorySample& x) {
  return {{"t", x.t}, {"p", {x.p_N.x(), x.p_N.y(), x.p_N.z()}}, {"e", {x.euler.phi, x.euler.theta, x.euler.psi}},
          {"nu", std::vector<double>(x.nu.data(), x.nu.data() + 6)},
          {"cmd", {x.commanded.delta_r, x.commanded.delta_s, x.commanded.delta_b}},
          {"act", {x.actual.delta_r, x.actual.delta_s, x.actual.delta_b}}, {"planes", x.planes},
          {"prop", {x.rps, x.thrust, x.torque}}};
}
TrajectorySample sample_from(const nlohmann::json& j) {
  TrajectorySample x;
  x.t = j["t"];
  x.p_N = Vec3(j["p"][0], j["p"][1], j["p"][2]);
  x.euler = {j["e"][0], j["e"][1], j["e"][2]};
  for (int i = 0; i < 6; ++i) x.nu(i) = j["nu"][i];
  x.commanded = {j["cmd"][0], j["cmd"][1], j["cmd"][2]};
  x.actual = {j["act"][0], j["act"][1], j["act"][2]};
  x.planes = j["planes"].get<std::vector<double>>();
  x.rps = j["prop"][0], x.thrust = j["prop"][1], x.torque = j["prop"][2];
  return x;
}
}  // namespace

nlohmann::json CoupledStepper::checkpoint() const {
  nlohmann::json j;
  j["state"] = state_json(s_);
  j["previous"] = state_json(prev_);
  j["have_previous"] = have_prev_;
  j["nu_dot"] = std::vector<double>(nu_dot_.data(), nu_dot_.data() + 6);
  j["phase"] = {{"executed", phase_.executed}, {"reversals", phase_.reversals}, {"sign", phase_.sign},
                {"segment", phase_.segment}, {"heading_marks", phase_.heading_marks}, {"finished", phase_.finished},
                {"jammed", phase_.jammed}, {"p0", {phase_.p0.x(), phase_.p0.y(), phase_.p0.z()}},
                {"psi0", phase_.psi0}, {"theta0", phase_.theta0}};
  j["next_output"] = next_output_;
  j["steps"] = steps_;
  for (const auto& x : traj_.samples) j["samples"].push_back(sample_json(x));
  for (const auto& e : traj_.events) j["events"].push_back({{"t", e.t}, {"kind", e.kind}, {"state", sample_json(e.state)}});
  return j;
}

void CoupledStepper::restore(const nlohmann::json& j) {
  s_ = state_from(j["state"]);
  prev_ = state_from(j["previous"]);
  have_prev_ = j["have_previous"];
  for (int i = 0; i < 6; ++i) nu_dot_(i) = j["nu_dot"][i];
  const auto& p = j["phase"];
  phase_.executed = p["executed"];
  phase_.reversals = p["reversals"];
  phase_.sign = p["sign"];
  phase_.segment = p["segment"];
  phase_.heading_marks = p["heading_marks"];
  phase_.finished = p["finished"];
  phase_.jammed = p["jammed"];
  phase_.p0 = Vec3(p["p0"][0], p["p0"][1], p["p0"][2]);
  phase_.psi0 = p["psi0"];
  phase_.theta0 = p["theta0"];
  next_output_ = j["next_output"];
  steps_ = j["steps"];
  traj_.samples.clear();
  traj_.events.clear();
  if (j.contains("samples"))
    for (const auto& x : j["samples"]) traj_.samples.push_back(sample_from(x));
  if (j.contains("events"))
    for (const auto& e : j["events"]) traj_.events.push_back({e["t"], e["kind"], sample_from(e["state"])});
}

}  // namespace freerun
