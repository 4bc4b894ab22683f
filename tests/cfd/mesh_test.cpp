// Mesh: geometry of a box, polyMesh write/read round trip identical, invalid meshes
// rejected with a diagnostic, the body-of-revolution mesher's volumes, GCI arithmetic.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>

#include "cfd/drivers/gci.hpp"
#include "cfd/mesh/mesh_builder.hpp"
#include "cfd/mesh/mesh_io.hpp"
#include "cfd/mesh/mesh_quality.hpp"
#include "cfd/mesh/revolution_mesher.hpp"
#include "test_util.hpp"

using namespace freerun::cfd;

TEST(Mesh, BoxGeometryIsExact) {
  BoxSpec s;
  s.hi = Vec3(2, 1, 0.5);
  s.nx = 4, s.ny = 3, s.nz = 2;
  Mesh m = make_box_mesh(s);
  EXPECT_EQ(m.n_cells, 24);
  EXPECT_NEAR(m.total_volume(), 1.0, 1e-14);
  EXPECT_TRUE(check_mesh(m, "box").empty());
  const auto q = mesh_quality(m);
  EXPECT_NEAR(q.max_non_orthogonality_deg, 0.0, 1e-9);
}

TEST(Mesh, PolyMeshRoundTripIsIdentical) {
  Mesh m = test::square_mesh(6, 5, 0.05);
  const auto dir = std::filesystem::temp_directory_path() / "freerun_polymesh_rt";
  write_polymesh(m, dir.string());
  Mesh r = read_polymesh(dir.string());
  EXPECT_EQ(r.points, m.points);
  EXPECT_EQ(r.face_offsets, m.face_offsets);
  EXPECT_EQ(r.face_points, m.face_points);
  EXPECT_EQ(r.owner, m.owner);
  EXPECT_EQ(r.neighbour, m.neighbour);
  ASSERT_EQ(r.patches.size(), m.patches.size());
  for (std::size_t i = 0; i < m.patches.size(); ++i) {
    EXPECT_EQ(r.patches[i].name, m.patches[i].name);
    EXPECT_EQ(r.patches[i].kind, m.patches[i].kind);
    EXPECT_EQ(r.patches[i].start, m.patches[i].start);
    EXPECT_EQ(r.patches[i].size, m.patches[i].size);
  }
  std::filesystem::remove_all(dir);
}

TEST(Mesh, InvalidMeshesAreRejectedBeforeAnyIteration) {
  Mesh m = test::square_mesh(3, 3);
  {  // inconsistent owner/neighbour
    Mesh b = m;
    std::swap(b.owner[0], b.neighbour[0]);
    b.update_geometry();
    EXPECT_FALSE(check_mesh(b, "t").empty());
  }
  {  // patches not covering the boundary
    Mesh b = m;
    b.patches.back().size -= 1;
    EXPECT_FALSE(check_mesh(b, "t").empty());
  }
  {  // open cell: drop a boundary face's points onto a line
    Mesh b = m;
    const int f = b.n_internal_faces();
    b.face_points[b.face_offsets[f] + 2] = b.face_points[b.face_offsets[f] + 1];
    b.update_geometry();
    EXPECT_FALSE(check_mesh(b, "t").empty());
  }
  {  // negative volume: mirror the mesh (inverts every cell)
    Mesh b = m;
    for (auto& p : b.points) p.x() = -p.x();
    b.update_geometry();
    const auto d = check_mesh(b, "t");
    ASSERT_FALSE(d.empty());
    EXPECT_NE(d.items()[0].message().find("positive volume"), std::string::npos);
  }
}

