#include "cfd/drivers/captive_runner.hpp"
#include "freerun/input_files.hpp"

#include "cfd/drivers/binary_io.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "cfd/drivers/cfd_run.hpp"
#include "cfd/numerics/forces.hpp"
#include "cfd/mesh/revolution_mesher.hpp"
#include "freerun/content_hash.hpp"
#include "freerun/json_input.hpp"
#include "freerun/propulsion.hpp"
#include "freerun/stages.hpp"
#include "freerun/vehicle.hpp"
#include "freerun/version.hpp"
#include "identification/captive_record.hpp"

namespace freerun::cfd {

namespace fs = std::filesystem;
using identification::CaptiveProgramme;
using identification::CaptiveRecord;
using identification::CaptiveRun;
using identification::PrescribedMotion;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint64_t kMagic = 0x6672656563617031ull;  // "freecap1"

using binary::get;
using binary::put;
void put_string(std::ostream& o, const std::string& s) {
  std::vector<char> v(s.begin(), s.end());
  put(o, v);
}
bool get_string(std::istream& in, std::string& s) {
  std::vector<char> v;
  if (!get(in, v)) return false;
  s.assign(v.begin(), v.end());
  return true;
}

/// One row of a run's history: time (or iteration), wrench in body axes, largest residual.
struct HistoryRow {
  double t = 0;
  double tau[6] = {0, 0, 0, 0, 0, 0};
  double residual = 0;
};

struct RunState {
  FlowState* st = nullptr;
  SstModel* sst = nullptr;
  std::vector<HistoryRow>* history = nullptr;
  std::vector<double>* plane_history = nullptr;  ///< per row and plane: force (3), moment (3), mean alpha
};
constexpr int kPlaneColumns = 7;

void write_checkpoint(const std::string& path, const std::string& key, const RunState& s) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out.write(reinterpret_cast<const char*>(&kMagic), sizeof kMagic);
    put_string(out, key);
    const FlowState& st = *s.st;
    const std::int64_t counters[2] = {st.iteration, st.time_step};
    out.write(reinterpret_cast<const char*>(counters), sizeof counters);
    out.write(reinterpret_cast<const char*>(&st.time), sizeof st.time);
    put(out, st.U.c);
    put(out, st.p.c);
    put(out, st.phi);
    put(out, st.U_old);
    put(out, st.U_old_old);
    put(out, st.phi_old);
    put(out, st.phi_old_old);
    if (s.sst) {
      put(out, s.sst->k().c);
      put(out, s.sst->omega().c);
      put(out, s.sst->nut());
    }
    put(out, *s.history);
    put(out, *s.plane_history);
  }
  fs::rename(tmp, path);
}

/// Load a checkpoint of this key; false if absent, of another key or unreadable.
bool read_checkpoint(const std::string& path, const std::string& key, const Mesh& m, RunState& s) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::uint64_t magic = 0;
  in.read(reinterpret_cast<char*>(&magic), sizeof magic);
  std::string k;
  if (!in || magic != kMagic || !get_string(in, k) || k != key) return false;
  FlowState& st = *s.st;
  std::int64_t counters[2] = {0, 0};
  in.read(reinterpret_cast<char*>(counters), sizeof counters);
  in.read(reinterpret_cast<char*>(&st.time), sizeof st.time);
  bool ok = static_cast<bool>(in) && get(in, st.U.c) && get(in, st.p.c) && get(in, st.phi) && get(in, st.U_old) &&
            get(in, st.U_old_old) && get(in, st.phi_old) && get(in, st.phi_old_old);
  ok = ok && st.U.c.size() == static_cast<std::size_t>(m.n_cells) && st.phi.size() == static_cast<std::size_t>(m.n_faces());
  if (ok && s.sst) {
    std::vector<double> nut;
    ok = get(in, s.sst->k().c) && get(in, s.sst->omega().c) && get(in, nut);
    if (ok) s.sst->set_nut(nut);
  }
  ok = ok && get(in, *s.history) && get(in, *s.plane_history);
  st.iteration = static_cast<int>(counters[0]);
  st.time_step = static_cast<int>(counters[1]);
  return ok;
}

std::string sidecar_key(const std::string& sidecar) {
  try {
    std::ifstream in(sidecar);
    if (!in) return "";
    const auto j = nlohmann::json::parse(in);
    return j.at("producer").at("settings_key").get<std::string>();
  } catch (const std::exception&) {
    return "";
  }
}

/// First-harmonic amplitude of each channel over each whole recorded cycle (uniform steps).
nlohmann::json cycle_amplitudes(const std::vector<HistoryRow>& h, const CaptiveRun& run, double dt) {
  nlohmann::json out = nlohmann::json::object();
  const double T = run.period();
  const int n_per = static_cast<int>(std::llround(T / dt));
  const int first = static_cast<int>(std::llround(run.settle / dt));  // history index of t = settle is first - 1
  std::vector<std::array<double, 6>> amp;
  for (int c0 = first; c0 + n_per <= static_cast<int>(h.size()); c0 += n_per) {
    std::array<double, 6> a{};
    for (int ch = 0; ch < 6; ++ch) {
      double sc = 0, ss = 0;
      for (int i = 0; i < n_per; ++i) {
        const HistoryRow& r = h[c0 + i];
        sc += r.tau[ch] * std::cos(run.omega() * r.t);
        ss += r.tau[ch] * std::sin(run.omega() * r.t);
      }
      a[ch] = 2.0 / n_per * std::hypot(sc, ss);
    }
    amp.push_back(a);
  }
  const char* names[6] = {"X", "Y", "Z", "K", "M", "N"};
  double worst = 0, scale_F = 1e-300, scale_M = 1e-300;
  for (const auto& a : amp) {
    scale_F = std::max({scale_F, a[0], a[1], a[2]});
    scale_M = std::max({scale_M, a[3], a[4], a[5]});
  }
  for (int ch = 0; ch < 6; ++ch) {
    std::vector<double> v;
    for (const auto& a : amp) v.push_back(a[ch]);
    out["first_harmonic_amplitude_per_cycle"][std::string(names[ch]) + (ch < 3 ? "_N" : "_Nm")] = v;
    if (amp.size() >= 2) {
      const double last = v.back(), prev = v[v.size() - 2];
      const double scale = ch < 3 ? scale_F : scale_M;
      // channels that carry at least 10 % of the largest amplitude of their kind
      if (std::max(last, prev) > 0.1 * scale) worst = std::max(worst, std::abs(last - prev) / std::max(last, 1e-300));
    }
  }
  out["cycles"] = amp.size();
  out["last_two_cycles_max_relative_change"] = amp.size() >= 2 ? nlohmann::json(worst) : nlohmann::json(nullptr);
  return out;
}

