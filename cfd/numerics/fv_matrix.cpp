#include "cfd/numerics/fv_matrix.hpp"

#include <algorithm>
#include <cmath>

#include "cfd/numerics/fv_operators.hpp"

namespace freerun::cfd {

template <class T>
double FvMatrix<T>::A(int c) const {
  double s = 0;
  for (int i = 0; i < n_components<T>(); ++i) s += component(bdiag[c], i);
  return diag[c] + s / n_components<T>();
}

template <class T>
void FvMatrix<T>::relax(const Mesh& m, double alpha, const std::vector<T>& cur) {
  const int ni = m.n_internal_faces();
#pragma omp parallel for schedule(static)
  for (int c = 0; c < m.n_cells; ++c) {
    double off = 0;
    for (int k = m.cell_face_offsets[c]; k < m.cell_face_offsets[c + 1]; ++k) {
      const int f = m.cell_faces[k];
      if (f < ni) off += std::abs(m.owner[f] == c ? upper[f] : lower[f]);
      else if (!coupled.empty()) off += std::abs(coupled[f - ni]);
    }
    const double d0 = diag[c];
    // diagonal dominance first (OpenFOAM fvMatrix::relax), then Patankar relaxation
    const double d1 = std::max(d0, off - A(c) + d0) / alpha;
    diag[c] = d1;
    source[c] += (d1 - d0) * cur[c];
  }
}

template <class T>
void FvMatrix<T>::set_values(const Mesh& m, const std::vector<int>& cells, const std::vector<T>& values) {
  std::vector<int> fixed(m.n_cells, -1);
  for (std::size_t i = 0; i < cells.size(); ++i) fixed[cells[i]] = static_cast<int>(i);
  const int ni = m.n_internal_faces();
  for (int f = 0; f < ni; ++f) {
    const int P = m.owner[f], N = m.neighbour[f];
    if (fixed[P] < 0 && fixed[N] < 0) continue;
    if (fixed[P] >= 0 && fixed[N] < 0) source[N] -= lower[f] * values[fixed[P]];
    if (fixed[N] >= 0 && fixed[P] < 0) source[P] -= upper[f] * values[fixed[N]];
    upper[f] = lower[f] = 0.0;
  }
  for (std::size_t k = 0; k < coupled.size(); ++k) {
    if (!m.cyclic.coupled(static_cast<int>(k))) continue;
    const int f = ni + static_cast<int>(k), P = m.owner[f], N = m.owner[m.cyclic.partner[k]];
    if (fixed[P] < 0 && fixed[N] >= 0) source[P] -= coupled[k] * rotate(m.cyclic.R[k], values[fixed[N]]);
    if (fixed[P] >= 0 || fixed[N] >= 0) coupled[k] = 0.0;
  }
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const int c = cells[i];
    bdiag[c] = zero<T>();
    source[c] = diag[c] * values[i];
  }
}

template <class T>
std::vector<T> FvMatrix<T>::H(const Mesh& m, const std::vector<T>& phi) const {
  std::vector<T> h(m.n_cells);
  const int ni = m.n_internal_faces();
#pragma omp parallel for schedule(static)
  for (int c = 0; c < m.n_cells; ++c) {
    T s = source[c];
    for (int k = m.cell_face_offsets[c]; k < m.cell_face_offsets[c + 1]; ++k) {
      const int f = m.cell_faces[k];
      if (f >= ni) {
        if (!coupled.empty() && m.cyclic.coupled(f - ni))
          s -= coupled[f - ni] * rotate(m.cyclic.R[f - ni], phi[m.owner[m.cyclic.partner[f - ni]]]);
        continue;
      }
      if (m.owner[f] == c) s -= upper[f] * phi[m.neighbour[f]];
      else s -= lower[f] * phi[m.owner[f]];
    }
    if constexpr (std::is_same_v<T, Vec3>) {
      const double mean = bdiag[c].sum() / 3.0;
      for (int i = 0; i < 3; ++i) s[i] -= (bdiag[c][i] - mean) * phi[c][i];
    }
    h[c] = s;
  }
  return h;
}

template <class T>
void FvMatrix<T>::add_cyclic_explicit(const Mesh& m, int i, const std::vector<T>& phi, std::vector<double>& b) const {
  if constexpr (std::is_same_v<T, Vec3>) {
    const int ni = m.n_internal_faces();
    for (std::size_t k = 0; k < coupled.size(); ++k) {
      if (!m.cyclic.coupled(static_cast<int>(k))) continue;
      const Eigen::Matrix3d& R = m.cyclic.R[k];
      const Vec3& uN = phi[m.owner[m.cyclic.partner[k]]];
      double off = 0;
      for (int j = 0; j < 3; ++j)
        if (j != i) off += R(i, j) * uN[j];
      b[m.owner[ni + static_cast<int>(k)]] -= coupled[k] * off;
    }
  }
}

template <class T>
SolverPerformance FvMatrix<T>::solve(const FvMesh& fm, std::vector<T>& phi, LinearSolver& solver) const {
  const Mesh& m = fm.mesh();
  SolverPerformance worst;
  CsrMatrix A;
  std::vector<double> x(m.n_cells), b(m.n_cells);
  for (int i = 0; i < n_components<T>(); ++i) {
    to_csr(fm, *this, i, A);
    for (int c = 0; c < m.n_cells; ++c) {
      x[c] = component(phi[c], i);
      b[c] = component(source[c], i);
    }
    // the components solved before this one enter with their new values
    add_cyclic_explicit(m, i, phi, b);
    const SolverPerformance p = solver.solve(A, x, b);
    for (int c = 0; c < m.n_cells; ++c) component(phi[c], i) = x[c];
    if (i == 0 || p.initial_residual > worst.initial_residual) {
      worst.initial_residual = p.initial_residual;
    }
    worst.final_residual = std::max(worst.final_residual, p.final_residual);
    worst.iterations = std::max(worst.iterations, p.iterations);
    worst.converged = (i == 0 ? true : worst.converged) && p.converged;
  }
  return worst;
}

template struct FvMatrix<double>;
template struct FvMatrix<Vec3>;

}  // namespace freerun::cfd
