// The SSG/LRR-omega Reynolds-stress model (cfd/models/ssg_lrr_model.hpp):
//  - the generalised-gradient (tensor) diffusion operator fvm::laplacian_tensor against a
//    manufactured solution, order of accuracy measured on orthogonal and non-orthogonal meshes;
//  - the model's point terms (production, pressure-strain, dissipation, omega's production and
//    destruction) in homogeneous shear: integrated in time they reach the equilibrium
//    anisotropy that solves the algebraic system of the resource's equations, written here
//    component by component in the resource's index notation, for the LRR (F1 = 1) and the
//    SSG (F1 = 0) coefficient sets.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfd/models/ssg_lrr_model.hpp"
#include "test_util.hpp"

using namespace freerun::cfd;

namespace {

constexpr double pi = 3.14159265358979323846;

/// -div(K grad phi) = f on the unit square, phi = sin(pi x) sin(pi y) fixed on the sides,
/// K = [[1 + x/2, 0.4 y, 0], [0.4 y, 1, 0], [0, 0, 1]] (symmetric positive definite,
/// anisotropic, varying): RMS error at the cell centres after the deferred-correction passes.
double tensor_diffusion_error(int n, double warp) {
  const Mesh m = test::square_mesh(n, n, warp);
  FvMesh fm(m);
  auto exact = [](const Vec3& x) { return std::sin(pi * x.x()) * std::sin(pi * x.y()); };
  auto K = [](const Vec3& x) {
    Mat3 k;
    k << 1 + 0.5 * x.x(), 0.4 * x.y(), 0, 0.4 * x.y(), 1, 0, 0, 0, 1;
    return k;
  };
  auto f = [](const Vec3& x) {
    const double sx = std::sin(pi * x.x()), sy = std::sin(pi * x.y()), cx = std::cos(pi * x.x()), cy = std::cos(pi * x.y());
    const double px = pi * cx * sy, pxx = -pi * pi * sx * sy, pxy = pi * pi * cx * cy, pyy = -pi * pi * sx * sy;
    // d/dx (Kxx px + Kxy py) + d/dy (Kxy px + Kyy py)
    const double div = 0.5 * px + (1 + 0.5 * x.x()) * pxx + 0.4 * x.y() * pxy + 0.4 * px + 0.4 * x.y() * pxy + pyy;
    return -div;
  };
  ScalarField phi("phi", m, 0.0);
  for (std::size_t p = 0; p < m.patches.size(); ++p)
    phi.patch_bc[p] = m.patches[p].kind == PatchKind::symmetry ? BcKind::symmetry : BcKind::fixed_value;
  const int ni = m.n_internal_faces();
  for (int fc = ni; fc < m.n_faces(); ++fc) phi.fixed[fc - ni] = exact(m.Cf[fc]);
  std::vector<Mat3> gamma(m.n_faces());
  for (int fc = 0; fc < m.n_faces(); ++fc) gamma[fc] = K(m.Cf[fc]);
  auto lin = make_linear_solver(test::solver("pcg", 1e-14, 0, 1000));
  const GradientSettings gs{GradScheme::least_squares, false};
  for (int it = 0; it < 200; ++it) {
    update_boundary(m, fm.face_patch(), phi, {});
    const auto g = fvc::grad(fm, phi, gs);
    FvMatrix<double> eq = -fvm::laplacian_tensor(fm, gamma, phi, g, true);
    for (int c = 0; c < m.n_cells; ++c) eq.source[c] += f(m.C[c]) * m.V[c];
    if (eq.solve(fm, phi.c, *lin).initial_residual < 1e-11) break;
  }
  double e2 = 0, vol = 0;
  for (int c = 0; c < m.n_cells; ++c) {
    const double e = phi.c[c] - exact(m.C[c]);
    e2 += e * e * m.V[c];
    vol += m.V[c];
  }
  return std::sqrt(e2 / vol);
}

}  // namespace