struct Context {
  const CaptiveProgramme* prog = nullptr;
  const CaptiveCfdSettings* settings = nullptr;
  const CaptiveRunOptions* options = nullptr;
  const Mesh* mesh = nullptr;
  const FvMesh* fm = nullptr;
  std::string mesh_hash;
  Eigen::Matrix3d R_BM;
  Vec3 x_ref_M;
  std::vector<int> force_patches;
  std::mutex* io = nullptr;
};

std::string run_key(const Context& ctx, const CaptiveRun& run) {
  nlohmann::json k;
  k["case"] = ctx.settings->flow_case.resolved;
  k["mesh"] = ctx.mesh_hash;
  k["pmm"] = ctx.settings->resolved.value("pmm", nlohmann::json());
  k["planes"] = ctx.settings->resolved.value("planes", nlohmann::json());
  k["propeller"] = ctx.settings->resolved.value("propeller", nlohmann::json());
  k["run"] = identification::test_entry(run);
  k["sample_interval_s"] = run.sample_interval;
  k["reference"] = {ctx.prog->reference_length, ctx.prog->density, ctx.prog->reference_point.aft_of_nose,
                    ctx.prog->reference_point.y, ctx.prog->reference_point.z};
  return json_hash(k);
}

CaptiveRunReport run_one(const Context& ctx, const CaptiveRun& run) {
  const auto t0 = std::chrono::steady_clock::now();
  const CaptiveRunOptions& o = *ctx.options;
  CaptiveRunReport rep;
  rep.name = run.name;
  const std::string key = run_key(ctx, run);
  const std::string sidecar = (fs::path(o.output_dir) / (run.name + ".json")).string();
  if (fs::exists(sidecar) && sidecar_key(sidecar) == key) {
    rep.status = CaptiveRunStatus::skipped;
    rep.message = "record up to date";
    rep.record = sidecar;
    return rep;
  }
  const fs::path work = fs::path(o.output_dir) / "runs" / run.name;
  fs::create_directories(work);
  const std::string ckp = (work / "checkpoint.bin").string();

  const Mesh& mesh = *ctx.mesh;
  const FvMesh& fm = *ctx.fm;
  const bool pmm = identification::is_pmm(run.type);
  CfdCase c = ctx.settings->flow_case;
  c.speed = run.speed;
  const CaptivePmmNumerics& pn = ctx.settings->pmm;
  double dt = 0;
  int last = c.iterations;
  if (pmm) {
    dt = run.period() / pn.steps_per_period;
    c.flow.ddt = pn.ddt;
    c.flow.dt = dt;
    c.flow.outer_correctors = pn.outer_correctors;
    c.flow.pressure_correctors = pn.pressure_correctors;
    c.flow.alpha_U = pn.alpha_U;
    c.flow.alpha_p = pn.alpha_p;
    c.alpha_turbulence = pn.alpha_turbulence;
    c.transient = true;
    // through the end of the last recorded period (the last sample is one interval earlier)
    const double t_end = std::max(run.settle + run.duration, (run.sample_count() - 1) * run.sample_interval);
    last = static_cast<int>(std::ceil(t_end / dt - 1e-9));
  } else {
    c.flow.ddt = DdtScheme::steady;
    c.transient = false;
  }
  CaseFields F = make_case_fields(c, fm, true);
  FlowState& st = F.state;
  IncompressibleFlow flow(fm, c.flow, *F.turbulence);
  const Eigen::Matrix3d R_BM = ctx.R_BM;
  const Vec3 x_ref = ctx.x_ref_M;
  FunctionFrameMotion frame([&run, R_BM, x_ref](double t) {
    return frame_of_motion(identification::prescribed_motion(run, t), R_BM, x_ref);
  });
  flow.set_frame(&frame, F.walls);
  // control planes as actuator surfaces, posed in the mesh: x_M = R_MB x_B + x_ref
  std::unique_ptr<ActuatorSurfaces> planes;
  const auto& cplanes = ctx.settings->planes;
  if (!cplanes.empty()) {
    std::vector<LiftingPlane> lp;
    for (const auto& cp : cplanes) lp.push_back(cp.plane);
    planes = std::make_unique<ActuatorSurfaces>(lp, c.rho);
    planes->locate(mesh, BodyPose{R_BM.transpose(), x_ref});
    flow.add_source(planes.get());
  }
  // the propeller, posed in the mesh
  std::unique_ptr<ActuatorDisk> disk;
  const auto& cprop = ctx.settings->propeller;
  double prop_J = 0;
  if (cprop) {
    ActuatorDiskGeometry g = cprop->disk;
    g.centre = R_BM.transpose() * cprop->disk.centre + x_ref;
    g.axis = R_BM.transpose() * Vec3::UnitX();
    disk = std::make_unique<ActuatorDisk>(mesh, g, c.rho);
    flow.add_source(disk.get());
  }
  auto update_propeller = [&](double t) {
    if (!disk) return;
    const FrameState fr = frame.at(t);
    const double VA = disk->inflow_speed(mesh, st.U.c, [&fr](const Vec3& x) { return fr.velocity_at(x); });
    prop_J = disk->set_load_from_curves(*cprop->curves, cprop->diameter, cprop->rpm / 60.0, VA);
  };
  auto update_planes = [&](double t) {
    if (!planes) return;
    const PrescribedMotion m = identification::prescribed_motion(run, t);
    std::vector<double> delta;
    for (const auto& cp : cplanes) delta.push_back(cp.rudder * m.delta_r + cp.sternplane * m.delta_s + cp.sailplane * m.delta_b);
    planes->set_deflections(delta);
    const FrameState fr = frame.at(t);
    planes->update(mesh, st.U.c, [&fr](const Vec3& x) { return fr.velocity_at(x); });
  };
  std::vector<HistoryRow> history;
  std::vector<double> plane_history;
  RunState rs{&st, F.sst, &history, &plane_history};
  if (read_checkpoint(ckp, key, mesh, rs)) rep.resumed = true;
  else history.clear(), plane_history.clear(), st.iteration = 0, st.time_step = 0, st.time = 0;
  flow.initialise(st);
  if (rep.resumed && F.sst) F.sst->refresh_boundaries(st);
  if (!rep.resumed && c.initial_field == "potential") {
    // potential start (the flow of an impulsive start) in the frame-relative velocity
    // U - u_frame, where the far field moves at -u_frame and the vehicle's walls are at rest
    flow.potential_initialise_in_frame(st, 3);
  }

  ForceReference ref;
  ref.rho = c.rho;
  ref.speed = run.speed;
  ref.area = c.reference_area;
  ref.length = c.reference_length;
  ref.point = x_ref;
  ref.R_BM = R_BM;
  auto wrench = [&](const FrameState& fr) {
    const auto nueff = F.turbulence->nu_eff_faces();
    Vec3 Fb = Vec3::Zero(), Mb = Vec3::Zero();
    for (int p : ctx.force_patches) {
      const bool moving = std::find(F.walls.begin(), F.walls.end(), p) != F.walls.end();
      const PatchForces pf = patch_forces(fm, st, nueff, p, ref, moving ? &fr : nullptr);
      Fb += pf.total_N();
      Mb += pf.total_moment_Nm();
    }
    if (planes)
      for (const auto& l : planes->loads()) Fb += l.force, Mb += l.moment;
    if (disk) {
      // thrust along body +x at the disk centre, torque reaction about the axis
      const Vec3 T = disk->thrust() * Vec3::UnitX();
      Fb += T;
      Mb += cprop->disk.centre.cross(T) - cprop->disk.rotation_sign * disk->torque() * Vec3::UnitX();
    }
    return std::pair{Fb, Mb};
  };
  auto say = [&](const std::string& s) {
    if (o.quiet) return;
    std::lock_guard<std::mutex> lock(*ctx.io);
    std::printf("%s\n", s.c_str());
    std::fflush(stdout);
  };
  char buf[512];
  std::snprintf(buf, sizeof buf, "  %s: %s %s, %s", run.name.c_str(), rep.resumed ? "resumed at" : "starting",
                pmm ? ("step " + std::to_string(st.time_step) + " of " + std::to_string(last)).c_str()
                    : ("iteration " + std::to_string(st.iteration)).c_str(),
                pmm ? ("PIMPLE dt " + format_number(dt) + " s").c_str() : "steady SIMPLE");
  say(buf);
  if (planes) {
    // the cell centres in each plane's undeflected strips (every strip holds at least one,
    // or locate() refused the plane)
    std::string line = "  " + run.name + ": actuator strips, cell centres per strip (min-max):";
    for (std::size_t k = 0; k < planes->planes().size(); ++k) {
      int lo = std::numeric_limits<int>::max(), hi = 0, n = 0;
      for (const auto& ss : planes->strip_samples())
        if (ss.plane == static_cast<int>(k)) lo = std::min(lo, ss.cells), hi = std::max(hi, ss.cells), ++n;
      line += " " + planes->planes()[k].name + " " + std::to_string(n) + " strips " + std::to_string(lo) + "-" + std::to_string(hi);
    }
    say(line);
  }

  const double umax = 100 * std::max(run.speed, 1e-12);
  auto diverged_cell = [&]() {
    for (int cc = 0; cc < mesh.n_cells; ++cc)
      if (!std::isfinite(st.U.c[cc].squaredNorm()) || st.U.c[cc].norm() > umax || !std::isfinite(st.p.c[cc])) return cc;
    return -1;
  };
  auto fail = [&](const std::string& message, int iterations) {
    rep.status = CaptiveRunStatus::failed;
    rep.message = message;
    rep.iterations = iterations;
    rep.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rep;
  };
  // Steady start of a PMM run: the time steps begin from the steady flow of the motion at
  // t = 0 (u = U and the oscillating velocity at its amplitude; every PMM acceleration is
  // zero at t = 0), solved by SIMPLE with the case's steady numerics in the frame frozen
  // at t = 0, instead of from the impulsive start of the initial field.
  int steady_start_done = 0;
  std::string steady_start_result;
  nlohmann::json steady_start_wrench;
  if (pmm && !rep.resumed && pn.steady_start_iterations > 0) {
    const CfdCase& cs = ctx.settings->flow_case;  // the steady numerics of the static runs
    FlowSettings fs_steady = cs.flow;
    fs_steady.ddt = DdtScheme::steady;
    IncompressibleFlow steady(fm, fs_steady, *F.turbulence);
    FunctionFrameMotion frozen([&frame](double) { return frame.at(0.0); });
    steady.set_frame(&frozen, F.walls);
    if (planes) steady.add_source(planes.get());
    if (disk) steady.add_source(disk.get());
    if (F.sst) F.sst->set_relaxation(cs.alpha_turbulence);
    steady.initialise(st);
    say("  " + run.name + ": steady start, SIMPLE at the motion of t = 0");
    steady_start_result = "stopped at the iteration limit";
    for (int it = 1; it <= pn.steady_start_iterations; ++it) {
      update_planes(0.0);
      update_propeller(0.0);
      const IterationResiduals r = steady.simple_iteration(st);
      steady_start_done = it;
      if (const int cc = diverged_cell(); cc >= 0) {
        std::ostringstream msg;
        msg << "diverged in the steady start at iteration " << it << " in cell " << cc << " at (" << mesh.C[cc].x() << ", "
            << mesh.C[cc].y() << ", " << mesh.C[cc].z() << ") m, |U| = " << st.U.c[cc].norm() << " m/s; no record written";
        return fail(msg.str(), 0);
      }
      double rmax = std::max(r.U.maxCoeff(), r.p);
      for (const auto& [n, v] : r.turbulence) rmax = std::max(rmax, v);
      if (!o.quiet && c.progress_interval > 0 && it % c.progress_interval == 0) {
        std::snprintf(buf, sizeof buf, "  %s: steady start iteration %d/%d  residual %.2e", run.name.c_str(), it,
                      pn.steady_start_iterations, rmax);
        say(buf);
      }
      if (rmax < cs.residual_tolerance) {
        steady_start_result = "residuals below " + format_number(cs.residual_tolerance);
        break;
      }
    }
    const auto [Fs, Ms] = wrench(frame.at(0.0));
    steady_start_wrench = {Fs.x(), Fs.y(), Fs.z(), Ms.x(), Ms.y(), Ms.z()};
    if (F.sst) F.sst->set_relaxation(c.alpha_turbulence);
    st.iteration = 0;
    flow.initialise(st);
  }
  std::string converged_by;
  IterationResiduals last_res;
  int done_here = 0;
  const int start = pmm ? st.time_step : st.iteration;
  for (int it = start + 1; it <= last; ++it) {
    if (o.stop_after >= 0 && done_here >= o.stop_after) {
      write_checkpoint(ckp, key, rs);
      rep.status = CaptiveRunStatus::stopped;
      rep.message = "stopped after " + std::to_string(done_here) + (pmm ? " steps" : " iterations") + ", checkpoint " + ckp;
      rep.iterations = it - 1;
      rep.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return rep;
    }
    update_planes(pmm ? st.time + dt : 0.0);
    update_propeller(pmm ? st.time + dt : 0.0);
    last_res = pmm ? flow.pimple_step(st) : flow.simple_iteration(st);
    ++done_here;
    if (const int cc = diverged_cell(); cc >= 0) {
      std::ostringstream msg;
      msg << "diverged at " << (pmm ? "step " : "iteration ") << it << " (t = " << st.time << " s) in cell " << cc
          << " at (" << mesh.C[cc].x() << ", " << mesh.C[cc].y() << ", " << mesh.C[cc].z() << ") m, |U| = " << st.U.c[cc].norm()
          << " m/s; no record written";
      return fail(msg.str(), it);
    }
    const FrameState fr = frame.at(st.time);
    const auto [Fb, Mb] = wrench(fr);
    HistoryRow row;
    row.t = pmm ? st.time : it;
    for (int i = 0; i < 3; ++i) row.tau[i] = Fb[i], row.tau[3 + i] = Mb[i];
    double rmax = std::max(last_res.U.maxCoeff(), last_res.p);
    for (const auto& [n, v] : last_res.turbulence) rmax = std::max(rmax, v);
    row.residual = rmax;
    history.push_back(row);
    if (planes)
      for (const auto& l : planes->loads()) {
        for (int i = 0; i < 3; ++i) plane_history.push_back(l.force[i]);
        for (int i = 0; i < 3; ++i) plane_history.push_back(l.moment[i]);
        plane_history.push_back(l.mean_alpha);
      }
    if (c.checkpoint_interval > 0 && it % c.checkpoint_interval == 0) write_checkpoint(ckp, key, rs);
    if (!o.quiet && c.progress_interval > 0 && it % c.progress_interval == 0) {
      std::snprintf(buf, sizeof buf, "  %s: %s %d/%d  residual %.2e  X %.4g Y %.4g Z %.4g N  K %.4g M %.4g N %.4g N m",
                    run.name.c_str(), pmm ? "step" : "iteration", it, last, rmax, Fb.x(), Fb.y(), Fb.z(), Mb.x(), Mb.y(),
                    Mb.z());
      say(buf);
    }
    if (!pmm) {
      if (rmax < c.residual_tolerance) {
        converged_by = "residuals below " + format_number(c.residual_tolerance);
        break;
      }
      const int w = c.force_window;
      if (w > 0 && static_cast<int>(history.size()) > w) {
        double change = 0, scale = 1e-300;
        for (int ch = 0; ch < 6; ++ch) {
          double lo = 1e300, hi = -1e300;
          for (std::size_t i = history.size() - w; i < history.size(); ++i)
            lo = std::min(lo, history[i].tau[ch]), hi = std::max(hi, history[i].tau[ch]);
          const double s = ch < 3 ? 1.0 : 1.0 / c.reference_length;
          change = std::max(change, (hi - lo) * s);
        }
        scale = std::max(scale, Fb.norm() + Mb.norm() / c.reference_length);
        if (change / scale < c.force_tolerance) {
          converged_by = "force and moment change over " + std::to_string(w) + " iterations below " +
                         format_number(c.force_tolerance) + " of |F| + |M|/L";
          break;
        }
      }
    }
  }
  rep.iterations = pmm ? st.time_step : st.iteration;
  // history file (complete, also after a restart)
  {
    std::ofstream h(work / "history.csv");
    h << (pmm ? "t_s" : "iteration") << ",X_N,Y_N,Z_N,K_Nm,M_Nm,N_Nm,max_residual";
    for (const auto& cp : cplanes)
      for (const char* col : {"_X_N", "_Y_N", "_Z_N", "_K_Nm", "_M_Nm", "_N_Nm", "_alpha_deg"}) h << ',' << cp.plane.name << col;
    h << '\n';
    h.precision(12);
    const std::size_t np = cplanes.size();
    for (std::size_t i = 0; i < history.size(); ++i) {
      const auto& r = history[i];
      h << r.t;
      for (double v : r.tau) h << ',' << v;
      h << ',' << r.residual;
      for (std::size_t k = 0; k < np * kPlaneColumns; ++k) {
        const double v = plane_history[i * np * kPlaneColumns + k];
        h << ',' << (k % kPlaneColumns == kPlaneColumns - 1 ? v * 180.0 / kPi : v);
      }
      h << '\n';
    }
  }
  if (!pmm && converged_by.empty()) {
    write_checkpoint(ckp, key, rs);
    return fail("not converged in " + std::to_string(c.iterations) + " iterations (last residual " +
                    format_number(history.empty() ? 0.0 : history.back().residual) + "); no record written, checkpoint kept",
                rep.iterations);
  }
  // the record
  CaptiveRecord r = identification::record_for(*ctx.prog, run);
  const std::size_t n = run.sample_count();
  r.samples.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& s = r.samples[i];
    s.t = run.sample_time(i);
    const PrescribedMotion m = identification::prescribed_motion(run, s.t);
    s.nu = m.nu;
    s.nu_dot = m.nu_dot;
    s.delta_r = m.delta_r;
    s.delta_s = m.delta_s;
    s.delta_b = m.delta_b;
    s.eta = m.eta;
    s.rps = cprop ? cprop->rpm / 60.0 : 0.0;
    if (!pmm) {
      for (int a = 0; a < 6; ++a) s.tau(a) = history.back().tau[a];
    } else {
      // history row j is at t = (j + 1) dt
      const double x = s.t / dt - 1.0;
      const int j = std::clamp(static_cast<int>(std::floor(x)), 0, static_cast<int>(history.size()) - 1);
      const int j1 = std::min(j + 1, static_cast<int>(history.size()) - 1);
      const double w = std::clamp(x - j, 0.0, 1.0);
      for (int a = 0; a < 6; ++a) s.tau(a) = (1 - w) * history[j].tau[a] + w * history[j1].tau[a];
    }
  }
  nlohmann::json producer;
  producer["name"] = "freerun cfd captive --engine native";
  producer["version"] = version();
  producer["settings_key"] = key;
  producer["settings_file"] = ctx.settings->file;
  producer["settings"] = ctx.settings->resolved;
  producer["mesh"] = {{"cells", mesh.n_cells}, {"faces", mesh.n_faces()}, {"input_hash", ctx.mesh_hash}};
  producer["model"] = "URANS in the body-fixed moving frame (cfd/numerics/moving_frame.hpp), turbulence " + c.turbulence +
                      "; wrench = pressure + viscous force on " + std::to_string(ctx.force_patches.size()) +
                      " patch(es) about the reference point, body axes";
  if (pmm) {
    const std::string from =
        steady_start_done > 0 ? "PIMPLE from the steady flow of the motion at t = 0 (" + std::to_string(steady_start_done) +
                                    " SIMPLE iterations, " + steady_start_result + ")"
        : pn.steady_start_iterations > 0 ? "PIMPLE (resumed from a checkpoint after a steady start)"
                                         : "PIMPLE from rest";
    producer["solution"] = from + ", dt = period / " + std::to_string(pn.steps_per_period) + " = " + format_number(dt) +
                           " s, " + std::to_string(rep.iterations) + " steps; samples interpolated linearly in time";
    producer["cycles"] = cycle_amplitudes(history, run, dt);
    if (steady_start_done > 0) producer["steady_start_wrench"] = steady_start_wrench;  // X Y Z N, K M N N m
  } else {
    producer["solution"] = "steady SIMPLE in the moving frame, " + std::to_string(rep.iterations) +
                           " iterations, converged: " + converged_by + "; every sample holds the converged wrench";
    producer["final_max_residual"] = history.back().residual;
  }
  if (planes) {
    // body axes, about the reference point; the last iteration or step
    producer["planes_note"] = "actuator-surface loads on the vehicle, body axes, about the reference point, included in the wrench";
    for (const auto& l : planes->loads()) {
      const std::size_t k = &l - planes->loads().data();
      producer["planes"].push_back({{"name", cplanes[k].plane.name},
                                    {"force_N", {l.force.x(), l.force.y(), l.force.z()}},
                                    {"moment_Nm", {l.moment.x(), l.moment.y(), l.moment.z()}},
                                    {"mean_alpha_deg", l.mean_alpha * 180.0 / kPi}});
      const auto& pl = planes->planes()[k];
      if (pl.sampling == InflowSampling::slender_body) {
        // the interference factor and the speed where the plane stands, strip by strip
        const auto& f = planes->interference()[k];
        nlohmann::json strips = nlohmann::json::array();
        for (const auto& ss : planes->strip_samples())
          if (ss.plane == static_cast<int>(k))
            strips.push_back({{"chord_m", ss.chord}, {"thickness_m", ss.thickness}, {"cells", ss.cells},
                              {"speed_ratio", ss.speed_ratio}});
        producer["planes"].back()["slender_body"] = {{"body_radius_m", f.body_radius}, {"r_over_s", f.tau},
                                                     {"K_WB", f.kwb}, {"K_BW", slender_body_kbw(f.tau)}, {"strips", strips}};
      }
    }
  }
  if (disk)
    producer["propeller"] = {{"thrust_N", disk->thrust()}, {"torque_Nm", disk->torque()}, {"J", prop_J},
                             {"rpm", cprop->rpm}, {"curves", cprop->curves->describe()},
                             {"disk_cells", disk->cells()},
                             {"note", "actuator disk (Hough-Ordway), last iteration or step; thrust and torque reaction included in the wrench"}};
  r.producer = producer;
  rep.record = identification::write_record(o.output_dir, r);
  fs::remove(ckp);
  rep.status = CaptiveRunStatus::done;
  rep.message = pmm ? "PIMPLE, " + std::to_string(rep.iterations) + " steps" : converged_by;
  rep.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