TEST(Mesh, RevolutionWedgeMeshEnclosesTheDomainMinusTheHull) {
  RevolutionMeshSpec s;
  s.hull = "spheroid6";
  s.upstream = 1.5, s.downstream = 3.0, s.radius = 1.5;
  s.cells_upstream = 10, s.cells_body = 40, s.cells_downstream = 12, s.cells_normal = 24;
  s.nose_spacing = 0.01, s.tail_spacing = 0.01, s.first_cell_height = 1e-4;
  Mesh m = make_revolution_mesh(s);
  EXPECT_TRUE(check_mesh(m, "spheroid").empty());
  // wedge volume: (angle / 2 pi) of the cylinder minus the spheroid (chord-polygon error
  // of the 40 hull faces and of the wedge's flat faces O(1e-3))
  const double cyl = 3.14159265358979 * 1.5 * 1.5 * 6.0, sph = 4.0 / 3.0 * 3.14159265358979 * 0.75 * 0.125 * 0.125;
  const double frac = s.wedge_angle / (2 * 3.14159265358979);
  EXPECT_NEAR(m.total_volume() / (frac * (cyl - sph)), 1.0, 2e-3);
  EXPECT_GE(m.find_patch("hull"), 0);
  EXPECT_GE(m.find_patch("wedge_neg"), 0);
  // levels have a constant refinement ratio
  const auto c = at_level(s, MeshLevel::coarse), f = at_level(s, MeshLevel::fine);
  EXPECT_EQ(c.cells_body, 28);
  EXPECT_EQ(f.cells_body, 57);
}

TEST(Mesh, RevolutionOGridAroundTheBluntSuboffNose) {
  // O-grid in the meridian plane: no corner at the stagnation point or the tail, so the
  // blunt SUBOFF nose meshes with low non-orthogonality (the C-grid gives 83 deg there)
  RevolutionMeshSpec s;
  s.hull = "suboff";
  s.meridian_topology = "o";
  s.normal_smoothing_passes = 200;
  s.normal_extent = 0.02;
  s.upstream = 4.356, s.downstream = 8.712, s.radius = 4.356;
  s.cells_body = 80, s.cells_normal = 40;
  s.nose_spacing = 0.02, s.tail_spacing = 0.008, s.first_cell_height = 4e-5;
  Mesh m = make_revolution_mesh(s);
  EXPECT_TRUE(check_mesh(m, "suboff o-grid").empty());
  const auto q = mesh_quality(m);
  EXPECT_LT(q.max_non_orthogonality_deg, 55.0);  // 50.0 measured here (36.8 on the finer cases/suboff medium mesh)
  EXPECT_LT(q.max_skewness, 3.0);                // 2.19
  {
    RevolutionMeshSpec c = s;  // the C-grid of the same counts, for comparison
    c.meridian_topology = "c";
    c.cells_upstream = 20, c.cells_downstream = 20;
    const auto qc = mesh_quality(make_revolution_mesh(c));
    EXPECT_GT(qc.max_non_orthogonality_deg, 70.0);
  }
  // domain: half ellipsoids of revolution up- and downstream, the cylinder over the hull,
  // minus the hull (0.69921 m^3, reference.md 1.1), times the wedge fraction
  const double pi = 3.14159265358979;
  const double dom = pi * s.radius * s.radius * (2.0 / 3.0 * s.upstream + 4.356 + 2.0 / 3.0 * s.downstream) - 0.69921;
  EXPECT_NEAR(m.total_volume() / (s.wedge_angle / (2 * pi) * dom), 1.0, 1e-2);
  for (const char* p : {"inlet", "outlet", "farfield", "hull", "wedge_neg", "wedge_pos"}) EXPECT_GE(m.find_patch(p), 0) << p;
}

// The same changes in the other order grow on refinement: no order may be claimed (the
// absolute value in the order formula used to give a positive order here)
TEST(Gci, MonotonicDivergenceHasNoOrder) {
  const double h1 = std::pow(18000.0, -0.5), h2 = std::pow(8000.0, -0.5), h3 = std::pow(4500.0, -0.5);
  const auto g = grid_convergence_index(h1, h2, h3, 6.063, 5.954, 5.863);  // e21 = -0.109, e32 = -0.091
  EXPECT_TRUE(g.diverging);
  EXPECT_FALSE(g.converged);
  EXPECT_EQ(g.gci_fine, 0.0);
  EXPECT_NE(g.note.find("divergence"), std::string::npos);
  const auto c = grid_convergence_index(h1, h2, h3, 6.063, 5.972, 5.863);
  EXPECT_FALSE(c.diverging);
  EXPECT_FALSE(c.equal);
  // equal fine and medium solutions (as values rounded to a few digits can be): no order,
  // and no extrapolated value of 0 to be read as one
  const auto e = grid_convergence_index(h1, h2, h3, 0.31, 0.31, 0.316);
  EXPECT_TRUE(e.equal);
  EXPECT_FALSE(e.converged);
  EXPECT_EQ(e.e_a21, 0.0);
  EXPECT_NE(e.note.find("equal"), std::string::npos);
}

