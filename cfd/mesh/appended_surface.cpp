#include "cfd/mesh/appended_surface.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>

#include <Eigen/Geometry>

#include "freerun/hull_geometry.hpp"
#include <algorithm>

namespace freerun::cfd {
namespace {

constexpr double ft = 0.3048;
constexpr double pi = 3.14159265358979323846;

// sail (reference.md 1.2), ft
constexpr double sail_le = 3.032986, sail_te = 4.241319, sail_zmax = 0.109375, sail_y0 = 1.507813;

double sail_half_thickness_ft(double x) {
  if (x <= sail_le || x >= sail_te) return 0.0;
  if (x <= 3.358507) {
    const double D = 3.072 * (x - sail_le);
    const double A = 2 * D * std::pow(D - 1, 4), B = D * D * std::pow(D - 1, 3) / 3.0,
                 C = 1 - std::pow(D - 1, 4) * (4 * D + 1);
    return sail_zmax * std::sqrt(std::max(0.0, 2.094759 * A + 0.2071781 * B + C));
  }
  if (x <= 3.559028) return sail_zmax;
  const double E = (sail_te - x) / 0.6822917;
  return sail_zmax * (2.238361 * E * std::pow(E - 1, 4) + 3.106529 * E * E * std::pow(E - 1, 3) +
                      (1 - std::pow(E - 1, 4) * (4 * E + 1)));
}

// stern planes (reference.md 1.3)
double naca0020(double xi) {
  xi = std::clamp(xi, 0.0, 1.0);
  return 0.29690 * std::sqrt(xi) - 0.12600 * xi - 0.35160 * xi * xi + 0.28520 * xi * xi * xi -
         0.10450 * xi * xi * xi * xi;
}
double plane_chord_ft(double r) { return -0.466308 * r + 0.88859; }

std::vector<double> cosine_stations(int n) {
  std::vector<double> s(n + 1);
  for (int i = 0; i <= n; ++i) s[i] = 0.5 * (1 - std::cos(pi * i / n));
  return s;
}

/// A stack of closed rings, each of 2n vertices (LE, n-1 on the + side, TE, n-1 on the -
/// side), joined by quads; the first ring closed by a fan from its centroid.
struct RingStack {
  SurfaceSolid& s;
  int n;
  std::vector<int> prev;  // vertex ids of the last ring
  int ring(int i) const { return prev[((i % (2 * n)) + 2 * n) % (2 * n)]; }