CaptivePmmNumerics read_pmm(JsonObjectReader r) {
  CaptivePmmNumerics p;
  const std::string ddt = r.choice("ddt", {"euler", "bdf2"});
  bool ok = true;
  p.ddt = ddt_scheme_from_string(ddt, &ok);
  p.steps_per_period = r.integer("steps_per_period");
  p.outer_correctors = r.integer("outer_correctors");
  p.pressure_correctors = r.integer("pressure_correctors");
  p.alpha_U = r.number("relaxation_U");
  p.alpha_p = r.number("relaxation_p");
  p.alpha_turbulence = r.number("relaxation_turbulence");
  if (const auto n = r.optional_integer("steady_start_iterations")) p.steady_start_iterations = *n;
  // the ranges of these keys are the key table's (core/key_table_data.cpp), checked by the reader
  r.finish();
  return p;
}

}  // namespace

std::string to_string(CaptiveRunStatus s) {
  switch (s) {
    case CaptiveRunStatus::done: return "done";
    case CaptiveRunStatus::skipped: return "skipped";
    case CaptiveRunStatus::stopped: return "stopped";
    case CaptiveRunStatus::failed: return "failed";
  }
  return "?";
}

int CaptiveCampaignSummary::count(CaptiveRunStatus s) const {
  return static_cast<int>(std::count_if(runs.begin(), runs.end(), [s](const auto& r) { return r.status == s; }));
}

