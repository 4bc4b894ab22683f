#include "rom/simulator.hpp"

#include <Eigen/LU>
#include <filesystem>
#include <cmath>
#include <sstream>

#include "freerun/version.hpp"

namespace freerun::rom {
namespace {

struct Layout {
  std::size_t pos = 0, att = 3, psi = 0, nu = 0, planes = 0, size = 0;
  bool quat = true;
  Layout(Attitude a, std::size_t n_planes) : quat(a == Attitude::quaternion) {
    if (quat) {
      psi = 7;
      nu = 8;
    } else {
      psi = 5;  // the Euler yaw is the heading
      nu = 6;
    }
    planes = nu + 6;
    size = planes + n_planes;
  }
};

class FreeRunningOde final : public OdeSystem {
 public:
  FreeRunningOde(const Vehicle& v, const CoefficientForceModel& model, const ManoeuvreLogic& logic,
                 const PropulsionModel& prop, Attitude att)
      : v_(v), model_(model), logic_(logic), prop_(prop), L_(att, v.planes.size()),
        hs_(v.hydrostatics()) {
    // the 6 x 6 rigid-body plus added mass is well conditioned: multiply by its inverse
    M_inv_ = (rigid_body_mass_matrix(v.mass) + model.added_mass()).inverse();
    scratch_.planes = PlaneAngles(v.planes.size());
  }
  std::size_t size() const override { return L_.size; }
  std::size_t root_count() const override { return manoeuvre_event_count; }

  void unpack(double t, const double* y, BodyState& s) const {
    s.t = t;
    s.p_N = Vec3(y[0], y[1], y[2]);
    if (L_.quat) {
      s.q_NB = Eigen::Quaterniond(y[3], y[4], y[5], y[6]).normalized();
      s.psi = y[L_.psi];
    } else {
      s.euler_state = {y[3], y[4], y[5]};
      s.q_NB = quaternion_from_euler(s.euler_state);
      s.psi = y[5];
    }
    for (int i = 0; i < 6; ++i) s.nu(i) = y[L_.nu + i];
    for (std::size_t i = 0; i < s.planes.size(); ++i) s.planes[i] = y[L_.planes + i];
  }

  void pack(const BodyState& s, double* y) const {
    y[0] = s.p_N.x();
    y[1] = s.p_N.y();
    y[2] = s.p_N.z();
    if (L_.quat) {
      y[3] = s.q_NB.w();
      y[4] = s.q_NB.x();
      y[5] = s.q_NB.y();
      y[6] = s.q_NB.z();
      y[L_.psi] = s.psi;
    } else {
      const EulerAngles e = s.euler();
      y[3] = e.phi;
      y[4] = e.theta;
      y[5] = e.psi;
    }
    for (int i = 0; i < 6; ++i) y[L_.nu + i] = s.nu(i);
    for (std::size_t i = 0; i < s.planes.size(); ++i) y[L_.planes + i] = s.planes[i];
  }

  /// Everything the right-hand side computes, for the output samples too.
  struct Evaluation {
    BodyRates rates;
    ControlCommands commands;
    PropellerForce propeller;
    Vec6 nu_dot;
    PlaneAngles plane_rates;
  };

  /// What an output sample needs (commands, propeller), without the force model.
  void observe(const BodyState& s, Evaluation& e) const {
    kinematics(s, e);
    e.commands = logic_.commands(s, e.rates, phase);
    prop_.wrench(v_, s.nu, &e.propeller);
  }

  void kinematics(const BodyState& s, Evaluation& e) const {
    if (L_.quat) {
      e.rates = body_rates(s);
    } else {
      e.rates.euler = s.euler_state;
      e.rates.R_NB = rotation_NB(s.euler_state);
      e.rates.p_dot_N = e.rates.R_NB * s.nu.head<3>();
      e.rates.euler_dot = euler_rates(s.euler_state, s.nu.tail<3>());
    }
  }

  void evaluate(const BodyState& s, Evaluation& e) const {
    kinematics(s, e);
    e.commands = logic_.commands(s, e.rates, phase);
    e.plane_rates = PlaneAngles(s.planes.size());
    v_.planes.actuator_rates(e.commands.planes.data(), s.planes.data(), e.plane_rates.data());
    const EffectiveAngles d = v_.planes.unmix(s.planes);
    MotionVariables<double> mv;
    mv.u = s.nu(0), mv.v = s.nu(1), mv.w = s.nu(2), mv.p = s.nu(3), mv.q = s.nu(4), mv.r = s.nu(5);
    mv.dr = d.delta_r, mv.ds = d.delta_s, mv.db = d.delta_b;
    mv.eta = prop_.eta(v_, s.nu);
    const Vec6 f = model_.velocity_wrench(mv);
    const Vec6 hs = hs_.wrench(e.rates.R_NB);
    const Vec6 pr = prop_.wrench(v_, s.nu, &e.propeller);
    e.nu_dot = M_inv_ * (f + hs + pr - rigid_body_coriolis(v_.mass, s.nu));
  }

