#include "cfd/drivers/free_running_flow.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>

#include "cfd/drivers/binary_io.hpp"
#include "cfd/drivers/cfd_run.hpp"
#include "cfd/mesh/mesh_io.hpp"
#include "freerun/json_input.hpp"
#include "freerun/units.hpp"

namespace freerun::cfd {

// ---- frame history ---------------------------------------------------------------------

namespace {
FrameState lerp(const FrameState& a, const FrameState& b, double w) {
  FrameState s = b;
  s.v_NO_M = (1 - w) * a.v_NO_M + w * b.v_NO_M;
  s.w_NM_M = (1 - w) * a.w_NM_M + w * b.w_NM_M;
  return s;
}
}  // namespace

FrameState SteppedFrameMotion::at(double t) const {
  // knots_ followed by the trial end, without copying them
  const std::size_t n = knots_.size() + (have_trial_ ? 1 : 0);
  if (n == 0) return FrameState{};
  auto knot = [&](std::size_t i) -> const std::pair<double, FrameState>& { return i < knots_.size() ? knots_[i] : trial_; };
  if (t <= knot(0).first) return knot(0).second;
  if (t >= knot(n - 1).first) return knot(n - 1).second;
  std::size_t i = 1;
  while (knot(i).first < t) ++i;
  const auto& a = knot(i - 1);
  const auto& b = knot(i);
  return lerp(a.second, b.second, (t - a.first) / (b.first - a.first));
}

void SteppedFrameMotion::set_trial(double t1, const FrameState& s) {
  trial_ = {t1, s};
  have_trial_ = true;
}

void SteppedFrameMotion::accept() {
  if (!have_trial_) return;
  knots_.push_back(trial_);
  have_trial_ = false;
  // BDF2 looks back two steps; keep a few knots
  if (knots_.size() > 4) knots_.erase(knots_.begin(), knots_.end() - 4);
}

void SteppedFrameMotion::reset(double t0, const FrameState& s) {
  knots_.assign(1, {t0, s});
  have_trial_ = false;
}

// ---- binary checkpoint helpers ----------------------------------------------------------

namespace {
constexpr std::uint64_t kCheckpointMagic = 0x6672656572756e31ULL;  // "freerun1"

using binary::put;
using binary::put_value;
template <class T>
void get(std::istream& in, std::vector<T>& v) {
  if (!binary::get(in, v)) throw std::runtime_error("truncated");
}
template <class T>
void get_value(std::istream& in, T& x) {
  binary::get_value(in, x);
}
template <class T>
void put_field(std::ostream& o, const Field<T>& f) {
  put(o, f.c);
  put(o, f.b);
  put(o, f.fixed);
}
template <class T>
void get_field(std::istream& in, Field<T>& f, std::size_t nc, std::size_t nb) {
  get(in, f.c);
  get(in, f.b);
  get(in, f.fixed);
  if (f.c.size() != nc || f.b.size() != nb || f.fixed.size() != nb) throw std::runtime_error("size mismatch");
}
}  // namespace

// ---- the flow ----------------------------------------------------------------------------

struct CfdFreeRunningFlow::Impl {
  Mesh mesh;
  std::unique_ptr<FvMesh> fm;
  CaseFields fields;
  std::unique_ptr<IncompressibleFlow> flow;
  SteppedFrameMotion frame;
  std::vector<int> force_patches;
  ForceReference ref;
  // the accepted state (restored before every sub-iteration)
  FlowState accepted;
  ScalarField k_acc, omega_acc;
  std::vector<double> nut_acc;
  bool have_turbulence_state = false;
  // the trial state of the last advance()
  FlowState trial;
};

CfdFreeRunningFlow::~CfdFreeRunningFlow() = default;

CfdFreeRunningFlow::CfdFreeRunningFlow(const CfdCase& c, const Vec3& body_origin_M)
    : impl_(std::make_unique<Impl>()), case_(c), origin_M_(body_origin_M) {
  const std::string file = c.file.empty() ? "cfd case" : c.file;
  if (!c.transient || !(c.flow.dt > 0))
    throw InputError(file, "/schemes/ddt", "a transient case (Euler or BDF2 with a time step) for a free run",
                     "a steady case");
  if ((c.reference_point - body_origin_M).norm() > 1e-9 * std::max(1.0, body_origin_M.norm()))
    throw InputError(file, "/forces/reference_point_m",
                     "the vehicle's body origin in mesh coordinates [" + format_number(body_origin_M.x()) + ", " +
                         format_number(body_origin_M.y()) + ", " + format_number(body_origin_M.z()) + "] m",
                     "[" + format_number(c.reference_point.x()) + ", " + format_number(c.reference_point.y()) + ", " +
                         format_number(c.reference_point.z()) + "] m");
  if (c.initial_field != "uniform")
    throw InputError(file, "/flow/initial_field", "\"uniform\" (a free run starts from water at rest; run_up_s develops the flow)",
                     "\"" + c.initial_field + "\"");
  R_BM_ = mesh_to_body(c);
  Impl& I = *impl_;
  I.mesh = load_case_mesh(c);
  check_case_against_mesh(c, I.mesh);
  wedge_scale_ = wedge_scale(I.mesh);
  I.fm = std::make_unique<FvMesh>(I.mesh, c.flow.corrections);
  I.fields = make_case_fields(c, *I.fm, true);
  I.flow = std::make_unique<IncompressibleFlow>(*I.fm, c.flow, *I.fields.turbulence);
  I.flow->set_frame(&I.frame, I.fields.walls);
  for (const auto& n : c.force_patches) I.force_patches.push_back(I.mesh.find_patch(n));
  I.ref.rho = c.rho;
  I.ref.speed = c.speed;
  I.ref.area = c.reference_area;
  I.ref.length = c.reference_length;
  I.ref.point = c.reference_point;
  I.ref.R_BM = R_BM_;
  I.ref.wedge = wedge_sector(I.mesh);
}

CfdFreeRunningFlow::CfdFreeRunningFlow(const CfdCase& c, const Vec3& body_origin_M, const Vehicle& v, bool actuator_disk)
    : CfdFreeRunningFlow(c, body_origin_M) {
  if (!actuator_disk) return;
  const std::string file = v.file.empty() ? v.name : v.file;
  if (!v.propeller || !v.propeller->curves)
    throw InputError(file, "/propeller", "a propeller with K_T/K_Q curves for the actuator disk", "none");
  const Propeller& P = *v.propeller;
  if (!(P.hub_radius > 0) || !(P.disk_thickness > 0))
    throw InputError(file, "/propeller", "hub_radius_m and disk_thickness_m for the actuator disk",
                     "hub radius " + format_number(P.hub_radius) + " m, thickness " + format_number(P.disk_thickness) + " m");
  propeller_ = &P;
  density_ = c.rho;
  ActuatorDiskGeometry g;
  disk_centre_M_ = origin_M_ + R_BM_.transpose() * P.position;
  g.centre = disk_centre_M_;
  g.axis = R_BM_.transpose() * Vec3::UnitX();
  g.hub_radius = P.hub_radius;
  g.tip_radius = 0.5 * P.diameter;
  g.thickness = P.disk_thickness;
  g.rotation_sign = P.rotation_sign;
  disk_ = std::make_unique<ActuatorDisk>(impl_->mesh, g, c.rho);
  impl_->flow->add_source(disk_.get());
}

LiftingPlane sail_lifting_plane(const Sail& sail, const PlaneSurfaceModel& model) {
  LiftingPlane p;
  p.name = "sail";
  p.root = sail.leading_edge_root - model.hinge_fraction * sail.chord * Vec3::UnitX();
  p.span_axis = -Vec3::UnitZ();
  p.span = sail.height;
  p.root_chord = p.tip_chord = sail.chord;
  p.hinge_fraction = model.hinge_fraction;
  p.thickness = model.sail_thickness;
  p.aspect_ratio_factor = model.aspect_ratio_factor;
  p.cd0 = model.cd0;
  p.oswald = model.oswald;
  p.alpha_stall = model.alpha_stall;
  p.alpha_width = model.alpha_width;
  p.strips = model.sail_strips;
  p.sampling = model.sampling;
  return p;
}

void CfdFreeRunningFlow::attach_planes(const Vehicle& v, const PlaneSurfaceModel& model) {
  const std::string file = v.file.empty() ? v.name : v.file;
  std::vector<LiftingPlane> lp;
  plane_index_.clear();
  for (std::size_t i = 0; i < v.planes.planes.size(); ++i) {
    const ControlPlane& cp = v.planes.planes[i];
    if (std::find(model.omit.begin(), model.omit.end(), cp.name) != model.omit.end()) continue;
    if (!(cp.span > 0) || !(cp.chord > 0))
      throw InputError(file, "/planes/" + cp.name,
                       "a span and a chord for the plane's actuator surface (or the plane in the free-run settings' "
                       "planes.omit)",
                       "span " + format_number(cp.span) + " m, chord " + format_number(cp.chord) + " m");
    LiftingPlane p;
    p.name = cp.name;
    p.root = cp.position;
    p.span_axis = Vec3(0, std::cos(cp.dihedral), -std::sin(cp.dihedral));
    p.span = cp.span;
    p.root_chord = p.tip_chord = cp.chord;
    p.hinge_fraction = model.hinge_fraction;
    p.thickness = model.thickness;
    p.aspect_ratio_factor = model.aspect_ratio_factor;
    p.cd0 = model.cd0;
    p.oswald = model.oswald;
    p.alpha_stall = model.alpha_stall;
    p.alpha_width = model.alpha_width;
    p.strips = model.strips;
    p.sampling = model.sampling;
    p.settings_file = model.file;
    p.settings_path = "/planes";
    std::string e;
    if (!p.IsValid(&e)) throw InputError(file, "/planes/" + cp.name, "a valid lifting plane", e);
    lp.push_back(p);
    plane_index_.push_back(static_cast<int>(i));
  }
  if (model.carry_sail) {
    if (!v.sail)
      throw InputError(file, "/sail", "a sail (the free-run settings carry one: sail.carried)", "none");
    LiftingPlane p = sail_lifting_plane(*v.sail, model);
    p.settings_file = model.file;
    p.settings_path = "/sail";
    std::string e;
    if (!p.IsValid(&e)) throw InputError(file, "/sail", "a valid lifting surface for the sail", e);
    lp.push_back(p);
    plane_index_.push_back(-1);
  }
  for (const auto& n : model.omit)
    if (std::none_of(v.planes.planes.begin(), v.planes.planes.end(), [&](const auto& cp) { return cp.name == n; }))
      throw InputError(file, "/planes", "a plane named '" + n + "' (named in the free-run settings' planes.omit)", "none");
  report_.plane_names.clear();
  for (const auto& p : lp) report_.plane_names.push_back(p.name);
  if (lp.empty()) return;
  planes_ = std::make_unique<ActuatorSurfaces>(lp, case_.rho);
  planes_->locate(impl_->mesh, BodyPose{R_BM_.transpose(), origin_M_});
  impl_->flow->add_source(planes_.get());
}

int CfdFreeRunningFlow::n_cells() const { return impl_->mesh.n_cells; }

void CfdFreeRunningFlow::write_vtk(const std::string& file) const {
  const Impl& I = *impl_;
  const FrameState fr = I.frame.at(I.accepted.time);
  VtkCellField U{"U", 3, {}}, Ur{"U_relative", 3, {}}, p{"p", 1, {}};
  for (int c = 0; c < I.mesh.n_cells; ++c) {
    const Vec3 u = I.accepted.U.c[c], ur = u - fr.velocity_at(I.mesh.C[c]);
    U.values.insert(U.values.end(), {u.x(), u.y(), u.z()});
    Ur.values.insert(Ur.values.end(), {ur.x(), ur.y(), ur.z()});
    p.values.push_back(case_.rho * I.accepted.p.c[c]);
  }
  std::vector<VtkCellField> fields{U, Ur, p};
  if (I.fields.sst && I.have_turbulence_state) {
    fields.push_back({"k", 1, I.k_acc.c});
    fields.push_back({"omega", 1, I.omega_acc.c});
    fields.push_back({"nut", 1, I.nut_acc});
  }
  cfd::write_vtk(I.mesh, file, fields);
}

bool CfdFreeRunningFlow::surge_only(const Vec6& nu) const {
  // lateral velocities and rates (rates times the reference length) below 1e-6 of the
  // speed scale: round-off of a neutrally buoyant body, not a manoeuvre
  const double scale = std::max(std::abs(nu(0)), std::max(case_.speed, 1e-3));
  return nu.segment<2>(1).norm() <= 1e-6 * scale && nu.tail<3>().norm() * case_.reference_length <= 1e-6 * scale;
}

FrameState CfdFreeRunningFlow::frame_of(const Vec6& nu) const {
  FrameState s;
  Vec6 n = nu;
  if (wedge()) n.tail<5>().setZero();  // the axisymmetric flow sees the surge only
  s.v_NO_M = R_BM_.transpose() * n.head<3>();
  s.w_NM_M = R_BM_.transpose() * n.tail<3>();
  s.x_O = origin_M_;
  return s;
}

void CfdFreeRunningFlow::start(double t0, const Vec6& nu0, int hold_steps) {
  Impl& I = *impl_;
  begin(t0, nu0, hold_steps);
  FlowState& st = I.fields.state;
  I.flow->initialise(st);
  run_up(t0, hold_steps);
}

int CfdFreeRunningFlow::start_steady(double t0, const Vec6& nu0, int hold_steps, const CfdCase& steady,
                                     SelfPropulsionSearch* sp) {
  Impl& I = *impl_;
  const std::string file = steady.file.empty() ? "steady case" : steady.file;
  if (steady.transient) throw InputError(file, "/schemes/ddt", "\"steady\" for the steady start", "a transient scheme");
  if (!surge_only(nu0) || !(nu0(0) > 0))
    throw std::invalid_argument("the steady start needs a body moving ahead in surge only");
  begin(t0, nu0, hold_steps);
  // the flow past the body at rest: U_inf = -u_frame (mesh axes)
  const Vec3 U_inf = -frame_of(nu0).v_NO_M;
  CfdCase sc = steady;
  sc.speed = U_inf.norm();
  sc.flow_direction = U_inf.normalized();
  CaseFields F = make_case_fields(sc, *I.fm, false);
  IncompressibleFlow sflow(*I.fm, sc.flow, *F.turbulence);
  FlowState& ss = F.state;
  sflow.initialise(ss);
  if (sc.initial_field == "potential") sflow.potential_initialise(ss, U_inf, 3);
  // the self-propulsion search: the disk, planes and sail in the steady flow too (the body
  // at rest in this frame, so the planes' and the disk's own velocity is zero)
  if (planes_) planes_->set_far_field_velocity(U_inf);  // the towed inflow (slender_body's undisturbed inflow)
  if (sp) {
    if (!disk_) throw std::invalid_argument("the self-propulsion search needs the propeller as an actuator disk");
    if (!(sp->rps > 0 && sp->tolerance > 0 && sp->interval > 0))
      throw std::invalid_argument("the self-propulsion search needs a first rps, a tolerance and an update interval > 0");
    sflow.add_source(disk_.get());
    if (planes_) {
      planes_->set_deflections(std::vector<double>(plane_index_.size(), 0.0));
      sflow.add_source(planes_.get());
    }
  }
  const auto at_rest = [](const Vec3&) { return Vec3::Zero(); };
  SelfPropulsionPoint point;
  double n = sp ? sp->rps : 0.0;
  int last_update = 0;
  // convergence as `freerun cfd run` judges it: every residual below the tolerance, or the
  // relative change of the axial force over the force window below the force tolerance
  ForceReference ref = I.ref;
  std::vector<double> history;
  int it = 0;
  bool converged = false, diverged = false, last_balanced = false;
  double last_rmax = 0, last_dF = 0;
  const double force_tolerance = sp && sp->flow_force_tolerance > 0 ? sp->flow_force_tolerance : sc.force_tolerance;
  for (it = 1; it <= sc.iterations; ++it) {
    if (sp) {
      const double VA = disk_->inflow_speed(I.mesh, ss.U.c, at_rest);
      point.J = disk_->set_load_from_curves(*propeller_->curves, propeller_->diameter, n, VA);
      if (planes_) planes_->update(I.mesh, ss.U.c, at_rest);
    }
    const IterationResiduals r = sflow.simple_iteration(ss);
    double rmax = std::max(r.U.maxCoeff(), r.p);
    for (const auto& [n, v] : r.turbulence) rmax = std::max(rmax, v);
    if (!std::isfinite(rmax)) {
      diverged = true;
      break;
    }
    const auto nueff = F.turbulence->nu_eff_faces();
    double X = 0;
    for (int p : I.force_patches) X += patch_forces(*I.fm, ss, nueff, p, ref).total_N().x();
    history.push_back(X);
    double dF = 1e300;
    if (sc.force_window > 0 && static_cast<int>(history.size()) > sc.force_window) {
      const auto [lo, hi] = std::minmax_element(history.end() - sc.force_window, history.end());
      dF = (*hi - *lo) / std::max(std::abs(X), 1e-300);
    }
    bool balanced = true;
    if (sp) {
      double Xp = 0;
      if (planes_)
        for (const auto& l : planes_->loads()) Xp += l.force.x();
      const double T = disk_->thrust();
      point.net_X_N = X + Xp + T;
      balanced = T > 0 && std::abs(point.net_X_N) <= sp->tolerance * T && point.updates > 0;
      if (it - last_update >= sp->interval && !(T > 0 && std::abs(point.net_X_N) <= 0.5 * sp->tolerance * T)) {
        const double ratio = T > 0 ? std::clamp((T - point.net_X_N) / T, 0.64, 1.5625) : 1.5625;
        n *= std::sqrt(ratio);
        last_update = it;
        ++point.updates;
      }
    }
    if (progress_ && (it % std::max(1, sc.progress_interval) == 0)) {
      std::printf("  steady start iter %5d  residual %.2e  X %.6g N  dX/X %.1e", it, rmax, X, dF == 1e300 ? 0.0 : dF);
      if (sp) std::printf("  rpm %.2f  T %.4g N  net X %.3g N", 60 * n, disk_->thrust(), point.net_X_N);
      std::printf("\n");
      std::fflush(stdout);
    }
    last_rmax = rmax, last_dF = dF, last_balanced = balanced;
    if ((rmax < sc.residual_tolerance || dF < force_tolerance) && balanced) {
      converged = true;
      break;
    }
  }
  if (diverged) throw std::runtime_error("the steady start at " + format_number(sc.speed) + " m/s diverged at iteration " + std::to_string(it));
  if (!converged && sp && last_balanced)
    throw std::runtime_error("the steady start at " + format_number(sc.speed) + " m/s found the self-propulsion point (" +
                             format_number(60 * n) + " rpm, net axial force " + format_number(point.net_X_N) +
                             " N against a thrust of " + format_number(disk_->thrust()) + " N) but its flow did not converge in " +
                             std::to_string(sc.iterations) + " iterations of " + file + ": the axial force still changes by " +
                             format_number(last_dF) + " of itself over " + std::to_string(sc.force_window) +
                             " iterations (force tolerance " + format_number(force_tolerance) + "), residual " +
                             format_number(last_rmax) + " (residual_tolerance " + format_number(sc.residual_tolerance) +
                             "); raise the steady case's iterations or steady_start.self_propulsion.flow_force_tolerance");
  if (!converged && sp)
    throw std::runtime_error("the self-propulsion search at " + format_number(sc.speed) + " m/s did not converge in " +
                             std::to_string(sc.iterations) + " iterations of " + file + ": at " + format_number(60 * n) +
                             " rpm the net axial force is " + format_number(point.net_X_N) + " N against a thrust of " +
                             format_number(disk_->thrust()) + " N (tolerance " + format_number(sp->tolerance) +
                             " of the thrust); raise the steady case's iterations or the tolerance");
  if (!converged)
    throw std::runtime_error("the steady start at " + format_number(sc.speed) + " m/s did not converge (residual tolerance " +
                             format_number(sc.residual_tolerance) + ", force tolerance " + format_number(sc.force_tolerance) +
                             " over " + std::to_string(sc.force_window) + " iterations, " + file + ") in " +
                             std::to_string(sc.iterations) + " iterations");
  // into the moving frame: absolute velocity, same relative fluxes and turbulence
  FlowState& st = I.fields.state;
  if (planes_) planes_->set_far_field_velocity(Vec3::Zero());  // the moving frame's far field at rest
  st.U.c = ss.U.c;
  for (auto& u : st.U.c) u -= U_inf;
  st.p.c = ss.p.c;
  st.phi = ss.phi;
  if (I.fields.sst && F.sst) {
    I.fields.sst->k().c = F.sst->k().c;
    I.fields.sst->omega().c = F.sst->omega().c;
    I.fields.sst->set_nut(F.sst->nut());
  }
  I.flow->initialise(st);
  if (I.fields.sst) I.fields.sst->refresh_boundaries(st);
  run_up(t0, hold_steps);
  report_.steady_start_iterations = it;
  if (sp) {
    sp->rps = n;
    point.rps = n;
    point.thrust_N = disk_->thrust();
    point.torque_Nm = disk_->torque();
    report_.self_propulsion = point;
  }
  return it;
}

void CfdFreeRunningFlow::begin(double t0, const Vec6& nu0, int hold_steps) {
  Impl& I = *impl_;
  if (wedge() && !surge_only(nu0))
    throw std::invalid_argument("a wedge (axisymmetric) mesh carries surge only; the initial state moves in other axes");
  if (hold_steps < 0) throw std::invalid_argument("hold steps must not be negative");
  const double dt = case_.flow.dt;
  const double t_hold = t0 - hold_steps * dt;
  I.frame.reset(t_hold - 2 * dt, frame_of(nu0));
  I.frame.set_trial(t0, frame_of(nu0));
  I.frame.accept();
  FlowState& st = I.fields.state;
  st.time = t_hold;
  st.time_step = 0;
  st.iteration = 0;
}

void CfdFreeRunningFlow::run_up(double t0, int hold_steps) {
  Impl& I = *impl_;
  FlowState& st = I.fields.state;
  // the captive run-up: the body towed at nu0, then released at t0
  for (int i = 0; i < hold_steps; ++i) {
    I.flow->pimple_step(st);
    for (const Vec3& u : st.U.c)
      if (!u.allFinite())
        throw std::runtime_error("the flow diverged during the run-up at t = " + format_number(st.time) + " s");
  }
  st.time = t0;  // round-off of the run-up
  I.accepted = st;
  save_turbulence();
  const auto names = report_.plane_names;
  report_ = {};
  report_.plane_names = names;
  report_.run_up_steps = hold_steps;
  wrench(I.accepted, t0, &report_.forces);
}

Vec6 CfdFreeRunningFlow::wrench(const FlowState& s, double t, std::vector<PatchForces>* per_patch) const {
  const Impl& I = *impl_;
  const auto nueff = I.fields.turbulence->nu_eff_faces();
  const FrameState fr = I.frame.at(t);
  Vec3 F = Vec3::Zero(), M = Vec3::Zero();
  if (per_patch) per_patch->clear();
  for (int p : I.force_patches) {
    const bool moving = std::find(I.fields.walls.begin(), I.fields.walls.end(), p) != I.fields.walls.end();
    const PatchForces pf = patch_forces(*I.fm, s, nueff, p, I.ref, moving ? &fr : nullptr);
    F += pf.total_N();
    M += pf.total_moment_Nm();
    if (per_patch) per_patch->push_back(pf);
  }
  if (planes_)
    for (const auto& l : planes_->loads()) F += l.force, M += l.moment;
  if (disk_) {  // the disk's reaction on the vehicle, at the propeller
    const Vec3 Fp(disk_->thrust(), 0, 0);
    F += Fp;
    M += propeller_->position.cross(Fp) + Vec3(-propeller_->rotation_sign * disk_->torque(), 0, 0);
  }
  Vec6 w;
  w << F, M;
  if (wedge()) {  // the axisymmetric solution carries no side force or moment
    w.tail<5>().setZero();
  }
  return w;
}

Vec6 CfdFreeRunningFlow::advance(const BodyMotion& m) {
  Impl& I = *impl_;
  const double h = m.t1 - m.t0;
  if (std::abs(h - case_.flow.dt) > 1e-9 * case_.flow.dt)
    throw std::runtime_error("the CFD free run advances with the case's constant time step " + format_number(case_.flow.dt) +
                             " s; the coupling asked for a step of " + format_number(h) + " s at t = " + format_number(m.t0) +
                             " s (an event inside a step); set the manoeuvre's event times on multiples of the time step");
  if (std::abs(m.t0 - I.accepted.time) > 1e-9 * std::max(1.0, std::abs(m.t0)))
    throw std::logic_error("free-running flow: step starts at " + format_number(m.t0) + " s, flow is at " +
                           format_number(I.accepted.time) + " s");
  if (wedge() && !surge_only(m.end.nu))
    throw std::runtime_error("a wedge (axisymmetric) mesh carries surge only; the body moves in another axis at t = " +
                             format_number(m.t1) + " s");
  // restart the step from the accepted fields
  FlowState& st = I.fields.state;
  st = I.accepted;
  restore_turbulence();
  I.frame.set_trial(m.t1, frame_of(m.end.nu));
  if (disk_) {  // J from the inflow at the start of the step, relative to the moving disk
    const FrameState f0 = I.frame.at(m.t0);
    const double inflow = disk_->inflow_speed(I.mesh, st.U.c, [&](const Vec3& x) { return f0.velocity_at(x); });
    report_.J = disk_->set_load_from_curves(*propeller_->curves, propeller_->diameter, m.rps, inflow);
  }
  if (planes_) {  // deflections at the end of the step, loads from the inflow at its start
    std::vector<double> delta;
    for (int i : plane_index_) delta.push_back(i >= 0 && i < static_cast<int>(m.planes.size()) ? m.planes[i] : 0.0);
    planes_->set_deflections(delta);
    const FrameState f0 = I.frame.at(m.t0);
    planes_->update(I.mesh, st.U.c, [&](const Vec3& x) { return f0.velocity_at(x); });
  }
  report_.last_residuals = I.flow->pimple_step(st);
  ++report_.pimple_steps;
  for (const Vec3& u : st.U.c)
    if (!u.allFinite()) throw std::runtime_error("the flow diverged at t = " + format_number(m.t1) + " s (non-finite velocity)");
  return wrench(st, m.t1, nullptr);
}

void CfdFreeRunningFlow::write_checkpoint(std::ostream& o) const {
  const Impl& I = *impl_;
  put_value(o, kCheckpointMagic);
  put_value(o, static_cast<std::int64_t>(I.mesh.n_cells));
  put_value(o, static_cast<std::int64_t>(I.mesh.n_faces()));
  const FlowState& s = I.accepted;
  put_field(o, s.U);
  put_field(o, s.p);
  put(o, s.phi);
  put(o, s.U_old);
  put(o, s.U_old_old);
  put(o, s.phi_old);
  put(o, s.phi_old_old);
  put_value(o, s.time);
  put_value(o, s.time_step);
  put_value(o, s.iteration);
  put_value(o, static_cast<char>(I.have_turbulence_state));
  if (I.have_turbulence_state) {
    put_field(o, I.k_acc);
    put_field(o, I.omega_acc);
    put(o, I.nut_acc);
  }
  const auto knots = I.frame.knots();
  put_value(o, static_cast<std::uint64_t>(knots.size()));
  for (const auto& [t, f] : knots) {
    put_value(o, t);
    put_value(o, f.v_NO_M);
    put_value(o, f.w_NM_M);
    put_value(o, f.x_O);
  }
  put_value(o, report_.run_up_steps);
  put_value(o, report_.steps);
  put_value(o, report_.pimple_steps);
}

void CfdFreeRunningFlow::read_checkpoint(std::istream& in, const std::string& file) {
  Impl& I = *impl_;
  try {
    std::uint64_t magic = 0;
    std::int64_t nc = 0, nf = 0;
    get_value(in, magic);
    get_value(in, nc);
    get_value(in, nf);
    if (!in || magic != kCheckpointMagic) throw std::runtime_error("not a freerun free-run checkpoint");
    if (nc != I.mesh.n_cells || nf != I.mesh.n_faces())
      throw std::runtime_error("written for a mesh of " + std::to_string(nc) + " cells, this mesh has " +
                               std::to_string(I.mesh.n_cells));
    const std::size_t ncell = I.mesh.n_cells, nb = I.mesh.n_faces() - I.mesh.n_internal_faces();
    FlowState s = I.fields.state;
    get_field(in, s.U, ncell, nb);
    get_field(in, s.p, ncell, nb);
    get(in, s.phi);
    get(in, s.U_old);
    get(in, s.U_old_old);
    get(in, s.phi_old);
    get(in, s.phi_old_old);
    get_value(in, s.time);
    get_value(in, s.time_step);
    get_value(in, s.iteration);
    char turb = 0;
    get_value(in, turb);
    if (static_cast<bool>(turb) != (I.fields.sst != nullptr)) throw std::runtime_error("turbulence model differs");
    if (turb) {
      get_field(in, I.k_acc, ncell, nb);
      get_field(in, I.omega_acc, ncell, nb);
      get(in, I.nut_acc);
      I.have_turbulence_state = true;
    }
    std::uint64_t nk = 0;
    get_value(in, nk);
    if (!in || nk > 64) throw std::runtime_error("bad frame history");
    std::vector<std::pair<double, FrameState>> knots(nk);
    for (auto& [t, f] : knots) {
      get_value(in, t);
      get_value(in, f.v_NO_M);
      get_value(in, f.w_NM_M);
      get_value(in, f.x_O);
    }
    get_value(in, report_.run_up_steps);
    get_value(in, report_.steps);
    get_value(in, report_.pimple_steps);
    if (!in) throw std::runtime_error("truncated");
    I.frame.set_knots(std::move(knots));
    I.accepted = s;
    I.fields.state = s;
    restore_turbulence();
    wrench(I.accepted, I.accepted.time, &report_.forces);
  } catch (const std::runtime_error& e) {
    throw InputError(file, "", "a free-run checkpoint of this case and mesh", e.what());
  }
}

void CfdFreeRunningFlow::save_turbulence() {
  Impl& I = *impl_;
  if (!I.fields.sst) return;
  I.k_acc = I.fields.sst->k();
  I.omega_acc = I.fields.sst->omega();
  I.nut_acc = I.fields.sst->nut();
  I.have_turbulence_state = true;
}

void CfdFreeRunningFlow::restore_turbulence() {
  Impl& I = *impl_;
  if (!I.have_turbulence_state) return;
  I.fields.sst->k() = I.k_acc;
  I.fields.sst->omega() = I.omega_acc;
  I.fields.sst->set_nut(I.nut_acc);
}

void CfdFreeRunningFlow::accept() {
  Impl& I = *impl_;
  I.frame.accept();
  I.accepted = I.fields.state;
  save_turbulence();
  ++report_.steps;
  wrench(I.accepted, I.accepted.time, &report_.forces);
  if (disk_) {
    report_.thrust_N = disk_->thrust();
    report_.torque_Nm = disk_->torque();
  }
  if (planes_) report_.plane_loads = planes_->loads();
}

}  // namespace freerun::cfd
