#include "cfd/models/actuator_surface.hpp"

#include "freerun/json_input.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace freerun::cfd {

LiftingPlane read_lifting_plane(JsonObjectReader& pr) {
  LiftingPlane p;
  p.name = pr.string("name");
  p.root = pr.quantity3("root", Dimension::length);
  const auto ax = pr.number_array("spanwise_direction");
  if (ax.size() == 3 && Vec3(ax[0], ax[1], ax[2]).norm() > 0) p.span_axis = Vec3(ax[0], ax[1], ax[2]).normalized();
  else pr.error("spanwise_direction", "3 components of a non-zero vector", std::to_string(ax.size()) + " components");
  p.span = pr.quantity("span", Dimension::length);
  if (auto pf = pr.optional_object("planform")) {
    for (const char* k : {"root_chord_m", "tip_chord_m", "hinge_fraction", "thickness_m"})
      if (pr.has(k)) pr.error(k, "no " + std::string(k) + " beside \"planform\" (the planform holds it)", "the key");
    Planform& f = p.planform;
    f.s = pf->number_array("s_m");
    f.leading_edge_x = pf->number_array("leading_edge_x_m");
    f.trailing_edge_x = pf->number_array("trailing_edge_x_m");
    f.thickness = pf->number_array("thickness_m");
    const std::size_t n = f.s.size();
    if (n < 2) pf->error("s_m", "at least 2 stations", std::to_string(n));
    for (const auto& [k, v] : {std::pair{"leading_edge_x_m", &f.leading_edge_x}, {"trailing_edge_x_m", &f.trailing_edge_x},
                               {"thickness_m", &f.thickness}})
      if (v->size() != n) pf->error(k, std::to_string(n) + " values (one per s_m)", std::to_string(v->size()));
    bool ok = n >= 2 && f.leading_edge_x.size() == n && f.trailing_edge_x.size() == n && f.thickness.size() == n;
    if (ok && (std::abs(f.s.front()) > 1e-9 || std::abs(f.s.back() - p.span) > 1e-9 * std::max(1.0, p.span)))
      pf->error("s_m", "stations from 0 (the root) to span_m = " + format_number(p.span),
                format_number(f.s.front()) + " to " + format_number(f.s.back())), ok = false;
    for (std::size_t i = 0; ok && i < n; ++i) {
      const double c = f.leading_edge_x[i] - f.trailing_edge_x[i];
      if (i > 0 && !(f.s[i] > f.s[i - 1]))
        pf->error("s_m", "increasing stations", format_number(f.s[i - 1]) + " then " + format_number(f.s[i])), ok = false;
      else if (!(c > 0))
        pf->error("trailing_edge_x_m", "every trailing edge aft of its leading edge (body x forward)",
                  "chord " + format_number(c) + " m at s = " + format_number(f.s[i]) + " m"), ok = false;
      else if (!(f.thickness[i] > 0) || f.thickness[i] > 0.2 * c * (1 + 1e-12))
        pf->error("thickness_m", "a slab thickness > 0 and no more than a fifth of the local chord (" + format_number(0.2 * c) + " m)",
                  format_number(f.thickness[i]) + " m at s = " + format_number(f.s[i]) + " m"), ok = false;
    }
    if (ok) {
      p.root_chord = f.chord(0), p.tip_chord = f.chord(p.span);
      p.thickness = *std::max_element(f.thickness.begin(), f.thickness.end());
    } else {
      p.planform = Planform{};
    }
  } else {
    p.root_chord = pr.quantity("root_chord", Dimension::length);
    p.tip_chord = pr.quantity("tip_chord", Dimension::length);
    p.hinge_fraction = pr.number("hinge_fraction");
    p.thickness = pr.quantity("thickness", Dimension::length);
  }
  p.aspect_ratio_factor = pr.number("aspect_ratio_factor");
  p.cd0 = pr.number("cd0");
  p.oswald = pr.number("oswald");
  p.alpha_stall = pr.quantity("alpha_stall", Dimension::angle);
  p.alpha_width = pr.quantity("alpha_width", Dimension::angle);
  p.strips = pr.integer("strips");
  p.sampling = read_inflow_sampling(pr);
  p.settings_file = pr.file();
  p.settings_path = pr.path();
  return p;
}