  void rhs(double t, const double* y, double* ydot) override {
    unpack(t, y, scratch_);
    Evaluation e;
    evaluate(scratch_, e);
    ydot[0] = e.rates.p_dot_N.x();
    ydot[1] = e.rates.p_dot_N.y();
    ydot[2] = e.rates.p_dot_N.z();
    if (L_.quat) {
      const Eigen::Quaterniond q(y[3], y[4], y[5], y[6]);
      Eigen::Vector4d qd = quaternion_rate(q, scratch_.nu.tail<3>());
      // drive |q| back to 1 (the constraint is otherwise only kept to the tolerance)
      const double c = 1.0 - (y[3] * y[3] + y[4] * y[4] + y[5] * y[5] + y[6] * y[6]);
      for (int i = 0; i < 4; ++i) ydot[3 + i] = qd(i) + c * y[3 + i];
      ydot[L_.psi] = e.rates.euler_dot.z();
    } else {
      ydot[3] = e.rates.euler_dot.x();
      ydot[4] = e.rates.euler_dot.y();
      ydot[5] = e.rates.euler_dot.z();
    }
    for (int i = 0; i < 6; ++i) ydot[L_.nu + i] = e.nu_dot(i);
    for (std::size_t i = 0; i < scratch_.planes.size(); ++i) ydot[L_.planes + i] = e.plane_rates[i];
  }

  /// The servos: delta' = (delta_c - delta) / tau, with delta_c independent of delta, while
  /// the rate is inside its limit; on a rate-limited servo the rate is constant (L = 0).
  void stiff_diagonal(double, const double*, const double* ydot, double* L) override {
    std::fill(L, L + L_.size, 0.0);
    const double tau = v_.planes.servo_time_constant;
    if (!(tau > 0)) return;
    for (std::size_t i = 0; i < v_.planes.size(); ++i)
      if (std::abs(ydot[L_.planes + i]) < (1.0 - 1e-9) * v_.planes.planes[i].rate_limit) L[L_.planes + i] = -1.0 / tau;
  }

  void roots(double t, const double* y, double* g) override {
    unpack(t, y, scratch_);
    logic_.event_functions(scratch_, phase, g);
  }

  ManoeuvrePhase phase;

 private:
  const Vehicle& v_;
  const CoefficientForceModel& model_;
  const ManoeuvreLogic& logic_;
  const PropulsionModel& prop_;
  Layout L_;
  Hydrostatics hs_;
  Mat6 M_inv_;
  BodyState scratch_;
};

std::string describe_state(const BodyState& s) {
  std::ostringstream o;
  o.precision(6);
  const EulerAngles e = s.euler();
  o << "t = " << s.t << " s, position (" << s.p_N.x() << ", " << s.p_N.y() << ", " << s.p_N.z()
    << ") m, attitude (phi, theta, psi) = (" << to_deg(e.phi) << ", " << to_deg(e.theta) << ", "
    << to_deg(e.psi) << ") deg, nu = (" << s.nu(0) << ", " << s.nu(1) << ", " << s.nu(2)
    << " m/s; " << to_deg(s.nu(3)) << ", " << to_deg(s.nu(4)) << ", " << to_deg(s.nu(5)) << " deg/s)";
  return o.str();
}

bool state_ok(const BodyState& s, double limit) {
  return s.p_N.allFinite() && s.nu.allFinite() && std::isfinite(s.psi) &&
         s.nu.head<3>().norm() < limit && s.nu.tail<3>().norm() < 50.0;
}

}  // namespace

void write_simulation(const std::string& dir, const SimulationResult& r, const CoefficientSet& c) {
  std::filesystem::create_directories(dir);
  write_trajectory_csv(dir + "/trajectory.csv", r.trajectory);
  nlohmann::json side = r.trajectory.metadata;
  side["coefficients"]["file"] = c.provenance.value("file", "");
  side["columns"] = trajectory_columns(r.trajectory.plane_names);
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : r.trajectory.events)
    ev.push_back({{"t_s", e.t}, {"kind", e.kind}, {"x_m", e.state.p_N.x()}, {"y_m", e.state.p_N.y()},
                  {"z_m", e.state.p_N.z()}, {"psi_deg", to_deg(e.state.euler.psi)},
                  {"theta_deg", to_deg(e.state.euler.theta)}});
  side["events"] = ev;
  side["integrator_steps"] = r.summary.steps;
  side["rhs_evaluations"] = r.summary.rhs_evaluations;
  write_json_atomic(dir + "/trajectory.json", side);
  nlohmann::json m = r.metrics;
  m["freerun_version"] = version();
  m["manoeuvre"] = r.trajectory.metadata["manoeuvre"].value("name", "");
  m["vehicle"] = r.trajectory.metadata["vehicle"].value("name", "");
  write_json_atomic(dir + "/metrics.json", m);
}

