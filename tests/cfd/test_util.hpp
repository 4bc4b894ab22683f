#pragma once
// Shared helpers for the CFD tests: 2-D unit-square meshes (one cell thick, symmetry
// front and back) and a steady SIMPLE driver.
#include <cmath>
#include <functional>

#include "cfd/incompressible_flow.hpp"
#include "cfd/mesh_builder.hpp"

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

}  // namespace freerun::cfd::test