// The grid uncertainty of the metrics of three runs: Celik's example as a monotone metric
// (interval f1 -+ GCI_fine |f1|, GCI_fine 2.17 %), an oscillatory one (half the range), a
// diverging one (the range, no order), and metrics that are not numbers in all three skipped.
TEST(Gci, MetricIntervalsOfAFineMediumCoarseSeries) {
  const std::array<double, 3> h = {std::pow(18000.0, -0.5), std::pow(8000.0, -0.5), std::pow(4500.0, -0.5)};
  const std::array<nlohmann::json, 3> m = {
      nlohmann::json{{"tactical_diameter_L", 6.063}, {"advance_L", 2.0}, {"transfer_L", 6.063}, {"steady_rpm", nullptr},
                     {"rpm", 273.9}, {"name", "a"}},
      nlohmann::json{{"tactical_diameter_L", 5.972}, {"advance_L", 2.1}, {"transfer_L", 5.954}, {"steady_rpm", 1.0},
                     {"rpm", 273.9}, {"name", "b"}},
      nlohmann::json{{"tactical_diameter_L", 5.863}, {"advance_L", 1.95}, {"transfer_L", 5.863}, {"steady_rpm", 1.0},
                     {"rpm", 273.9 * (1 + 1e-14)}, {"name", "c"}}};
  const auto us = metric_grid_uncertainty(m, h);
  ASSERT_EQ(us.size(), 4u);  // steady_rpm (null on the fine run) and the string are skipped
  std::map<std::string, MetricUncertainty> by;
  for (const auto& u : us) by[u.name] = u;
  const auto& td = by.at("tactical_diameter_L");
  EXPECT_EQ(td.kind, "monotone");
  EXPECT_NEAR(td.gci.gci_fine, 0.0217, 0.0005);
  EXPECT_NEAR(td.high - 6.063, td.gci.gci_fine * 6.063, 1e-12);
  EXPECT_NEAR(6.063 - td.low, td.gci.gci_fine * 6.063, 1e-12);
  const auto& ad = by.at("advance_L");  // 2.0, 2.1, 1.95: e21 = 0.1, e32 = -0.15
  EXPECT_EQ(ad.kind, "oscillatory");
  EXPECT_NEAR(ad.low, 2.0 - 0.075, 1e-12);
  EXPECT_NEAR(ad.high, 2.0 + 0.075, 1e-12);
  const auto& tr = by.at("transfer_L");  // the changes grow on refinement
  EXPECT_EQ(tr.kind, "diverging");
  EXPECT_EQ(tr.low, 5.863);
  EXPECT_EQ(tr.high, 6.063);
  EXPECT_EQ(by.at("rpm").kind, "unchanged");  // a setting the same on every level: no order, no interval
  EXPECT_NEAR(by.at("rpm").high - by.at("rpm").low, 0.0, 1e-10);
}

TEST(Gci, CelikExampleReproduced) {
  // Celik et al. 2008 Table 1, column phi = dimensionless reattachment length:
  // N 18000, 8000, 4500 -> h ratio r21 = 1.5, r32 = 1.333 (2-D); phi 6.063, 5.972, 5.863;
  // published p = 1.53, phi_ext = 6.1685, e_a21 = 1.5 %, GCI_fine = 2.17 %
  const double h1 = std::pow(18000.0, -0.5), h2 = std::pow(8000.0, -0.5), h3 = std::pow(4500.0, -0.5);
  const auto g = grid_convergence_index(h1, h2, h3, 6.063, 5.972, 5.863);
  EXPECT_NEAR(g.p, 1.53, 0.01);
  EXPECT_NEAR(g.f_ext, 6.1685, 0.002);
  EXPECT_NEAR(100 * g.gci_fine, 2.17, 0.02);
}