nlohmann::json to_json(const SimulationSettings& s) {
  return {{"integrator", s.integrator.method},
          {"rtol", s.integrator.rtol},
          {"atol", s.integrator.atol},
          {"rk4_step_s", s.integrator.rk4_step},
          {"attitude", s.attitude == Attitude::quaternion ? "quaternion" : "euler"}};
}

SimulationResult simulate(const Vehicle& v, const CoefficientSet& c, const Manoeuvre& m,
                          const SimulationSettings& settings) {
  {
    Diagnostics diag;
    check_manoeuvre_against_vehicle(m, v, diag);
    diag.throw_if_any();
  }
  const CoefficientForceModel model(c, v.density, v.reference_length);
  const ManoeuvreLogic logic(v, m);
  const PropulsionModel prop =
      resolve_propulsion(v, m, [&](double u) { return model.resistance(u); });
  FreeRunningOde ode(v, model, logic, prop, settings.attitude);
  auto integ = make_integrator(ode, settings.integrator);

  SimulationResult res;
  res.summary.propeller_rps = prop.rps;
  Trajectory& tr = res.trajectory;
  for (const auto& p : v.planes.planes) tr.plane_names.push_back(p.name);

  BodyState s = logic.initial_state();
  ode.phase = logic.initial_phase(s);
  std::vector<double> y(ode.size());
  ode.pack(s, y.data());
  integ->restart(0.0, y.data());

  auto record = [&](const BodyState& st) {
    FreeRunningOde::Evaluation e;
    ode.observe(st, e);
    return make_sample(v, st, e.rates.euler, e.commands, prop.rps, e.propeller);
  };
  const long n_out = static_cast<long>(std::floor(m.duration / m.output_interval + 1e-9));
  tr.samples.reserve(static_cast<std::size_t>(n_out + 1));
  tr.samples.push_back(record(s));

  const double limit = settings.runaway_speed_factor * std::max(m.initial_speed, 0.1);
  double t = 0.0;
  for (long k = 1; k <= n_out; ++k) {
    const double t_out = std::min(m.duration, k * m.output_interval);
    while (true) {
      const AdvanceResult r = integ->advance(t_out, y.data());
      ode.unpack(r.t, y.data(), s);
      if (r.status == AdvanceStatus::failure || !state_ok(s, limit)) {
        res.summary.status = r.status == AdvanceStatus::failure ? RunStatus::integrator_failure
                                                                : RunStatus::diverged;
        res.summary.message = (r.status == AdvanceStatus::failure ? r.message + " at " : "runaway at ") +
                              describe_state(s) + "; last good output at t = " +
                              format_number(tr.samples.back().t) + " s";
        res.summary.steps = integ->steps();
        res.summary.rhs_evaluations = integ->rhs_evaluations();
        return res;
      }
      t = r.t;
      if (r.status == AdvanceStatus::root) {
        bool restart = false;
        for (int i = 0; i < manoeuvre_event_count; ++i) {
          if (!r.roots[i]) continue;
          const auto ev = static_cast<ManoeuvreEvent>(i);
          restart = restart || ManoeuvreLogic::changes_dynamics(ev);
          ode.phase = logic.on_event(ev, s, ode.phase);
          TrajectoryEvent te;
          te.t = t;
          te.kind = logic.event_label(ev, ode.phase);
          te.state = record(s);
          tr.events.push_back(te);
        }
        // a new command is a discontinuity: restart the integrator there; a recorded mark
        // only moves its root function, which CVODE re-evaluates after a root return
        if (restart) integ->restart(t, y.data());
        if (t >= t_out - 1e-12) break;
        continue;
      }
      break;
    }
    tr.samples.push_back(record(s));
  }
  res.summary.steps = integ->steps();
  res.summary.rhs_evaluations = integ->rhs_evaluations();

  nlohmann::json meta;
  meta["producer"] = "freerun rom (coefficient model, " + integ->name() + ")";
  meta["freerun_version"] = version();
  meta["vehicle"] = v.resolved;
  meta["manoeuvre"] = m.resolved;
  meta["coefficients"] = {{"vehicle", c.vehicle}, {"terms", c.count()},
                          {"reference_length_m", c.reference_length}};
  meta["settings"] = to_json(settings);
  meta["propulsion"] = {{"rpm", prop.rps * 60.0},
                        {"self_propulsion_J", prop.self_propulsion_J},
                        {"mode", prop.setting.mode == PropulsionMode::thrust ? "thrust"
                                 : prop.rps > 0                             ? "fixed_rpm"
                                                                            : "none"}};
  meta["integrator_steps"] = res.summary.steps;
  tr.metadata = meta;
  res.metrics = compute_metrics(tr, metrics_request(m, v.reference_length));
  return res;
}

}  // namespace freerun::rom
