#pragma once
// Linear solvers behind one interface. A system is a square sparse matrix in CSR form,
// built once per mesh from the LDU addressing (CsrPattern) and refilled from each
// assembled matrix. Implementations:
//   pcg       conjugate gradient, diagonal-incomplete-Cholesky (DIC) preconditioner
//             (symmetric matrices: pressure)
//   pbicgstab BiCGStab (van der Vorst 1992) with a diagonal-incomplete-LU preconditioner
//             (asymmetric: momentum, turbulence)
//   gauss_seidel symmetric Gauss-Seidel sweeps
//   eigen_cg  Eigen's ConjugateGradient with its incomplete-Cholesky preconditioner
//   amg       hypre BoomerAMG (when built with hypre) as preconditioner of CG
// Convergence: the normalised residual of OpenFOAM, sum|b - A x| / normFactor with
// normFactor = sum(|A x - A xbar| + |b - A xbar|), xbar the mean of x; stop at
// `tolerance` absolute or `rel_tol` relative to the initial residual, or max_iter.
#include <memory>
#include <string>
#include <vector>

#include "cfd/mesh/mesh.hpp"

namespace freerun::cfd {

struct CsrPattern {
  std::vector<int> row_offsets, cols;
  std::vector<int> diag_pos;    ///< position of the diagonal in each row
  std::vector<int> upper_pos;   ///< position of upper[f] (row owner, col neighbour)
  std::vector<int> lower_pos;   ///< position of lower[f] (row neighbour, col owner)
  /// per boundary face: position of the cyclic coupling (row owner, col the partner
  /// face's cell), -1 where the face is not cyclic (mesh.hpp, CyclicCoupling); a column that
  /// occurs twice in a row (a cell coupled to the same cell through an internal and a
  /// cyclic face, or to itself) shares one position
  std::vector<int> coupled_pos;
  explicit CsrPattern(const Mesh& m);
  int n() const { return static_cast<int>(row_offsets.size()) - 1; }
};

struct CsrMatrix {
  const CsrPattern* pattern = nullptr;
  std::vector<double> values;
  void multiply(const std::vector<double>& x, std::vector<double>& y) const;
};

struct SolverPerformance {
  double initial_residual = 0, final_residual = 0;
  int iterations = 0;
  bool converged = false;
};

struct LinearSolverSettings {
  std::string type;           ///< pcg | pbicgstab | gauss_seidel | eigen_cg | amg
  double tolerance = 0;       ///< absolute normalised residual
  double rel_tol = 0;         ///< relative to the initial residual
  int max_iter = 0;
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  virtual SolverPerformance solve(const CsrMatrix& A, std::vector<double>& x, const std::vector<double>& b) = 0;
  const LinearSolverSettings& settings() const { return s_; }

 protected:
  explicit LinearSolver(LinearSolverSettings s) : s_(std::move(s)) {}
  LinearSolverSettings s_;
};

/// Types that are available in this build ("amg" only with hypre).
std::vector<std::string> linear_solver_types();
std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSettings& s);

/// OpenFOAM's normalisation factor.
double residual_norm_factor(const CsrMatrix& A, const std::vector<double>& x, const std::vector<double>& b,
                            const std::vector<double>& Ax);

}  // namespace freerun::cfd
