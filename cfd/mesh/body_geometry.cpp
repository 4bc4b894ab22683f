#include "cfd/mesh/body_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include <Eigen/Geometry>

#include "cfd/mesh/wall_distance.hpp"
#include "freerun/json_input.hpp"

namespace freerun::cfd {
namespace {

constexpr double pi = 3.14159265358979323846;

/// NACA four-digit symmetric half-thickness per chord, closed trailing edge.
double naca4_closed(double xi, double t) {
  xi = std::clamp(xi, 0.0, 1.0);
  return 5 * t * (0.2969 * std::sqrt(xi) - 0.1260 * xi - 0.3516 * xi * xi + 0.2843 * xi * xi * xi -
                  0.1036 * xi * xi * xi * xi);
}
/// Location of the maximum thickness of the four-digit section (per chord).
constexpr double naca4_max_xi = 0.2998;

std::vector<double> cosine_points(int n) {
  std::vector<double> s(n + 1);
  for (int i = 0; i <= n; ++i) s[i] = 0.5 * (1 - std::cos(pi * i / n));
  return s;
}

int count_for(double length, double resolution, int minimum) {
  return std::max(minimum, static_cast<int>(std::ceil(length / resolution)));
}

/// A closed foil solid: K+1 chordwise rings of 2n vertices, ring k point (i, side) =
/// place(k, i, side) for i = 0 (leading edge) .. n (trailing edge), side +1 / -1 (the
/// same point at i = 0 and n). The first ring is closed by a fan; the last by a fan when
/// cap_levels == 0, else by a cap: at station i a half ellipse from the + side over
/// cap(i) (the outward semi-axis vector) to the - side.
SurfaceSolid foil_solid(std::string name, int n, int K, const std::function<Vec3(int, int, int)>& place,
                        int cap_levels, const std::function<Vec3(int)>& cap) {
  SurfaceSolid s;
  s.name = std::move(name);
  std::vector<int> prev;
  auto ring_point = [&](int k, int m) {
    const int i = m <= n ? m : 2 * n - m;
    return place(k, i, m <= n ? 1 : -1);
  };
  auto fan = [&](const std::vector<int>& ids, bool first) {
    Vec3 c = Vec3::Zero();
    for (int id : ids) c += s.vertices[id];
    c /= static_cast<double>(ids.size());
    const int ci = static_cast<int>(s.vertices.size());
    s.vertices.push_back(c);
    const int N = static_cast<int>(ids.size());
    for (int m = 0; m < N; ++m)
      s.triangles.push_back(first ? std::array<int, 3>{ci, ids[(m + 1) % N], ids[m]}
                                  : std::array<int, 3>{ci, ids[m], ids[(m + 1) % N]});
  };
  for (int k = 0; k <= K; ++k) {
    std::vector<int> ids(2 * n);
    for (int m = 0; m < 2 * n; ++m) {
      ids[m] = static_cast<int>(s.vertices.size());
      s.vertices.push_back(ring_point(k, m));
    }
    if (k == 0) {
      fan(ids, true);
    } else {
      triangulate_band(s, prev, ids);
    }
    prev = ids;
  }
  if (cap_levels <= 0) {
    fan(prev, false);
  } else {
    const int M = cap_levels;
    std::vector<std::vector<int>> col(n + 1);
    for (int i = 1; i < n; ++i) {
      col[i].resize(2 * M + 1);
      col[i][0] = prev[i];
      col[i][2 * M] = prev[2 * n - i];
      const Vec3 p = s.vertices[prev[i]], q = s.vertices[prev[2 * n - i]];
      const Vec3 c = 0.5 * (p + q), a = cap(i);
      for (int j = 1; j < 2 * M; ++j) {
        const double phi = pi * j / (2.0 * M);
        col[i][j] = static_cast<int>(s.vertices.size());
        s.vertices.push_back(c + std::cos(phi) * (p - c) + std::sin(phi) * a);
      }
    }
    triangulate_cap(s, prev[0], prev[n], col, n, M);
  }
  orient_outward(s);
  return s;
}

/// A closed body of revolution r(x, theta) (theta from +y toward +z) on stations xs: a
/// pole vertex where the radius at an end station is zero, otherwise a flat disc.
SurfaceSolid revolved_solid(std::string name, const std::vector<double>& xs, int sectors,
                            const std::function<double(double, double)>& radius) {
  SurfaceSolid s;
  s.name = std::move(name);
  const int N = static_cast<int>(xs.size());
  std::vector<std::vector<int>> ring(N);
  for (int k = 0; k < N; ++k) {
    const bool pole = radius(xs[k], 0.5 * pi) <= 0 && (k == 0 || k == N - 1);
    if (pole) {
      ring[k].assign(sectors, static_cast<int>(s.vertices.size()));
      s.vertices.push_back(Vec3(xs[k], 0, 0));
      continue;
    }
    for (int m = 0; m < sectors; ++m) {
      const double th = 2 * pi * m / sectors, r = radius(xs[k], th);
      ring[k].push_back(static_cast<int>(s.vertices.size()));
      s.vertices.push_back(Vec3(xs[k], r * std::cos(th), r * std::sin(th)));
    }
  }
  auto disc = [&](int k, bool first) {
    const int c = static_cast<int>(s.vertices.size());
    s.vertices.push_back(Vec3(xs[k], 0, 0));
    for (int m = 0; m < sectors; ++m) {
      const int a = ring[k][m], b = ring[k][(m + 1) % sectors];
      s.triangles.push_back(first ? std::array<int, 3>{c, b, a} : std::array<int, 3>{c, a, b});
    }
  };
  if (ring[0][0] != ring[0][std::min(1, sectors - 1)] || sectors == 1) disc(0, true);
  for (int k = 0; k + 1 < N; ++k)
    for (int m = 0; m < sectors; ++m) {
      const int a0 = ring[k][m], b0 = ring[k][(m + 1) % sectors], a1 = ring[k + 1][m], b1 = ring[k + 1][(m + 1) % sectors];
      if (a0 != b0) s.triangles.push_back({a0, b0, b1});
      if (a1 != b1) s.triangles.push_back({a0, b1, a1});
    }
  if (ring[N - 1][0] != ring[N - 1][1]) disc(N - 1, false);
  orient_outward(s);
  return s;
}

/// Stations between a and b, uniform in arc length of the meridian curve r(x) (the nose's
/// infinite slope gets its points), about `resolution` apart.
std::vector<double> arc_stations(double a, double b, const std::function<double(double)>& r, double resolution) {
  const int nt = 20000;
  std::vector<double> tx(nt + 1), ts(nt + 1, 0.0);
  for (int i = 0; i <= nt; ++i) {
    tx[i] = a + (b - a) * 0.5 * (1 - std::cos(pi * i / nt));
    if (i) ts[i] = ts[i - 1] + std::hypot(tx[i] - tx[i - 1], r(tx[i]) - r(tx[i - 1]));
  }
  const int n = count_for(ts.back(), resolution, 8);
  std::vector<double> xs(n + 1);
  for (int k = 0; k <= n; ++k) {
    const double s = ts.back() * k / n;
    const auto it = std::lower_bound(ts.begin(), ts.end(), s);
    const std::size_t j = std::clamp<std::size_t>(static_cast<std::size_t>(it - ts.begin()), 1, nt);
    const double w = (s - ts[j - 1]) / std::max(1e-300, ts[j] - ts[j - 1]);
    xs[k] = tx[j - 1] + w * (tx[j] - tx[j - 1]);
  }
  xs.front() = a;
  xs.back() = b;
  return xs;
}

class GeometryCasing final : public CasingShape {
 public:
  explicit GeometryCasing(BodyGeometry g) : g_(std::move(g)) {}
  double height(double x, double phi) const override {
    return g_.casing_height(x * g_.scale_ratio + g_.origin_x(), phi) / g_.scale_ratio;
  }

