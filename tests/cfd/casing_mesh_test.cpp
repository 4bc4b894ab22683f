// The BB2 deck casing meshed by the body-of-revolution mesher (cases/bb2/cfd-mesh-casing.json):
// a valid mesh whose casing patch is a wall, left-right symmetric, and whose enclosed
// casing volume converges at second order in the sector and axial counts to the volume of the
// specified shape, which is the casing of the displacement match (hull_geometry.hpp)
// to within 1 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfd/mesh/body_geometry.hpp"
#include "cfd/mesh/mesh_quality.hpp"
#include "cfd/mesh/revolution_mesher.hpp"
#include "freerun/input_error.hpp"

using namespace freerun;
using namespace freerun::cfd;

namespace {
const std::string spec_file = std::string(FREERUN_SOURCE_DIR) + "/cases/bb2/cfd-mesh-casing.json";

// the specified casing volume: int dx int dphi ((R + h)^2 - R^2) / 2, phi from the top,
// h = h(x, R sin phi), by the midpoint rule on a fine grid
double casing_volume(const RevolutionMeshSpec& s) {
  const auto hull = make_mesh_hull(s);
  const double L = hull->length(), pi = 3.14159265358979;
  const int nx = 4000, np = 2000;
  double v = 0;
  for (int i = 0; i < nx; ++i) {
    const double x = L * (i + 0.5) / nx, R = hull->radius(x);
    for (int k = 0; k < np; ++k) {
      const double phi = -0.5 * pi + pi * (k + 0.5) / np;
      const double h = s.casing.height_at(x, R * std::sin(phi), R);
      v += (R * h + 0.5 * h * h) * (pi / np) * (L / nx);
    }
  }
  return v;
}

// a light version of the BB2 spec: few wall-normal cells (the volume does not depend on
// them), axial cells refined with the sectors, since the casing's tapers are axial
RevolutionMeshSpec light(RevolutionMeshSpec s, int sectors, bool with_casing) {
  s.cells_body = 5 * sectors / 2, s.cells_normal = 8, s.cells_theta = sectors;
  // the volume check needs no appendage resolution: no bands, sectors from +y
  s.band_spacing = s.band_distance = 0, s.axial_bands.clear(), s.sector_centre_deg.reset();
  if (!with_casing) s.casing = CasingSpec{};
  return s;
}
}  // namespace

TEST(CasingMesh, ValidSymmetricWallPatchWhoseVolumeConvergesToTheSpecifiedShape) {
  const RevolutionMeshSpec spec = read_revolution_mesh_spec(spec_file);
  ASSERT_TRUE(spec.casing.present());
  const double v_spec = casing_volume(spec);
  // the shape is the displacement match's casing (0.024979 m^3), its arc deck 0.6 % fuller
  const Bb2Hull::Displacement disp = Bb2Hull().displacement();
  EXPECT_NEAR(v_spec / disp.casing_m3, 1.0, 0.01) << v_spec;

  // the coarse level as the runs use it
  {
    const Mesh m = make_revolution_mesh(at_level(spec, MeshLevel::coarse));
    EXPECT_TRUE(check_mesh(m, "bb2 casing coarse").empty());
    const int pc = m.find_patch("casing");
    ASSERT_GE(pc, 0);
    EXPECT_EQ(m.patches[pc].kind, PatchKind::wall);
    EXPECT_LT(m.find_patch("axis"), 0);  // the collapsed axis patch is dropped, as without a casing
    Vec3 area = Vec3::Zero();
    double zmin = 1e9, amag = 0;
    for (int f = m.patches[pc].start; f < m.patches[pc].start + m.patches[pc].size; ++f) {
      area += m.Sf[f];
      amag += m.magSf[f];
      zmin = std::min(zmin, m.Cf[f].z());
    }
    EXPECT_LT(std::abs(area.y()), 1e-12 * amag);  // left-right symmetric
    EXPECT_LT(area.z(), -0.5 * amag);  // on top (+z in the mesh): the domain's outward normal points down into it
    EXPECT_GT(zmin, 0.0);
    const auto q = mesh_quality(m);
    EXPECT_LT(q.max_non_orthogonality_deg, 70.0) << q.text();
    std::printf("coarse casing mesh: %d cells, %d casing faces, max non-orthogonality %.1f deg, max skewness %.2f\n", q.n_cells,
                m.patches[pc].size, q.max_non_orthogonality_deg, q.max_skewness);
  }

  // the enclosed casing volume, bare minus casing mesh of the same counts
  std::vector<double> err;
  for (int sectors : {16, 32, 64}) {
    const double vb = make_revolution_mesh(light(spec, sectors, false)).total_volume();
    const double vc = make_revolution_mesh(light(spec, sectors, true)).total_volume();
    err.push_back(std::abs((vb - vc) - v_spec) / v_spec);
  }
  // second order (the faces are planar between grid lines)
  const double p1 = std::log2(err[0] / err[1]), p2 = std::log2(err[1] / err[2]);
  std::printf("casing volume %.6f m^3 (displacement match %.6f); error at 16/32/64 sectors %.3e %.3e %.3e, order %.2f %.2f\n",
              v_spec, disp.casing_m3, err[0], err[1], err[2], p1, p2);
  EXPECT_GT(p2, 1.7) << err[0] << " " << err[1] << " " << err[2] << " p " << p1 << " " << p2;
  EXPECT_LT(err[2], 0.01);
}

