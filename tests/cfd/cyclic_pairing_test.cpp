// Rotationally periodic pairing (cfd/mesh/cyclic_pairing.hpp) on an annular sector of
// 120 deg (a one-blade passage of a 3-bladed wheel): every face of one side finds its
// partner on the other, the rotation carries a solid-body swirl from one side to the
// other, and a wrong angle or axis is bad input naming the face.
#include <gtest/gtest.h>

#include <cmath>

#include "cfd/mesh/cyclic_pairing.hpp"
#include "cfd/mesh/mesh_builder.hpp"
#include "freerun/input_error.hpp"

using namespace freerun::cfd;

namespace {
constexpr double pi = 3.14159265358979323846;

/// Sector R1 < r < R2, 0 < theta < alpha, z in [0, h]; radial grading so that faces differ.
Mesh sector(double R1, double R2, double alpha, int nr, int nt, int nz) {
  MeshBuilder b;
  const int inner = b.add_patch("inner", PatchKind::wall), outer = b.add_patch("outer", PatchKind::wall);
  const int side_a = b.add_patch("side_a", PatchKind::patch), side_b = b.add_patch("side_b", PatchKind::patch);
  const int ends = b.add_patch("ends", PatchKind::wall);
  auto id = [&](int i, int j, int k) { return i + (nr + 1) * (j + (nt + 1) * k); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= nt; ++j)
      for (int i = 0; i <= nr; ++i) {
        const double s = double(i) / nr, r = R1 + (R2 - R1) * s * s, t = alpha * j / nt;
        b.add_point(Vec3(r * std::cos(t), r * std::sin(t), 0.1 * k / nz + 0.01 * s * s * k));
      }
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nt; ++j)
      for (int i = 0; i < nr; ++i) {
        const int v[8] = {id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
                          id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        const int tags[6] = {i == 0 ? inner : -1,      i == nr - 1 ? outer : -1, j == 0 ? side_a : -1,
                             j == nt - 1 ? side_b : -1, k == 0 ? ends : -1,       k == nz - 1 ? ends : -1};
        b.add_hex(v, tags);
      }
  return b.build("sector");
}
}  // namespace

TEST(CyclicPairing, SectorSidesPairUnderTheRotationAndCarryASwirl) {
  const double alpha = 2 * pi / 3;
  const Mesh m = sector(0.1, 0.5, alpha, 7, 9, 3);
  const auto c = pair_cyclic_patches(m, "side_a", "side_b", Vec3::Zero(), Vec3::UnitZ(), alpha, "sector");
  const auto& A = m.patches[c.patch_a];
  ASSERT_EQ(A.size, 21);
  std::printf("cyclic pairing: %d faces, largest centre mismatch %.2e m, area mismatch %.2e\n", A.size,
              c.max_centre_mismatch, c.max_area_mismatch);
  EXPECT_LT(c.max_centre_mismatch, 1e-14);
  for (int i = 0; i < A.size; ++i) {
    const int fa = A.start + i, fb = c.partner_of_a[i];
    EXPECT_EQ(c.partner_of_b[fb - m.patches[c.patch_b].start], fa);
    // solid-body swirl U = Omega x x is rotationally periodic: U(C_B) = R U(C_A)
    const Vec3 Omega(0, 0, 3.0);
    EXPECT_LT((Omega.cross(m.Cf[fb]) - c.R * Omega.cross(m.Cf[fa])).norm(), 1e-13) << i;
    // a radial scalar is equal on both sides
    EXPECT_NEAR(std::hypot(m.Cf[fa].x(), m.Cf[fa].y()), std::hypot(m.Cf[fb].x(), m.Cf[fb].y()), 1e-14);
  }
}

TEST(CyclicPairing, WrongAngleOrAxisIsBadInputNamingTheFace) {
  const double alpha = 2 * pi / 3;
  const Mesh m = sector(0.1, 0.5, alpha, 4, 5, 2);
  try {
    pair_cyclic_patches(m, "side_a", "side_b", Vec3::Zero(), Vec3::UnitZ(), 2 * pi / 4, "sector.msh");
    ADD_FAILURE() << "no error for 90 deg on a 120 deg sector";
  } catch (const freerun::InputError& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("sector.msh: patch side_a, face 0"), std::string::npos) << s;
    EXPECT_NE(s.find("90 deg"), std::string::npos) << s;
  }
  EXPECT_THROW(pair_cyclic_patches(m, "side_a", "side_b", Vec3::Zero(), -Vec3::UnitZ(), alpha, "sector.msh"),
               freerun::InputError);
  EXPECT_THROW(pair_cyclic_patches(m, "side_a", "outer", Vec3::Zero(), Vec3::UnitZ(), alpha, "sector.msh"),
               freerun::InputError);
}