bool CaptiveRunOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& e) {
    if (error) *error = e;
    return false;
  };
  if (output_dir.empty()) return fail("an output directory is required");
  if (parallel_runs < 1) return fail("parallel runs must be at least 1, found " + std::to_string(parallel_runs));
  if (threads_per_run < 1) return fail("threads per run must be at least 1, found " + std::to_string(threads_per_run));
  return true;
}

FrameState frame_of_motion(const PrescribedMotion& m, const Eigen::Matrix3d& R_BM, const Vec3& x_ref_M) {
  FrameState s;
  s.v_NO_M = R_BM.transpose() * Vec3(m.nu[0], m.nu[1], m.nu[2]);
  s.w_NM_M = R_BM.transpose() * Vec3(m.nu[3], m.nu[4], m.nu[5]);
  s.x_O = x_ref_M;
  return s;
}

CaptiveCfdSettings read_captive_cfd_settings(const std::string& file) {
  CaptiveCfdSettings s;
  s.file = file;
  const nlohmann::json j = load_json_file(file);
  Diagnostics d;
  JsonObjectReader r(j, file, "", d);
  const std::string tag = r.string("freerun");
  r.require(tag == "cfd_captive", "freerun", "the file type \"cfd_captive\"", "\"" + tag + "\"");
  const std::string case_rel = r.string("case");
  const std::string case_path = resolve_relative(file, case_rel);
  s.pmm = read_pmm(r.object("pmm"));
  std::vector<JsonObjectReader> plane_readers;
  if (r.has("planes")) plane_readers = r.object_array("planes");
  for (auto& pr : plane_readers) {
    CaptivePlane cp;
    cp.plane = read_lifting_plane(pr);
    auto mx = pr.object("mixing");
    cp.rudder = mx.optional_number("rudder").value_or(0.0);
    cp.sternplane = mx.optional_number("sternplane").value_or(0.0);
    cp.sailplane = mx.optional_number("sailplane").value_or(0.0);
    mx.finish();
    std::string e;
    if (pr.valid() && !cp.plane.IsValid(&e)) pr.error("name", "a valid lifting plane", e);
    pr.finish();
    s.planes.push_back(cp);
  }
  if (auto pr = r.optional_object("propeller")) {
    CaptivePropeller cp;
    cp.disk.centre = pr->quantity3("position", Dimension::length);
    cp.diameter = pr->quantity("diameter", Dimension::length);
    cp.disk.tip_radius = 0.5 * cp.diameter;
    cp.disk.hub_radius = pr->quantity("hub_radius", Dimension::length);
    cp.disk.thickness = pr->quantity("disk_thickness", Dimension::length);
    cp.disk.rotation_sign = pr->choice("rotation", {"right", "left"}) == "right" ? 1 : -1;
    cp.disk.inflow_offset = pr->quantity("inflow_offset", Dimension::length);
    cp.rpm = pr->number("rpm");
    pr->require(cp.rpm >= 0, "rpm", "a rotational speed >= 0", format_number(cp.rpm));
    pr->require(cp.diameter > 0 && cp.disk.hub_radius >= 0 && cp.disk.hub_radius < 0.5 * cp.diameter && cp.disk.thickness > 0,
                "diameter_m", "a positive diameter, 0 <= hub radius < D/2 and a positive disk thickness",
                format_number(cp.diameter) + " m, hub " + format_number(cp.disk.hub_radius) + " m, thickness " +
                    format_number(cp.disk.thickness) + " m");
    auto cr = pr->object("curves");
    if (cr.valid()) cp.curves = parse_propeller_curves(cr);
    pr->finish();
    s.propeller = cp;
  }
  r.finish();
  d.throw_if_any();
  require_file_reference(file, "/case", case_path, "a readable CFD case file (\"freerun\": \"cfd_case\")");
  s.flow_case = read_cfd_case(case_path);
  require_moving_body_case(case_path, s.flow_case);
  if (s.flow_case.transient)
    throw InputError(case_path, "/schemes/ddt", "\"steady\" (the static runs are steady; PMM time stepping is set in " + file + ")",
                     "a transient scheme");
  s.resolved = j;
  s.resolved["case"] = s.flow_case.resolved;
  s.resolved["case_file"] = case_path;
  return s;
}