  /// points of a ring: station i -> (x, +t) mapped through `place`
  template <class Place>
  void add_ring(const std::vector<double>& xi, const std::vector<double>& t, Place place) {
    std::vector<int> ids(2 * n);
    const int base = static_cast<int>(s.vertices.size());
    for (int m = 0; m < 2 * n; ++m) {
      const int i = m <= n ? m : 2 * n - m;
      const double sign = m <= n ? 1.0 : -1.0;
      s.vertices.push_back(place(xi[i], sign * t[i]));
      ids[m] = base + m;
    }
    if (prev.empty()) {
      Vec3 c = Vec3::Zero();
      for (int id : ids) c += s.vertices[id];
      c /= 2.0 * n;
      const int ci = static_cast<int>(s.vertices.size());
      s.vertices.push_back(c);
      for (int m = 0; m < 2 * n; ++m) s.triangles.push_back({ci, ids[(m + 1) % (2 * n)], ids[m]});
    } else {
      triangulate_band(s, prev, ids);
    }
    prev = ids;
  }
  void close_with_fan() {
    Vec3 c = Vec3::Zero();
    for (int id : prev) c += s.vertices[id];
    c /= 2.0 * n;
    const int ci = static_cast<int>(s.vertices.size());
    s.vertices.push_back(c);
    for (int m = 0; m < 2 * n; ++m) s.triangles.push_back({ci, prev[m], prev[(m + 1) % (2 * n)]});
  }
};

SurfaceSolid make_hull_solid(int stations, int sectors) {
  const SuboffHull hull;
  const double L = hull.length();
  SurfaceSolid s;
  s.name = "hull";
  s.vertices.push_back(Vec3(0, 0, 0));
  std::vector<double> xs = cosine_stations(stations);
  for (int k = 1; k < stations; ++k) {
    const double x = xs[k] * L, r = hull.radius(x);
    for (int m = 0; m < sectors; ++m) {
      const double th = 2 * pi * m / sectors;
      s.vertices.push_back(Vec3(x, r * std::cos(th), r * std::sin(th)));
    }
  }
  const int tail = static_cast<int>(s.vertices.size());
  s.vertices.push_back(Vec3(L, 0, 0));
  triangulate_revolved(s, 0, 1, stations - 1, sectors, tail);
  orient_outward(s);
  return s;
}

SurfaceSolid make_sail_solid(const SuboffAppendedSpec& spec) {
  SurfaceSolid s;
  s.name = "sail";
  const int n = spec.chord_points;
  const std::vector<double> xi = cosine_stations(n);
  std::vector<double> t(n + 1);
  for (int i = 0; i <= n; ++i) t[i] = sail_half_thickness_ft(sail_le + xi[i] * (sail_te - sail_le));
  t[0] = t[n] = 0;
  RingStack st{s, n, {}};
  // report axes: y up, z lateral; mesh: z up, y starboard
  for (int k = 0; k <= spec.span_levels; ++k) {
    const double y = suboff_sail_root_ft + (sail_y0 - suboff_sail_root_ft) * k / spec.span_levels;
    st.add_ring(xi, t, [&](double x, double z) {
      return Vec3((sail_le + x * (sail_te - sail_le)) * ft, z * ft, y * ft);
    });
  }
  // the ellipsoidal cap: at station i a half ellipse from the + side over the top to the - side
  const int M = spec.cap_levels;
  std::vector<std::vector<int>> col(n + 1);
  for (int i = 1; i < n; ++i) {
    col[i].resize(2 * M + 1);
    col[i][0] = st.ring(i);
    col[i][2 * M] = st.ring(2 * n - i);
    const double x = (sail_le + xi[i] * (sail_te - sail_le)) * ft, Z1 = t[i] * ft;
    for (int j = 1; j < 2 * M; ++j) {
      const double phi = pi * j / (2.0 * M);
      col[i][j] = static_cast<int>(s.vertices.size());
      s.vertices.push_back(Vec3(x, Z1 * std::cos(phi), sail_y0 * ft + 0.5 * Z1 * std::sin(phi)));
    }
  }
  triangulate_cap(s, st.ring(0), st.ring(n), col, n, M);
  orient_outward(s);
  return s;
}

SurfaceSolid make_plane_solid(const SuboffAppendedSpec& spec, int p) {
  SurfaceSolid s;
  s.name = suboff_plane_names()[p];
  const int n = spec.chord_points;
  const std::vector<double> xi = cosine_stations(n);
  std::vector<double> t(n + 1);
  for (int i = 0; i <= n; ++i) t[i] = naca0020(xi[i]);
  t[0] = t[n] = 0;
  const Vec3 e_span = suboff_plane_axis(p), e_x(1, 0, 0), e_thick = e_x.cross(e_span);
  const double h = spec.stern_te_ft;
  const double stock = spec.stock_x_ft > 0 ? spec.stock_x_ft : default_stock_x_ft(h);
  const Mat3 R = Eigen::AngleAxisd(spec.deflection[p], e_span).toRotationMatrix();
  const Vec3 pivot(stock * ft, 0, 0);
  RingStack st{s, n, {}};
  const double r_tip = SuboffHull::r_max_ft;
  for (int k = 0; k <= spec.span_levels; ++k) {
    const double r = suboff_plane_root_ft + (r_tip - suboff_plane_root_ft) * k / spec.span_levels;
    const double c = plane_chord_ft(r);
    st.add_ring(xi, t, [&](double x, double z) {
      const Vec3 q = (h - c + x * c) * ft * e_x + r * ft * e_span + z * c * ft * e_thick;
      return Vec3(pivot + R * (q - pivot));
    });
  }
  st.close_with_fan();
  orient_outward(s);
  return s;
}

template <class F>
double simpson(F f, double a, double b, int n = 20000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4 : 2);
  return s * h / 3;
}

}  // namespace

const std::array<std::string, 4>& suboff_plane_names() {
  static const std::array<std::string, 4> n{"upper_rudder", "stbd_sternplane", "lower_rudder", "port_sternplane"};
  return n;
}

Vec3 suboff_plane_axis(int i) {
  // mesh axes: up is +z, starboard +y (control_planes.hpp's span axes (0, cos d, -sin d)
  // in body axes, mapped by R_BM = diag(-1, 1, -1))
  switch (i) {
    case 0: return Vec3(0, 0, 1);
    case 1: return Vec3(0, 1, 0);
    case 2: return Vec3(0, 0, -1);
    default: return Vec3(0, -1, 0);
  }
}

double default_stock_x_ft(double h) {
  const double r_mid = 0.5 * (SuboffHull::radius_ft(h) + SuboffHull::r_max_ft);
  return h - 0.75 * plane_chord_ft(r_mid);
}

std::vector<SurfaceSolid> make_suboff_surface(const SuboffAppendedSpec& spec) {
  if (spec.hull_stations < 8 || spec.hull_sectors < 8 || spec.chord_points < 4 || spec.span_levels < 1 ||
      spec.cap_levels < 1)
    throw std::invalid_argument("make_suboff_surface: resolution too small");
  std::vector<SurfaceSolid> out;
  out.push_back(make_hull_solid(spec.hull_stations, spec.hull_sectors));
  if (spec.sail) out.push_back(make_sail_solid(spec));
  if (spec.stern_planes)
    for (int p = 0; p < 4; ++p) out.push_back(make_plane_solid(spec, p));
  return out;
}