TEST(SsgLrr, TensorDiffusionSecondOrderAgainstAManufacturedSolution) {
  const double e1 = tensor_diffusion_error(10, 0), e2 = tensor_diffusion_error(20, 0), e3 = tensor_diffusion_error(40, 0);
  const double w2 = tensor_diffusion_error(20, 0.06), w3 = tensor_diffusion_error(40, 0.06);
  std::printf("tensor diffusion, orthogonal: RMS errors %.3e %.3e %.3e, orders %.2f %.2f; non-orthogonal (warp 0.06): "
              "%.3e %.3e, order %.2f\n",
              e1, e2, e3, std::log2(e1 / e2), std::log2(e2 / e3), w2, w3, std::log2(w2 / w3));
  EXPECT_GT(std::log2(e2 / e3), 1.8);
  EXPECT_LT(std::log2(e2 / e3), 2.3);
  EXPECT_GT(std::log2(w2 / w3), 1.8);
}

namespace {

/// The equilibrium of homogeneous shear dU/dy = S from the resource's equations in the form
/// of the anisotropy equation: with the omega equation at equilibrium (omega constant, so
/// P/eps = beta_w / (alpha_w C_mu)), a_ij and eta = S k / eps solve
///   0 = P_ij/eps + Pi_ij/eps - (2/3) delta_ij - (a_ij + (2/3) delta_ij) (P/eps - 1),  P/eps = -a_12 eta.
/// Written component by component from the resource's index notation (not the model's
/// matrix code); Newton on (a11, a22, a12, eta), a33 = -a11 - a22, a13 = a23 = 0.
struct ShearEquilibrium {
  double a11, a22, a33, a12, eta;
};

ShearEquilibrium shear_equilibrium(const SsgLrrCoefficients& c) {
  const double r = c.beta_w / (c.alpha_w * 0.09);
  auto residual = [&](const std::array<double, 4>& x) {
    const double a11 = x[0], a22 = x[1], a12 = x[2], eta = x[3];
    double a[3][3] = {{a11, a12, 0}, {a12, a22, 0}, {0, 0, -a11 - a22}};
    // unit shear g_ij = dU_i/dx_j / S: g_01 = 1
    double g[3][3] = {{0, 1, 0}, {0, 0, 0}, {0, 0, 0}}, s[3][3], w[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) s[i][j] = 0.5 * (g[i][j] + g[j][i]), w[i][j] = 0.5 * (g[i][j] - g[j][i]);
    double aa = 0, as = 0;
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l) aa += a[k][l] * a[k][l], as += a[k][l] * s[k][l];
    std::array<double, 4> out{};
    const int I[3] = {0, 1, 0}, J[3] = {0, 1, 1};
    for (int e = 0; e < 3; ++e) {
      const int i = I[e], j = J[e];
      const double d = i == j ? 1.0 : 0.0;
      // P_ij / eps = -(R_ik dU_j/dx_k + R_jk dU_i/dx_k) / eps, R = k (a + 2/3 I), S k / eps = eta
      double P = 0, aik_akj = 0, aS = 0, aW = 0;
      for (int k = 0; k < 3; ++k) {
        P -= eta * ((a[i][k] + 2.0 / 3.0 * (i == k)) * g[j][k] + (a[j][k] + 2.0 / 3.0 * (j == k)) * g[i][k]);
        aik_akj += a[i][k] * a[k][j];
        aS += a[i][k] * s[j][k] + a[j][k] * s[i][k];
        aW += a[i][k] * w[j][k] + a[j][k] * w[i][k];
      }
      const double Pi = -(c.C1 + c.C1s * r) * a[i][j] + c.C2 * (aik_akj - aa / 3.0 * d) +
                        (c.C3 - c.C3s * std::sqrt(aa)) * eta * s[i][j] + c.C4 * eta * (aS - 2.0 / 3.0 * as * d) +
                        c.C5 * eta * aW;
      out[e] = P + Pi - 2.0 / 3.0 * d - (a[i][j] + 2.0 / 3.0 * d) * (r - 1);
    }
    out[3] = -a12 * eta - r;
    return out;
  };
  std::array<double, 4> x{0.1, -0.1, -0.3, 4.0};
  for (int it = 0; it < 100; ++it) {
    const auto F = residual(x);
    Eigen::Matrix4d Jm;
    for (int q = 0; q < 4; ++q) {
      auto xp = x;
      xp[q] += 1e-7;
      const auto Fp = residual(xp);
      for (int p = 0; p < 4; ++p) Jm(p, q) = (Fp[p] - F[p]) / 1e-7;
    }
    const Eigen::Vector4d dx = Jm.fullPivLu().solve(-Eigen::Vector4d(F[0], F[1], F[2], F[3]));
    for (int q = 0; q < 4; ++q) x[q] += dx[q];
    if (dx.norm() < 1e-13) break;
  }
  return {x[0], x[1], -x[0] - x[1], x[2], x[3]};
}