 private:
  BodyGeometry g_;
};

std::vector<double> read_increasing(JsonObjectReader& r, std::string_view name, std::size_t min_size) {
  auto v = r.quantity_array(name, Dimension::length);
  const std::string key = std::string(name) + "_m";
  if (v.size() < min_size) {
    r.error(key, "at least " + std::to_string(min_size) + " values", std::to_string(v.size()));
    return v;
  }
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) {
      r.error(key + "/" + std::to_string(i), "values increasing",
              format_number(v[i - 1]) + " then " + format_number(v[i]));
      break;
    }
  return v;
}

void require_positive(JsonObjectReader& r, std::string_view key, double v) {
  r.require(v > 0, key, "a positive value", format_number(v));
}

void same_size(JsonObjectReader& r, std::string_view key, std::size_t n, std::size_t expected) {
  r.require(n == expected, key, std::to_string(expected) + " values", std::to_string(n));
}

}  // namespace

// ---- interpolation ----------------------------------------------------------------------

MonotoneCubic::MonotoneCubic(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  const std::size_t n = x_.size();
  d_.assign(n, 0.0);
  if (n < 2) return;
  std::vector<double> delta(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) delta[i] = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
  d_[0] = delta[0];
  d_[n - 1] = delta[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (delta[i - 1] * delta[i] <= 0) continue;
    const double h0 = x_[i] - x_[i - 1], h1 = x_[i + 1] - x_[i];
    const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
    d_[i] = (w1 + w2) / (w1 / delta[i - 1] + w2 / delta[i]);
  }
}

double MonotoneCubic::operator()(double x) const {
  if (x_.empty()) return 0;
  if (x <= x_.front()) return y_.front();
  if (x >= x_.back()) return y_.back();
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - x_.begin()) - 1;
  const double h = x_[i + 1] - x_[i], t = (x - x_[i]) / h;
  const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t), h01 = t * t * (3 - 2 * t),
               h11 = t * t * (t - 1);
  return h00 * y_[i] + h10 * h * d_[i] + h01 * y_[i + 1] + h11 * h * d_[i + 1];
}