void write_stl_ascii(const std::vector<SurfaceSolid>& solids, const std::string& file) {
  std::ofstream o(file);
  if (!o) throw std::runtime_error("cannot write " + file);
  char b[200];
  for (const auto& s : solids) {
    o << "solid " << s.name << "\n";
    for (const auto& t : s.triangles) {
      const Vec3 &a = s.vertices[t[0]], &p = s.vertices[t[1]], &c = s.vertices[t[2]];
      Vec3 nrm = (p - a).cross(c - a);
      if (nrm.norm() > 0) nrm.normalize();
      std::snprintf(b, sizeof b, "  facet normal %.9g %.9g %.9g\n    outer loop\n", nrm.x(), nrm.y(), nrm.z());
      o << b;
      for (const Vec3* v : {&a, &p, &c}) {
        std::snprintf(b, sizeof b, "      vertex %.10g %.10g %.10g\n", v->x(), v->y(), v->z());
        o << b;
      }
      o << "    endloop\n  endfacet\n";
    }
    o << "endsolid " << s.name << "\n";
  }
  if (!o) throw std::runtime_error("error writing " + file);
}

double enclosed_volume(const SurfaceSolid& s) {
  double v = 0;
  for (const auto& t : s.triangles)
    v += s.vertices[t[0]].dot(s.vertices[t[1]].cross(s.vertices[t[2]]));
  return v / 6.0;
}

void orient_outward(SurfaceSolid& s) {
  if (enclosed_volume(s) < 0)
    for (auto& t : s.triangles) std::swap(t[1], t[2]);
}

void triangulate_band(SurfaceSolid& s, const std::vector<int>& from, const std::vector<int>& to) {
  const int N = static_cast<int>(from.size());
  for (int m = 0; m < N; ++m) {
    const int a0 = from[m], b0 = from[(m + 1) % N], a1 = to[m], b1 = to[(m + 1) % N];
    s.triangles.push_back({a0, b0, b1});
    s.triangles.push_back({a0, b1, a1});
  }
}

void triangulate_revolved(SurfaceSolid& s, int nose, int first, int rings, int sectors, int tail) {
  auto id = [&](int k, int m) { return first + k * sectors + ((m % sectors) + sectors) % sectors; };
  for (int m = 0; m < sectors; ++m) s.triangles.push_back({nose, id(0, m + 1), id(0, m)});
  for (int k = 0; k + 1 < rings; ++k)
    for (int m = 0; m < sectors; ++m) {
      s.triangles.push_back({id(k, m), id(k, m + 1), id(k + 1, m + 1)});
      s.triangles.push_back({id(k, m), id(k + 1, m + 1), id(k + 1, m)});
    }
  for (int m = 0; m < sectors; ++m) s.triangles.push_back({tail, id(rings - 1, m), id(rings - 1, m + 1)});
}

void triangulate_cap(SurfaceSolid& s, int le, int te, const std::vector<std::vector<int>>& col, int n, int M) {
  for (int j = 0; j < 2 * M; ++j) s.triangles.push_back({le, col[1][j], col[1][j + 1]});
  for (int i = 1; i + 1 < n; ++i)
    for (int j = 0; j < 2 * M; ++j) {
      s.triangles.push_back({col[i][j], col[i + 1][j], col[i + 1][j + 1]});
      s.triangles.push_back({col[i][j], col[i + 1][j + 1], col[i][j + 1]});
    }
  for (int j = 0; j < 2 * M; ++j) s.triangles.push_back({te, col[n - 1][j + 1], col[n - 1][j]});
}

EdgeCheck check_edges(const SurfaceSolid& s) {
  std::map<std::pair<int, int>, std::pair<int, int>> e;  // (lo, hi) -> (lo->hi count, hi->lo count)
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a < b) ++e[{a, b}].first;
      else ++e[{b, a}].second;
    }
  EdgeCheck c;
  for (const auto& [k, n] : e) {
    if (n.first + n.second != 2) ++c.open_or_nonmanifold;
    else if (n.first != 1) ++c.misoriented;
  }
  return c;
}

double suboff_sail_volume_above(double y_root) {
  const double a = simpson([](double x) { return 2 * sail_half_thickness_ft(x); }, sail_le, sail_te);
  const double cap = simpson([](double x) { const double z = sail_half_thickness_ft(x); return pi * z * z / 4; },
                             sail_le, sail_te);
  return (a * (sail_y0 - y_root) + cap) * ft * ft * ft;
}

double suboff_plane_volume(double r_root) {
  const double section = simpson([](double xi) { return 2 * naca0020(xi); }, 0, 1, 200000);
  const double c2 = simpson([](double r) { return plane_chord_ft(r) * plane_chord_ft(r); }, r_root,
                            SuboffHull::r_max_ft);
  return section * c2 * ft * ft * ft;
}

}  // namespace freerun::cfd