InflowSampling read_inflow_sampling(JsonObjectReader& r) {
  const auto s = r.optional_choice("inflow_sampling", {"ahead", "wall_following", "slender_body"});
  if (s && *s == "wall_following") return InflowSampling::wall_following;
  if (s && *s == "slender_body") return InflowSampling::slender_body;
  return InflowSampling::ahead;
}

const char* to_string(InflowSampling s) {
  switch (s) {
    case InflowSampling::wall_following: return "wall_following";
    case InflowSampling::slender_body: return "slender_body";
    default: return "ahead";
  }
}

double slender_body_kwb(double t) {
  // NACA Report 1307 (Pitts, Nielsen & Kaattari 1957), slender-body K_W(B):
  // (2/pi) {(1 + t^4) [atan((1/t - t)/2)/2 + pi/4] - t^2 [(1/t - t) + 2 atan t]} / (1 - t)^2
  constexpr double pi_ = 3.14159265358979323846;
  if (!(t >= 0 && t < 1)) throw std::invalid_argument("slender_body_kwb: r/s in [0, 1)");
  if (t < 1e-12) return 1.0;
  const double num = (1 + t * t * t * t) * (0.5 * std::atan(0.5 * (1 / t - t)) + pi_ / 4) - t * t * ((1 / t - t) + 2 * std::atan(t));
  return 2 / pi_ * num / ((1 - t) * (1 - t));
}

double slender_body_kbw(double t) { return (1 + t) * (1 + t) - slender_body_kwb(t); }

namespace {
double interp(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), at);
  const std::size_t i = static_cast<std::size_t>(it - x.begin());
  const double w = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}
}  // namespace

double Planform::chord(double at) const { return interp(s, leading_edge_x, at) - interp(s, trailing_edge_x, at); }
double Planform::leading_edge(double at) const { return interp(s, leading_edge_x, at); }
double Planform::thickness_at(double at) const { return interp(s, thickness, at); }
double Planform::area() const {
  double a = 0;
  for (std::size_t i = 1; i < s.size(); ++i)
    a += 0.5 * (s[i] - s[i - 1]) * ((leading_edge_x[i] - trailing_edge_x[i]) + (leading_edge_x[i - 1] - trailing_edge_x[i - 1]));
  return a;
}

namespace {
constexpr double pi = 3.14159265358979323846;

// The error of a plane's settings key found when the plane meets the mesh: in the file and
// at the path it was read from, or, for a plane built in memory, under its name.
InputError plane_error(const LiftingPlane& p, const std::string& key, const std::string& expected,
                       const std::string& found) {
  const std::string path = p.settings_file.empty() && p.settings_path.empty()
                               ? "actuator surface " + p.name + " " + key
                               : p.settings_path + "/" + key;
  return InputError(p.settings_file, path, expected + " (actuator surface " + p.name + ")", found);
}

// Deflected chord direction (leading to trailing edge) and normal of a plane.
void section_axes(const LiftingPlane& p, double delta, const Eigen::Matrix3d& R, Vec3& chord, Vec3& normal, Vec3& span) {
  const Vec3 s = p.span_axis.normalized();
  const Vec3 x = Vec3::UnitX();
  const Vec3 n = x.cross(s).normalized();
  // rotate (-x) and n about s by +delta: the trailing edge moves along +n
  chord = R * (-std::cos(delta) * x + std::sin(delta) * n);
  normal = R * (std::cos(delta) * n + std::sin(delta) * x);
  span = R * s;
}

// The mesh's wall faces, for the signed normal distance of a point from the nearest one
// (positive in the fluid: boundary face normals point out of the domain).
class WallSurface {
 public:
  explicit WallSurface(const Mesh& m) : m_(m) {
    for (const auto& p : m.patches)
      if (p.kind == PatchKind::wall)
        for (int f = p.start; f < p.start + p.size; ++f) faces_.push_back(f);
  }
  double distance(const Vec3& x) const {
    if (faces_.empty()) return std::numeric_limits<double>::infinity();
    double best = std::numeric_limits<double>::infinity();
    int bf = -1;
    for (int f : faces_) {
      const double d2 = (x - m_.Cf[f]).squaredNorm();
      if (d2 < best) best = d2, bf = f;
    }
    return -(x - m_.Cf[bf]).dot(m_.Sf[bf]) / m_.magSf[bf];
  }
  /// The point x + t s whose distance is `target`, with t found by bracketing outward from
  /// x in steps of a tenth of the span and bisection (the distance grows along s for a
  /// plane whose span axis points away from the hull). A strip whose centre lies inside the
  /// hull (target < 0: a buried root) samples inside it too, and sees the wall's velocity.
  Vec3 along_to_distance(const Vec3& x, const Vec3& s, double target, const LiftingPlane& p) const {
    if (faces_.empty())
      throw plane_error(p, "inflow_sampling", "a mesh with a wall patch (wall_following measures the distance from the wall)",
                        "no wall faces");
    auto f = [&](double t) { return distance(x + t * s) - target; };
    const double step = 0.1 * p.span;
    double a = 0, fa = f(0), b = 0, fb = fa;
    const double dir = fa < 0 ? 1.0 : -1.0;
    for (int i = 0; i < 60 && (fa < 0) == (fb < 0); ++i) {
      a = b, fa = fb;
      b = a + dir * step;
      fb = f(b);
    }
    if ((fa < 0) == (fb < 0))
      throw plane_error(p, "inflow_sampling",
                        "a point one chord ahead of every strip at the strip's distance from the wall, within 6 spans "
                        "along the span axis",
                        "none (is the span axis pointing away from the hull?)");
    for (int i = 0; i < 60; ++i) {
      const double c = 0.5 * (a + b), fc = f(c);
      if ((fc < 0) == (fa < 0)) a = c, fa = fc;
      else b = c, fb = fc;
    }
    // the distance to the nearest face centre jumps where the nearest face changes; a
    // bisection that closed on such a jump instead of a root is refused
    const double t = 0.5 * (a + b), miss = std::abs(f(t));
    if (miss > 0.05 * std::abs(target) + 1e-3)
      throw plane_error(p, "inflow_sampling",
                        "a point one chord ahead at the strip's wall distance " + format_number(target) + " m",
                        "a jump of the wall distance along the span axis there (" + format_number(miss) +
                            " m off; refine the mesh at the wall or use \"ahead\")");
    return x + t * s;
  }

