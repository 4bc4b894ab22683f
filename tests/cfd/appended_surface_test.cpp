// The appended SUBOFF surface (cfd/mesh/appended_surface.hpp): every solid closed and
// consistently oriented (each edge in exactly two triangles, traversed once each way),
// outward normals (positive volume), volumes close to the analytic ones of
// reference.md 1.1-1.3, the planes' deflection a rigid rotation about the stock with the
// sign of control_planes.hpp, and the STL readable as named solids.
#include "cfd/mesh/appended_surface.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "freerun/hull_geometry.hpp"

namespace freerun::cfd {
namespace {

constexpr double ft = 0.3048;

TEST(AppendedSurface, EverySolidClosedOrientedWithTheAnalyticVolume) {
  SuboffAppendedSpec spec;
  spec.sail = spec.stern_planes = true;
  const auto solids = make_suboff_surface(spec);
  ASSERT_EQ(solids.size(), 6u);
  const double hull = hull_properties(SuboffHull()).volume_m3;  // 0.69921 m^3 (reference.md 1.1)
  EXPECT_NEAR(hull, 0.69921, 1e-4);
  const double sail = suboff_sail_volume_above(suboff_sail_root_ft);
  const double plane = suboff_plane_volume(suboff_plane_root_ft);
  for (const auto& s : solids) {
    SCOPED_TRACE(s.name);
    const EdgeCheck e = check_edges(s);
    EXPECT_EQ(e.open_or_nonmanifold, 0);
    EXPECT_EQ(e.misoriented, 0);
    const double v = enclosed_volume(s);
    EXPECT_GT(v, 0);
    const double ref = s.name == "hull" ? hull : s.name == "sail" ? sail : plane;
    // chordal (inscribed) facets lose a little volume: < 0.5 % at the default resolution
    EXPECT_NEAR(v / ref, 1.0, 5e-3) << v << " vs " << ref;
    EXPECT_LT(v, ref * 1.0001);
  }
  // the NACA 0020 section area 0.13627 c^2 (integral of the thickness form) sets the plane volume
  const double c2 = [] {
    double s = 0;
    for (int i = 0; i < 1000; ++i) {
      const double r = suboff_plane_root_ft + (5.0 / 6 - suboff_plane_root_ft) * (i + 0.5) / 1000;
      const double c = -0.466308 * r + 0.88859;
      s += c * c * (5.0 / 6 - suboff_plane_root_ft) / 1000;
    }
    return s;
  }();
  EXPECT_NEAR(plane / (0.136267 * c2 * ft * ft * ft), 1.0, 1e-4);
}

TEST(AppendedSurface, GeometryWhereTheReportPutsIt) {
  SuboffAppendedSpec spec;
  spec.sail = spec.stern_planes = true;
  const auto solids = make_suboff_surface(spec);
  auto box = [](const SurfaceSolid& s) {
    Vec3 lo = s.vertices[0], hi = s.vertices[0];
    for (const auto& v : s.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    return std::pair{lo, hi};
  };
  const auto [hlo, hhi] = box(solids[0]);
  EXPECT_NEAR(hhi.x(), 14.291666 * ft, 1e-6);
  EXPECT_NEAR(hhi.z(), 5.0 / 6 * ft, 1e-6);
  const auto [slo, shi] = box(solids[1]);
  EXPECT_NEAR(slo.x(), 3.032986 * ft, 1e-6);
  EXPECT_NEAR(shi.x(), 4.241319 * ft, 1e-6);
  EXPECT_NEAR(shi.z(), 1.5625 * ft, 1e-5);           // cap apex
  EXPECT_NEAR(shi.y(), 0.109375 * ft, 1e-4);         // max half thickness
  const auto [plo, phi] = box(solids[2]);            // upper rudder, undeflected
  EXPECT_NEAR(phi.x(), 13.146284 * ft, 1e-6);        // straight trailing edge
  EXPECT_NEAR(phi.z(), 5.0 / 6 * ft, 1e-9);          // tip at R_MAX
  EXPECT_NEAR(plo.x(), (13.146284 - (-0.466308 * 0.2 + 0.88859)) * ft, 1e-6);  // root LE
  // tip thickness: max z/c 0.10003 of the 0.5 ft tip chord each side
  double tip_half = 0;
  for (const auto& v : solids[2].vertices)
    if (std::abs(v.z() - 5.0 / 6 * ft) < 1e-9) tip_half = std::max(tip_half, std::abs(v.y()));
  EXPECT_NEAR(tip_half, 0.10003 * 0.5 * ft, 2e-4 * ft);
}

TEST(AppendedSurface, DeflectionIsARotationAboutTheStockWithTheControlPlaneSign) {
  SuboffAppendedSpec a;
  a.stern_planes = true;
  SuboffAppendedSpec b = a;
  const double d = 10 * 3.14159265358979323846 / 180;
  b.deflection = {d, d, -d, -d};  // delta_r = +10 deg on the cruciform (upper +, lower -), and planes
  const auto sa = make_suboff_surface(a), sb = make_suboff_surface(b);
  const double xs = default_stock_x_ft(13.146284) * ft;
  for (int p = 1; p <= 4; ++p) {
    SCOPED_TRACE(sa[p].name);
    ASSERT_EQ(sa[p].vertices.size(), sb[p].vertices.size());
    EXPECT_NEAR(enclosed_volume(sb[p]), enclosed_volume(sa[p]), 1e-12);
    const Vec3 axis = suboff_plane_axis(p - 1);
    for (std::size_t k = 0; k < sa[p].vertices.size(); ++k) {
      const Vec3 u = sa[p].vertices[k] - Vec3(xs, 0, 0), w = sb[p].vertices[k] - Vec3(xs, 0, 0);
      EXPECT_NEAR(u.norm(), w.norm(), 1e-12);       // rigid about a point on the stock
      EXPECT_NEAR(u.dot(axis), w.dot(axis), 1e-12); // spanwise position kept
    }
  }
  // trailing edge of the upper rudder (aft of the stock) goes to starboard (+y) for +delta_r
  // and of the lower rudder too (its angle is -delta_r about the downward axis)
  auto te_y = [](const SurfaceSolid& s) {
    double best = -1, y = 0;
    for (const auto& v : s.vertices)
      if (v.x() > best) best = v.x(), y = v.y();
    return y;
  };
  EXPECT_GT(te_y(sb[1]), 0.01);
  EXPECT_GT(te_y(sb[3]), 0.01);
  // stock assumption: quarter chord at mid exposed span, ahead of the trailing edge
  EXPECT_NEAR(default_stock_x_ft(13.146284), 12.673, 2e-3);
}

TEST(AppendedSurface, StlHasOneNamedSolidPerPart) {
  SuboffAppendedSpec spec;
  spec.sail = spec.stern_planes = true;
  spec.hull_stations = 40;
  spec.hull_sectors = 16;
  const auto solids = make_suboff_surface(spec);
  const auto f = std::filesystem::temp_directory_path() / "freerun-appended-surface.stl";
  write_stl_ascii(solids, f.string());
  std::ifstream in(f);
  std::string w;
  std::set<std::string> names;
  std::size_t facets = 0, total = 0;
  while (in >> w) {
    if (w == "solid") {
      in >> w;
      names.insert(w);
    } else if (w == "facet") {
      ++facets;
    }
  }
  for (const auto& s : solids) total += s.triangles.size();
  EXPECT_EQ(names, (std::set<std::string>{"hull", "sail", "upper_rudder", "lower_rudder", "stbd_sternplane",
                                          "port_sternplane"}));
  EXPECT_EQ(facets, total);
}

}  // namespace
}  // namespace freerun::cfd