/// RK4 integration of the model's point rates in homogeneous shear from isotropic turbulence
/// (k = 1, S k / eps = 1), R renormalised to k = 1 after every step (the R equations are
/// homogeneous of degree one in R and the omega equation of degree zero, so a_ij and omega are
/// unchanged by it), until a_ij settles.
ShearEquilibrium integrate_shear(double F1) {
  const double S = 1.0;
  Mat3 G = Mat3::Zero();
  G(0, 1) = S;
  Mat3 R = (2.0 / 3.0) * Mat3::Identity();
  double w = S / 0.09;
  const double dt = 0.01 / S;
  for (int n = 0; n < 400000; ++n) {
    auto f = [&](const Mat3& r, double om) { return ssg_lrr_point_rates(r, om, G, F1); };
    const auto k1 = f(R, w);
    const auto k2 = f(R + 0.5 * dt * k1.dR, w + 0.5 * dt * k1.domega);
    const auto k3 = f(R + 0.5 * dt * k2.dR, w + 0.5 * dt * k2.domega);
    const auto k4 = f(R + dt * k3.dR, w + dt * k3.domega);
    const Mat3 Rn = R + dt / 6 * (k1.dR + 2 * k2.dR + 2 * k3.dR + k4.dR);
    const double wn = w + dt / 6 * (k1.domega + 2 * k2.domega + 2 * k3.domega + k4.domega);
    const Mat3 Rs = Rn / (0.5 * Rn.trace());
    const double change = (Rs - R).norm() + std::abs(wn - w) / w;
    R = Rs;
    w = wn;
    if (n > 1000 && change < 1e-14) break;
  }
  const double k = 0.5 * R.trace();
  return {R(0, 0) / k - 2.0 / 3.0, R(1, 1) / k - 2.0 / 3.0, R(2, 2) / k - 2.0 / 3.0, R(0, 1) / k, S * k / (0.09 * k * w)};
}

}  // namespace

TEST(SsgLrr, HomogeneousShearReachesTheEquilibriumAnisotropyOfTheAlgebraicSystem) {
  for (const double F1 : {1.0, 0.0}) {
    const auto eq = shear_equilibrium(ssg_lrr_coefficients(F1));
    const auto tr = integrate_shear(F1);
    std::printf("%s: equilibrium a11 %.5f a22 %.5f a33 %.5f a12 %.5f S k/eps %.4f; integrated a11 %.5f a22 %.5f a33 %.5f "
                "a12 %.5f S k/eps %.4f\n",
                F1 == 1.0 ? "LRR (F1 = 1)" : "SSG (F1 = 0)", eq.a11, eq.a22, eq.a33, eq.a12, eq.eta, tr.a11, tr.a22, tr.a33,
                tr.a12, tr.eta);
    EXPECT_NEAR(tr.a11, eq.a11, 1e-6);
    EXPECT_NEAR(tr.a22, eq.a22, 1e-6);
    EXPECT_NEAR(tr.a33, eq.a33, 1e-6);
    EXPECT_NEAR(tr.a12, eq.a12, 1e-6);
    EXPECT_NEAR(tr.eta, eq.eta, 1e-5 * eq.eta);
    // a realizable state carrying shear stress: u'v' < 0, u'u' > v'v', every R_ii > 0 (a_ii > -2/3)
    EXPECT_LT(eq.a12, 0);
    EXPECT_GT(eq.a11, eq.a22);
    for (double aii : {eq.a11, eq.a22, eq.a33}) EXPECT_GT(aii, -2.0 / 3.0);
  }
}
