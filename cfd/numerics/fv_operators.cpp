#include "cfd/numerics/fv_operators.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace freerun::cfd {

std::vector<int> boundary_face_patches(const Mesh& m) {
  std::vector<int> fp(m.n_faces() - m.n_internal_faces(), -1);
  for (std::size_t p = 0; p < m.patches.size(); ++p)
    for (int f = m.patches[p].start; f < m.patches[p].start + m.patches[p].size; ++f)
      fp[f - m.n_internal_faces()] = static_cast<int>(p);
  return fp;
}

GradScheme grad_scheme_from_string(const std::string& s, bool* ok) {
  *ok = true;
  if (s == "gauss_linear") return GradScheme::gauss_linear;
  if (s == "least_squares") return GradScheme::least_squares;
  *ok = false;
  return GradScheme::least_squares;
}
ConvectionScheme convection_scheme_from_string(const std::string& s, bool* ok) {
  *ok = true;
  if (s == "upwind") return ConvectionScheme::upwind;
  if (s == "linear") return ConvectionScheme::linear;
  if (s == "linear_upwind") return ConvectionScheme::linear_upwind;
  if (s == "van_leer") return ConvectionScheme::van_leer;
  if (s == "minmod") return ConvectionScheme::minmod;
  *ok = false;
  return ConvectionScheme::upwind;
}
DdtScheme ddt_scheme_from_string(const std::string& s, bool* ok) {
  *ok = true;
  if (s == "steady") return DdtScheme::steady;
  if (s == "euler") return DdtScheme::euler;
  if (s == "bdf2") return DdtScheme::bdf2;
  *ok = false;
  return DdtScheme::steady;
}
std::string to_string(ConvectionScheme s) {
  switch (s) {
    case ConvectionScheme::upwind: return "upwind";
    case ConvectionScheme::linear: return "linear";
    case ConvectionScheme::linear_upwind: return "linear_upwind";
    case ConvectionScheme::van_leer: return "van_leer";
    case ConvectionScheme::minmod: return "minmod";
  }
  return "?";
}

FvMesh::FvMesh(const Mesh& m, FaceCorrections corrections)
    : m_(&m), corrections_(corrections), face_patch_(boundary_face_patches(m)), csr_(m) {
  update_geometry();
}

void FvMesh::update_geometry() {
  ++geometry_version_;
  const Mesh& m = *m_;
  lsq_inv_.assign(m.n_cells, Mat3::Zero());
  const int ni = m.n_internal_faces();
  skew_.resize(ni);
  mid_.resize(ni);
  for (int f = 0; f < ni; ++f) {
    const int P = m.owner[f], N = m.neighbour[f];
    const double w = m.weight[f];
    skew_[f] = m.Cf[f] - (w * m.C[P] + (1 - w) * m.C[N]);
    mid_[f] = m.Cf[f] - 0.5 * (m.C[P] + m.C[N]);
  }
  bdist_.resize(m.n_faces() - ni);
  for (int f = ni; f < m.n_faces(); ++f) {
    const Vec3 n = m.Sf[f] / m.magSf[f];
    bdist_[f - ni] = std::max(std::abs(n.dot(m.Cf[f] - m.C[m.owner[f]])), 1e-300);
  }
#pragma omp parallel for schedule(static)
  for (int c = 0; c < m.n_cells; ++c) {
    Mat3 M = Mat3::Zero();
    for (int k = m.cell_face_offsets[c]; k < m.cell_face_offsets[c + 1]; ++k) {
      const int f = m.cell_faces[k];
      Vec3 d;
      if (f < ni) {
        d = m.C[m.owner[f] == c ? m.neighbour[f] : m.owner[f]] - m.C[c];
      } else if (m.cyclic.coupled(f - ni)) {
        d = m.cyclic.neighbour_centre[f - ni] - m.C[c];
      } else {
        d = m.Cf[f] - m.C[c];
      }
      M += d * d.transpose() / d.squaredNorm();
    }
    Eigen::FullPivLU<Mat3> lu(M);
    lsq_inv_[c] = lu.isInvertible() ? Mat3(lu.inverse()) : Mat3::Zero();
  }
}

