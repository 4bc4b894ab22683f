#include "cfd/mesh/mesh.hpp"

#include <algorithm>
#include <cmath>

#include "freerun/json_input.hpp"

namespace freerun::cfd {

std::string to_string(PatchKind k) {
  switch (k) {
    case PatchKind::patch: return "patch";
    case PatchKind::wall: return "wall";
    case PatchKind::symmetry: return "symmetryPlane";
    case PatchKind::wedge: return "wedge";
    case PatchKind::empty: return "empty";
  }
  return "patch";
}

PatchKind patch_kind_from_string(const std::string& s, bool* ok) {
  if (ok) *ok = true;
  if (s == "wall") return PatchKind::wall;
  if (s == "symmetryPlane" || s == "symmetry") return PatchKind::symmetry;
  if (s == "wedge") return PatchKind::wedge;
  if (s == "empty") return PatchKind::empty;
  if (s != "patch" && ok) *ok = false;
  return PatchKind::patch;
}

void Mesh::add_face(const std::vector<int>& pts) {
  face_points.insert(face_points.end(), pts.begin(), pts.end());
  face_offsets.push_back(static_cast<int>(face_points.size()));
}

int Mesh::find_patch(const std::string& name) const {
  for (std::size_t i = 0; i < patches.size(); ++i)
    if (patches[i].name == name) return static_cast<int>(i);
  return -1;
}

void Mesh::transform_points(const Eigen::Matrix3d& R, const Vec3& t) {
  for (auto& p : points) p = R * p + t;
}

double Mesh::total_volume() const {
  double v = 0;
  for (double x : V) v += x;
  return v;
}

void Mesh::update_geometry() {
  const int nf = n_faces();
  Cf.assign(nf, Vec3::Zero());
  Sf.assign(nf, Vec3::Zero());
  magSf.assign(nf, 0.0);
#pragma omp parallel for schedule(static)
  for (int f = 0; f < nf; ++f) {
    const int n = face_size(f);
    const int* p = face_begin(f);
    if (n == 3) {
      const Vec3 &a = points[p[0]], &b = points[p[1]], &c = points[p[2]];
      Cf[f] = (a + b + c) / 3.0;
      Sf[f] = 0.5 * (b - a).cross(c - a);
    } else {
      Vec3 avg = Vec3::Zero();
      for (int i = 0; i < n; ++i) avg += points[p[i]];
      avg /= n;
      Vec3 sumN = Vec3::Zero(), sumAc = Vec3::Zero();
      double sumA = 0;
      for (int i = 0; i < n; ++i) {
        const Vec3& a = points[p[i]];
        const Vec3& b = points[p[(i + 1) % n]];
        const Vec3 c = a + b + avg;
        const Vec3 nrm = (b - a).cross(avg - a);
        const double A = nrm.norm();
        sumN += nrm;
        sumA += A;
        sumAc += A * c;
      }
      Cf[f] = sumA > 1e-300 ? Vec3(sumAc / (3.0 * sumA)) : avg;
      Sf[f] = 0.5 * sumN;
    }
    magSf[f] = Sf[f].norm();
  }
  // cell-face lists
  cell_face_offsets.assign(n_cells + 1, 0);
  for (int f = 0; f < nf; ++f) {
    if (owner[f] >= 0 && owner[f] < n_cells) ++cell_face_offsets[owner[f] + 1];
    if (f < n_internal_faces() && neighbour[f] >= 0 && neighbour[f] < n_cells)
      ++cell_face_offsets[neighbour[f] + 1];
  }
  for (int c = 0; c < n_cells; ++c) cell_face_offsets[c + 1] += cell_face_offsets[c];
  cell_faces.assign(cell_face_offsets.back(), 0);
  {
    std::vector<int> fill(cell_face_offsets.begin(), cell_face_offsets.end() - 1);
    for (int f = 0; f < nf; ++f) {
      if (owner[f] >= 0 && owner[f] < n_cells) cell_faces[fill[owner[f]]++] = f;
      if (f < n_internal_faces() && neighbour[f] >= 0 && neighbour[f] < n_cells)
        cell_faces[fill[neighbour[f]]++] = f;
    }
  }
  C.assign(n_cells, Vec3::Zero());
  V.assign(n_cells, 0.0);
#pragma omp parallel for schedule(static)
  for (int c = 0; c < n_cells; ++c) {
    const int b = cell_face_offsets[c], e = cell_face_offsets[c + 1];
    if (e == b) continue;
    Vec3 est = Vec3::Zero();
    for (int k = b; k < e; ++k) est += Cf[cell_faces[k]];
    est /= (e - b);
    double vol = 0;
    Vec3 cen = Vec3::Zero();
    for (int k = b; k < e; ++k) {
      const int f = cell_faces[k];
      const double sgn = owner[f] == c ? 1.0 : -1.0;
      const double pv = sgn * Sf[f].dot(Cf[f] - est);  // 3 x pyramid volume
      vol += pv;
      cen += pv * (0.75 * Cf[f] + 0.25 * est);
    }
    V[c] = vol / 3.0;
    C[c] = std::abs(vol) > 1e-300 ? Vec3(cen / vol) : est;
  }
  weight.assign(n_internal_faces(), 0.5);
#pragma omp parallel for schedule(static)
  for (int f = 0; f < n_internal_faces(); ++f) {
    const int P = owner[f], N = neighbour[f];
    if (P < 0 || N < 0 || P >= n_cells || N >= n_cells) continue;
    const Vec3 n = Sf[f] / std::max(magSf[f], 1e-300);
    const double dP = std::abs(n.dot(Cf[f] - C[P])), dN = std::abs(n.dot(C[N] - Cf[f]));
    weight[f] = dP + dN > 0 ? dN / (dP + dN) : 0.5;
  }
}

Diagnostics check_mesh_topology(const Mesh& m, const std::string& src) {
  Diagnostics d;
  const int nf = m.n_faces(), ni = m.n_internal_faces(), np = static_cast<int>(m.points.size());
  auto face_name = [](int f) { return "face " + std::to_string(f); };
  const std::size_t max_reports = 20;
  bool topology_ok = true;
  if (m.n_cells <= 0) {
    d.add(src, "cells", "at least one cell", std::to_string(m.n_cells));
    return d;
  }
  if (static_cast<int>(m.face_offsets.size()) != nf + 1) {
    d.add(src, "faces", std::to_string(nf) + " faces as in owner", std::to_string(m.face_offsets.size() - 1));
    return d;
  }
  if (ni > nf) {
    d.add(src, "neighbour", "no more entries than faces", std::to_string(ni));
    return d;
  }
  for (int f = 0; f < nf && d.size() < max_reports; ++f) {
    if (m.face_size(f) < 3) {
      d.add(src, face_name(f), "at least 3 points", std::to_string(m.face_size(f)));
      topology_ok = false;
    }
    for (int k = 0; k < m.face_size(f); ++k) {
      const int p = m.face_begin(f)[k];
      if (p < 0 || p >= np) {
        d.add(src, face_name(f), "point labels in [0, " + std::to_string(np) + ")", std::to_string(p));
        topology_ok = false;
        break;
      }
    }
    const int P = m.owner[f];
    if (P < 0 || P >= m.n_cells) {
      d.add(src, "owner of " + face_name(f), "a cell in [0, " + std::to_string(m.n_cells) + ")", std::to_string(P));
      topology_ok = false;
    }
    if (f < ni) {
      const int N = m.neighbour[f];
      if (N < 0 || N >= m.n_cells) {
        d.add(src, "neighbour of " + face_name(f), "a cell in [0, " + std::to_string(m.n_cells) + ")",
              std::to_string(N));
        topology_ok = false;
      } else if (N <= P) {
        d.add(src, "owner/neighbour of " + face_name(f), "owner < neighbour (consistent addressing)",
              "owner " + std::to_string(P) + ", neighbour " + std::to_string(N));
        topology_ok = false;
      }
    }
  }
  // patches tile [ni, nf)
  {
    int next = ni;
    for (std::size_t i = 0; i < m.patches.size(); ++i) {
      const Patch& p = m.patches[i];
      if (p.start != next || p.size < 0)
        d.add(src, "patch '" + p.name + "'",
              "start face " + std::to_string(next) + " (patches must cover the boundary faces contiguously)",
              "start " + std::to_string(p.start) + ", size " + std::to_string(p.size));
      next = p.start + std::max(p.size, 0);
    }
    if (next != nf)
      d.add(src, "boundary", "patches covering boundary faces " + std::to_string(ni) + ".." + std::to_string(nf - 1),
            "patches end at face " + std::to_string(next));
  }
  if (!topology_ok && d.empty()) d.add(src, "topology", "valid face, owner and neighbour labels", "invalid");
  return d;
}

Diagnostics check_mesh(const Mesh& m, const std::string& src) {
  Diagnostics d = check_mesh_topology(m, src);
  if (!d.empty()) return d;
  const int nf = m.n_faces(), ni = m.n_internal_faces();
  auto face_name = [](int f) { return "face " + std::to_string(f); };
  const std::size_t max_reports = 20;
  if (static_cast<int>(m.V.size()) != m.n_cells) {
    d.add(src, "geometry", "update_geometry() before check_mesh", "no geometry");
    return d;
  }
  // cells: faces, closedness, volume, orientation
  std::size_t nbad = 0;
  for (int c = 0; c < m.n_cells; ++c) {
    const int b = m.cell_face_offsets[c], e = m.cell_face_offsets[c + 1];
    if (e - b < 4) {
      if (nbad++ < max_reports)
        d.add(src, "cell " + std::to_string(c), "a closed cell of at least 4 faces", std::to_string(e - b) + " faces");
      continue;
    }
    Vec3 sum = Vec3::Zero();
    double asum = 0;
    for (int k = b; k < e; ++k) {
      const int f = m.cell_faces[k];
      sum += (m.owner[f] == c ? 1.0 : -1.0) * m.Sf[f];
      asum += m.magSf[f];
    }
    if (sum.norm() > 1e-6 * asum) {
      if (nbad++ < max_reports)
        d.add(src, "cell " + std::to_string(c) + " at (" + format_number(m.C[c].x()) + ", " +
                       format_number(m.C[c].y()) + ", " + format_number(m.C[c].z()) + ")",
              "a closed cell (sum of outward face area vectors 0)",
              "open: |sum Sf| / sum |Sf| = " + format_number(sum.norm() / asum));
      continue;
    }
    if (!(m.V[c] > 0)) {
      if (nbad++ < max_reports)
        d.add(src, "cell " + std::to_string(c) + " at (" + format_number(m.C[c].x()) + ", " +
                       format_number(m.C[c].y()) + ", " + format_number(m.C[c].z()) + ")",
              "a positive volume", format_number(m.V[c]) + " m^3");
    }
  }
  if (nbad > max_reports) d.add(src, "cells", "no further bad cells", std::to_string(nbad - max_reports) + " more");
  if (!d.empty()) return d;
  nbad = 0;
  for (int f = 0; f < nf; ++f) {
    const Vec3 dvec = f < ni ? Vec3(m.C[m.neighbour[f]] - m.C[m.owner[f]]) : Vec3(m.Cf[f] - m.C[m.owner[f]]);
    if (!(dvec.dot(m.Sf[f]) > 0) && nbad++ < max_reports)
      d.add(src, face_name(f), "a normal pointing from owner to neighbour (or out of the domain)",
            "it points the other way or the face has zero area");
  }
  return d;
}

void validate_mesh(const Mesh& mesh, const std::string& source) { check_mesh(mesh, source).throw_if_any(); }

}  // namespace freerun::cfd
