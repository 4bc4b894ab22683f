// Laminar verification: plane Poiseuille flow against the exact solution and the
// lid-driven cavity against Ghia, Ghia & Shin (1982) (tests/cfd/data/ghia1982_cavity.json).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "cfd/numerics/incompressible_flow.hpp"
#include "test_util.hpp"

using namespace freerun::cfd;

namespace {
FlowSettings laminar_settings(ConvectionScheme conv) {
  FlowSettings fs;
  fs.grad_U = fs.grad_p = GradientSettings{GradScheme::least_squares, false};
  fs.div_U = conv;
  fs.alpha_U = 0.7;
  fs.alpha_p = 0.3;
  fs.U_solver = test::solver("pbicgstab", 1e-12, 0.01, 100);
  fs.p_solver = test::solver("pcg", 1e-12, 0.01, 500);
  return fs;
}

/// Value of a cell field at a point by inverse-distance interpolation of the nearest cells
/// along a line (structured square mesh: linear interpolation between centres).
double sample(const Mesh& m, const std::vector<Vec3>& U, int comp, const Vec3& x) {
  // bilinear on the structured grid: find the four nearest centres
  std::vector<std::pair<double, int>> d;
  for (int c = 0; c < m.n_cells; ++c) d.push_back({(m.C[c] - x).head<2>().squaredNorm(), c});
  std::partial_sort(d.begin(), d.begin() + 4, d.end());
  // least-squares plane through 4 points, evaluated at x
  Eigen::Matrix<double, 4, 3> A;
  Eigen::Vector4d b;
  for (int k = 0; k < 4; ++k) {
    const Vec3& c = m.C[d[k].second];
    A.row(k) << 1.0, c.x() - x.x(), c.y() - x.y();
    b[k] = U[d[k].second][comp];
  }
  return (A.transpose() * A).ldlt().solve(A.transpose() * b)[0];
}
}  // namespace

TEST(Laminar, PoiseuilleChannelMatchesTheExactSolution) {
  // channel 0 <= y <= h = 1, length 4; parabolic inlet u = 6 Ub y (h - y)/h^2, Re_h = 10;
  // exact: the same profile everywhere and dp/dx = -12 nu Ub / h^2
  const double Ub = 1.0, h = 1.0, nu = 0.1;
  auto solve = [&](int ny) {
    BoxSpec s;
    s.hi = Vec3(4.0, h, 0.1);
    s.nx = 4 * ny / 2;
    s.ny = ny;
    s.names = {"inlet", "outlet", "wall", "wall", "back", "front"};
    s.kinds = {PatchKind::patch, PatchKind::patch, PatchKind::wall, PatchKind::wall, PatchKind::symmetry, PatchKind::symmetry};
    Mesh m = make_box_mesh(s);
    FvMesh fm(m);
    FlowState st;
    st.U = VectorField("U", m, Vec3(Ub, 0, 0));
    st.p = ScalarField("p", m, 0.0);
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
      const auto& n = m.patches[p].name;
      st.U.patch_bc[p] = n == "inlet" ? BcKind::fixed_value : n == "outlet" ? BcKind::zero_gradient
                         : n == "wall" ? BcKind::fixed_value : BcKind::symmetry;
      st.p.patch_bc[p] = n == "outlet" ? BcKind::fixed_value : n == "back" || n == "front" ? BcKind::symmetry : BcKind::zero_gradient;
    }
    const int ni = m.n_internal_faces();
    for (int f = ni; f < m.n_faces(); ++f) {
      const double y = m.Cf[f].y();
      st.U.fixed[f - ni] = m.patches[fm.face_patch()[f - ni]].name == "inlet" ? Vec3(6 * Ub * y * (h - y) / (h * h), 0, 0) : Vec3::Zero();
      st.p.fixed[f - ni] = 0.0;
    }
    LaminarModel lam(m, nu);
    IncompressibleFlow flow(fm, laminar_settings(ConvectionScheme::linear_upwind), lam);
    flow.initialise(st);
    for (int it = 0; it < 4000; ++it) {
      const auto r = flow.simple_iteration(st);
      if (std::max(r.U.maxCoeff(), r.p) < 1e-9) break;
    }
    // profile error at x = 3 (developed) and pressure gradient between x = 2 and 3
    double e = 0, n = 0, p2 = 0, p3 = 0, n2 = 0, n3 = 0;
    for (int c = 0; c < m.n_cells; ++c) {
      const double x = m.C[c].x(), y = m.C[c].y();
      if (std::abs(x - 3.0) < 2.0 / s.nx) {
        e += std::pow(st.U.c[c].x() - 6 * Ub * y * (h - y), 2);
        ++n;
      }
      if (std::abs(x - 2.0) < 1.01 * 2.0 / s.nx) p2 += st.p.c[c], ++n2;
      if (std::abs(x - 3.0) < 1.01 * 2.0 / s.nx) p3 += st.p.c[c], ++n3;
    }
    const double dpdx = (p3 / n3 - p2 / n2) / 1.0;
    return std::make_pair(std::sqrt(e / n), dpdx);
  };
  const auto [e1, g1] = solve(10);
  const auto [e2, g2] = solve(20);
  const double exact_dpdx = -12 * nu * Ub / (h * h);
  std::printf("Poiseuille: profile RMS error %.3e (10 cells) %.3e (20 cells), order %.2f; dp/dx %.5f %.5f exact %.5f\n",
              e1, e2, std::log2(e1 / e2), g1, g2, exact_dpdx);
  EXPECT_LT(e2, 0.01 * 1.5 * Ub);
  EXPECT_GT(std::log2(e1 / e2), 1.8);
  EXPECT_NEAR(g2, exact_dpdx, 0.01 * std::abs(exact_dpdx));
}

