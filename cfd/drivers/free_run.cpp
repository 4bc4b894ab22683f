#include "cfd/drivers/free_run.hpp"
#include "freerun/input_files.hpp"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cfd/drivers/free_running_flow.hpp"
#include "cfd/mesh/revolution_mesher.hpp"
#include "freerun/json_input.hpp"
#include "freerun/metrics.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/units.hpp"
#include "freerun/vehicle.hpp"
#include "freerun/version.hpp"

namespace freerun::cfd {
namespace fs = std::filesystem;

CfdFreeRunSettings read_cfd_free_run_settings(const std::string& file) {
  CfdFreeRunSettings s;
  s.file = file;
  const nlohmann::json j = load_json_file(file);
  Diagnostics d;
  JsonObjectReader r(j, file, "", d);
  const std::string tag = r.string("freerun");
  r.require(tag == "cfd_freerun", "freerun", "the file type \"cfd_freerun\"", "\"" + tag + "\"");
  const std::string case_rel = r.string("case");
  {
    auto c = r.object("coupling");
    s.coupling.tolerance = c.number("tolerance");
    s.coupling.max_subiterations = c.integer("max_subiterations");
    s.coupling.relaxation = c.number("relaxation");
    s.coupling.divergence_window = c.integer("divergence_window");
    const auto m = c.quantity_array("added_mass_estimate", Dimension::mass);
    const auto i = c.quantity_array("added_inertia_estimate", Dimension::inertia);
    if (m.size() != 3) c.error("added_mass_estimate_kg", "3 values (surge, sway, heave)", std::to_string(m.size()) + " values");
    if (i.size() != 3) c.error("added_inertia_estimate_kgm2", "3 values (roll, pitch, yaw)", std::to_string(i.size()) + " values");
    if (m.size() == 3 && i.size() == 3)
      for (int k = 0; k < 3; ++k) {
        s.coupling.added_mass_estimate(k, k) = m[k];
        s.coupling.added_mass_estimate(k + 3, k + 3) = i[k];
      }
    c.finish();
  }
  if (r.has("planes")) {
    auto p = r.object("planes");
    s.have_planes = true;
    s.planes.file = file;
    s.planes.hinge_fraction = p.number("hinge_fraction");
    s.planes.thickness = p.quantity("thickness", Dimension::length);
    s.planes.aspect_ratio_factor = p.number("aspect_ratio_factor");
    s.planes.cd0 = p.number("cd0");
    s.planes.oswald = p.number("oswald");
    s.planes.alpha_stall = p.quantity("alpha_stall", Dimension::angle);
    s.planes.alpha_width = p.quantity("alpha_width", Dimension::angle);
    s.planes.strips = p.integer("strips");
    s.planes.sampling = read_inflow_sampling(p);
    if (const auto* o = p.raw("omit"); o && o->is_array())
      for (const auto& x : *o) s.planes.omit.push_back(x.get<std::string>());
    else
      p.error("omit", "an array of plane names (may be empty)", "none");
    p.finish();
  }
  if (r.has("sail")) {
    auto sa = r.object("sail");
    s.planes.carry_sail = sa.boolean("carried");
    if (s.planes.carry_sail) {
      s.planes.sail_thickness = sa.quantity("thickness", Dimension::length);
      s.planes.sail_strips = sa.integer("strips");
      sa.require(s.planes.sail_thickness > 0, "thickness_m", "a positive slab thickness",
                 format_number(s.planes.sail_thickness));
      sa.require(s.planes.sail_strips >= 1, "strips", "at least one strip", std::to_string(s.planes.sail_strips));
      r.require(s.have_planes, "planes", "the section model of the actuator surfaces (the sail uses it)", "none");
    }
    sa.finish();
  }
  std::string steady_rel;
  if (r.has("steady_start")) {
    auto st = r.object("steady_start");
    steady_rel = st.string("case");
    if (auto sp = st.optional_object("self_propulsion")) {
      s.have_self_propulsion = true;
      s.self_propulsion_tolerance = sp->number("tolerance");
      s.self_propulsion_interval = sp->integer("update_interval_iterations");
      sp->require(s.self_propulsion_tolerance > 0 && s.self_propulsion_tolerance < 0.5, "tolerance",
                  "a fraction of the thrust between 0 and 0.5", format_number(s.self_propulsion_tolerance));
      sp->require(s.self_propulsion_interval > 0, "update_interval_iterations", "a positive number of iterations",
                  std::to_string(s.self_propulsion_interval));
      if (const auto ft = sp->optional_number("flow_force_tolerance")) {
        s.self_propulsion_flow_force_tolerance = *ft;
        sp->require(*ft > 0 && *ft < 0.1, "flow_force_tolerance", "a relative force change between 0 and 0.1",
                    format_number(*ft));
      }
      sp->finish();
    }
    st.finish();
  }
  if (const auto* sn = r.raw("snapshots_s")) {
    if (!sn->is_array()) {
      r.error("snapshots_s", "an array of increasing times, s", json_excerpt(*sn));
    } else {
      for (const auto& x : *sn) {
        if (!x.is_number() || x.get<double>() < 0 || (!s.snapshots.empty() && x.get<double>() <= s.snapshots.back())) {
          r.error("snapshots_s", "increasing times >= 0, s", json_excerpt(*sn));
          break;
        }
        s.snapshots.push_back(x.get<double>());
      }
    }
  }
  s.run_up = r.quantity("run_up", Dimension::time);
  s.checkpoint_interval = r.integer("checkpoint_interval_steps");
  r.require(s.run_up >= 0, "run_up_s", "a run-up time >= 0", format_number(s.run_up));
  r.require(s.checkpoint_interval > 0, "checkpoint_interval_steps", "a positive number of steps",
            std::to_string(s.checkpoint_interval));
  r.finish();
  d.throw_if_any();
  const std::string case_path = resolve_relative(file, case_rel);
  require_file_reference(file, "/case", case_path, "a readable CFD case file (\"freerun\": \"cfd_case\")");
  s.flow_case = read_cfd_case(case_path);
  require_moving_body_case(case_path, s.flow_case);
  if (!s.flow_case.transient)
    throw InputError(case_path, "/schemes/ddt", "a transient scheme (euler or bdf2) for a free run", "\"steady\"");
  s.coupling.dt = s.flow_case.flow.dt;
  s.coupling.whole_steps = true;  // the PIMPLE step is constant (CfdFreeRunningFlow::fixed_step)
  if (!steady_rel.empty()) {
    const std::string sp = resolve_relative(file, steady_rel);
    require_file_reference(file, "/steady_start/case", sp, "a readable CFD case file (\"freerun\": \"cfd_case\")");
    s.steady_case = read_cfd_case(sp);
    require_moving_body_case(sp, s.steady_case);
    s.have_steady_start = true;
    if (s.steady_case.transient)
      throw InputError(sp, "/schemes/ddt", "\"steady\" for the steady start of a free run", "a transient scheme");
  }
  std::string err;
  if (!s.coupling.IsValid(&err)) throw InputError(file, "/coupling", "valid coupling settings", err);
  const double n_run_up = s.run_up / s.coupling.dt;
  if (std::abs(n_run_up - std::round(n_run_up)) > 1e-9 * std::max(1.0, n_run_up))
    throw InputError(file, "/run_up_s", "a whole number of time steps of " + format_number(s.coupling.dt) + " s",
                     format_number(s.run_up) + " s");
  s.resolved = j;
  s.resolved["case"] = s.flow_case.resolved;
  s.resolved["case_file"] = case_path;
  if (s.have_steady_start) {
    s.resolved["steady_start"]["resolved"] = s.steady_case.resolved;
    s.resolved["steady_start"]["case_file"] = s.steady_case.file;
  }
  return s;
}

void use_generated_mesh(CfdFreeRunSettings& s, const std::string& spec, const std::string& level,
                        const std::string& where_file, const std::string& where_path) {
  if (!fs::is_regular_file(spec))
    throw InputError(where_file, where_path, "a body-of-revolution mesh spec (\"freerun\": \"cfd_mesh\")",
                     "\"" + spec + "\": no such file");
  const RevolutionMeshSpec r = read_revolution_mesh_spec(spec);
  (void)at_level(r, mesh_level_from_string(level, spec));
  auto apply = [&](CfdCase& c, nlohmann::json& resolved) {
    if (c.mesh_kind != "generate")
      throw InputError(where_file, where_path,
                       "a flow case that generates its mesh (" + c.file + " /mesh/kind is \"" + c.mesh_kind +
                           "\": the mesh is imported, so the case names it)",
                       "a mesh spec");
    c.mesh_path = spec;
    c.mesh_level = level;
    resolved["mesh"] = {{"kind", "generate"}, {"path", spec}, {"level", level}};
  };
  apply(s.flow_case, s.flow_case.resolved);
  s.resolved["case"] = s.flow_case.resolved;
  if (s.have_steady_start) {
    apply(s.steady_case, s.steady_case.resolved);
    s.resolved["steady_start"]["resolved"] = s.steady_case.resolved;
  }
  s.resolved["mesh_override"] = {{"spec", spec}, {"level", level}};
}

std::vector<std::string> free_run_input_files(const CfdFreeRunSettings& s) {
  std::vector<std::string> f = {s.file, s.flow_case.file, s.flow_case.mesh_path};
  if (s.have_steady_start) {
    f.push_back(s.steady_case.file);
    if (s.steady_case.mesh_path != s.flow_case.mesh_path) f.push_back(s.steady_case.mesh_path);
  }
  return f;
}

void check_cfd_free_run(const CfdFreeRunSettings& s, const Vehicle& v, const Manoeuvre& m) {
  Diagnostics diag;
  check_manoeuvre_against_vehicle(m, v, diag);
  diag.throw_if_any();
  if (!v.planes.planes.empty() && !s.have_planes)
    throw InputError(s.file, "/planes", "the section model of the actuator-surface planes (" + v.name + " has " +
                                            std::to_string(v.planes.planes.size()) + " control planes)",
                     "none");
  if (v.sail && !s.resolved.contains("sail"))
    throw InputError(s.file, "/sail", "whether the CFD carries " + v.name + "'s sail: {\"carried\": true, \"thickness_m\", \"strips\"} or {\"carried\": false}",
                     "none");
  if (!s.snapshots.empty() && s.snapshots.back() > m.duration)
    throw InputError(s.file, "/snapshots_s", "times within the manoeuvre's duration (" + format_number(m.duration) + " s)",
                     format_number(s.snapshots.back()) + " s");
  if (m.propulsion.mode == PropulsionMode::rpm_for_speed) {
    if (!s.have_steady_start || !s.have_self_propulsion)
      throw InputError(s.file, s.have_steady_start ? "/steady_start/self_propulsion" : "/steady_start",
                       "a steady start with a self-propulsion search ({\"case\", \"self_propulsion\": {\"tolerance\", "
                       "\"update_interval_iterations\"}}) for the \"rpm_for_speed\" of " + m.file,
                       "none");
    if (!v.propeller || !v.propeller->curves)
      throw InputError(m.file, "/propulsion/mode", "a propulsion " + v.name + " can fly (it has no propeller with curves)",
                       "\"rpm_for_speed\"");
  }
}

namespace {

void write_atomic(const std::string& path, const std::function<void(std::ostream&)>& f, bool binary) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream o(tmp, binary ? std::ios::binary : std::ios::out);
    f(o);
    if (!o) throw std::runtime_error("cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

}  // namespace

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SelfPropulsionPoint, rps, thrust_N, torque_Nm, J, net_X_N, updates)

namespace {

std::string snapshot_file(double t) { return "snapshots/t" + format_number(t) + "s.vtk"; }

std::string force_header(const std::vector<std::string>& planes, const std::vector<std::string>& patches) {
  std::string h = "step,t_s,subiterations,residual,disk_thrust_N,disk_torque_Nm,disk_J";
  for (const auto& p : planes)
    for (const char* c : {"X_N", "Y_N", "Z_N", "K_Nm", "M_Nm", "N_Nm", "alpha_deg"}) h += "," + p + "_" + c;
  for (const auto& p : patches)
    for (const char* c : {"X_N", "Y_N", "Z_N", "K_Nm", "M_Nm", "N_Nm", "X_pressure_N", "X_viscous_N"})
      h += "," + p + "_" + c;
  return h;
}

}  // namespace

CfdFreeRunSummary run_cfd_free_run(const CfdFreeRunSettings& s, const Vehicle& v, const Manoeuvre& m,
                                   const CfdFreeRunOptions& o) {
  const auto t_wall0 = std::chrono::steady_clock::now();
  check_cfd_free_run(s, v, m);
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const CfdCase& c = s.flow_case;
  const Vec3 origin_M = c.mesh_axes == "x_aft" ? Vec3(v.nose_x, 0, 0) : Vec3::Zero();
  const bool self_propelled = m.propulsion.mode == PropulsionMode::rpm_for_speed;
  // rpm_for_speed: the rpm comes from the steady start's self-propulsion search; until then
  // (and as its first guess) the rpm of J = 0.8 at the initial speed and wake fraction
  Manoeuvre m_fixed = m;
  if (self_propelled) {
    m_fixed.propulsion.mode = PropulsionMode::fixed_rpm;
    m_fixed.propulsion.rps = m.initial_speed * (1.0 - v.propeller->wake_fraction) / (0.8 * v.propeller->diameter);
  }
  auto propulsion_at = [&](double rps) {
    Manoeuvre mf = m_fixed;
    if (self_propelled) mf.propulsion.rps = rps;
    PropulsionModel p = resolve_propulsion(v, mf, {});
    if (self_propelled)
      p.self_propulsion_J = m.initial_speed * (1.0 - v.propeller->wake_fraction) / (rps * v.propeller->diameter);
    return p;
  };
  PropulsionModel prop = propulsion_at(m_fixed.propulsion.rps);
  // a turning propeller is an actuator disk in the flow; a prescribed thrust a body force
  const bool disk = prop.rps > 0 && m.propulsion.mode != PropulsionMode::thrust;
  CfdFreeRunningFlow flow(c, origin_M, v, disk);
  if (s.have_planes) flow.attach_planes(v, s.planes);
  flow.set_progress(!o.quiet);
  // the coupling; rebuilt with the self-propulsion rpm once the steady start has found it
  std::optional<CoupledStepper> stepper;
  stepper.emplace(v, m, prop, s.coupling);
  fs::create_directories(o.output_dir);
  const std::string ckp_json = o.output_dir + "/checkpoint.json", ckp_bin = o.output_dir + "/checkpoint.bin";
  const std::string forces_csv = o.output_dir + "/forces.csv";
  const int run_up_steps = static_cast<int>(std::lround(s.run_up / s.coupling.dt));

  std::vector<std::string> patch_names = c.force_patches;
  std::optional<SelfPropulsionPoint> self_point;
  int start_step = 0;
  nlohmann::json restarted_with;
  if (o.restart && fs::exists(ckp_json) && fs::exists(ckp_bin)) {
    const nlohmann::json j = load_json_file(ckp_json);
    // the coupling controls (tolerance, sub-iterations, relaxation, M_est) and the
    // checkpoint interval may change on a restart, e.g. after a "not converged" stop; the
    // flow case, start, vehicle and manoeuvre may not
    auto fixed = [](nlohmann::json x) {
      x.erase("coupling");
      x.erase("checkpoint_interval_steps");
      x.erase("note");
      return x;
    };
    const nlohmann::json old_settings = j.value("settings", nlohmann::json::object());
    if (fixed(old_settings) != fixed(s.resolved) || j.value("manoeuvre", nlohmann::json()) != m.resolved ||
        j.value("vehicle", nlohmann::json()) != v.resolved)
      throw InputError(ckp_json, "", "a checkpoint of this vehicle, manoeuvre, flow case and start",
                       "one written for different inputs (delete " + o.output_dir + " to start afresh)");
    if (old_settings.value("coupling", nlohmann::json()) != s.resolved.value("coupling", nlohmann::json()) && !o.quiet)
      std::printf("  restart with changed coupling settings (the steps before the restart keep the old ones)\n");
    restarted_with = old_settings.value("coupling", nlohmann::json());
    if (self_propelled) {  // the rpm the search found before the checkpoint
      if (!j.contains("self_propulsion"))
        throw InputError(ckp_json, "/self_propulsion", "the self-propulsion point of the run (rpm_for_speed)", "none");
      self_point = j.at("self_propulsion").get<SelfPropulsionPoint>();
      prop = propulsion_at(self_point->rps);
      stepper.emplace(v, m, prop, s.coupling);
    }
    stepper->restore(j.at("stepper"));
    std::ifstream in(ckp_bin, std::ios::binary);
    flow.read_checkpoint(in, ckp_bin);
    start_step = j.at("steps").get<int>();
    // keep the force rows up to the checkpoint
    std::ifstream fin(forces_csv);
    std::vector<std::string> keep;
    std::string line;
    while (std::getline(fin, line))
      if (keep.empty() || std::stoi(line.substr(0, line.find(','))) <= start_step) keep.push_back(line);
    std::ofstream fout(forces_csv);
    for (const auto& l : keep) fout << l << '\n';
  } else {
    stepper->start();
    if (s.have_steady_start && self_propelled) {
      SelfPropulsionSearch search{m_fixed.propulsion.rps, s.self_propulsion_tolerance, s.self_propulsion_interval,
                                  s.self_propulsion_flow_force_tolerance};
      const int its = flow.start_steady(0.0, stepper->state().nu, run_up_steps, s.steady_case, &search);
      self_point = *flow.report().self_propulsion;
      prop = propulsion_at(search.rps);
      stepper.emplace(v, m, prop, s.coupling);
      stepper->start();
      if (!o.quiet)
        std::printf("  steady start: %d SIMPLE iterations; self-propulsion at %s m/s: %.3f rpm, thrust %.5g N, J %.4f "
                    "(net X %.3g N after %d rpm updates)\n",
                    its, format_number(m.initial_speed).c_str(), 60 * search.rps, self_point->thrust_N, self_point->J,
                    self_point->net_X_N, self_point->updates);
    } else if (s.have_steady_start) {
      const int its = flow.start_steady(0.0, stepper->state().nu, run_up_steps, s.steady_case);
      if (!o.quiet) std::printf("  steady start: %d SIMPLE iterations\n", its);
    } else {
      flow.start(0.0, stepper->state().nu, run_up_steps);
    }
    std::ofstream(forces_csv) << force_header(flow.report().plane_names, patch_names) << '\n';
  }
  std::ofstream forces(forces_csv, std::ios::app);
  forces.precision(10);

  auto checkpoint = [&](int steps) {
    nlohmann::json j;
    j["freerun_version"] = version();
    j["settings"] = s.resolved;
    j["manoeuvre"] = m.resolved;
    j["vehicle"] = v.resolved;
    j["steps"] = steps;
    j["stepper"] = stepper->checkpoint();
    if (self_point) j["self_propulsion"] = *self_point;
    forces.flush();
    write_atomic(ckp_bin, [&](std::ostream& out) { flow.write_checkpoint(out); }, true);
    write_atomic(ckp_json, [&](std::ostream& out) { out << j.dump(1) << '\n'; }, false);
  };

  CfdFreeRunSummary sum;
  const double T = m.duration;
  if (!o.quiet)
    std::printf("cfd free run: %s, %s on %d cells, dt %s s, %s%s\n", v.name.c_str(), m.name.c_str(), flow.n_cells(),
                format_number(s.coupling.dt).c_str(), o.restart && start_step > 0 ? "resumed at step " : "run-up ",
                (o.restart && start_step > 0 ? std::to_string(start_step) : format_number(s.run_up) + " s").c_str());
  int step = start_step;
  std::size_t next_snapshot = 0;
  while (next_snapshot < s.snapshots.size() && s.snapshots[next_snapshot] < stepper->time() - 1e-9 * s.coupling.dt)
    ++next_snapshot;
  const auto t_loop0 = std::chrono::steady_clock::now();
  while (!stepper->finished()) {
    if (o.stop_after_steps >= 0 && step - start_step >= o.stop_after_steps) {
      checkpoint(step);
      break;
    }
    const StepReport rep = stepper->step(flow);
    sum.last = rep;
    if (rep.status != StepStatus::ok) {
      checkpoint(step);  // the last good state
      break;
    }
    ++step;
    forces << step << ',' << stepper->time() << ',' << rep.subiterations << ',' << rep.residual << ','
           << flow.report().thrust_N << ',' << flow.report().torque_Nm << ',' << flow.report().J;
    for (const auto& l : flow.report().plane_loads)
      forces << ',' << l.force.x() << ',' << l.force.y() << ',' << l.force.z() << ',' << l.moment.x() << ',' << l.moment.y()
             << ',' << l.moment.z() << ',' << to_deg(l.mean_alpha);
    for (const auto& pf : flow.report().forces) {
      const Vec3 F = pf.total_N(), M = pf.total_moment_Nm();
      forces << ',' << F.x() << ',' << F.y() << ',' << F.z() << ',' << M.x() << ',' << M.y() << ',' << M.z() << ','
             << pf.pressure_N.x() << ',' << pf.viscous_N.x();
    }
    forces << '\n';
    // a snapshot at the first step end at or after its time (those passed before a
    // restart were written before it)
    while (next_snapshot < s.snapshots.size() && stepper->time() >= s.snapshots[next_snapshot] - 1e-9 * s.coupling.dt) {
      fs::create_directories(o.output_dir + "/snapshots");
      flow.write_vtk(o.output_dir + "/" + snapshot_file(s.snapshots[next_snapshot]));
      if (!o.quiet) std::printf("  snapshot at t = %.3f s: %s\n", stepper->time(), snapshot_file(s.snapshots[next_snapshot]).c_str());
      ++next_snapshot;
    }
    if (step % s.checkpoint_interval == 0) checkpoint(step);
    if (!o.quiet && (step % 10 == 0 || stepper->finished())) {
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_loop0).count();
      const double done = (step - start_step) * s.coupling.dt;  // simulated by this process
      const double left = done > 0 ? el / done * (T - stepper->time()) : 0.0;
      std::printf("  t = %7.3f of %g s  u = %.5f m/s  heading %.2f deg  depth %.4f m  sub-its %d  left %.0f s\n",
                  stepper->time(), T, stepper->state().nu(0), to_deg(stepper->state().euler().psi), stepper->state().p_N.z(),
                  rep.subiterations, left);
      std::fflush(stdout);
    }
  }
  sum.steps = step;
  sum.self_propulsion = self_point;
  sum.finished = stepper->finished();
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall0).count();
  if (!sum.finished) return sum;

  checkpoint(step);
  Trajectory tr = stepper->trajectory();
  tr.plane_names.clear();
  for (const auto& p : v.planes.planes) tr.plane_names.push_back(p.name);
  nlohmann::json meta;
  meta["producer"] = "freerun cfd (URANS free run, coupled PIMPLE)";
  meta["freerun_version"] = version();
  meta["vehicle"] = v.resolved;
  meta["manoeuvre"] = m.resolved;
  meta["settings"] = s.resolved;
  meta["mesh_cells"] = flow.n_cells();
  if (!restarted_with.is_null() && restarted_with != s.resolved.value("coupling", nlohmann::json()))
    meta["coupling_before_restart"] = restarted_with;
  if (self_point) meta["self_propulsion"] = *self_point;
  meta["coupling_steps"] = step;
  meta["pimple_steps"] = flow.report().pimple_steps;
  tr.metadata = meta;
  sum.metrics = compute_metrics(tr, metrics_request(m, v.reference_length));
  write_trajectory_csv(o.output_dir + "/trajectory.csv", tr);
  nlohmann::json side = meta;
  side["columns"] = trajectory_columns(tr.plane_names);
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : tr.events) ev.push_back({{"t_s", e.t}, {"kind", e.kind}});
  side["events"] = ev;
  nlohmann::json snaps = nlohmann::json::array();
  for (double t : s.snapshots)
    snaps.push_back({{"requested_s", t}, {"time_s", std::ceil(t / s.coupling.dt - 1e-9) * s.coupling.dt},
                     {"file", snapshot_file(t)}});
  side["snapshots"] = snaps;
  side["wall_time_s"] = sum.wall_time_s;
  write_json_atomic(o.output_dir + "/trajectory.json", side);
  nlohmann::json mj = sum.metrics;
  mj["freerun_version"] = version();
  mj["manoeuvre"] = m.name;
  mj["vehicle"] = v.name;
  mj["producer"] = meta["producer"];
  write_json_atomic(o.output_dir + "/metrics.json", mj);
  return sum;
}

}  // namespace freerun::cfd
