#pragma once
// Shared helpers for the CFD tests: 2-D unit-square meshes (one cell thick, symmetry
// front and back), linear-solver settings and the manufactured-solution drivers for steady
// convection-diffusion and steady incompressible Navier-Stokes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include "cfd/numerics/fv_operators.hpp"
#include "cfd/numerics/incompressible_flow.hpp"
#include "cfd/mesh/mesh_builder.hpp"

namespace freerun::cfd::test {

/// n x n cells on [0,1]^2 x [0, h]; warp > 0 moves interior points by
/// warp * sin(pi x) sin(pi y) * (1, 1) / n-scaled amplitude (non-orthogonal cells).
inline Mesh square_mesh(int nx, int ny, double warp = 0.0, const std::vector<std::string>& names = {"left", "right", "bottom", "top", "back", "front"}) {
  BoxSpec s;
  s.lo = Vec3(0, 0, 0);
  s.hi = Vec3(1, 1, 1.0 / std::max(nx, ny));
  s.nx = nx;
  s.ny = ny;
  s.nz = 1;
  s.names = names;
  s.kinds = {PatchKind::patch, PatchKind::patch, PatchKind::patch, PatchKind::patch, PatchKind::symmetry,
             PatchKind::symmetry};
  auto w = [warp](const Vec3& p) {
    const double pi = 3.14159265358979323846;
    const double a = warp * std::sin(pi * p.x()) * std::sin(pi * p.y());
    return Vec3(p.x() + a * std::sin(2 * pi * p.y()), p.y() + a * std::sin(2 * pi * p.x()), p.z());
  };
  if (warp > 0) return make_box_mesh(s, w);
  return make_box_mesh(s);
}

inline LinearSolverSettings solver(const std::string& type, double tol, double rel, int maxit) {
  LinearSolverSettings s;
  s.type = type;
  s.tolerance = tol;
  s.rel_tol = rel;
  s.max_iter = maxit;
  return s;
}

/// Steady div(u phi) - Gamma lap(phi) = source on `m`, phi = exact on every patch but the
/// symmetry ones, least squares gradients, over-relaxed non-orthogonal correction, up to
/// `iterations` deferred-correction passes (stopping once the initial residual is below
/// `tolerance`): the volume-weighted RMS error against `exact` at the cell centres.
/// `corrections`: the skewness and boundary non-orthogonal corrections (none by default),
/// `grad`: the gradient scheme.
inline double scalar_mms_error(const Mesh& m, const Vec3& u, double Gamma, const std::function<double(const Vec3&)>& exact,
                               const std::function<double(const Vec3&)>& source, ConvectionScheme scheme, int iterations,
                               double tolerance, int solver_iterations, FaceCorrections corrections = {},
                               GradScheme grad = GradScheme::least_squares) {
  FvMesh fm(m, corrections);
  ScalarField phi("phi", m, 0.0);
  for (std::size_t p = 0; p < m.patches.size(); ++p)
    phi.patch_bc[p] = m.patches[p].kind == PatchKind::symmetry ? BcKind::symmetry : BcKind::fixed_value;
  const int ni = m.n_internal_faces();
  for (int f = ni; f < m.n_faces(); ++f) phi.fixed[f - ni] = exact(m.Cf[f]);
  std::vector<double> flux(m.n_faces());
  for (int f = 0; f < m.n_faces(); ++f) flux[f] = u.dot(m.Sf[f]);
  std::vector<double> gamma(m.n_faces(), Gamma);
  GradientSettings gs{grad, false};
  auto lin = make_linear_solver(solver("pbicgstab", 1e-14, 0, solver_iterations));
  for (int it = 0; it < iterations; ++it) {
    update_boundary(m, fm.face_patch(), phi, flux);
    const auto g = fvc::grad(fm, phi, gs);
    FvMatrix<double> eq = fvm::div(fm, flux, phi, scheme, g) - fvm::laplacian(fm, gamma, phi, g, true);
    for (int c = 0; c < m.n_cells; ++c) eq.source[c] += source(m.C[c]) * m.V[c];
    if (eq.solve(fm, phi.c, *lin).initial_residual < tolerance) break;
  }
  double e2 = 0, vol = 0;
  for (int c = 0; c < m.n_cells; ++c) {
    const double e = phi.c[c] - exact(m.C[c]);
    e2 += e * e * m.V[c];
    vol += m.V[c];
  }
  return std::sqrt(e2 / vol);
}


/// scalar_mms_error in three dimensions: phi = sin(pi x) sin(pi y) sin(pi z) + x y z,
/// u = (1, 0.5, 0.25), Gamma = 0.1, phi fixed on every patch, up to 200 passes (initial
/// residual 1e-11, 1000 solver iterations): the volume-weighted RMS error.
inline double box_mms_error(const Mesh& m, FaceCorrections corrections = {}, GradScheme grad = GradScheme::least_squares,
                            ConvectionScheme scheme = ConvectionScheme::linear_upwind) {
  constexpr double pi = 3.14159265358979323846;
  const Vec3 u(1.0, 0.5, 0.25);
  const double G = 0.1;
  auto exact = [](const Vec3& x) {
    return std::sin(pi * x.x()) * std::sin(pi * x.y()) * std::sin(pi * x.z()) + x.x() * x.y() * x.z();
  };
  auto source = [&](const Vec3& x) {
    const double sx = std::sin(pi * x.x()), sy = std::sin(pi * x.y()), sz = std::sin(pi * x.z());
    const double cx = std::cos(pi * x.x()), cy = std::cos(pi * x.y()), cz = std::cos(pi * x.z());
    const Vec3 g(pi * cx * sy * sz + x.y() * x.z(), pi * sx * cy * sz + x.x() * x.z(), pi * sx * sy * cz + x.x() * x.y());
    return u.dot(g) + G * 3 * pi * pi * sx * sy * sz;
  };
  return scalar_mms_error(m, u, G, exact, source, scheme, 200, 1e-11, 1000, corrections, grad);
}

/// The manufactured Navier-Stokes flow u = sin(pi x) cos(pi y), v = -cos(pi x) sin(pi y),
/// p = (cos 2 pi x + cos 2 pi y)/4, nu = 0.05: the forcing f = (u.grad)u - nu lap u + grad p.
struct NsMmsForcing final : MomentumSource {
  double nu;
  void add(const Mesh& m, const FlowState&, std::vector<Vec3>& su, std::vector<double>&) const override {
    constexpr double pi = 3.14159265358979323846;
    for (int c = 0; c < m.n_cells; ++c) {
      const double x = m.C[c].x(), y = m.C[c].y();
      const double sx = std::sin(pi * x), cx = std::cos(pi * x), sy = std::sin(pi * y), cy = std::cos(pi * y);
      const double u = sx * cy, v = -cx * sy;
      const double ux = pi * cx * cy, uy = -pi * sx * sy, vx = pi * sx * sy, vy = -pi * cx * cy;
      const double lapu = -2 * pi * pi * u, lapv = -2 * pi * pi * v;
      const double px = -0.5 * pi * std::sin(2 * pi * x), py = -0.5 * pi * std::sin(2 * pi * y);
      su[c] += Vec3(u * ux + v * uy - nu * lapu + px, u * vx + v * vy - nu * lapv + py, 0.0);
    }
  }
};

struct NsErrors {
  double u, p;  ///< volume-weighted RMS errors of U and of p (both means removed)
};

/// Steady SIMPLE on `m` (one cell thick, symmetry front and back) for the NsMmsForcing flow:
/// U fixed to the exact value on the other patches, p zero-gradient there; least-squares
/// gradients, linear-upwind convection, relaxation 0.7 / 0.3, `nonorthogonal_correctors`
/// extra pressure solves, up to 3000 iterations (until both residuals are below 1e-7;
/// MMS_DEBUG prints them). `corrections`: the skewness and boundary non-orthogonal corrections;
/// `grad_p`: the pressure's gradient scheme (the velocity's is least squares).
inline NsErrors ns_mms_errors(const Mesh& m, FaceCorrections corrections = {}, int nonorthogonal_correctors = 0,
                              GradScheme grad_p = GradScheme::least_squares) {
  constexpr double pi = 3.14159265358979323846;
  FvMesh fm(m, corrections);
  const double nu = 0.05;
  auto Uex = [](const Vec3& x) {
    return Vec3(std::sin(pi * x.x()) * std::cos(pi * x.y()), -std::cos(pi * x.x()) * std::sin(pi * x.y()), 0.0);
  };
  auto pex = [](const Vec3& x) { return 0.25 * (std::cos(2 * pi * x.x()) + std::cos(2 * pi * x.y())); };
  FlowState s;
  s.U = VectorField("U", m, Vec3::Zero());
  s.p = ScalarField("p", m, 0.0);
  const int ni = m.n_internal_faces();
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    const bool sym = m.patches[p].kind == PatchKind::symmetry;
    s.U.patch_bc[p] = sym ? BcKind::symmetry : BcKind::fixed_value;
    s.p.patch_bc[p] = sym ? BcKind::symmetry : BcKind::zero_gradient;
  }
  for (int f = ni; f < m.n_faces(); ++f) s.U.fixed[f - ni] = Uex(m.Cf[f]);
  FlowSettings fs;
  fs.grad_U = GradientSettings{GradScheme::least_squares, false};
  fs.grad_p = GradientSettings{grad_p, false};
  fs.div_U = ConvectionScheme::linear_upwind;
  fs.alpha_U = 0.7;
  fs.alpha_p = 0.3;
  fs.nonorthogonal_correctors = nonorthogonal_correctors;
  fs.U_solver = solver("pbicgstab", 1e-14, 0.01, 200);
  fs.p_solver = solver("pcg", 1e-14, 0.01, 500);
  LaminarModel lam(m, nu);
  IncompressibleFlow flow(fm, fs, lam);
  NsMmsForcing forcing;
  forcing.nu = nu;
  flow.add_source(&forcing);
  flow.initialise(s);
  for (int it = 0; it < 3000; ++it) {
    const auto r = flow.simple_iteration(s);
    if (std::getenv("MMS_DEBUG") && it % 100 == 0)
      std::printf("it %d U %.3e p %.3e continuity %.3e\n", it, r.U.maxCoeff(), r.p, r.continuity);
    if (std::max(r.U.maxCoeff(), r.p) < 1e-7) break;
  }
  double eu = 0, ep = 0, vol = 0, pm = 0, pem = 0;
  for (int c = 0; c < m.n_cells; ++c) {
    pm += s.p.c[c] * m.V[c];
    pem += pex(m.C[c]) * m.V[c];
    vol += m.V[c];
  }
  pm /= vol;
  pem /= vol;
  for (int c = 0; c < m.n_cells; ++c) {
    eu += (s.U.c[c] - Uex(m.C[c])).squaredNorm() * m.V[c];
    const double e = (s.p.c[c] - pm) - (pex(m.C[c]) - pem);
    ep += e * e * m.V[c];
  }
  return {std::sqrt(eu / vol), std::sqrt(ep / vol)};
}

}  // namespace freerun::cfd::test