namespace {
template <class T>
inline Grad<T> outer(const T& v, const Vec3& d) {
  if constexpr (std::is_same_v<T, double>) {
    return v * d;
  } else {
    return v * d.transpose();
  }
}
template <class T>
inline Grad<T> apply_lsq(const Grad<T>& g, const Mat3& Minv) {
  if constexpr (std::is_same_v<T, double>) {
    return Minv * g;
  } else {
    return g * Minv;
  }
}

// Whether boundary face k holds a zero normal gradient of the field (every component):
// zero gradient; a scalar's symmetry; the freestream kinds where they are zero gradient.
template <class T>
bool zero_normal_gradient(const Field<T>& f, BcKind bc, int k) {
  if (bc == BcKind::zero_gradient) return true;
  if constexpr (std::is_same_v<T, double>) {
    return bc == BcKind::symmetry || (bc == BcKind::freestream_pressure && f.free_stream_enters(k));
  } else {
    return bc == BcKind::freestream_velocity && !f.free_stream_enters(k);
  }
}
// A vector's symmetry face: its normal component vanishes, its tangential components have
// a zero normal gradient.
template <class T>
bool vector_symmetry(BcKind bc) {
  if constexpr (std::is_same_v<T, double>) {
    return false;
  } else {
    return bc == BcKind::symmetry;
  }
}
}  // namespace