void check_captive_settings(const CaptiveProgramme& prog, const CaptiveCfdSettings& settings,
                            const CaptiveRunOptions& o) {
  std::string err;
  if (!o.IsValid(&err)) throw InputError("", "options", "valid campaign options", err);
  const CfdCase& c = settings.flow_case;
  const std::string cf = c.file.empty() ? "cfd case" : c.file;
  // the settings must fit the programme
  if (std::abs(c.rho - prog.density) > 1e-9 * prog.density)
    throw InputError(cf, "/fluid/density_kgpm3", "the programme's water density " + format_number(prog.density) + " kg/m^3 (" + prog.file + ")",
                     format_number(c.rho) + " kg/m^3");
  if (c.mesh_axes == "x_aft") {
    const Vec3 want(prog.reference_point.aft_of_nose, prog.reference_point.y, -prog.reference_point.z);
    if ((c.reference_point - want).norm() > 1e-9 * std::max(1.0, want.norm()))
      throw InputError(cf, "/forces/reference_point_m",
                       "the programme's reference point in mesh axes [" + format_number(want.x()) + ", " + format_number(want.y()) +
                           ", " + format_number(want.z()) + "] m (" + prog.file + ")",
                       "[" + format_number(c.reference_point.x()) + ", " + format_number(c.reference_point.y()) + ", " +
                           format_number(c.reference_point.z()) + "] m");
  }
  std::vector<const CaptiveRun*> runs;
  for (const auto& run : prog.runs)
    if (o.only.empty() || std::find(o.only.begin(), o.only.end(), run.name) != o.only.end()) runs.push_back(&run);
  for (const auto& name : o.only)
    if (std::none_of(prog.runs.begin(), prog.runs.end(), [&](const auto& r) { return r.name == name; }))
      throw InputError(prog.file, "/tests", "a run named '" + name + "'", "no such run");
  const bool any_pmm = std::any_of(runs.begin(), runs.end(), [](const auto* r) { return identification::is_pmm(r->type); });
  if (any_pmm && settings.pmm.steps_per_period < 8)
    throw InputError(settings.file, "/pmm/steps_per_period", "at least 8 time steps per period", std::to_string(settings.pmm.steps_per_period));
  if (!o.mesh_spec.empty()) {
    const RevolutionMeshSpec spec = read_revolution_mesh_spec(o.mesh_spec);
    (void)at_level(spec, mesh_level_from_string(o.mesh_level, o.mesh_spec));
  }
}

