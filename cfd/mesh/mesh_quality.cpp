#include "cfd/mesh/mesh_quality.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "freerun/units.hpp"

namespace freerun::cfd {

MeshQuality mesh_quality(const Mesh& m) {
  MeshQuality q;
  q.n_cells = m.n_cells;
  q.n_faces = m.n_faces();
  q.n_internal_faces = m.n_internal_faces();
  q.n_points = static_cast<int>(m.points.size());
  q.min_volume = 1e300;
  for (int c = 0; c < m.n_cells; ++c) {
    q.min_volume = std::min(q.min_volume, m.V[c]);
    q.max_volume = std::max(q.max_volume, m.V[c]);
    q.total_volume += m.V[c];
    double amin = 1e300, amax = 0;
    for (int k = m.cell_face_offsets[c]; k < m.cell_face_offsets[c + 1]; ++k) {
      amin = std::min(amin, m.magSf[m.cell_faces[k]]);
      amax = std::max(amax, m.magSf[m.cell_faces[k]]);
    }
    const double ar = std::sqrt(amax / std::max(amin, 1e-300));
    if (ar > q.max_aspect_ratio) {
      q.max_aspect_ratio = ar;
      q.worst_aspect_cell = c;
    }
  }
  double sum_no = 0;
  for (int f = 0; f < m.n_faces(); ++f) {
    const int P = m.owner[f];
    const bool internal = f < m.n_internal_faces();
    const Vec3 d = internal ? Vec3(m.C[m.neighbour[f]] - m.C[P]) : Vec3(m.Cf[f] - m.C[P]);
    const Vec3 n = m.Sf[f] / m.magSf[f];
    const double cosang = std::clamp(d.dot(n) / d.norm(), -1.0, 1.0);
    const double ang = std::acos(cosang) / deg;
    if (internal) {
      sum_no += ang;
      if (ang > 70) ++q.faces_above_70_deg;
      if (ang > q.max_non_orthogonality_deg) {
        q.max_non_orthogonality_deg = ang;
        q.worst_non_orthogonal_face = f;
      }
      const double r = std::max(m.V[P], m.V[m.neighbour[f]]) / std::max(1e-300, std::min(m.V[P], m.V[m.neighbour[f]]));
      q.max_volume_ratio = std::max(q.max_volume_ratio, r);
    }
    // skewness
    const double dn = d.dot(n);
    if (std::abs(dn) > 1e-300) {
      const double t = (m.Cf[f] - m.C[P]).dot(n) / dn;
      const Vec3 xi = m.C[P] + t * d;
      const double sk = (m.Cf[f] - xi).norm() / d.norm();
      if (sk > q.max_skewness) {
        q.max_skewness = sk;
        q.worst_skew_face = f;
      }
    }
  }
  q.mean_non_orthogonality_deg = m.n_internal_faces() ? sum_no / m.n_internal_faces() : 0;
  if (q.worst_non_orthogonal_face >= 0) q.worst_non_orthogonal_at = m.Cf[q.worst_non_orthogonal_face];
  if (q.worst_skew_face >= 0) q.worst_skew_at = m.Cf[q.worst_skew_face];
  return q;
}

std::string MeshQuality::text() const {
  std::ostringstream o;
  o << "cells " << n_cells << ", faces " << n_faces << " (internal " << n_internal_faces << "), points "
    << n_points << "\n"
    << "volume: min " << min_volume << " m^3, max " << max_volume << " m^3, total " << total_volume
    << " m^3, max neighbour ratio " << max_volume_ratio << "\n"
    << "non-orthogonality: max " << max_non_orthogonality_deg << " deg, mean " << mean_non_orthogonality_deg
    << " deg, faces above 70 deg " << faces_above_70_deg << ", worst at (" << worst_non_orthogonal_at.x() << ", "
    << worst_non_orthogonal_at.y() << ", " << worst_non_orthogonal_at.z() << ") m\n"
    << "skewness: max " << max_skewness << " at (" << worst_skew_at.x() << ", " << worst_skew_at.y() << ", "
    << worst_skew_at.z() << ") m\n"
    << "aspect ratio: max " << max_aspect_ratio << "\n";
  return o.str();
}

}  // namespace freerun::cfd
