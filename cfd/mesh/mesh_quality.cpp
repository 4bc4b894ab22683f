#include "cfd/mesh/mesh_quality.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "freerun/input_error.hpp"
#include "freerun/json_input.hpp"
#include "freerun/units.hpp"

namespace freerun::cfd {

namespace {
double face_non_orthogonality_deg(const Mesh& m, int f) {
  const Vec3 d = m.C[m.neighbour[f]] - m.C[m.owner[f]];
  return std::acos(std::clamp(d.dot(m.Sf[f]) / (d.norm() * m.magSf[f]), -1.0, 1.0)) / deg;
}

// primitiveMeshTools::faceSkewness / boundaryFaceSkewness
double normalised_skewness(const Mesh& m, int f) {
  const Vec3 Cpf = m.Cf[f] - m.C[m.owner[f]];
  const Vec3& S = m.Sf[f];
  Vec3 d;
  if (f < m.n_internal_faces()) {
    d = m.C[m.neighbour[f]] - m.C[m.owner[f]];
  } else {
    const Vec3 n = S / m.magSf[f];
    d = n * n.dot(Cpf);
  }
  const double dS = S.dot(d);
  const Vec3 sv = Cpf - (S.dot(Cpf) / (std::abs(dS) > 1e-300 ? dS : 1e-300)) * d;
  const double msv = sv.norm();
  const Vec3 svhat = sv / (msv + 1e-300);
  double fd = 0.2 * d.norm() + 1e-300;
  for (int k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k)
    fd = std::max(fd, std::abs(svhat.dot(m.points[m.face_points[k]] - m.Cf[f])));
  return msv / fd;
}
}  // namespace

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
  for (int f = 0; f < m.n_faces(); ++f) {
    const double sk = normalised_skewness(m, f);
    if (f < m.n_internal_faces()) {
      if (sk > q.max_normalised_skewness) q.max_normalised_skewness = sk, q.worst_normalised_skew_face = f;
    } else if (sk > q.max_boundary_normalised_skewness) {
      q.max_boundary_normalised_skewness = sk, q.worst_boundary_normalised_skew_face = f;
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
    << "normalised skewness (checkMesh): max " << max_normalised_skewness << " internal, "
    << max_boundary_normalised_skewness << " boundary\n"
    << "aspect ratio: max " << max_aspect_ratio << "\n";
  return o.str();
}

void require_mesh_quality(const Mesh& m, const QualityLimits& lim, const std::string& source, const std::string& key_prefix) {
  Diagnostics d;
  const int ni = m.n_internal_faces();
  auto at = [&](int f) {
    const Vec3& x = m.Cf[f];
    std::string s = "face " + std::to_string(f) + " of cell " + std::to_string(m.owner[f]);
    if (f < ni) s += " and cell " + std::to_string(m.neighbour[f]);
    return s + ", at (" + format_number(x.x()) + ", " + format_number(x.y()) + ", " + format_number(x.z()) + ") m";
  };
  // one limit: per face value, the faces it applies to, the key and the wording
  auto apply = [&](const char* key, const char* what, double limit, int f0, int f1, const std::function<double(int)>& value,
                   const char* unit) {
    std::vector<char> bad(m.n_cells, 0);
    double worst = -1;
    int worst_face = -1;
    for (int f = f0; f < f1; ++f) {
      const double v = value(f);
      if (!(v <= limit)) {  // NaN counts as beyond
        bad[m.owner[f]] = 1;
        if (f < ni) bad[m.neighbour[f]] = 1;
        if (!(v <= worst)) worst = v, worst_face = f;
      }
    }
    if (worst_face < 0) return;
    int n = 0;
    for (char b : bad) n += b;
    d.add(source, key_prefix + key,
          std::string(what) + " at most " + format_number(limit) + unit + " (raise it with " + key_prefix + key + ")",
          std::to_string(n) + " of " + std::to_string(m.n_cells) + " cells beyond it, worst " + format_number(worst) + unit +
              " on " + at(worst_face));
  };
  apply("/max_non_orthogonality_deg", "non-orthogonality of internal faces", lim.max_non_orthogonality_deg, 0, ni,
        [&](int f) { return face_non_orthogonality_deg(m, f); }, " deg");
  apply("/max_skewness", "skewness of internal faces (checkMesh's normalised skewness)", lim.max_skewness, 0, ni,
        [&](int f) { return normalised_skewness(m, f); }, "");
  apply("/max_boundary_skewness", "skewness of boundary faces (checkMesh's normalised skewness)", lim.max_boundary_skewness, ni,
        m.n_faces(), [&](int f) { return normalised_skewness(m, f); }, "");
  d.throw_if_any();
}

}  // namespace freerun::cfd