CaptiveCampaignSummary run_captive_programme(const CaptiveProgramme& prog, const CaptiveCfdSettings& settings,
                                             const CaptiveRunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  check_captive_settings(prog, settings, o);
  const CfdCase& c = settings.flow_case;
  const Eigen::Matrix3d R_BM = mesh_to_body(c);
  std::vector<const CaptiveRun*> runs;
  for (const auto& run : prog.runs)
    if (o.only.empty() || std::find(o.only.begin(), o.only.end(), run.name) != o.only.end()) runs.push_back(&run);

  Mesh mesh;
  std::string mesh_input = c.mesh_path;
  if (!o.mesh_spec.empty()) {
    RevolutionMeshSpec spec = read_revolution_mesh_spec(o.mesh_spec);
    if (spec.topology == "wedge") spec.topology = "full", spec.cells_theta = o.cells_theta;
    mesh = make_revolution_mesh(at_level(spec, mesh_level_from_string(o.mesh_level, o.mesh_spec)));
    validate_mesh(mesh, o.mesh_spec);
    mesh_input = o.mesh_spec;
  } else {
    mesh = load_case_mesh(c);
  }
  check_case_against_mesh(c, mesh);
  if (wedge_scale(mesh) != 1.0)
    throw InputError(c.mesh_path, "/topology", "a full 3-D mesh for captive runs", "a wedge (axisymmetric) mesh");
  FvMesh fm(mesh, c.flow.corrections);
  Context ctx;
  ctx.prog = &prog;
  ctx.settings = &settings;
  ctx.options = &o;
  ctx.mesh = &mesh;
  ctx.fm = &fm;
  ctx.mesh_hash = json_hash({StageRunner::path_hash(mesh_input), o.mesh_level, o.cells_theta, o.mesh_spec.empty()});
  ctx.R_BM = R_BM;
  ctx.x_ref_M = c.reference_point;
  for (const auto& n : c.force_patches) ctx.force_patches.push_back(mesh.find_patch(n));
  std::mutex io;
  ctx.io = &io;
  fs::create_directories(o.output_dir);

  CaptiveCampaignSummary sum;
  sum.runs.resize(runs.size());
  std::atomic<std::size_t> next{0};
  // time left: each kind (steady, PMM) at the mean time of its own computed runs (a PMM
  // costs ten or more steady runs), a kind with none computed yet at the mean of all
  int finished = 0;
  std::array<int, 2> computed_of{0, 0}, left_of{0, 0};
  std::array<double, 2> time_of{0.0, 0.0};
  for (const CaptiveRun* r : runs) ++left_of[identification::is_pmm(r->type) ? 1 : 0];
  if (!o.quiet)
    std::printf("captive campaign %s: %zu runs on %d cells, %d side by side x %d threads -> %s\n", prog.name.c_str(), runs.size(),
                mesh.n_cells, o.parallel_runs, o.threads_per_run, o.output_dir.c_str());
  auto worker = [&]() {
    omp_set_num_threads(o.threads_per_run);
    for (;;) {
      const std::size_t i = next++;
      if (i >= runs.size()) return;
      CaptiveRunReport rep;
      try {
        rep = run_one(ctx, *runs[i]);
      } catch (const std::exception& e) {
        rep.name = runs[i]->name;
        rep.status = CaptiveRunStatus::failed;
        rep.message = e.what();
      }
      std::lock_guard<std::mutex> lock(io);
      sum.runs[i] = rep;
      ++finished;
      const int kind = identification::is_pmm(runs[i]->type) ? 1 : 0;
      --left_of[kind];
      if (rep.status == CaptiveRunStatus::done || rep.status == CaptiveRunStatus::failed) {
        ++computed_of[kind], time_of[kind] += rep.wall_time_s;
      }
      if (!o.quiet) {
        const int computed = computed_of[0] + computed_of[1];
        const double per = computed > 0 ? (time_of[0] + time_of[1]) / computed : 0.0;
        double left_s = 0;
        for (int k = 0; k < 2; ++k) left_s += left_of[k] * (computed_of[k] > 0 ? time_of[k] / computed_of[k] : per);
        std::printf("[%d/%zu] %s: %s (%s) in %.1f s; %.1f s per computed run, about %.0f s left\n", finished, runs.size(),
                    rep.name.c_str(), to_string(rep.status).c_str(), rep.message.c_str(), rep.wall_time_s, per,
                    left_s / o.parallel_runs);
        std::fflush(stdout);
      }
    }
  };
  const int nthreads = std::max(1, std::min<int>(o.parallel_runs, static_cast<int>(runs.size())));
  if (nthreads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < nthreads; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json cj;
  cj["freerun"] = "cfd_captive_campaign";
  cj["version"] = version();
  cj["programme"] = prog.resolved;
  cj["programme_file"] = prog.file;
  cj["settings"] = settings.resolved;
  cj["mesh"] = {{"cells", mesh.n_cells}, {"faces", mesh.n_faces()}};
  cj["parallel_runs"] = o.parallel_runs;
  cj["threads_per_run"] = o.threads_per_run;
  cj["wall_time_s"] = sum.wall_time_s;
  for (const auto& r : sum.runs)
    cj["runs"].push_back({{"name", r.name}, {"status", to_string(r.status)}, {"message", r.message},
                          {"wall_time_s", r.wall_time_s}, {"iterations", r.iterations}, {"resumed", r.resumed}, {"record", r.record}});
  {
    const std::string path = (fs::path(o.output_dir) / "campaign.json").string();
    std::ofstream(path + ".tmp") << cj.dump(2) << '\n';
    fs::rename(path + ".tmp", path);
  }
  return sum;
}

NativeCaptiveSetup prepare_native_captive(const CaptiveCfdOptions& o) {
  if (o.write_only || o.collect)
    throw InputError("", o.write_only ? "--write-only" : "--collect", "an option of --engine native",
                     "an option of the OpenFOAM engine only");
  const auto prog = identification::load_programme(o.programme);
  const Vehicle v = load_vehicle(o.vehicle);
  {
    Diagnostics d;
    identification::check_programme_against_vehicle(prog, v, d);
    d.throw_if_any();
  }
  if (v.name != prog.vehicle)
    throw InputError(o.vehicle, "/name", "the programme's vehicle \"" + prog.vehicle + "\" (" + o.programme + ")",
                     "\"" + v.name + "\"");
  if (std::abs(v.reference_length - prog.reference_length) > 1e-9 * prog.reference_length)
    throw InputError(o.vehicle, "/reference_length_m",
                     "the programme's reference length " + format_number(prog.reference_length) + " m",
                     format_number(v.reference_length) + " m");
  // the engine numerics: --settings, else cfd-captive.json beside the vehicle
  const std::string settings_file =
      o.settings.empty() ? (fs::path(o.vehicle).parent_path() / "cfd-captive.json").string() : o.settings;
  if (!fs::exists(settings_file))
    throw InputError(settings_file, "", "a native captive settings file (\"freerun\": \"cfd_captive\")", "no such file");
  NativeCaptiveSetup setup{prog, read_captive_cfd_settings(settings_file), {}};
  CaptiveRunOptions& ro = setup.options;
  ro.output_dir = o.out;
  ro.threads_per_run = o.np;
  ro.parallel_runs = o.parallel_runs;
  ro.mesh_level = o.level;
  ro.cells_theta = o.cells_theta;
  const CfdCase& c = setup.settings.flow_case;
  ro.mesh_spec = !o.mesh.empty() ? o.mesh : c.mesh_kind == "generate" ? c.mesh_path : "";
  check_captive_settings(setup.programme, setup.settings, ro);
  return setup;
}

std::vector<std::string> NativeCaptiveSetup::input_files() const {
  std::vector<std::string> f = programme.files.empty() ? std::vector<std::string>{programme.file} : programme.files;
  f.push_back(settings.file);
  f.push_back(settings.flow_case.file);
  f.push_back(options.mesh_spec.empty() ? settings.flow_case.mesh_path : options.mesh_spec);
  return f;
}

CaptiveCampaignSummary run_native_captive(const CaptiveCfdOptions& o) {
  const NativeCaptiveSetup setup = prepare_native_captive(o);
  return run_captive_programme(setup.programme, setup.settings, setup.options);
}

}  // namespace freerun::cfd
