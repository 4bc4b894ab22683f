#include "cfd/models/actuator_surface.hpp"

#include "freerun/json_input.hpp"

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
  p.root_chord = pr.quantity("root_chord", Dimension::length);
  p.tip_chord = pr.quantity("tip_chord", Dimension::length);
  p.hinge_fraction = pr.number("hinge_fraction");
  p.thickness = pr.quantity("thickness", Dimension::length);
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
  const auto s = r.optional_choice("inflow_sampling", {"ahead", "wall_following"});
  return s && *s == "wall_following" ? InflowSampling::wall_following : InflowSampling::ahead;
}

const char* to_string(InflowSampling s) { return s == InflowSampling::wall_following ? "wall_following" : "ahead"; }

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
      st.chord = p.root_chord + eta * (p.tip_chord - p.root_chord);
      const Vec3 hinge = p.root + eta * p.span * s;
      st.le_body = hinge + p.hinge_fraction * st.chord * Vec3::UnitX();
      strips_.push_back(st);
    }
  }
  // candidate cells: the box that any deflection up to about +-30 deg sweeps; the slab of
  // the deflected plane is chosen among them at every update
  const WallSurface walls(mesh);
  samples_.clear();
  for (auto& st : strips_) {
    const auto& p = planes_[st.plane];
    const Vec3 s = p.span_axis.normalized(), n = Vec3::UnitX().cross(s).normalized();
    const Vec3 hinge = st.le_body - p.hinge_fraction * st.chord * Vec3::UnitX();
    const double reach = std::max(p.hinge_fraction, 1 - p.hinge_fraction) * st.chord;
    const double half_t = 0.5 * p.thickness + 0.5 * reach;
    double best = std::numeric_limits<double>::infinity();
    StripSample ss;
    ss.plane = st.plane;
    ss.centre_mesh = pose.R * hinge + pose.origin;
    Vec3 sample = pose.R * (st.le_body + st.chord * Vec3::UnitX()) + pose.origin;  // one chord ahead
    ss.centre_wall_distance = walls.distance(ss.centre_mesh);
    if (p.sampling == InflowSampling::wall_following) sample = walls.along_to_distance(sample, pose.R * s, ss.centre_wall_distance, p);
    ss.sample_mesh = sample;
    ss.sample_wall_distance = walls.distance(sample);
    samples_.push_back(ss);
    for (int c = 0; c < mesh.n_cells; ++c) {
      const Vec3 d = pose.R.transpose() * (mesh.C[c] - pose.origin) - hinge;  // body axes
      if (std::abs(d.dot(s)) <= 0.5 * st.width && std::abs(d.dot(n)) <= half_t && std::abs(d.x()) <= reach + 0.5 * p.thickness)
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
  assign_cells(mesh);
}

void ActuatorSurfaces::assign_cells(const Mesh& mesh) {
  for (auto& st : strips_) {
    const auto& p = planes_[st.plane];
    Vec3 chord, normal, span;
    section_axes(p, delta_[st.plane], Eigen::Matrix3d::Identity(), chord, normal, span);
    const Vec3 hinge = st.le_body - p.hinge_fraction * st.chord * Vec3::UnitX();
    st.cells.clear();
    st.volume = 0;
    for (int c : st.candidates) {
      const Vec3 d = pose_.R.transpose() * (mesh.C[c] - pose_.origin) - hinge;
      const double along_chord = d.dot(chord);
      if (std::abs(d.dot(normal)) <= 0.5 * p.thickness && along_chord >= -p.hinge_fraction * st.chord &&
          along_chord <= (1 - p.hinge_fraction) * st.chord) {
        st.cells.push_back(c);
        st.volume += mesh.V[c];
      }
    }
    if (st.cells.empty())
      throw plane_error(p, "thickness_m",
                        "cells inside every strip of the plane (refine the mesh, thicken the slab or use fewer strips)",
                        "a strip with no cell centre (slab " + format_number(p.thickness) + " m, " +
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
    const Vec3 hinge = st.le_body - p.hinge_fraction * st.chord * Vec3::UnitX();
    const Vec3 qc_mesh = pose_.R * (hinge + (0.25 - p.hinge_fraction) * st.chord * chord) + pose_.origin;
    Vec3 u_fluid = Vec3::Zero();
    for (int c : st.sample_cells) u_fluid += U[c];
    u_fluid /= static_cast<double>(st.sample_cells.size());
    compute(k, u_fluid - (frame ? frame(qc_mesh) : Vec3::Zero()));
  }
  // loads on the vehicle, body axes
  for (auto& l : loads_) l = PlaneLoad{};
  std::vector<int> n(planes_.size(), 0);
  for (auto& st : strips_) {
    const auto& p = planes_[st.plane];
    const Vec3 F = pose_.R.transpose() * st.force_mesh;
    Vec3 chord, normal, span;
    section_axes(p, delta_[st.plane], Eigen::Matrix3d::Identity(), chord, normal, span);
    const Vec3 hinge = st.le_body - p.hinge_fraction * st.chord * Vec3::UnitX();
    const Vec3 arm = hinge + (0.25 - p.hinge_fraction) * st.chord * chord;  // quarter chord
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