namespace fvc {

template <class T>
std::vector<Grad<T>> grad(const FvMesh& fm, const Field<T>& fld, const GradientSettings& s) {
  const Mesh& m = fm.mesh();
  const int ni = m.n_internal_faces();
  std::vector<Grad<T>> g(m.n_cells, GradOf<T>::zero());
  const bool lsq = s.scheme == GradScheme::least_squares;
#pragma omp parallel for schedule(static)
  for (int c = 0; c < m.n_cells; ++c) {
    Grad<T> acc = GradOf<T>::zero();
    const T& pc = fld.c[c];
    for (int k = m.cell_face_offsets[c]; k < m.cell_face_offsets[c + 1]; ++k) {
      const int f = m.cell_faces[k];
      const bool own = m.owner[f] == c;
      if (lsq) {
        Vec3 d;
        T dv;
        if (f < ni) {
          const int o = own ? m.neighbour[f] : m.owner[f];
          d = m.C[o] - m.C[c];
          dv = fld.c[o] - pc;
        } else if (m.cyclic.coupled(f - ni) && fld.patch_bc[fm.face_patch()[f - ni]] == BcKind::cyclic) {
          d = m.cyclic.neighbour_centre[f - ni] - m.C[c];
          dv = rotate(m.cyclic.R[f - ni], fld.c[m.owner[m.cyclic.partner[f - ni]]]) - pc;
        } else {
          d = m.Cf[f] - m.C[c];
          dv = fld.b[f - ni] - pc;
        }
        acc += outer<T>(dv, d / d.squaredNorm());
      } else {
        T vf;
        if (f < ni) {
          const double w = m.weight[f];
          vf = w * fld.c[m.owner[f]] + (1 - w) * fld.c[m.neighbour[f]];
        } else {
          vf = fld.b[f - ni];
        }
        acc += outer<T>(vf, own ? Vec3(m.Sf[f]) : Vec3(-m.Sf[f]));
      }
    }
    g[c] = lsq ? apply_lsq<T>(acc, fm.lsq_inverse()[c]) : Grad<T>(acc / m.V[c]);
  }
  if (lsq && fm.corrections().boundary_nonorthogonal) {
    // A boundary face with a zero normal gradient says only that the gradient's component
    // along the face normal n vanishes there: its value phi_P (update_boundary) is wrong by
    // grad . (d - n (n . d)) wherever the cell centre is off the face normal (tetrahedra,
    // prisms), an O(1) error of the cell's gradient. Its least-squares row becomes
    // grad . n (n . d) = 0, the face value extrapolated along the face: the implicit form
    // of phi_b = phi_P + grad_P . (d - n (n . d)).
    std::vector<int> cells;
    bool passes = false;  // a vector's symmetry face: the tangential extrapolation by passes
    for (int f = ni; f < m.n_faces(); ++f)
      if (const BcKind bc = fld.patch_bc[fm.face_patch()[f - ni]];
          zero_normal_gradient(fld, bc, f - ni) || vector_symmetry<T>(bc)) {
        const Vec3 d = m.Cf[f] - m.C[m.owner[f]];
        if ((d - m.Sf[f] * (d.dot(m.Sf[f]) / (m.magSf[f] * m.magSf[f]))).norm() > 1e-9 * d.norm()) {
          cells.push_back(m.owner[f]);
          passes = passes || vector_symmetry<T>(bc);
        }
      }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    // a vector's symmetry face takes (I - n n)(phi_P + grad_P . d_t), d_t = d - n (n . d),
    // with the previous pass's gradient, until it changes by less than 1e-12 (at most 30)
    for (int pass = 0; pass < (passes ? 30 : 1); ++pass) {
      double change = 0, size = 0;
#pragma omp parallel for schedule(static) reduction(max : change, size)
      for (std::size_t i = 0; i < cells.size(); ++i) {
        const int c = cells[i];
        Mat3 M = Mat3::Zero();
        Grad<T> acc = GradOf<T>::zero();
        for (int k = m.cell_face_offsets[c]; k < m.cell_face_offsets[c + 1]; ++k) {
          const int f = m.cell_faces[k];
          if (f < ni) {
            const int o = m.owner[f] == c ? m.neighbour[f] : m.owner[f];
            const Vec3 d = m.C[o] - m.C[c];
            M += d * d.transpose() / d.squaredNorm();
            acc += outer<T>(T(fld.c[o] - fld.c[c]), d / d.squaredNorm());
          } else {
            const Vec3 d = m.Cf[f] - m.C[c];
            const Vec3 n = m.Sf[f] / m.magSf[f];
            const BcKind bc = fld.patch_bc[fm.face_patch()[f - ni]];
            if (zero_normal_gradient(fld, bc, f - ni)) {
              M += n * n.transpose() * (n.dot(d) * n.dot(d) / d.squaredNorm());
            } else {
              T b = fld.b[f - ni];
              if constexpr (!std::is_same_v<T, double>) {
                if (bc == BcKind::symmetry) {
                  const Vec3 u = fld.c[c] + g[c] * Vec3(d - n * n.dot(d));
                  b = u - n * n.dot(u);
                }
              }
              M += d * d.transpose() / d.squaredNorm();
              acc += outer<T>(T(b - fld.c[c]), d / d.squaredNorm());
            }
          }
        }
        Eigen::FullPivLU<Mat3> lu(M);
        if (lu.isInvertible()) {
          const Grad<T> gn = apply_lsq<T>(acc, Mat3(lu.inverse()));
          change = std::max(change, double((gn - g[c]).norm()));
          size = std::max(size, double(gn.norm()));
          g[c] = gn;
        }
      }
      if (change <= 1e-12 * size) break;
    }
  }
  const bool bnonorth = fm.corrections().boundary_nonorthogonal;
  if (!lsq && (fm.corrections().skew || bnonorth)) {
    // face values moved to the face centres with the previous pass's gradient, until the
    // gradient changes by less than 1e-12 of its largest value (a linear field's gradient
    // is then exact on planar faces), at most 30 passes. The passes solve
    // g = g0 + (1/V) sum_f S_f (grad_f . r_f) for the fixed point: the terms in the cell's
    // own gradient (its weight in grad_f' on the internal faces, the extrapolation along its
    // zero-gradient boundary faces) are taken implicitly, g (I - M) = g0 + the neighbours'
    // terms, with M the cell's 3x3 self-coupling (block Jacobi). The neighbours' terms alone
    // fall by a factor 10 or more per pass (12 to 13 passes on the coarse appended SUBOFF
    // polyMesh); with the self-terms explicit, the layer cells that snappyHexMesh leaves
    // (tetrahedra and pyramids where the layers end: up to 0.7 of the cell's own gradient
    // per pass) hold the change at 1e-5 after 30 passes. A cell whose I - M is near
    // singular keeps its self-terms explicit; a
    // vector's symmetry face (its projection does not act on the gradient from the right)
    // stays explicit too.
    const std::vector<Grad<T>> g0 = g;
    std::vector<Mat3> self_inv(m.n_cells);  // (I - M)^-1 (scalars: its transpose)
    std::vector<char> implicit(m.n_cells, 0);
#pragma omp parallel for schedule(static)
    for (int c = 0; c < m.n_cells; ++c) {
      Mat3 M = Mat3::Zero();
      for (int k = m.cell_face_offsets[c]; k < m.cell_face_offsets[c + 1]; ++k) {
        const int f = m.cell_faces[k];
        if (f >= ni) {
          const BcKind bc = fld.patch_bc[fm.face_patch()[f - ni]];
          if (bnonorth && zero_normal_gradient(fld, bc, f - ni)) {
            const Vec3 n = m.Sf[f] / m.magSf[f], d = m.Cf[f] - m.C[c];
            M += Vec3(d - n * n.dot(d)) * m.Sf[f].transpose();
          }
        } else if (fm.corrections().skew) {
          const bool own = m.owner[f] == c;
          M += (own ? m.weight[f] : 1 - m.weight[f]) * fm.skew_vector()[f] *
               (own ? Vec3(m.Sf[f]) : Vec3(-m.Sf[f])).transpose();
        }
      }
      const Mat3 A = Mat3::Identity() - M / m.V[c];
      // well conditioned: |det| of at least 0.01 of the product of its row norms
      const double det = A.determinant();
      const double scale = A.row(0).norm() * A.row(1).norm() * A.row(2).norm();
      if (std::abs(det) > 1e-2 * scale) {
        const Mat3 inv = A.inverse();
        self_inv[c] = std::is_same_v<T, double> ? Mat3(inv.transpose()) : inv;
        implicit[c] = 1;
      }
    }
    for (int pass = 0; pass < 30; ++pass) {
      std::vector<Grad<T>> gn(m.n_cells);
      double change2 = 0, size2 = 0;
#pragma omp parallel for schedule(static) reduction(max : change2, size2)
      for (int c = 0; c < m.n_cells; ++c) {
        Grad<T> acc = GradOf<T>::zero();
        for (int k = m.cell_face_offsets[c]; k < m.cell_face_offsets[c + 1]; ++k) {
          const int f = m.cell_faces[k];
          if (f >= ni) {
            // a zero normal gradient: the face value phi_P extrapolated along the face
            const BcKind bc = fld.patch_bc[fm.face_patch()[f - ni]];
            if (!bnonorth) continue;
            const bool sym = vector_symmetry<T>(bc);
            if (sym || (!implicit[c] && zero_normal_gradient(fld, bc, f - ni))) {
              const Vec3 n = m.Sf[f] / m.magSf[f], d = m.Cf[f] - m.C[c];
              T dv = extrapolate(g[c], Vec3(d - n * n.dot(d)));
              if constexpr (!std::is_same_v<T, double>) {
                if (sym) dv -= n * n.dot(dv);
              }
              acc += outer<T>(dv, Vec3(m.Sf[f]));
            }
            continue;
          }
          if (!fm.corrections().skew) continue;
          const bool own = m.owner[f] == c;
          const double w = m.weight[f];
          const Grad<T> gf = implicit[c] ? Grad<T>((own ? 1 - w : w) * g[own ? m.neighbour[f] : m.owner[f]])
                                      : Grad<T>(w * g[m.owner[f]] + (1 - w) * g[m.neighbour[f]]);
          const T dv = extrapolate(gf, fm.skew_vector()[f]);
          acc += outer<T>(dv, own ? Vec3(m.Sf[f]) : Vec3(-m.Sf[f]));
        }
        const Grad<T> rhs = g0[c] + Grad<T>(acc / m.V[c]);
        gn[c] = implicit[c] ? apply_lsq<T>(rhs, self_inv[c]) : rhs;
        change2 = std::max(change2, double((gn[c] - g[c]).squaredNorm()));
        size2 = std::max(size2, double(gn[c].squaredNorm()));
      }
      g = std::move(gn);
      if (std::sqrt(change2) <= 1e-12 * std::sqrt(size2)) break;
    }
  }
  if (s.limited) {
    // per cell: every component's bounds over the face neighbours in one sweep of the faces,
    // then every component's limiter in a second (the arithmetic of one component at a time)
    constexpr int nc = n_components<T>();
#pragma omp parallel for schedule(static)
    for (int c = 0; c < m.n_cells; ++c) {
      double pc[nc], mx[nc], mn[nc], lim[nc];
      Vec3 gi[nc];
      for (int i = 0; i < nc; ++i) {
        pc[i] = mx[i] = mn[i] = component(fld.c[c], i);
        lim[i] = 1.0;
        if constexpr (std::is_same_v<T, double>) {
          gi[i] = g[c];
        } else {
          gi[i] = g[c].row(i).transpose();
        }
      }
      for (int k = m.cell_face_offsets[c]; k < m.cell_face_offsets[c + 1]; ++k) {
        const int f = m.cell_faces[k];
        const T& v = f < ni ? fld.c[m.owner[f] == c ? m.neighbour[f] : m.owner[f]] : fld.b[f - ni];
        for (int i = 0; i < nc; ++i) {
          mx[i] = std::max(mx[i], component(v, i));
          mn[i] = std::min(mn[i], component(v, i));
        }
      }
      for (int k = m.cell_face_offsets[c]; k < m.cell_face_offsets[c + 1]; ++k) {
        const Vec3 d = m.Cf[m.cell_faces[k]] - m.C[c];
        for (int i = 0; i < nc; ++i) {
          const double dlt = gi[i].dot(d);
          if (dlt > 1e-300) lim[i] = std::min(lim[i], (mx[i] - pc[i]) / dlt);
          else if (dlt < -1e-300) lim[i] = std::min(lim[i], (mn[i] - pc[i]) / dlt);
        }
      }
      for (int i = 0; i < nc; ++i) {
        if constexpr (std::is_same_v<T, double>) {
          g[c] *= std::max(lim[i], 0.0);
        } else {
          g[c].row(i) *= std::max(lim[i], 0.0);
        }
      }
    }
  }
  return g;
}

template <class T>
std::vector<Grad<T>> CachedGradient<T>::operator()(const FvMesh& fm, const Field<T>& f, const GradientSettings& s) {
  const bool same = fm_ == &fm && geometry_ == fm.geometry_version() && s_.scheme == s.scheme &&
                    s_.limited == s.limited && s_.limit_convection_only == s.limit_convection_only && c_ == f.c &&
                    b_ == f.b && bc_ == f.patch_bc && enters_ == f.enters;
  if (same) {
    ++hits_;
    return g_;
  }
  ++misses_;
  g_ = grad(fm, f, s);
  fm_ = &fm;
  geometry_ = fm.geometry_version();
  s_ = s;
  c_ = f.c;
  b_ = f.b;
  bc_ = f.patch_bc;
  enters_ = f.enters;
  return g_;
}

template class CachedGradient<double>;
template class CachedGradient<Vec3>;

std::vector<double> div(const Mesh& m, const std::vector<double>& phi) {
  std::vector<double> d(m.n_cells, 0.0);
#pragma omp parallel for schedule(static)
  for (int c = 0; c < m.n_cells; ++c) {
    double s = 0;
    for (int k = m.cell_face_offsets[c]; k < m.cell_face_offsets[c + 1]; ++k) {
      const int f = m.cell_faces[k];
      s += m.owner[f] == c ? phi[f] : -phi[f];
    }
    d[c] = s;
  }
  return d;
}

template <class T>
std::vector<T> interpolate(const Mesh& m, const Field<T>& fld) {
  std::vector<T> out(m.n_faces());
  const int ni = m.n_internal_faces();
#pragma omp parallel for schedule(static)
  for (int f = 0; f < m.n_faces(); ++f) {
    if (f < ni) {
      const double w = m.weight[f];
      out[f] = w * fld.c[m.owner[f]] + (1 - w) * fld.c[m.neighbour[f]];
    } else {
      out[f] = fld.b[f - ni];
    }
  }
  return out;
}

std::vector<double> interpolate(const Mesh& m, const std::vector<double>& cell, const std::vector<double>& boundary) {
  std::vector<double> out(m.n_faces());
  const int ni = m.n_internal_faces();
  for (int f = 0; f < m.n_faces(); ++f) {
    if (f < ni) {
      const double w = m.weight[f];
      out[f] = w * cell[m.owner[f]] + (1 - w) * cell[m.neighbour[f]];
    } else {
      out[f] = boundary[f - ni];
    }
  }
  return out;
}

template std::vector<Grad<double>> grad(const FvMesh&, const Field<double>&, const GradientSettings&);
template std::vector<Grad<Vec3>> grad(const FvMesh&, const Field<Vec3>&, const GradientSettings&);
template std::vector<double> interpolate(const Mesh&, const Field<double>&);
template std::vector<Vec3> interpolate(const Mesh&, const Field<Vec3>&);

}  // namespace fvc