// cells_theta_even: every level keeps an even sector count (a grid line on the top and the
// bottom, the casing left-right symmetric); without it the fine level would get 31.
TEST(CasingMesh, EvenSectorCountsAtEveryLevel) {
  RevolutionMeshSpec spec = read_revolution_mesh_spec(spec_file);
  ASSERT_TRUE(spec.cells_theta_even);
  EXPECT_EQ(spec.cells_theta, 22);
  EXPECT_EQ(at_level(spec, MeshLevel::coarse).cells_theta, 16);
  EXPECT_EQ(at_level(spec, MeshLevel::fine).cells_theta, 32);
  spec.cells_theta_even = false;
  EXPECT_EQ(at_level(spec, MeshLevel::coarse).cells_theta, 16);
  EXPECT_EQ(at_level(spec, MeshLevel::fine).cells_theta, 31);
  // the fine level's casing patch is symmetric
  const RevolutionMeshSpec fine = at_level(read_revolution_mesh_spec(spec_file), MeshLevel::fine);
  const Mesh m = make_revolution_mesh(light(fine, fine.cells_theta, true));
  const int pc = m.find_patch("casing");
  ASSERT_GE(pc, 0);
  double sy = 0, area = 0;
  for (int f = m.patches[pc].start; f < m.patches[pc].start + m.patches[pc].size; ++f) sy += m.Cf[f].y() * m.magSf[f], area += m.magSf[f];
  EXPECT_NEAR(sy / area, 0.0, 1e-12);
}

TEST(CasingMesh, CasingOnAWedgeOrWithABadShapeIsAnInputError) {
  RevolutionMeshSpec s = read_revolution_mesh_spec(spec_file);
  s.topology = "wedge";
  try {
    (void)make_revolution_mesh(s);
    FAIL() << "a casing on a wedge was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/casing"), std::string::npos) << e.what();
  }
  s = read_revolution_mesh_spec(spec_file);
  s.casing.foot_half_width = 0.5 * s.casing.deck_half_width;
  try {
    (void)make_revolution_mesh(s);
    FAIL() << "a foot inside the deck was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/casing/foot_half_width_m"), std::string::npos) << e.what();
  }
}

// The published BB2 (cases/bb2/cfd-mesh-geometry.json: the hull and hub of geometry.json as
// offsets, its measured casing as a tabulated shape): the offsets' volume and the casing's
// specified volume are the geometry's quadratures, the coarse mesh is valid with a casing
// wall patch on top, and its enclosed casing volume converges to the specified one.
TEST(CasingMesh, PublishedGeometryOffsetsAndCasing) {
  const std::string file = std::string(FREERUN_SOURCE_DIR) + "/cases/bb2/cfd-mesh-geometry.json";
  const RevolutionMeshSpec spec = read_revolution_mesh_spec(file);
  ASSERT_TRUE(spec.casing.present());
  const BodyGeometry g = read_body_geometry(std::string(FREERUN_SOURCE_DIR) + "/cases/bb2/geometry.json");
  // the geometry's quadratures, full scale -> model
  const double k3 = std::pow(g.scale_ratio, -3.0), pi = 3.14159265358979;
  double v_hull = 0, v_casing = 0;
  const int nx = 20000, np = 400;
  const double x0 = g.origin_x(), x1 = g.profile_end_x(), dx = (x1 - x0) / nx;
  for (int i = 0; i < nx; ++i) {
    const double x = x0 + (i + 0.5) * dx, R = g.profile_radius(x);
    v_hull += pi * R * R * dx;
    for (int j = 0; j < np; ++j) {
      const double h = g.casing_height(x, -0.5 * pi + pi * (j + 0.5) / np);
      v_casing += (g.hull_radius(x) * h + 0.5 * h * h) * (pi / np) * dx;
    }
  }
  const double v_offsets = hull_properties(*make_mesh_hull(spec), 20000).volume_m3;
  EXPECT_NEAR(v_offsets / (v_hull * k3), 1.0, 2e-4) << v_offsets;
  EXPECT_NEAR(casing_volume(spec) / (v_casing * k3), 1.0, 2e-3);
  const Mesh m = make_revolution_mesh(at_level(spec, MeshLevel::coarse));
  EXPECT_TRUE(check_mesh(m, "bb2 published coarse").empty());
  const int pc = m.find_patch("casing");
  ASSERT_GE(pc, 0);
  const auto q = mesh_quality(m);
  EXPECT_LT(q.max_non_orthogonality_deg, 70.0) << q.text();
  std::vector<double> err;
  for (int sectors : {16, 32, 64}) {
    const double vb = make_revolution_mesh(light(spec, sectors, false)).total_volume();
    const double vc = make_revolution_mesh(light(spec, sectors, true)).total_volume();
    err.push_back(std::abs((vb - vc) - casing_volume(spec)) / casing_volume(spec));
  }
  std::printf("published BB2: offsets %.6f m^3 (quadrature %.6f), casing %.6f m^3; coarse %d cells, %d casing faces, "
              "non-orthogonality %.1f deg; casing volume error at 16/32/64 sectors %.3e %.3e %.3e\n",
              v_offsets, v_hull * k3, casing_volume(spec), q.n_cells, m.patches[pc].size, q.max_non_orthogonality_deg,
              err[0], err[1], err[2]);
  EXPECT_LT(err[2], err[1]);
  EXPECT_LT(err[2], 0.01);
}