 private:
  const Mesh& m_;
  std::vector<int> faces_;
};
}  // namespace

double LiftingPlane::lift_slope() const {
  const double A = effective_aspect_ratio();
  return 2 * pi * A / (2 + std::sqrt(A * A + 4));
}

bool LiftingPlane::IsValid(std::string* e) const {
  auto fail = [&](const char* m) {
    if (e) *e = name + ": " + m;
    return false;
  };
  if (!(span > 0 && root_chord > 0 && tip_chord > 0)) return fail("span and chords must be positive");
  if (!(thickness > 0)) return fail("thickness of the force slab must be positive");
  if (!(alpha_stall > 0 && alpha_width > 0)) return fail("stall angle and width must be positive");
  if (!(cd0 >= 0 && oswald > 0 && strips >= 1)) return fail("cd0 >= 0, oswald > 0 and at least one strip");
  if (std::abs(span_axis.x()) > 1e-9 * span_axis.norm()) return fail("span axis must be normal to the body x axis");
  return true;
}

SectionCoefficients section_coefficients(const LiftingPlane& p, double alpha) {
  const double sigma = 1.0 / (1.0 + std::exp(-(std::abs(alpha) - p.alpha_stall) / p.alpha_width));
  const double cl_lin = p.lift_slope() * alpha;
  SectionCoefficients c;
  c.cl = (1 - sigma) * cl_lin + sigma * 2 * std::sin(alpha) * std::cos(alpha);
  c.cd = p.cd0 + (1 - sigma) * cl_lin * cl_lin / (pi * p.oswald * p.effective_aspect_ratio()) +
         sigma * 2 * std::sin(alpha) * std::sin(alpha);
  return c;
}

ActuatorSurfaces::ActuatorSurfaces(std::vector<LiftingPlane> planes, double density)
    : planes_(std::move(planes)), rho_(density), delta_(planes_.size(), 0.0), loads_(planes_.size()) {
  for (const auto& p : planes_) {
    std::string e;
    if (!p.IsValid(&e)) throw std::invalid_argument("actuator surface " + e);
  }
}

void ActuatorSurfaces::set_deflections(const std::vector<double>& d) {
  if (d.size() != planes_.size()) throw std::invalid_argument("one deflection per plane");
  delta_ = d;
}