namespace {
/// Gather per-face diagonal contributions into cells.
template <class T>
void gather(const Mesh& m, const std::vector<double>& dP, const std::vector<double>& dN, const std::vector<T>& sP,
            FvMatrix<T>& M) {
  const int ni = m.n_internal_faces();
#pragma omp parallel for schedule(static)
  for (int c = 0; c < m.n_cells; ++c) {
    double d = 0;
    T s = zero<T>();
    for (int k = m.cell_face_offsets[c]; k < m.cell_face_offsets[c + 1]; ++k) {
      const int f = m.cell_faces[k];
      if (f >= ni) continue;
      if (m.owner[f] == c) {
        d += dP[f];
        s += sP[f];
      } else {
        d += dN[f];
        s -= sP[f];
      }
    }
    M.diag[c] += d;
    M.source[c] += s;
  }
}

}  // namespace

Vec3 boundary_nonorthogonal_part(const Mesh& m, int f) {
  const Vec3 d = m.Cf[f] - m.C[m.owner[f]];
  const Vec3& S = m.Sf[f];
  return S - d * (S.squaredNorm() / d.dot(S));
}

namespace {
inline double psi_limiter(ConvectionScheme s, double r) {
  switch (s) {
    case ConvectionScheme::van_leer: return r > 0 ? 2 * r / (1 + r) : 0.0;
    case ConvectionScheme::minmod: return std::max(0.0, std::min(1.0, r));
    default: return 1.0;
  }
}
}  // namespace

