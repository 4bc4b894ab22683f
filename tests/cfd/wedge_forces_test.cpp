// Forces on a wedge say what they mean (issue 24 item 7): a wedge mesh's forces are the full
// revolution's (forces.hpp): the axial force and the moments that survive the turn, no
// lateral force from the sector's radial force. The same hull meshed as a 5 deg wedge and as
// a full revolution of 72 sectors, with the same axisymmetric pressure and velocity, must
// give the same force and moment in every component.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfd/mesh/revolution_mesher.hpp"
#include "cfd/numerics/forces.hpp"

using namespace freerun::cfd;

namespace {
RevolutionMeshSpec small_suboff(const std::string& topology) {
  const RevolutionMeshSpec full = read_revolution_mesh_spec(std::string(FREERUN_SOURCE_DIR) + "/cases/suboff/cfd-mesh.json");
  RevolutionMeshSpec s = at_level(full, MeshLevel::coarse);
  s.cells_body = 24, s.cells_upstream = 4, s.cells_downstream = 6, s.cells_normal = 8;
  s.topology = topology;
  s.cells_theta = topology == "full" ? 72 : 1;
  return s;
}

PatchForces hull_forces(const Mesh& m, const ForceReference& ref) {
  FvMesh fm(m);
  FlowState st;
  st.U = VectorField("U", m, Vec3::Zero());
  st.p = ScalarField("p", m, 0.0);
  // an axisymmetric field: p(x, r) on the hull, u(x, r) axial and radial in the cells
  const int ni = m.n_internal_faces();
  for (int f = ni; f < m.n_faces(); ++f) {
    const Vec3& x = m.Cf[f];
    const double r = std::hypot(x.y(), x.z());
    st.p.b[f - ni] = 3.0 * std::cos(2.0 * x.x()) + 2.0 * r;
    st.U.b[f - ni] = Vec3::Zero();
  }
  for (int c = 0; c < m.n_cells; ++c) {
    const Vec3& x = m.C[c];
    st.U.c[c] = Vec3(1.0 + 0.3 * std::sin(x.x()), 0.2 * x.y(), 0.2 * x.z());
  }
  const std::vector<double> nu_eff(m.n_faces(), 1e-3);
  return patch_forces(fm, st, nu_eff, m.find_patch("hull"), ref);
}
}  // namespace

TEST(WedgeForces, AWedgeReportsTheFullRevolutionsForceAndMomentsAndNoLateralForce) {
  const Mesh wedge = make_revolution_mesh(small_suboff("wedge"));
  const Mesh full = make_revolution_mesh(small_suboff("full"));
  const auto sector = wedge_sector(wedge);
  ASSERT_TRUE(sector.has_value());
  EXPECT_NEAR(sector->sectors, 72.0, 1e-9);
  EXPECT_NEAR(std::abs(sector->axis.x()), 1.0, 1e-12);
  EXPECT_LT(std::hypot(sector->axis_point.y(), sector->axis_point.z()), 1e-12);
  EXPECT_FALSE(wedge_sector(full).has_value());
  for (const Vec3& point : {Vec3(2.013, 0, 0), Vec3(2.013, 0.0, 0.3)}) {  // on the axis, and above it
    ForceReference ref;
    ref.point = point;
    const PatchForces whole = hull_forces(full, ref);
    ForceReference sector_only = ref;
    const PatchForces one = hull_forces(wedge, sector_only);  // the sector's own force
    ref.wedge = sector;
    const PatchForces w = hull_forces(wedge, ref);
    const double F = whole.total_N().norm(), M = whole.total_moment_Nm().norm() + F;
    std::printf("ref z %.1f: full X %.6f Y %.2e Z %.2e M (%.2e %.6f %.2e); wedge X %.6f Y %.2e M (%.2e %.6f %.2e); sector Y "
                "x 72 = %.4f\n",
                point.z(), whole.total_N().x(), whole.total_N().y(), whole.total_N().z(), whole.total_moment_Nm().x(),
                whole.total_moment_Nm().y(), whole.total_moment_Nm().z(), w.total_N().x(), w.total_N().y(),
                w.total_moment_Nm().x(), w.total_moment_Nm().y(), w.total_moment_Nm().z(), 72 * one.total_N().y());
    // the old scaling multiplied the sector's radial force by 72: here a side force of
    // about 490 N (1e-4 of the axial force here, 1e10 times the tolerance below), which the
    // full revolution does not have
    EXPECT_GT(std::abs(72 * one.total_N().y()), 1e-4 * std::abs(whole.total_N().x()));
    EXPECT_LT(whole.total_N().tail<2>().norm(), 1e-9 * F);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(w.pressure_N[i], whole.pressure_N[i], 1e-9 * F) << i;
      EXPECT_NEAR(w.viscous_N[i], whole.viscous_N[i], 1e-9 * F) << i;
      EXPECT_NEAR(w.pressure_moment_Nm[i], whole.pressure_moment_Nm[i], 1e-9 * M) << i;
      EXPECT_NEAR(w.viscous_moment_Nm[i], whole.viscous_moment_Nm[i], 1e-9 * M) << i;
    }
  }
}