void ActuatorSurfaces::locate(const Mesh& mesh, const BodyPose& pose) {
  pose_ = pose;
  strips_.clear();
  for (std::size_t ip = 0; ip < planes_.size(); ++ip) {
    const auto& p = planes_[ip];
    const Vec3 s = p.span_axis.normalized();
    for (int k = 0; k < p.strips; ++k) {
      Strip st;
      st.plane = static_cast<int>(ip);
      const double eta = (k + 0.5) / p.strips;
      st.width = p.span / p.strips;
      const Vec3 hinge = p.root + eta * p.span * s;
      if (p.planform.empty()) {
        st.chord = p.root_chord + eta * (p.tip_chord - p.root_chord);
        st.hinge_fraction = p.hinge_fraction;
        st.thickness = p.thickness;
      } else {
        st.chord = p.planform.chord(eta * p.span);
        st.hinge_fraction = (p.planform.leading_edge(eta * p.span) - p.root.x()) / st.chord;
        st.thickness = p.planform.thickness_at(eta * p.span);
      }
      st.le_body = hinge + st.hinge_fraction * st.chord * Vec3::UnitX();
      strips_.push_back(st);
    }
  }
  // candidate cells: the box that any deflection up to about +-30 deg sweeps; the slab of
  // the deflected plane is chosen among them at every update
  const WallSurface walls(mesh);
  samples_.clear();
  interference_.assign(planes_.size(), PlaneInterference{});
  for (std::size_t ip = 0; ip < planes_.size(); ++ip) {
    const auto& p = planes_[ip];
    if (p.sampling != InflowSampling::slender_body) continue;
    if (!std::isfinite(walls.distance(Vec3::Zero())))
      throw plane_error(p, "inflow_sampling", "a mesh with a wall patch (slender_body finds the body radius on it)", "no wall faces");
    // the body radius along the span axis at the root: the root's distance from the body x
    // axis less its distance from the wall
    const double r_root = std::hypot(p.root.y(), p.root.z());
    PlaneInterference& f = interference_[ip];
    f.body_radius = r_root - walls.distance(pose.R * p.root + pose.origin);
    f.tau = f.body_radius / (r_root + p.span);
    if (!(f.tau >= 0 && f.tau < 1))
      throw plane_error(p, "inflow_sampling", "a plane rooted on the body, 0 <= r/s < 1 (slender_body)",
                        "body radius " + format_number(f.body_radius) + " m for a tip " + format_number(r_root + p.span) + " m from the axis");
    f.kwb = slender_body_kwb(f.tau);
  }
  for (auto& st : strips_) {
    const auto& p = planes_[st.plane];
    const Vec3 s = p.span_axis.normalized(), n = Vec3::UnitX().cross(s).normalized();
    const Vec3 hinge = st.le_body - st.hinge_fraction * st.chord * Vec3::UnitX();
    const double reach = std::max(st.hinge_fraction, 1 - st.hinge_fraction) * st.chord;
    const double half_t = 0.5 * st.thickness + 0.5 * reach;
    double best = std::numeric_limits<double>::infinity();
    StripSample ss;
    ss.plane = st.plane;
    ss.centre_mesh = pose.R * hinge + pose.origin;
    ss.chord = st.chord, ss.leading_edge_x = st.le_body.x(), ss.thickness = st.thickness;
    Vec3 sample = pose.R * (st.le_body + st.chord * Vec3::UnitX()) + pose.origin;  // one chord ahead
    ss.centre_wall_distance = walls.distance(ss.centre_mesh);
    if (p.sampling == InflowSampling::wall_following) sample = walls.along_to_distance(sample, pose.R * s, ss.centre_wall_distance, p);
    if (p.sampling == InflowSampling::slender_body) sample = pose.R * (st.le_body - 0.5 * st.chord * Vec3::UnitX()) + pose.origin;  // mid-chord
    ss.sample_mesh = sample;
    ss.sample_wall_distance = walls.distance(sample);
    samples_.push_back(ss);
    for (int c = 0; c < mesh.n_cells; ++c) {
      const Vec3 d = pose.R.transpose() * (mesh.C[c] - pose.origin) - hinge;  // body axes
      if (std::abs(d.dot(s)) <= 0.5 * st.width && std::abs(d.dot(n)) <= half_t && std::abs(d.x()) <= reach + 0.5 * st.thickness)
        st.candidates.push_back(c);
      const double dist = (mesh.C[c] - sample).squaredNorm();
      if (dist < best) best = dist, st.sample_cell = c;
    }
    // every cell as near as the nearest (to round-off): a sample point on a symmetry plane
    // of the mesh sees the mean of the mirrored cells, not whichever comes first
    st.sample_cells.clear();
    for (int c = 0; c < mesh.n_cells; ++c)
      if ((mesh.C[c] - sample).squaredNorm() <= best * (1 + 1e-9) + 1e-24) st.sample_cells.push_back(c);
  }
  const auto d0 = delta_;
  std::fill(delta_.begin(), delta_.end(), 0.0);
  assign_cells(mesh);
  for (std::size_t k = 0; k < strips_.size(); ++k) samples_[k].cells = static_cast<int>(strips_[k].cells.size());
  delta_ = d0;
  assign_cells(mesh);
}