namespace {
struct CavityResult {
  double max_u_error, max_v_error;
};

CavityResult cavity(int n, double Re, const std::string& key) {
  Mesh m = test::square_mesh(n, n, 0.0, {"wall", "wall", "wall", "lid", "back", "front"});
  FvMesh fm(m);
  FlowState st;
  st.U = VectorField("U", m, Vec3::Zero());
  st.p = ScalarField("p", m, 0.0);
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    const bool sym = m.patches[p].kind == PatchKind::symmetry;
    st.U.patch_bc[p] = sym ? BcKind::symmetry : BcKind::fixed_value;
    st.p.patch_bc[p] = sym ? BcKind::symmetry : BcKind::zero_gradient;
  }
  const int ni = m.n_internal_faces();
  for (int f = ni; f < m.n_faces(); ++f)
    st.U.fixed[f - ni] = m.patches[fm.face_patch()[f - ni]].name == "lid" ? Vec3(1, 0, 0) : Vec3::Zero();
  LaminarModel lam(m, 1.0 / Re);
  FlowSettings fs = laminar_settings(ConvectionScheme::linear);
  IncompressibleFlow flow(fm, fs, lam);
  flow.initialise(st);
  int its = 0;
  for (; its < 6000; ++its) {
    const auto r = flow.simple_iteration(st);
    if (std::max(r.U.maxCoeff(), r.p) < 1e-5) break;
  }
  std::printf("cavity Re %.0f: %d SIMPLE iterations\n", Re, its);
  std::ifstream in(std::string(FREERUN_SOURCE_DIR) + "/tests/cfd/data/ghia1982_cavity.json");
  const auto j = nlohmann::json::parse(in);
  CavityResult r{0, 0};
  const auto& uy = j["u_vertical_centreline"]["y"];
  const auto& uref = j["u_vertical_centreline"][key];
  for (std::size_t i = 1; i + 1 < uy.size(); ++i)
    r.max_u_error = std::max(r.max_u_error, std::abs(sample(m, st.U.c, 0, Vec3(0.5, uy[i], 0)) - uref[i].get<double>()));
  const auto& vx = j["v_horizontal_centreline"]["x"];
  const auto& vref = j["v_horizontal_centreline"][key];
  for (std::size_t i = 1; i + 1 < vx.size(); ++i)
    r.max_v_error = std::max(r.max_v_error, std::abs(sample(m, st.U.c, 1, Vec3(vx[i], 0.5, 0)) - vref[i].get<double>()));
  return r;
}
}  // namespace

TEST(Laminar, LidDrivenCavityRe100MatchesGhia) {
  const auto r = cavity(32, 100, "Re100");
  std::printf("cavity Re 100, 32x32: max |u - Ghia| %.4f, max |v - Ghia| %.4f (lid speed 1)\n", r.max_u_error, r.max_v_error);
  EXPECT_LT(r.max_u_error, 0.015);
  EXPECT_LT(r.max_v_error, 0.015);
}

TEST(Laminar, LidDrivenCavityRe1000MatchesGhia) {
  const auto r = cavity(48, 1000, "Re1000");
  std::printf("cavity Re 1000, 48x48: max |u - Ghia| %.4f, max |v - Ghia| %.4f (lid speed 1)\n", r.max_u_error, r.max_v_error);
  EXPECT_LT(r.max_u_error, 0.05);
  EXPECT_LT(r.max_v_error, 0.05);
}
