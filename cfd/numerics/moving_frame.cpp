#include "cfd/numerics/moving_frame.hpp"

namespace freerun::cfd {

FrameFluxGeometry::FrameFluxGeometry(const Mesh& m) : moment_(m.n_faces(), Vec3::Zero()) {
  const int nf = m.n_faces();
#pragma omp parallel for schedule(static)
  for (int f = 0; f < nf; ++f) {
    const int n = m.face_size(f);
    const int* p = m.face_begin(f);
    if (n == 3) {
      const Vec3 &a = m.points[p[0]], &b = m.points[p[1]], &c = m.points[p[2]];
      moment_[f] = ((a + b + c) / 3.0).cross(0.5 * (b - a).cross(c - a));
      continue;
    }
    // the triangles of Mesh::update_geometry: (a, b, point average)
    Vec3 avg = Vec3::Zero();
    for (int i = 0; i < n; ++i) avg += m.points[p[i]];
    avg /= n;
    Vec3 mo = Vec3::Zero();
    for (int i = 0; i < n; ++i) {
      const Vec3& a = m.points[p[i]];
      const Vec3& b = m.points[p[(i + 1) % n]];
      mo += ((a + b + avg) / 3.0).cross(0.5 * (b - a).cross(avg - a));
    }
    moment_[f] = mo;
  }
}

double FrameFluxGeometry::face_flux(const Mesh& m, const FrameState& s, int f) const {
  // integral of (v + w x (x - x_O)) . n dA = v . S + w . (M_f - x_O x S_f)
  return s.v_NO_M.dot(m.Sf[f]) + s.w_NM_M.dot(moment_[f] - s.x_O.cross(m.Sf[f]));
}

std::vector<double> FrameFluxGeometry::face_flux(const Mesh& m, const FrameState& s) const {
  std::vector<double> phi(m.n_faces());
  const int nf = m.n_faces();
#pragma omp parallel for schedule(static)
  for (int f = 0; f < nf; ++f) phi[f] = face_flux(m, s, f);
  return phi;
}

}  // namespace freerun::cfd