void ActuatorSurfaces::assign_cells(const Mesh& mesh) {
  for (auto& st : strips_) {
    const auto& p = planes_[st.plane];
    Vec3 chord, normal, span;
    section_axes(p, delta_[st.plane], Eigen::Matrix3d::Identity(), chord, normal, span);
    const Vec3 hinge = st.le_body - st.hinge_fraction * st.chord * Vec3::UnitX();
    st.cells.clear();
    st.volume = 0;
    for (int c : st.candidates) {
      const Vec3 d = pose_.R.transpose() * (mesh.C[c] - pose_.origin) - hinge;
      const double along_chord = d.dot(chord);
      if (std::abs(d.dot(normal)) <= 0.5 * st.thickness && along_chord >= -st.hinge_fraction * st.chord &&
          along_chord <= (1 - st.hinge_fraction) * st.chord) {
        st.cells.push_back(c);
        st.volume += mesh.V[c];
      }
    }
    if (st.cells.empty())
      throw plane_error(p, p.planform.empty() ? "thickness_m" : "planform/thickness_m",
                        "cells inside every strip of the plane (refine the mesh, thicken the slab or use fewer strips)",
                        "a strip with no cell centre (slab " + format_number(st.thickness) + " m, chord " +
                            format_number(st.chord) + " m, " +
                            std::to_string(p.strips) + " strips)");
  }
}

void ActuatorSurfaces::compute(std::size_t k, const Vec3& w) {
  auto& st = strips_[k];
  const auto& p = planes_[st.plane];
  Vec3 chord, normal, span;
  section_axes(p, delta_[st.plane], pose_.R, chord, normal, span);
  const Vec3 w2 = w - w.dot(span) * span;  // in the section plane
  const double V2 = w2.squaredNorm();
  if (V2 <= 0) {
    st.force_mesh.setZero();
    return;
  }
  const double alpha = std::atan2(w2.dot(normal), w2.dot(chord));
  st.alpha = alpha;
  const auto c = section_coefficients(p, alpha);
  const Vec3 drag_dir = w2.normalized();
  Vec3 lift_dir = span.cross(drag_dir);
  if (lift_dir.dot(normal) < 0) lift_dir = -lift_dir;  // C_L > 0 pushes along +normal
  const double q = 0.5 * rho_ * V2 * st.chord * st.width;
  st.force_mesh = q * (c.cl * lift_dir + c.cd * drag_dir);
}

void ActuatorSurfaces::compute_slender(std::size_t k, const Vec3& w, double ratio) {
  auto& st = strips_[k];
  const auto& p = planes_[st.plane];
  Vec3 chord, normal, span, chord0, normal0, span0;
  section_axes(p, delta_[st.plane], pose_.R, chord, normal, span);
  section_axes(p, 0.0, pose_.R, chord0, normal0, span0);
  const Vec3 w2 = w - w.dot(span) * span;
  const double V2 = w2.squaredNorm() * ratio * ratio;
  if (!(V2 > 0)) {
    st.force_mesh.setZero();
    return;
  }
  // the body's incidence at the plane times K_W(B), less the deflection
  const double alpha_body = std::atan2(w2.dot(normal0), w2.dot(chord0));
  const double alpha = interference_[st.plane].kwb * alpha_body - delta_[st.plane];
  st.alpha = alpha;
  const auto c = section_coefficients(p, alpha);
  const Vec3 drag_dir = w2.normalized();
  Vec3 lift_dir = span.cross(drag_dir);
  if (lift_dir.dot(normal0) < 0) lift_dir = -lift_dir;
  const double q = 0.5 * rho_ * V2 * st.chord * st.width;
  st.force_mesh = q * (c.cl * lift_dir + c.cd * drag_dir);
}

