// Method of manufactured solutions (Roache 2002): observed order of accuracy of the
// discretisation on a sequence of meshes refined by 2, orthogonal and non-orthogonal.
//  - steady convection-diffusion div(u phi) - Gamma lap(phi) = S with
//    phi = sin(pi x) sin(pi y) + x y, u = (1, 0.5), Gamma = 0.05;
//  - steady incompressible Navier-Stokes with u = sin(pi x) cos(pi y),
//    v = -cos(pi x) sin(pi y), p = (cos 2 pi x + cos 2 pi y)/4, nu = 0.05, forcing
//    f = (u.grad)u - nu lap u + grad p; velocity prescribed on the boundary.
// Designed order 2 (linear-upwind / linear convection, least-squares gradients,
// over-relaxed non-orthogonal correction); the tests ask for an observed order > 1.8.
#include <gtest/gtest.h>

#include <cmath>

#include "cfd/numerics/fv_operators.hpp"
#include "cfd/numerics/incompressible_flow.hpp"
#include "test_util.hpp"

using namespace freerun::cfd;
namespace {
constexpr double pi = 3.14159265358979323846;

double solve_scalar_mms(int n, double warp, ConvectionScheme scheme) {
  Mesh m = test::square_mesh(n, n, warp);
  const Vec3 u(1.0, 0.5, 0.0);
  const double G = 0.05;
  auto exact = [](const Vec3& x) { return std::sin(pi * x.x()) * std::sin(pi * x.y()) + x.x() * x.y(); };
  auto source = [&](const Vec3& x) {
    const double s = std::sin(pi * x.x()), c = std::cos(pi * x.x()), sy = std::sin(pi * x.y()), cy = std::cos(pi * x.y());
    const double dx = pi * c * sy + x.y(), dy = pi * s * cy + x.x();
    const double lap = -2 * pi * pi * s * sy;
    return u.x() * dx + u.y() * dy - G * lap;
  };
  return test::scalar_mms_error(m, u, G, exact, source, scheme, 60, 1e-12, 500);
}

test::NsErrors solve_ns_mms(int n, double warp) { return test::ns_mms_errors(test::square_mesh(n, n, warp)); }
}  // namespace

TEST(Mms, ConvectionDiffusionSecondOrderOnOrthogonalMeshes) {
  const double e1 = solve_scalar_mms(10, 0, ConvectionScheme::linear_upwind);
  const double e2 = solve_scalar_mms(20, 0, ConvectionScheme::linear_upwind);
  const double e3 = solve_scalar_mms(40, 0, ConvectionScheme::linear_upwind);
  const double order = std::log2(e2 / e3);
  std::printf("convection-diffusion orthogonal: L2 errors %.3e %.3e %.3e, orders %.2f %.2f\n", e1, e2, e3,
              std::log2(e1 / e2), order);
  EXPECT_GT(order, 1.8);
  EXPECT_LT(order, 2.3);
  // first-order upwind shows order ~1 on the same meshes (the test can tell the difference)
  const double u2 = solve_scalar_mms(20, 0, ConvectionScheme::upwind), u3 = solve_scalar_mms(40, 0, ConvectionScheme::upwind);
  EXPECT_LT(std::log2(u2 / u3), 1.3);
}

TEST(Mms, ConvectionDiffusionSecondOrderOnNonOrthogonalMeshes) {
  const double e2 = solve_scalar_mms(20, 0.06, ConvectionScheme::linear_upwind);
  const double e3 = solve_scalar_mms(40, 0.06, ConvectionScheme::linear_upwind);
  const double order = std::log2(e2 / e3);
  std::printf("convection-diffusion non-orthogonal: L2 errors %.3e %.3e, order %.2f\n", e2, e3, order);
  EXPECT_GT(order, 1.8);
}

TEST(Mms, NavierStokesSecondOrderOnOrthogonalAndNonOrthogonalMeshes) {
  for (double warp : {0.0, 0.06}) {
    const int n0 = getenv("MMS_N") ? atoi(getenv("MMS_N")) : 16;
    const test::NsErrors a = solve_ns_mms(n0, warp), b = solve_ns_mms(2 * n0, warp);
    const double ou = std::log2(a.u / b.u), op = std::log2(a.p / b.p);
    std::printf("Navier-Stokes warp %.2f: U errors %.3e %.3e (order %.2f), p errors %.3e %.3e (order %.2f)\n", warp,
                a.u, b.u, ou, a.p, b.p, op);
    EXPECT_GT(ou, 1.8) << "warp " << warp;
    EXPECT_GT(op, 1.5) << "warp " << warp;
  }
}
