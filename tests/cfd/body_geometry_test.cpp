// BB2 from its geometry file (cfd/mesh/body_geometry.hpp, cases/bb2/geometry.json): the
// generated surfaces pass within 2 mm (model scale) of every measured station and section
// point of cases/bb2/geometry-data.md; every solid is closed and consistently oriented
// with outward normals; the hull's enclosed volume is the quadrature of its equations;
// the assembly's displaced volume and wetted area are printed beside the published
// displacement; the revolution mesher's offsets reproduce the stations; bad input is
// reported with its key.
#include "cfd/mesh/body_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "freerun/input_error.hpp"

namespace freerun::cfd {
namespace {

const std::string geometry_file = std::string(FREERUN_SOURCE_DIR) + "/cases/bb2/geometry.json";
constexpr double pi = 3.14159265358979323846;
constexpr double tolerance = 0.002;  // m, model scale

struct Fixture {
  BodyGeometry g = read_body_geometry(geometry_file);
  std::vector<SurfaceSolid> solids = make_body_surfaces(g, BodySurfaceOptions{0.01, {}});
  const SurfaceSolid& part(const std::string& n) const {
    for (const auto& s : solids)
      if (s.name == n) return s;
    throw std::runtime_error("no part " + n);
  }
  /// a point of the data (full scale, data axes) in generated axes
  Vec3 at(double x, double y, double z) const {
    const double k = 1 / g.scale_ratio;
    return Vec3((x - g.origin_x()) * k, y * k, z * k);
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

struct Check {
  double worst = 0;
  std::string where;
  void add(const SurfaceSolid& s, const Vec3& p, const std::string& what) {
    const double d = distance_to_surface(s, p);
    if (d > worst) worst = d, where = what;
    EXPECT_LT(d, tolerance) << what;
  }
};

TEST(BodyGeometry, EverySolidClosedAndOutward) {
  const auto& f = fixture();
  EXPECT_EQ(f.solids.size(), body_part_names(f.g).size());
  for (const auto& s : f.solids) {
    const auto e = check_edges(s);
    EXPECT_EQ(e.open_or_nonmanifold, 0) << s.name;
    EXPECT_EQ(e.misoriented, 0) << s.name;
    EXPECT_GT(enclosed_volume(s), 0) << s.name;
  }
}

TEST(BodyGeometry, HullStationsWithinTwoMillimetres) {
  const auto& f = fixture();
  // geometry-data.md, "Hull": measured radius r(x) below the casing (x, r, full scale)
  const double st[][2] = {{0.34, 0.943},  {1.04, 1.817},  {2.09, 2.549},  {3.77, 3.286},  {5.42, 3.770},
                          {7.11, 4.133},  {8.85, 4.399},  {10.62, 4.588}, {12.41, 4.713}, {14.22, 4.777},
                          {16.04, 4.799}, {47.58, 4.799}, {49.09, 4.787}, {50.57, 4.735}, {52.00, 4.643},
                          {53.38, 4.517}, {54.72, 4.359}, {56.01, 4.174}, {57.25, 3.966}, {58.58, 3.708},
                          {60.07, 3.381}, {61.64, 2.986}, {63.23, 2.540}, {64.73, 2.072}, {66.07, 1.619},
                          {67.17, 1.220}, {68.00, 0.903}, {68.89, 0.549}};
  Check c;
  const auto& hull = f.part("hull");
  const auto mesher = revolution_offsets(f.g);
  double worst_offsets = 0;
  for (const auto& p : st) {
    const std::string w = "hull station x = " + std::to_string(p[0]);
    c.add(hull, f.at(p[0], 0, -p[1]), w + " (keel)");
    c.add(hull, f.at(p[0], p[1], 0), w + " (starboard)");
    c.add(hull, f.at(p[0], -p[1], 0), w + " (port)");
    const double d = std::abs(mesher.radius((p[0] - f.g.origin_x()) / f.g.scale_ratio) - p[1] / f.g.scale_ratio);
    worst_offsets = std::max(worst_offsets, d);
    EXPECT_LT(d, tolerance) << w << " (revolution mesher offsets)";
  }
  std::printf("hull: worst station %.2f mm (%s); mesher offsets %.2f mm\n", 1e3 * c.worst, c.where.c_str(),
              1e3 * worst_offsets);
}

TEST(BodyGeometry, CasingProfileAndSectionWithinTwoMillimetres) {
  const auto& f = fixture();
  const auto& hull = f.part("hull");
  Check c;
  const double sec[][2] = {{0, 5.80},    {1.01, 5.73}, {1.94, 5.36}, {2.74, 4.58},
                           {3.43, 3.53}, {4.07, 2.54}, {4.50, 1.67}, {4.74, 0.73}};
  for (double x : {20.0, 32.0, 45.0})
    for (const auto& p : sec)
      for (int side : {1, -1})
        c.add(hull, f.at(x, side * p[0], p[1]), "casing section at x = " + std::to_string(x) + ", y = " + std::to_string(side * p[0]));
  const double top[][2] = {{5.4, 3.82},   {7.05, 4.39},  {8.74, 4.87},  {10.48, 5.26}, {12.26, 5.55},
                           {14.07, 5.73}, {15.9, 5.80},  {47.7, 5.80},  {49.25, 5.76}, {50.73, 5.61},
                           {52.14, 5.36}, {53.5, 5.03},  {54.79, 4.63}, {56.0, 4.18}};
  for (const auto& p : top) c.add(hull, f.at(p[0], 0, p[1]), "casing top at x = " + std::to_string(p[0]));
  std::printf("casing: worst point %.2f mm (%s)\n", 1e3 * c.worst, c.where.c_str());
}

TEST(BodyGeometry, AppendagesWithinTwoMillimetres) {
  const auto& f = fixture();
  Check c;
  // sail: NACA 0022, chord 10.994, LE 19.872, TE 30.866, max thickness 2.42, top 11.40
  const auto& sail = f.part("sail");
  for (double z : {6.5, 8.0, 10.0}) {
    c.add(sail, f.at(19.872, 0, z), "sail leading edge");
    c.add(sail, f.at(30.866, 0, z), "sail trailing edge");
    for (int side : {1, -1}) c.add(sail, f.at(19.872 + 0.2998 * 10.994, side * 1.21, z), "sail maximum thickness");
  }
  c.add(sail, f.at(19.872 + 0.2998 * 10.994, 0, 11.40), "sail top");
  // sail planes: chord 2.285, LE 20.811, TE 23.096, chord plane z 9.726, exposed root 1.28, tip 4.192
  for (int side : {1, -1}) {
    const auto& sp = f.part(side > 0 ? "sail_stbd" : "sail_port");
    for (double y : {1.28, 2.5, 3.9}) {
      c.add(sp, f.at(20.811, side * y, 9.726), "sail plane leading edge");
      c.add(sp, f.at(23.096, side * y, 9.726), "sail plane trailing edge");
    }
    c.add(sp, f.at(20.811 + 0.2998 * 2.285, side * 4.192, 9.726), "sail plane tip");
  }
  // X-planes: planform along s, thickness 0.50 at the root and 0.45 at the tip
  const double pf[][3] = {{4.75, 61.72, 64.93}, {5.5, 61.87, 64.93}, {6.0, 61.96, 64.93}, {6.5, 62.10, 64.93}, {7.0, 62.16, 64.91}};
  for (int i = 0; i < 4; ++i) {
    const auto& pl = f.part(x_plane_names()[i]);
    const Vec3 e = x_plane_axis(i), n = Vec3::UnitX().cross(e);
    auto at_s = [&](double x, double s, double t) { return f.at(x, s * e.y() + t * n.y(), s * e.z() + t * n.z()); };
    for (const auto& p : pf) {
      const double s = std::min(p[0], 6.97);  // the tip station on the rounded tip's outline
      c.add(pl, at_s(p[1], s, 0), x_plane_names()[i] + " leading edge, s = " + std::to_string(p[0]));
      c.add(pl, at_s(p[2], s, 0), x_plane_names()[i] + " trailing edge, s = " + std::to_string(p[0]));
    }
    for (int side : {1, -1}) {
      c.add(pl, at_s(61.72 + 0.2998 * 3.21, 4.75, side * 0.25), x_plane_names()[i] + " root thickness");
      c.add(pl, at_s(62.16 + 0.2998 * 2.75, 6.94, side * 0.225), x_plane_names()[i] + " tip thickness");
    }
    c.add(pl, at_s(62.16 + 0.2998 * 2.75, 7.0, 0), x_plane_names()[i] + " tip");
    const auto& fa = f.part("fairing_" + x_plane_names()[i]);
    c.add(fa, at_s(61.38, 4.0, 0), "fairing leading edge");
    c.add(fa, at_s(64.95, 3.5, 0), "fairing trailing edge");
  }
  // hub: x 69.01 to 70.14, radius 0.557
  const auto& hub = f.part("hub");
  c.add(hub, f.at(69.4, 0.557, 0), "hub radius");
  c.add(hub, f.at(70.14, 0, 0), "hub end");
  std::printf("appendages: worst point %.2f mm (%s)\n", 1e3 * c.worst, c.where.c_str());
}

TEST(BodyGeometry, VolumeAgainstQuadratureAndThePublishedDisplacement) {
  const auto& f = fixture();
  const double k = 1 / f.g.scale_ratio;
  // hull with casing: int dx [pi R^2 + int dphi (R h + h^2 / 2)], midpoint rule
  double v = 0, v_casing = 0;
  const int nx = 20000, np = 400;
  const double x0 = f.g.origin_x(), x1 = f.g.hull.end_x;
  for (int i = 0; i < nx; ++i) {
    const double x = x0 + (x1 - x0) * (i + 0.5) / nx, R = f.g.hull_radius(x), dx = (x1 - x0) / nx;
    v += pi * R * R * dx;
    for (int j = 0; j < np; ++j) {
      const double phi = -0.5 * pi + pi * (j + 0.5) / np, h = f.g.casing_height(x, phi);
      v_casing += (R * h + 0.5 * h * h) * (pi / np) * dx;
    }
  }
  const double hull_q = (v + v_casing) * k * k * k;
  const double hull_s = enclosed_volume(f.part("hull"));
  std::printf("hull with casing: surface %.6f m^3, quadrature %.6f m^3 (casing %.6f m^3)\n", hull_s, hull_q,
              v_casing * k * k * k);
  EXPECT_NEAR(hull_s / hull_q, 1.0, 2e-3);
  const auto m = measure_assembly(f.solids, 0.002);
  std::printf("assembly: displaced volume %.6f m^3 (%.1f kg in fresh water), wetted area %.4f m^2, %d rays (%d odd)\n",
              m.volume, 1000 * m.volume, m.wetted_area, m.rays, m.odd_rays);
  std::printf("published displacement 0.7012 t (4440 t / 18.348^3 / 1.025): difference %+.2f %%; seed mass 703.976 kg\n",
              100 * (m.volume - 0.7012) / 0.7012);
  for (const auto& [n, a] : m.part_wetted_area)
    std::printf("  %-16s enclosed %.6f m^3, wetted %.5f m^2\n", n.c_str(), m.part_volume.at(n), a);
  EXPECT_LT(m.odd_rays, m.rays / 1000 + 1);
  // the union lies between the hull and the sum of the parts
  double sum = 0;
  for (const auto& s : f.solids) sum += enclosed_volume(s);
  EXPECT_GT(m.volume, hull_s);
  EXPECT_LT(m.volume, sum);
}

TEST(BodyGeometry, BadInputNamesTheKey) {
  nlohmann::json j = load_json_file(geometry_file);
  j["stern_planes"]["planform"]["s_m"] = {4.75, 5.5, 5.5, 6.5, 7.0};
  j["hull"]["nose"]["length_m"] = -1;
  j["sail"]["chrod_m"] = 1;
  Diagnostics d;
  parse_body_geometry(j, "g.json", d);
  std::string all;
  for (const auto& e : d.items()) all += e.message() + "\n";
  EXPECT_NE(all.find("/stern_planes/planform/s_m/2"), std::string::npos) << all;
  EXPECT_NE(all.find("/hull/nose/length_m"), std::string::npos) << all;
  EXPECT_NE(all.find("chrod_m"), std::string::npos) << all;
}

}  // namespace
}  // namespace freerun::cfd