void ActuatorSurfaces::update(const Mesh& mesh, const std::vector<Vec3>& U,
                              const std::function<Vec3(const Vec3&)>& frame) {
  assign_cells(mesh);
  for (std::size_t k = 0; k < strips_.size(); ++k) {
    // the fluid's velocity from the cells ahead, the plane's own velocity at its quarter
    // chord: with the frame velocity taken at the sampling point instead, a turning body's
    // planes would see the rotation with the lever arm of the point one chord ahead
    const auto& st = strips_[k];
    const auto& p = planes_[st.plane];
    Vec3 chord, normal, span;
    section_axes(p, delta_[st.plane], Eigen::Matrix3d::Identity(), chord, normal, span);
    const Vec3 hinge = st.le_body - st.hinge_fraction * st.chord * Vec3::UnitX();
    const Vec3 qc_mesh = pose_.R * (hinge + (0.25 - st.hinge_fraction) * st.chord * chord) + pose_.origin;
    Vec3 u_fluid = Vec3::Zero();
    for (int c : st.sample_cells) u_fluid += U[c];
    u_fluid /= static_cast<double>(st.sample_cells.size());
    const Vec3 u_frame = frame ? frame(qc_mesh) : Vec3::Zero();
    if (p.sampling == InflowSampling::slender_body) {
      // the undisturbed inflow's direction, the local axial speed where the plane stands
      const Vec3 w_inf = far_field_ - u_frame, aft = -(pose_.R * Vec3::UnitX());
      const double ax_inf = w_inf.dot(aft);
      const double ratio = ax_inf > 0 ? std::max(0.0, (u_fluid - u_frame).dot(aft)) / ax_inf : 0.0;
      samples_[k].speed_ratio = ratio;
      compute_slender(k, w_inf, ratio);
    } else {
      compute(k, u_fluid - u_frame);
    }
  }
  // loads on the vehicle, body axes
  for (auto& l : loads_) l = PlaneLoad{};
  std::vector<int> n(planes_.size(), 0);
  for (auto& st : strips_) {
    const auto& p = planes_[st.plane];
    const Vec3 F = pose_.R.transpose() * st.force_mesh;
    Vec3 chord, normal, span;
    section_axes(p, delta_[st.plane], Eigen::Matrix3d::Identity(), chord, normal, span);
    const Vec3 hinge = st.le_body - st.hinge_fraction * st.chord * Vec3::UnitX();
    const Vec3 arm = hinge + (0.25 - st.hinge_fraction) * st.chord * chord;  // quarter chord
    loads_[st.plane].force += F;
    loads_[st.plane].moment += arm.cross(F);
    loads_[st.plane].mean_alpha += st.alpha;
    ++n[st.plane];
  }
  for (std::size_t ip = 0; ip < loads_.size(); ++ip) loads_[ip].mean_alpha /= std::max(n[ip], 1);
}

void ActuatorSurfaces::update_uniform(const Vec3& w) {
  for (std::size_t k = 0; k < strips_.size(); ++k) compute(k, w);
  for (auto& l : loads_) l = PlaneLoad{};
  for (auto& st : strips_) loads_[st.plane].force += pose_.R.transpose() * st.force_mesh;
}

void ActuatorSurfaces::add(const Mesh& mesh, const FlowState&, std::vector<Vec3>& su, std::vector<double>&) const {
  for (const auto& st : strips_) {
    const Vec3 f = -st.force_mesh / (rho_ * st.volume);  // the fluid receives the reaction
    for (int c : st.cells) su[c] += f;
  }
  (void)mesh;
}

Vec3 ActuatorSurfaces::integrated_fluid_force(const Mesh& mesh) const {
  std::vector<Vec3> su(mesh.n_cells, Vec3::Zero());
  std::vector<double> sp(mesh.n_cells, 0.0);
  add(mesh, FlowState{}, su, sp);
  Vec3 F = Vec3::Zero();
  for (int c = 0; c < mesh.n_cells; ++c) F += rho_ * su[c] * mesh.V[c];
  return F;
}

}  // namespace freerun::cfd