namespace fvm {

template <class T>
FvMatrix<T> ddt(const Mesh& m, DdtScheme s, double dt, const std::vector<T>& old, const std::vector<T>& old_old) {
  FvMatrix<T> M(m);
  if (s == DdtScheme::steady) return M;
  for (int c = 0; c < m.n_cells; ++c) {
    const double r = m.V[c] / dt;
    if (s == DdtScheme::euler || old_old.empty()) {
      M.diag[c] = r;
      M.source[c] = r * old[c];
    } else {
      M.diag[c] = 1.5 * r;
      M.source[c] = r * (2.0 * old[c] - 0.5 * old_old[c]);
    }
  }
  return M;
}

template <class T>
FvMatrix<T> div(const FvMesh& fm, const std::vector<double>& phi, const Field<T>& fld, ConvectionScheme s,
                const std::vector<Grad<T>>& grad) {
  const Mesh& m = fm.mesh();
  FvMatrix<T> M(m);
  const int ni = m.n_internal_faces();
  std::vector<double> dP(ni), dN(ni);
  std::vector<T> corr(ni);
  constexpr int nc = n_components<T>();
  const bool skew = fm.corrections().skew && static_cast<int>(grad.size()) == m.n_cells;
#pragma omp parallel for schedule(static)
  for (int f = 0; f < ni; ++f) {
    const double F = phi[f];
    const int P = m.owner[f], N = m.neighbour[f];
    dP[f] = std::max(F, 0.0);
    M.upper[f] = std::min(F, 0.0);
    dN[f] = -std::min(F, 0.0);
    M.lower[f] = -std::max(F, 0.0);
    const int U = F >= 0 ? P : N, D = F >= 0 ? N : P;
    const T& phU = fld.c[U];
    T ho = phU;
    const double w = m.weight[f];
    auto linear = [&]() {
      T v = w * fld.c[P] + (1 - w) * fld.c[N];
      if (skew) v += extrapolate(Grad<T>(w * grad[P] + (1 - w) * grad[N]), fm.skew_vector()[f]);
      return v;
    };
    switch (s) {
      case ConvectionScheme::upwind: break;
      case ConvectionScheme::linear: ho = linear(); break;
      case ConvectionScheme::linear_upwind: ho = phU + extrapolate(grad[U], m.Cf[f] - m.C[U]); break;
      case ConvectionScheme::van_leer:
      case ConvectionScheme::minmod: {
        const T lin = linear();
        const Vec3 dUD = m.C[D] - m.C[U];
        const T gd = extrapolate(grad[U], dUD);
        for (int i = 0; i < nc; ++i) {
          const double dd = component(fld.c[D], i) - component(phU, i);
          const double r = std::abs(dd) > 1e-300 ? 2.0 * component(gd, i) / dd - 1.0 : 1.0;
          component(ho, i) = component(phU, i) + psi_limiter(s, r) * (component(lin, i) - component(phU, i));
        }
        break;
      }
    }
    corr[f] = -F * (ho - phU);  // moved to the source of the owner
  }
  gather(m, dP, dN, corr, M);
  // boundary faces
  for (int f = ni; f < m.n_faces(); ++f) {
    const int k = f - ni, P = m.owner[f];
    const double F = phi[f];
    switch (fld.patch_bc[fm.face_patch()[k]]) {
      case BcKind::fixed_value: M.source[P] -= F * fld.fixed[k]; break;
      case BcKind::inlet_outlet:
        if (F < 0) M.source[P] -= F * fld.fixed[k];
        else M.diag[P] += F;
        break;
      case BcKind::freestream_velocity:  // backflow where the free stream leaves takes its value
        if (F < 0 || fld.free_stream_enters(k)) M.source[P] -= F * fld.fixed[k];
        else M.diag[P] += F;
        break;
      case BcKind::freestream_pressure:
        if (fld.free_stream_enters(k)) M.diag[P] += F;
        else M.source[P] -= F * fld.fixed[k];
        break;
      case BcKind::zero_gradient: M.diag[P] += F; break;
      case BcKind::symmetry:
      case BcKind::empty: break;
      case BcKind::cyclic: {
        // as an internal face between P and the partner's cell N (turned to this side)
        const int N = m.owner[m.cyclic.partner[k]];
        const Mat3& R = m.cyclic.R[k];
        const double w = m.cyclic.weight[k];
        const Vec3& xN = m.cyclic.neighbour_centre[k];
        if (F >= 0) M.diag[P] += F;
        else M.coupled[k] += F;
        if (s == ConvectionScheme::upwind) break;
        const T phN = rotate(R, fld.c[N]);
        const T phU = F >= 0 ? fld.c[P] : phN, phD = F >= 0 ? phN : fld.c[P];
        const T lin = w * fld.c[P] + (1 - w) * phN;
        T ho = lin;
        if (s != ConvectionScheme::linear) {
          const Grad<T> gU = F >= 0 ? grad[P] : Grad<T>(rotate_grad(R, grad[N]));
          const Vec3 xU = F >= 0 ? m.C[P] : xN, xD = F >= 0 ? xN : m.C[P];
          if (s == ConvectionScheme::linear_upwind) {
            ho = phU + extrapolate(gU, m.Cf[f] - xU);
          } else {
            const T gd = extrapolate(gU, Vec3(xD - xU));
            for (int i = 0; i < nc; ++i) {
              const double dd = component(phD, i) - component(phU, i);
              const double r = std::abs(dd) > 1e-300 ? 2.0 * component(gd, i) / dd - 1.0 : 1.0;
              component(ho, i) = component(phU, i) + psi_limiter(s, r) * (component(lin, i) - component(phU, i));
            }
          }
        }
        M.source[P] -= F * (ho - phU);
        break;
      }
    }
  }
  return M;
}

template <class T>
FvMatrix<T> laplacian(const FvMesh& fm, const std::vector<double>& gamma, const Field<T>& fld,
                      const std::vector<Grad<T>>& grad, bool nonorth) {
  const Mesh& m = fm.mesh();
  FvMatrix<T> M(m);
  const int ni = m.n_internal_faces();
  std::vector<double> dP(ni), dN(ni);
  std::vector<T> corr(ni);
  const bool has_grad = static_cast<int>(grad.size()) == m.n_cells;
  const bool skew = fm.corrections().skew && has_grad;
#pragma omp parallel for schedule(static)
  for (int f = 0; f < ni; ++f) {
    const int P = m.owner[f], N = m.neighbour[f];
    const Vec3 d = m.C[N] - m.C[P];
    const Vec3& S = m.Sf[f];
    const double dS = d.dot(S);
    const double D = gamma[f] * S.squaredNorm() / dS;
    M.upper[f] = D;
    M.lower[f] = D;
    dP[f] = -D;
    dN[f] = -D;
    corr[f] = zero<T>();
    if (nonorth) {
      const Vec3 kvec = S - d * (S.squaredNorm() / dS);
      const double w = m.weight[f];
      const Grad<T> gf = w * grad[P] + (1 - w) * grad[N];
      corr[f] = -gamma[f] * extrapolate(gf, kvec);  // value += corr => source -= corr
    }
    if (skew) corr[f] -= D * extrapolate(Grad<T>(grad[N] - grad[P]), fm.midpoint_offset()[f]);
  }
  gather(m, dP, dN, corr, M);
  const bool bnonorth = nonorth && has_grad && fm.corrections().boundary_nonorthogonal;
  for (int f = ni; f < m.n_faces(); ++f) {
    const int k = f - ni, P = m.owner[f];
    const double D = gamma[f] * m.magSf[f] / fm.boundary_distance()[k];
    const BcKind bc = fld.patch_bc[fm.face_patch()[k]];
    if (fld.dirichlet(bc, k)) {  // inlet_outlet, freestream_velocity: zero diffusive flux either way
      M.diag[P] -= D;
      M.source[P] -= D * fld.fixed[k];
      if (bnonorth) M.source[P] -= gamma[f] * extrapolate(grad[P], boundary_nonorthogonal_part(m, f));
    } else if (bc == BcKind::cyclic) {
      // as an internal face between P and the partner's cell N (turned to this side)
      const Vec3 d = m.cyclic.neighbour_centre[k] - m.C[P];
      const Vec3& S = m.Sf[f];
      const double dS = d.dot(S);
      const double Dc = gamma[f] * S.squaredNorm() / dS;
      M.diag[P] -= Dc;
      M.coupled[k] += Dc;
      if (nonorth && has_grad) {
        const int N = m.owner[m.cyclic.partner[k]];
        const double w = m.cyclic.weight[k];
        const Grad<T> gf = w * grad[P] + (1 - w) * Grad<T>(rotate_grad(m.cyclic.R[k], grad[N]));
        M.source[P] -= gamma[f] * extrapolate(gf, Vec3(S - d * (S.squaredNorm() / dS)));
      }
    } else if (bc == BcKind::symmetry) {
      if constexpr (std::is_same_v<T, Vec3>) {
        const Vec3 n = m.Sf[f] / m.magSf[f];
        const Vec3& u = fld.c[P];
        for (int i = 0; i < 3; ++i) {
          M.bdiag[P][i] -= D * n[i] * n[i];
          M.source[P][i] += D * n[i] * (n.dot(u) - n[i] * u[i]);
        }
      }
    }
  }
  return M;
}

FvMatrix<double> laplacian_tensor(const FvMesh& fm, const std::vector<Mat3>& gamma, const Field<double>& fld,
                                  const std::vector<Vec3>& grad, bool nonorth) {
  const Mesh& m = fm.mesh();
  const int ni = m.n_internal_faces();
  std::vector<double> gn(m.n_faces());
  for (int f = 0; f < m.n_faces(); ++f) gn[f] = m.Sf[f].dot(gamma[f] * m.Sf[f]) / m.Sf[f].squaredNorm();
  FvMatrix<double> M = laplacian(fm, gn, fld, grad, nonorth);
  // the explicit cross-diffusion flux out of the owner, grad(phi)_f . (Gamma S - gamma_n S)
  for (int f = 0; f < ni; ++f) {
    const int P = m.owner[f], N = m.neighbour[f];
    const double w = m.weight[f];
    const Vec3 t = gamma[f] * m.Sf[f] - gn[f] * m.Sf[f];
    const double flux = (w * grad[P] + (1 - w) * grad[N]).dot(t);
    M.source[P] -= flux;
    M.source[N] += flux;
  }
  for (int f = ni; f < m.n_faces(); ++f) {
    const int k = f - ni, P = m.owner[f];
    if (!fld.dirichlet(fld.patch_bc[fm.face_patch()[k]], k)) continue;
    M.source[P] -= grad[P].dot(gamma[f] * m.Sf[f] - gn[f] * m.Sf[f]);
  }
  return M;
}

template <class T>
FvMatrix<T> Sp(const Mesh& m, const std::vector<double>& sp) {
  FvMatrix<T> M(m);
  for (int c = 0; c < m.n_cells; ++c) M.diag[c] = sp[c] * m.V[c];
  return M;
}

template FvMatrix<double> ddt(const Mesh&, DdtScheme, double, const std::vector<double>&, const std::vector<double>&);
template FvMatrix<Vec3> ddt(const Mesh&, DdtScheme, double, const std::vector<Vec3>&, const std::vector<Vec3>&);
template FvMatrix<double> div(const FvMesh&, const std::vector<double>&, const Field<double>&, ConvectionScheme,
                              const std::vector<Grad<double>>&);
template FvMatrix<Vec3> div(const FvMesh&, const std::vector<double>&, const Field<Vec3>&, ConvectionScheme,
                            const std::vector<Grad<Vec3>>&);
template FvMatrix<double> laplacian(const FvMesh&, const std::vector<double>&, const Field<double>&,
                                    const std::vector<Grad<double>>&, bool);
template FvMatrix<Vec3> laplacian(const FvMesh&, const std::vector<double>&, const Field<Vec3>&,
                                  const std::vector<Grad<Vec3>>&, bool);
template FvMatrix<double> Sp(const Mesh&, const std::vector<double>&);
template FvMatrix<Vec3> Sp(const Mesh&, const std::vector<double>&);

}  // namespace fvm

