#pragma once
// Shared helpers for the CFD tests: 2-D unit-square meshes (one cell thick, symmetry
// front and back), linear-solver settings and a manufactured-solution driver for steady
// convection-diffusion.
#include <cmath>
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

}  // namespace freerun::cfd::test
