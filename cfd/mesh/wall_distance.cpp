#include "cfd/mesh/wall_distance.hpp"

#include <algorithm>
#include <cmath>

namespace freerun::cfd {
namespace {
std::vector<int> wall_face_list(const Mesh& m) {
  std::vector<int> wall_faces;
  for (const auto& p : m.patches)
    if (p.kind == PatchKind::wall)
      for (int f = p.start; f < p.start + p.size; ++f) wall_faces.push_back(f);
  return wall_faces;
}
}  // namespace

std::vector<double> wall_distance(const Mesh& m) {
  const std::vector<int> wall_faces = wall_face_list(m);
  std::vector<double> y(m.n_cells, 1e30);
  if (wall_faces.empty()) return y;
#pragma omp parallel for schedule(dynamic, 256)
  for (int c = 0; c < m.n_cells; ++c) {
    double best = 1e300;
    int bf = -1;
    for (int f : wall_faces) {
      const double d2 = (m.C[c] - m.Cf[f]).squaredNorm();
      if (d2 < best) best = d2, bf = f;
    }
    const Vec3 n = m.Sf[bf] / m.magSf[bf];
    const double dn = std::abs(n.dot(m.C[c] - m.Cf[bf]));
    // on curved walls the normal distance to the nearest face is a good estimate; never
    // let it exceed the straight distance
    y[c] = std::max(std::min(dn, std::sqrt(best)), 1e-300);
  }
  return y;
}

Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double den = 1 / (va + vb + vc);
  return a + ab * (vb * den) + ac * (vc * den);
}

std::vector<double> wall_surface_distance(const Mesh& m) {
  const std::vector<int> wall_faces = wall_face_list(m);
  std::vector<double> y(m.n_cells, 1e30);
  if (wall_faces.empty()) return y;
  std::vector<double> radius(wall_faces.size(), 0.0);  // of each face about its centre
  for (std::size_t i = 0; i < wall_faces.size(); ++i) {
    const int f = wall_faces[i];
    for (const int* q = m.face_begin(f); q != m.face_begin(f + 1); ++q)
      radius[i] = std::max(radius[i], (m.points[*q] - m.Cf[f]).norm());
  }
#pragma omp parallel for schedule(dynamic, 256)
  for (int c = 0; c < m.n_cells; ++c) {
    // the nearest face centre bounds the distance; faces farther than that by more than their
    // radius cannot hold a nearer point
    double best = 1e300;
    for (const int f : wall_faces) best = std::min(best, (m.C[c] - m.Cf[f]).squaredNorm());
    best = std::sqrt(best);
    for (std::size_t i = 0; i < wall_faces.size(); ++i) {
      const int f = wall_faces[i];
      if ((m.C[c] - m.Cf[f]).norm() - radius[i] > best) continue;
      // the face as a fan of triangles about its centre
      const int* b = m.face_begin(f);
      const int n = static_cast<int>(m.face_begin(f + 1) - b);
      for (int j = 0; j < n; ++j) {
        const Vec3 q = closest_on_triangle(m.C[c], m.Cf[f], m.points[b[j]], m.points[b[(j + 1) % n]]);
        best = std::min(best, (m.C[c] - q).norm());
      }
    }
    y[c] = std::max(best, 1e-300);
  }
  return y;
}

}  // namespace freerun::cfd