template <class T>
void to_csr(const FvMesh& fm, const FvMatrix<T>& M, int ci, CsrMatrix& A) {
  const CsrPattern& p = fm.csr();
  A.pattern = &p;
  A.values.assign(p.cols.size(), 0.0);
  const Mesh& m = fm.mesh();
  for (int c = 0; c < m.n_cells; ++c) A.values[p.diag_pos[c]] = M.diag[c] + component(M.bdiag[c], ci);
  for (int f = 0; f < m.n_internal_faces(); ++f) {
    A.values[p.upper_pos[f]] += M.upper[f];
    A.values[p.lower_pos[f]] += M.lower[f];
  }
  // cyclic faces: the implicit part of the coupling (FvMatrix::coupled)
  for (std::size_t k = 0; k < M.coupled.size(); ++k)
    if (p.coupled_pos[k] >= 0) {
      double Rii = 1.0;
      if constexpr (std::is_same_v<T, Vec3>) Rii = m.cyclic.R[k](ci, ci);
      A.values[p.coupled_pos[k]] += M.coupled[k] * Rii;
    }
}
template void to_csr(const FvMesh&, const FvMatrix<double>&, int, CsrMatrix&);
template void to_csr(const FvMesh&, const FvMatrix<Vec3>&, int, CsrMatrix&);

}  // namespace freerun::cfd
