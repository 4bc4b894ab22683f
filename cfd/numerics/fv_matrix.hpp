#pragma once
// Finite-volume matrix in LDU (face) addressing, as OpenFOAM's fvMatrix: for cell P
//   (diag_P + bdiag_P,i) phi_P,i + sum_faces a_N phi_N,i = source_P,i
// upper[f] is the coefficient of the neighbour in the owner's row, lower[f] that of the
// owner in the neighbour's row. Coefficients are shared by the components of a vector
// equation; bdiag carries the component-dependent implicit part of boundary conditions
// (symmetry planes). coupled[k] is the coefficient, in the owner's row, of the partner
// cell N of cyclic boundary face k (mesh.hpp, CyclicCoupling), multiplying N's value turned
// to this side, R phi_N: implicit in the matrix for scalars; for vectors the component i
// keeps coupled R_ii phi_N,i in the matrix and the rest, coupled sum_{j != i} R_ij phi_N,j,
// goes to the source with the latest phi (OpenFOAM's cyclic transform for segregated
// components). Equations are assembled from fvm:: terms (fv_operators.hpp) and
// relaxed and solved here.
#include <vector>

#include "cfd/numerics/field.hpp"
#include "cfd/numerics/linear_solver.hpp"

namespace freerun::cfd {

class FvMesh;

template <class T>
struct FvMatrix {
  std::vector<double> diag, upper, lower;
  std::vector<double> coupled;  ///< per boundary face (empty without cyclic faces)
  std::vector<T> bdiag, source;

  explicit FvMatrix(const Mesh& m) {
    diag.assign(m.n_cells, 0.0);
    upper.assign(m.n_internal_faces(), 0.0);
    lower.assign(m.n_internal_faces(), 0.0);
    if (m.cyclic.any()) coupled.assign(m.n_faces() - m.n_internal_faces(), 0.0);
    bdiag.assign(m.n_cells, zero<T>());
    source.assign(m.n_cells, zero<T>());
  }
  FvMatrix& operator+=(const FvMatrix& o) {
    for (std::size_t i = 0; i < diag.size(); ++i) {
      diag[i] += o.diag[i];
      bdiag[i] += o.bdiag[i];
      source[i] += o.source[i];
    }
    for (std::size_t f = 0; f < upper.size(); ++f) {
      upper[f] += o.upper[f];
      lower[f] += o.lower[f];
    }
    for (std::size_t k = 0; k < coupled.size(); ++k) coupled[k] += o.coupled[k];
    return *this;
  }
  /// Implicit under-relaxation (Patankar): diag / alpha, with the lost part to the source
  /// using the current field. Diagonal dominance is enforced first as in OpenFOAM.
  void relax(const Mesh& m, double alpha, const std::vector<T>& current);
  /// Fix the solution in `cells` to `values` (OpenFOAM's fvMatrix::setValues): the row of a
  /// fixed cell becomes diag phi = diag value, its coupling to the neighbours goes to their
  /// sources and is removed from the matrix. Unlike a large-diagonal penalty this keeps the
  /// scale of the matrix, so the normalised residual (and the solver's tolerance test)
  /// still measures the free cells.
  void set_values(const Mesh& m, const std::vector<int>& cells, const std::vector<T>& values);
  /// Row of cell c for component i: diagonal.
  double diag_of(int c, int i) const { return diag[c] + component(bdiag[c], i); }
  /// Mean diagonal over components (OpenFOAM's A() * V).
  double A(int c) const;
  /// H(phi) = source - sum_N a_N phi_N - (bdiag_i - mean bdiag) phi_P,i.
  std::vector<T> H(const Mesh& m, const std::vector<T>& phi) const;
  /// b -= the explicit part of the cyclic coupling of component i: coupled sum_{j != i}
  /// R_ij phi_N,j per cyclic face (nothing for scalars).
  void add_cyclic_explicit(const Mesh& m, int i, const std::vector<T>& phi, std::vector<double>& b) const;
  /// Solve for `phi` component by component; returns the largest initial residual.
  SolverPerformance solve(const FvMesh& fm, std::vector<T>& phi, LinearSolver& solver) const;
};

}  // namespace freerun::cfd