double linear_extrapolated(const std::vector<double>& x, const std::vector<double>& y, double v) {
  if (x.size() == 1) return y[0];
  std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin());
  i = std::clamp<std::size_t>(i, 1, x.size() - 1);
  const double w = (v - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

// ---- evaluation ---------------------------------------------------------------------------

double BodyGeometry::hull_radius(double x) const {
  const Hull& h = hull;
  if (x <= h.nose_start_x || x > h.end_x) return 0;
  if (x < h.nose_start_x + h.nose_length) {
    const double u = 1 - (x - h.nose_start_x) / h.nose_length;
    return h.radius * std::pow(std::max(0.0, 1 - std::pow(u, h.nose_inner_exponent)), 1 / h.nose_outer_exponent);
  }
  if (x <= h.tail_start_x) return h.radius;
  const double u = (x - h.tail_start_x) / h.tail_length;
  return h.radius * std::max(0.0, 1 - std::pow(u, h.tail_exponent));
}

double BodyGeometry::profile_radius(double x) const {
  double r = hull_radius(x);
  if (hub.present && x >= hub.start_x && x <= hub.end_x) {
    double rh = hub.radius;
    if (x > hub.cylinder_end_x) {
      const double u = (x - hub.cylinder_end_x) / (hub.end_x - hub.cylinder_end_x);
      rh = hub.radius * std::sqrt(std::max(0.0, 1 - u * u));
    }
    r = std::max(r, rh);
  }
  return r;
}

double BodyGeometry::profile_end_x() const { return hub.present ? std::max(hub.end_x, hull.end_x) : hull.end_x; }

double BodyGeometry::casing_height(double x, double phi) const {
  if (!casing.present || std::abs(phi) > 0.5 * pi || x <= casing.fore_end_x || x >= casing.aft_end_x) return 0;
  return std::max(0.0, profile_h_(x)) * std::max(0.0, section_f_(std::abs(phi)));
}

double BodyGeometry::stern_hinge_x() const {
  const double s = stern_planes.hinge_s;
  return stern_le(s) + stern_planes.hinge_chord_fraction * (stern_te(s) - stern_le(s));
}

double BodyGeometry::sail_plane_hinge_x() const {
  return sail_planes.leading_edge_x + sail_planes.hinge_chord_fraction * sail_planes.chord;
}

void BodyGeometry::prepare() {
  if (!casing.present) return;
  const double R = hull.radius, H = casing.top_z - R;
  std::vector<double> phi, f;
  for (std::size_t i = 0; i < casing.section_y.size(); ++i) {
    phi.push_back(std::atan2(std::abs(casing.section_y[i]), casing.section_z[i]));
    f.push_back(std::max(0.0, (std::hypot(casing.section_y[i], casing.section_z[i]) - R) / H));
  }
  // mirrored about the centreline, so the section is even in phi and smooth across the top
  std::vector<double> mp, mf;
  for (std::size_t i = phi.size(); i-- > 0;)
    if (phi[i] > 0) mp.push_back(-phi[i]), mf.push_back(f[i]);
  for (std::size_t i = 0; i < phi.size(); ++i) mp.push_back(phi[i]), mf.push_back(f[i]);
  section_f_ = MonotoneCubic(mp, mf);
  std::vector<double> px{casing.fore_end_x}, ph{0.0};
  for (std::size_t i = 0; i < casing.profile_x.size(); ++i) {
    if (casing.profile_x[i] <= casing.fore_end_x || casing.profile_x[i] >= casing.aft_end_x) continue;
    px.push_back(casing.profile_x[i]);
    ph.push_back(std::max(0.0, casing.profile_z[i] - hull_radius(casing.profile_x[i])));
  }
  px.push_back(casing.aft_end_x);
  ph.push_back(0.0);
  profile_h_ = MonotoneCubic(px, ph);
}

// ---- reading ----------------------------------------------------------------------------

BodyGeometry parse_body_geometry(const nlohmann::json& j, const std::string& file, Diagnostics& d) {
  BodyGeometry g;
  g.file = file;
  JsonObjectReader r(j, file, "", d);
  if (!r.valid()) return g;
  const std::string tag = r.string("freerun", "");
  r.require(tag == "body_geometry", "freerun", "\"body_geometry\" (the file type)", "\"" + tag + "\"");
  g.name = r.string("name", "");
  r.optional_string("source");
  r.optional_string("axes");
  r.optional_string("note");
  g.scale_ratio = r.number("scale_ratio", 1.0);
  require_positive(r, "scale_ratio", g.scale_ratio);

  {
    auto h = r.object("hull");
    g.hull.radius = h.quantity("radius", Dimension::length);
    require_positive(h, "radius_m", g.hull.radius);
    auto n = h.object("nose");
    g.hull.nose_start_x = n.quantity("start_x", Dimension::length);
    g.hull.nose_length = n.quantity("length", Dimension::length);
    g.hull.nose_inner_exponent = n.number("inner_exponent");
    g.hull.nose_outer_exponent = n.number("outer_exponent");
    require_positive(n, "length_m", g.hull.nose_length);
    require_positive(n, "inner_exponent", g.hull.nose_inner_exponent);
    require_positive(n, "outer_exponent", g.hull.nose_outer_exponent);
    n.optional_string("note");
    n.finish();
    auto t = h.object("tail");
    g.hull.tail_start_x = t.quantity("start_x", Dimension::length);
    g.hull.tail_length = t.quantity("length", Dimension::length);
    g.hull.tail_exponent = t.number("exponent");
    g.hull.end_x = t.quantity("end_x", Dimension::length);
    require_positive(t, "length_m", g.hull.tail_length);
    require_positive(t, "exponent", g.hull.tail_exponent);
    t.require(g.hull.tail_start_x >= g.hull.nose_start_x + g.hull.nose_length, "start_x_m",
              "a tail starting aft of the nose's end (" + format_number(g.hull.nose_start_x + g.hull.nose_length) + ")",
              format_number(g.hull.tail_start_x));
    t.require(g.hull.end_x > g.hull.tail_start_x && g.hull.end_x <= g.hull.tail_start_x + g.hull.tail_length, "end_x_m",
              "an end within the tail (" + format_number(g.hull.tail_start_x) + " to " +
                  format_number(g.hull.tail_start_x + g.hull.tail_length) + ")",
              format_number(g.hull.end_x));
    t.optional_string("note");
    t.finish();
    h.optional_string("note");
    h.finish();
  }
  if (auto co = r.optional_object("casing")) {
    auto& c = *co;
    g.casing.present = true;
    g.casing.top_z = c.quantity("top_z", Dimension::length);
    c.require(g.casing.top_z > g.hull.radius, "top_z_m", "a deck above the hull (radius " + format_number(g.hull.radius) + ")",
              format_number(g.casing.top_z));
    auto s = c.object("section");
    g.casing.section_y = read_increasing(s, "y", 3);
    g.casing.section_z = s.quantity_array("z", Dimension::length);
    same_size(s, "z_m", g.casing.section_z.size(), g.casing.section_y.size());
    if (!g.casing.section_y.empty() && g.casing.section_y.front() != 0.0)
      s.error("y_m/0", "0 (the centreline point first)", format_number(g.casing.section_y.front()));
    s.optional_string("note");
    s.finish();
    auto p = c.object("profile");
    g.casing.fore_end_x = p.quantity("fore_end_x", Dimension::length);
    g.casing.aft_end_x = p.quantity("aft_end_x", Dimension::length);
    g.casing.profile_x = read_increasing(p, "x", 2);
    g.casing.profile_z = p.quantity_array("z", Dimension::length);
    same_size(p, "z_m", g.casing.profile_z.size(), g.casing.profile_x.size());
    if (!g.casing.profile_x.empty())
      p.require(g.casing.fore_end_x < g.casing.profile_x.front() && g.casing.aft_end_x >= g.casing.profile_x.back(),
                "fore_end_x_m", "ends enclosing the profile stations (" + format_number(g.casing.profile_x.front()) + " to " +
                                    format_number(g.casing.profile_x.back()) + ")",
                format_number(g.casing.fore_end_x) + " to " + format_number(g.casing.aft_end_x));
    p.optional_string("note");
    p.finish();
    c.optional_string("note");
    c.finish();
  }
  if (auto so = r.optional_object("sail")) {
    auto& s = *so;
    g.sail.present = true;
    s.choice("section", {"naca4"});
    g.sail.thickness_ratio = s.number("thickness_ratio");
    g.sail.chord = s.quantity("chord", Dimension::length);
    g.sail.leading_edge_x = s.quantity("leading_edge_x", Dimension::length);
    g.sail.root_z = s.quantity("root_z", Dimension::length);
    g.sail.cap_start_z = s.quantity("cap_start_z", Dimension::length);
    g.sail.top_z = s.quantity("top_z", Dimension::length);
    s.require(g.sail.thickness_ratio > 0 && g.sail.thickness_ratio < 1, "thickness_ratio", "0 < t/c < 1",
              format_number(g.sail.thickness_ratio));
    require_positive(s, "chord_m", g.sail.chord);
    s.require(g.sail.root_z < g.sail.cap_start_z && g.sail.cap_start_z < g.sail.top_z, "cap_start_z_m",
              "root_z_m < cap_start_z_m < top_z_m",
              format_number(g.sail.root_z) + ", " + format_number(g.sail.cap_start_z) + ", " + format_number(g.sail.top_z));
    s.optional_string("note");
    s.finish();
  }
  if (auto so = r.optional_object("sail_planes")) {
    auto& s = *so;
    g.sail_planes.present = true;
    s.choice("section", {"naca4"});
    g.sail_planes.thickness_ratio = s.number("thickness_ratio");
    g.sail_planes.chord = s.quantity("chord", Dimension::length);
    g.sail_planes.leading_edge_x = s.quantity("leading_edge_x", Dimension::length);
    g.sail_planes.z = s.quantity("z", Dimension::length);
    g.sail_planes.root_y = s.quantity("root_y", Dimension::length);
    g.sail_planes.tip_y = s.quantity("tip_y", Dimension::length);
    g.sail_planes.hinge_chord_fraction = s.number("hinge_chord_fraction");
    s.require(g.sail_planes.thickness_ratio > 0 && g.sail_planes.thickness_ratio < 1, "thickness_ratio", "0 < t/c < 1",
              format_number(g.sail_planes.thickness_ratio));
    require_positive(s, "chord_m", g.sail_planes.chord);
    s.require(g.sail_planes.tip_y - 0.5 * g.sail_planes.thickness_ratio * g.sail_planes.chord > g.sail_planes.root_y,
              "tip_y_m", "a tip beyond root_y_m plus the half thickness", format_number(g.sail_planes.tip_y));
    s.require(g.sail_planes.hinge_chord_fraction >= 0 && g.sail_planes.hinge_chord_fraction <= 1, "hinge_chord_fraction",
              "a fraction in [0, 1]", format_number(g.sail_planes.hinge_chord_fraction));
    s.optional_string("note");
    s.finish();
  }
  if (auto so = r.optional_object("stern_planes")) {
    auto& s = *so;
    auto& p = g.stern_planes;
    p.present = true;
    s.choice("configuration", {"x"});
    s.choice("section", {"naca4"});
    auto pf = s.object("planform");
    p.s = read_increasing(pf, "s", 1);
    p.leading_edge_x = pf.quantity_array("leading_edge_x", Dimension::length);
    p.trailing_edge_x = pf.quantity_array("trailing_edge_x", Dimension::length);
    same_size(pf, "leading_edge_x_m", p.leading_edge_x.size(), p.s.size());
    same_size(pf, "trailing_edge_x_m", p.trailing_edge_x.size(), p.s.size());
    for (std::size_t i = 0; i < std::min(p.leading_edge_x.size(), p.trailing_edge_x.size()); ++i)
      if (!(p.trailing_edge_x[i] > p.leading_edge_x[i]))
        pf.error("trailing_edge_x_m/" + std::to_string(i), "a trailing edge aft of the leading edge (" +
                 format_number(p.leading_edge_x[i]) + ")", format_number(p.trailing_edge_x[i]));
    pf.optional_string("note");
    pf.finish();
    auto th = s.object("thickness");
    p.thickness_s = read_increasing(th, "s", 1);
    p.thickness = th.quantity_array("thickness", Dimension::length);
    same_size(th, "thickness_m", p.thickness.size(), p.thickness_s.size());
    th.optional_string("note");
    th.finish();
    p.inner_s = s.quantity("inner_s", Dimension::length);
    p.straight_tip_s = s.quantity("straight_tip_s", Dimension::length);
    p.tip_s = s.quantity("tip_s", Dimension::length);
    s.require(p.inner_s < p.straight_tip_s && p.straight_tip_s < p.tip_s, "straight_tip_s_m",
              "inner_s_m < straight_tip_s_m < tip_s_m",
              format_number(p.inner_s) + ", " + format_number(p.straight_tip_s) + ", " + format_number(p.tip_s));
    p.hinge_s = s.quantity("hinge_s", Dimension::length);
    p.hinge_chord_fraction = s.number("hinge_chord_fraction");
    if (auto fo = s.optional_object("fairing")) {
      auto& f = *fo;
      p.fairing = true;
      p.fairing_leading_edge_x = f.quantity("leading_edge_x", Dimension::length);
      p.fairing_trailing_edge_x = f.quantity("trailing_edge_x", Dimension::length);
      p.fairing_thickness = f.quantity("thickness", Dimension::length);
      p.fairing_inner_s = f.quantity("inner_s", Dimension::length);
      p.fairing_outer_s = f.quantity("outer_s", Dimension::length);
      f.require(p.fairing_trailing_edge_x > p.fairing_leading_edge_x, "trailing_edge_x_m",
                "a trailing edge aft of the leading edge", format_number(p.fairing_trailing_edge_x));
      f.require(p.fairing_outer_s > p.fairing_inner_s, "outer_s_m", "outer_s_m > inner_s_m", format_number(p.fairing_outer_s));
      require_positive(f, "thickness_m", p.fairing_thickness);
      f.optional_string("note");
      f.finish();
    }
    s.optional_string("note");
    s.finish();
    if (d.empty())
      for (double v : {p.inner_s, p.tip_s})
        s.require(g.stern_te(v) > g.stern_le(v) && g.stern_thickness(v) > 0, "planform",
                  "a positive chord and thickness from inner_s_m to tip_s_m", "none at s = " + format_number(v));
  }
  if (auto ho = r.optional_object("hub")) {
    auto& h = *ho;
    g.hub.present = true;
    g.hub.start_x = h.quantity("start_x", Dimension::length);
    g.hub.cylinder_end_x = h.quantity("cylinder_end_x", Dimension::length);
    g.hub.end_x = h.quantity("end_x", Dimension::length);
    g.hub.radius = h.quantity("radius", Dimension::length);
    require_positive(h, "radius_m", g.hub.radius);
    h.require(g.hub.start_x < g.hull.end_x && g.hub.start_x < g.hub.cylinder_end_x && g.hub.cylinder_end_x < g.hub.end_x,
              "cylinder_end_x_m", "start_x_m (inside the hull, before its end " + format_number(g.hull.end_x) +
                                      ") < cylinder_end_x_m < end_x_m",
              format_number(g.hub.start_x) + ", " + format_number(g.hub.cylinder_end_x) + ", " + format_number(g.hub.end_x));
    h.optional_string("note");
    h.finish();
  }
  r.finish();
  if (d.empty()) g.prepare();
  return g;
}

BodyGeometry read_body_geometry(const std::string& file) { return load_checked(file, parse_body_geometry); }

// ---- revolution mesher --------------------------------------------------------------------

RevolutionOffsets revolution_offset_table(const BodyGeometry& g, int stations) {
  const double x0 = g.origin_x(), x1 = g.profile_end_x(), k = 1.0 / g.scale_ratio;
  auto r = [&](double x) { return g.profile_radius(x); };
  // stations uniform in arc length: spacing = arc / stations
  double arc = 0;
  {
    const int nt = 20000;
    double xp = x0, rp = 0;
    for (int i = 1; i <= nt; ++i) {
      const double x = x0 + (x1 - x0) * 0.5 * (1 - std::cos(pi * i / nt));
      arc += std::hypot(x - xp, r(x) - rp);
      xp = x, rp = r(x);
    }
  }
  const auto xs = arc_stations(x0, x1, r, arc / stations);
  RevolutionOffsets t;
  for (double x : xs) {
    t.x.push_back((x - x0) * k);
    t.r.push_back(r(x) * k);
  }
  t.x.front() = 0;
  t.r.front() = 0;
  t.r.back() = 0;
  return t;
}

TabulatedHull revolution_offsets(const BodyGeometry& g, int stations) {
  auto t = revolution_offset_table(g, stations);
  return TabulatedHull(t.x, t.r, g.file);
}

CasingSpec revolution_casing(const BodyGeometry& g, double fade_length) {
  CasingSpec c;
  if (!g.casing.present) return c;
  double hmax = 0;
  for (int i = 0; i <= 2000; ++i) {
    const double x = g.casing.fore_end_x + (g.casing.aft_end_x - g.casing.fore_end_x) * i / 2000.0;
    for (int k = 0; k <= 90; ++k) hmax = std::max(hmax, g.casing_height(x, 0.5 * pi * k / 90.0));
  }
  c.height = hmax / g.scale_ratio;
  c.fade_length = fade_length;
  c.shape = std::make_shared<GeometryCasing>(g);
  return c;
}

// ---- surfaces -----------------------------------------------------------------------------

const std::vector<std::string>& x_plane_names() {
  static const std::vector<std::string> n{"up_stbd", "up_port", "down_port", "down_stbd"};
  return n;
}

Vec3 x_plane_axis(int i) {
  const double a = (45.0 + 90.0 * i) * pi / 180.0;
  return Vec3(0, std::cos(a), std::sin(a));
}

std::vector<std::string> body_part_names(const BodyGeometry& g) {
  std::vector<std::string> n{"hull"};
  if (g.hub.present) n.push_back("hub");
  if (g.sail.present) n.push_back("sail");
  if (g.sail_planes.present) n.insert(n.end(), {"sail_stbd", "sail_port"});
  if (g.stern_planes.present) {
    for (const auto& p : x_plane_names()) n.push_back(p);
    if (g.stern_planes.fairing)
      for (const auto& p : x_plane_names()) n.push_back("fairing_" + p);
  }
  return n;
}

std::vector<SurfaceSolid> make_body_surfaces(const BodyGeometry& g, const BodySurfaceOptions& o) {
  if (!(o.resolution > 0)) throw std::invalid_argument("make_body_surfaces: resolution must be positive");
  const double k = 1.0 / g.scale_ratio, x0 = g.origin_x(), res = o.resolution;
  auto X = [&](double x) { return (x - x0) * k; };
  auto deflection = [&](const std::string& name) {
    const auto it = o.deflection.find(name);
    return it == o.deflection.end() ? 0.0 : it->second;
  };
  const int sectors = 4 * count_for(0.5 * pi * g.hull.radius * k, res, 16);
  std::vector<SurfaceSolid> out;
  {  // hull and casing
    const auto xs = arc_stations(x0, g.hull.end_x, [&](double x) { return g.hull_radius(x); }, res / k);
    std::vector<double> xm;
    for (double x : xs) xm.push_back(X(x));
    out.push_back(revolved_solid("hull", xm, sectors, [&](double x, double th) {
      const double xf = x / k + x0, phi = std::abs(0.5 * pi - th);
      const double sth = std::sin(th);
      return (g.hull_radius(xf) + (sth > 0 ? g.casing_height(xf, phi) : 0.0)) * k;
    }));
  }
  if (g.hub.present) {
    const auto& h = g.hub;
    auto rh = [&](double x) {
      if (x <= h.cylinder_end_x) return h.radius;
      const double u = (x - h.cylinder_end_x) / (h.end_x - h.cylinder_end_x);
      return h.radius * std::sqrt(std::max(0.0, 1 - u * u));
    };
    auto xs = arc_stations(h.start_x, h.end_x, rh, res / k);
    std::vector<double> xm;
    for (double x : xs) xm.push_back(X(x));
    const int hs = 4 * count_for(0.5 * pi * h.radius * k, res, 8);
    out.push_back(revolved_solid("hub", xm, std::max(hs, 32), [&](double x, double) { return rh(x / k + x0) * k; }));
  }
  if (g.sail.present) {
    const auto& s = g.sail;
    const int n = count_for(1.5 * s.chord * k, res, 16), K = count_for((s.cap_start_z - s.root_z) * k, res, 4);
    const auto xi = cosine_points(n);
    const double tmax = naca4_closed(naca4_max_xi, s.thickness_ratio);
    out.push_back(foil_solid(
        "sail", n, K,
        [&](int kk, int i, int side) {
          const double z = s.root_z + (s.cap_start_z - s.root_z) * kk / K;
          const double t = (i == 0 || i == n) ? 0.0 : naca4_closed(xi[i], s.thickness_ratio) * s.chord;
          return Vec3(X(s.leading_edge_x + xi[i] * s.chord), side * t * k, z * k);
        },
        count_for(0.5 * pi * tmax * s.chord * k, res, 6),
        [&](int i) {
          return Vec3(0, 0, (s.top_z - s.cap_start_z) * naca4_closed(xi[i], s.thickness_ratio) / tmax * k);
        }));
  }
  if (g.sail_planes.present) {
    const auto& p = g.sail_planes;
    const int n = count_for(1.5 * p.chord * k, res, 16);
    const auto xi = cosine_points(n);
    const double half_max = naca4_closed(naca4_max_xi, p.thickness_ratio) * p.chord;
    const double y_straight = p.tip_y - half_max;
    const int K = count_for((y_straight - p.root_y) * k, res, 4);
    for (int side_sign : {1, -1}) {
      const std::string name = side_sign > 0 ? "sail_stbd" : "sail_port";
      const Vec3 e_span(0, side_sign, 0);
      const Vec3 pivot(X(g.sail_plane_hinge_x()), 0, p.z * k);
      const Mat3 R = Eigen::AngleAxisd(deflection(name), e_span).toRotationMatrix();
      auto section_t = [&](int i) { return (i == 0 || i == n) ? 0.0 : naca4_closed(xi[i], p.thickness_ratio) * p.chord; };
      out.push_back(foil_solid(
          name, n, K,
          [&](int kk, int i, int side) {
            const double y = p.root_y + (y_straight - p.root_y) * kk / K;
            const Vec3 q(X(p.leading_edge_x + xi[i] * p.chord), side_sign * y * k, (p.z + side * section_t(i)) * k);
            return Vec3(pivot + R * (q - pivot));
          },
          count_for(0.5 * pi * half_max * k, res, 6), [&](int i) { return Vec3(R * (section_t(i) * k * e_span)); }));
    }
  }
  if (g.stern_planes.present) {
    const auto& p = g.stern_planes;
    const double c_root = g.stern_te(p.inner_s) - g.stern_le(p.inner_s);
    const int n = count_for(1.5 * c_root * k, res, 16);
    const auto xi = cosine_points(n);
    const int K = count_for((p.straight_tip_s - p.inner_s) * k, res, 4);
    const double ts = p.straight_tip_s, t_tip = g.stern_thickness(ts);
    for (int i = 0; i < 4; ++i) {
      const std::string& name = x_plane_names()[i];
      const Vec3 e_span = x_plane_axis(i), e_thick = Vec3::UnitX().cross(e_span);
      const Vec3 pivot(X(g.stern_hinge_x()), 0, 0);
      const Mat3 R = Eigen::AngleAxisd(deflection(name), e_span).toRotationMatrix();
      auto half = [&](double s, int j) {
        const double c = g.stern_te(s) - g.stern_le(s), tc = g.stern_thickness(s) / c;
        return (j == 0 || j == n) ? 0.0 : naca4_closed(xi[j], tc) * c;
      };
      out.push_back(foil_solid(
          name, n, K,
          [&](int kk, int j, int side) {
            const double s = p.inner_s + (ts - p.inner_s) * kk / K;
            const double x = g.stern_le(s) + xi[j] * (g.stern_te(s) - g.stern_le(s));
            const Vec3 q = X(x) * Vec3::UnitX() + s * k * e_span + side * half(s, j) * k * e_thick;
            return Vec3(pivot + R * (q - pivot));
          },
          count_for(0.5 * pi * 0.5 * t_tip * k, res, 6),
          [&](int j) {
            const double c = g.stern_te(ts) - g.stern_le(ts);
            const double a = (p.tip_s - ts) * (half(ts, j) / (naca4_closed(naca4_max_xi, t_tip / c) * c));
            return Vec3(R * (a * k * e_span));
          }));
    }
    if (p.fairing) {
      const double c = p.fairing_trailing_edge_x - p.fairing_leading_edge_x, tc = p.fairing_thickness / c;
      const int nf = count_for(1.5 * c * k, res, 16), Kf = count_for((p.fairing_outer_s - p.fairing_inner_s) * k, res, 4);
      const auto xf = cosine_points(nf);
      for (int i = 0; i < 4; ++i) {
        const Vec3 e_span = x_plane_axis(i), e_thick = Vec3::UnitX().cross(e_span);
        out.push_back(foil_solid(
            "fairing_" + x_plane_names()[i], nf, Kf,
            [&](int kk, int j, int side) {
              const double s = p.fairing_inner_s + (p.fairing_outer_s - p.fairing_inner_s) * kk / Kf;
              const double t = (j == 0 || j == nf) ? 0.0 : naca4_closed(xf[j], tc) * c;
              return Vec3(X(p.fairing_leading_edge_x + xf[j] * c) * Vec3::UnitX() + s * k * e_span + side * t * k * e_thick);
            },
            0, {}));
      }
    }
  }
  return out;
}

// ---- measures -----------------------------------------------------------------------------

namespace {

/// Triangles of a solid bucketed on a (y, z) grid, for rays along x.
struct RayGrid {
  const SurfaceSolid* s;
  double y0, z0, h;
  int ny, nz;
  std::vector<std::vector<int>> cells;
  RayGrid(const SurfaceSolid& solid, double y0_, double z0_, double h_, int ny_, int nz_)
      : s(&solid), y0(y0_), z0(z0_), h(h_), ny(ny_), nz(nz_), cells(static_cast<std::size_t>(ny_) * nz_) {
    for (int t = 0; t < static_cast<int>(solid.triangles.size()); ++t) {
      double ya = 1e300, yb = -1e300, za = 1e300, zb = -1e300;
      for (int v : solid.triangles[t]) {
        ya = std::min(ya, solid.vertices[v].y()), yb = std::max(yb, solid.vertices[v].y());
        za = std::min(za, solid.vertices[v].z()), zb = std::max(zb, solid.vertices[v].z());
      }
      const int i0 = std::max(0, static_cast<int>(std::floor((ya - y0) / h))), i1 = std::min(ny - 1, static_cast<int>(std::floor((yb - y0) / h)));
      const int j0 = std::max(0, static_cast<int>(std::floor((za - z0) / h))), j1 = std::min(nz - 1, static_cast<int>(std::floor((zb - z0) / h)));
      for (int i = i0; i <= i1; ++i)
        for (int j = j0; j <= j1; ++j) cells[static_cast<std::size_t>(i) * nz + j].push_back(t);
    }
  }
  /// x of the crossings of the ray (y, z) with the surface.
  void crossings(double y, double z, std::vector<double>& xs) const {
    xs.clear();
    const int i = static_cast<int>(std::floor((y - y0) / h)), j = static_cast<int>(std::floor((z - z0) / h));
    if (i < 0 || j < 0 || i >= ny || j >= nz) return;
    for (int t : cells[static_cast<std::size_t>(i) * nz + j]) {
      const auto& tri = s->triangles[t];
      const Vec3 &a = s->vertices[tri[0]], &b = s->vertices[tri[1]], &c = s->vertices[tri[2]];
      const double det = (b.y() - a.y()) * (c.z() - a.z()) - (c.y() - a.y()) * (b.z() - a.z());
      if (std::abs(det) < 1e-300) continue;
      const double u = ((y - a.y()) * (c.z() - a.z()) - (c.y() - a.y()) * (z - a.z())) / det;
      const double v = ((b.y() - a.y()) * (z - a.z()) - (y - a.y()) * (b.z() - a.z())) / det;
      if (u < 0 || v < 0 || u + v > 1) continue;
      xs.push_back(a.x() + u * (b.x() - a.x()) + v * (c.x() - a.x()));
    }
    std::sort(xs.begin(), xs.end());
  }
};

}  // namespace

double distance_to_surface(const SurfaceSolid& s, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : s.triangles)
    best = std::min(best, (p - closest_on_triangle(p, s.vertices[t[0]], s.vertices[t[1]], s.vertices[t[2]])).squaredNorm());
  return std::sqrt(best);
}

AssemblyMeasure measure_assembly(const std::vector<SurfaceSolid>& solids, double h) {
  AssemblyMeasure m;
  double y0 = 1e300, y1 = -1e300, z0 = 1e300, z1 = -1e300;
  for (const auto& s : solids)
    for (const auto& v : s.vertices) y0 = std::min(y0, v.y()), y1 = std::max(y1, v.y()), z0 = std::min(z0, v.z()), z1 = std::max(z1, v.z());
  y0 -= 2 * h, z0 -= 2 * h;
  const int ny = static_cast<int>(std::ceil((y1 - y0) / h)) + 2, nz = static_cast<int>(std::ceil((z1 - z0) / h)) + 2;
  std::vector<RayGrid> grids;
  grids.reserve(solids.size());
  for (const auto& s : solids) grids.emplace_back(s, y0, z0, h, ny, nz);
  // ray positions off the cell centres by irrational fractions, away from symmetry planes
  const double fy = 0.5 + 0.1 * (std::sqrt(2.0) - 1), fz = 0.5 - 0.1 * (std::sqrt(3.0) - 1.5);
  std::vector<double> xs;
  std::vector<std::pair<double, double>> iv;
  for (int i = 0; i < ny; ++i)
    for (int j = 0; j < nz; ++j) {
      const double y = y0 + (i + fy) * h, z = z0 + (j + fz) * h;
      iv.clear();
      bool any = false, odd = false;
      for (const auto& g : grids) {
        g.crossings(y, z, xs);
        if (xs.empty()) continue;
        any = true;
        if (xs.size() % 2) {
          odd = true;
          break;
        }
        for (std::size_t k = 0; k < xs.size(); k += 2) iv.emplace_back(xs[k], xs[k + 1]);
      }
      if (!any) continue;
      ++m.rays;
      if (odd) {
        ++m.odd_rays;
        continue;
      }
      std::sort(iv.begin(), iv.end());
      double len = 0, a = iv[0].first, b = iv[0].second;
      for (std::size_t k = 1; k < iv.size(); ++k) {
        if (iv[k].first > b) {
          len += b - a;
          a = iv[k].first, b = iv[k].second;
        } else {
          b = std::max(b, iv[k].second);
        }
      }
      len += b - a;
      m.volume += len * h * h;
    }
  for (std::size_t a = 0; a < solids.size(); ++a) {
    const auto& s = solids[a];
    double area = 0;
    for (const auto& t : s.triangles) {
      const Vec3 &p = s.vertices[t[0]], &q = s.vertices[t[1]], &r = s.vertices[t[2]];
      const Vec3 c = (p + q + r) / 3.0;
      bool inside = false;
      for (std::size_t b = 0; b < solids.size() && !inside; ++b) {
        if (b == a) continue;
        grids[b].crossings(c.y(), c.z(), xs);
        inside = std::count_if(xs.begin(), xs.end(), [&](double x) { return x > c.x(); }) % 2 == 1;
      }
      if (!inside) area += 0.5 * (q - p).cross(r - p).norm();
    }
    m.part_wetted_area[s.name] = area;
    m.part_volume[s.name] = enclosed_volume(s);
    m.wetted_area += area;
  }
  return m;
}

}  // namespace freerun::cfd
