// The linear solvers behind one interface solve the same SPD system (a graded 2-D
// Poisson matrix, Dirichlet-like boundary terms) to the requested normalised residual,
// and agree with each other; "amg" (hypre BoomerAMG + PCG) when the build has hypre.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cfd/numerics/fv_matrix.hpp"
#include "cfd/numerics/fv_operators.hpp"
#include "cfd/numerics/linear_solver.hpp"
#include "cfd/mesh/mesh_builder.hpp"
#include "test_util.hpp"

using namespace freerun::cfd;

TEST(LinearSolver, AllSymmetricSolversAgreeOnAPoissonSystem) {
  BoxSpec b;
  b.nx = 40, b.ny = 30, b.nz = 1;
  // strong grading in y (aspect ratios up to ~100, as in wall layers)
  const Mesh m = make_box_mesh(b, {}, [](int dir, double s) { return dir == 1 ? std::pow(s, 3.0) : s; });
  const CsrPattern pat(m);
  CsrMatrix A;
  A.pattern = &pat;
  A.values.assign(pat.cols.size(), 0.0);
  const int ni = m.n_internal_faces();
  for (int f = 0; f < m.n_faces(); ++f) {
    const int P = m.owner[f];
    if (f < ni) {
      const int N = m.neighbour[f];
      const double a = m.magSf[f] / (m.C[N] - m.C[P]).norm();
      A.values[pat.upper_pos[f]] -= a;
      A.values[pat.lower_pos[f]] -= a;
      A.values[pat.diag_pos[P]] += a;
      A.values[pat.diag_pos[N]] += a;
    } else {
      A.values[pat.diag_pos[P]] += m.magSf[f] / (m.Cf[f] - m.C[P]).norm();
    }
  }
  std::vector<double> rhs(m.n_cells);
  for (int c = 0; c < m.n_cells; ++c) rhs[c] = m.V[c] * (1.0 + m.C[c].x());
  std::vector<std::vector<double>> sol;
  for (const auto& t : linear_solver_types()) {
    if (t == "pbicgstab" || t == "gauss_seidel") continue;
    auto s = make_linear_solver(test::solver(t, 1e-12, 1e-10, 5000));
    std::vector<double> x(m.n_cells, 0.0);
    const auto perf = s->solve(A, x, rhs);
    EXPECT_LT(perf.final_residual, 1e-8) << t;
    EXPECT_GT(perf.iterations, 0) << t;
    sol.push_back(x);
  }
  ASSERT_GE(sol.size(), 2u);
  double xmax = 0;
  for (double v : sol[0]) xmax = std::max(xmax, std::abs(v));
  for (std::size_t k = 1; k < sol.size(); ++k)
    for (int c = 0; c < m.n_cells; ++c) EXPECT_NEAR(sol[k][c], sol[0][c], 1e-6 * xmax);
}

// A value fixed in a cell (FvMatrix::set_values, as the SST model fixes omega in the wall
// cells) must not make the free cells look converged. The fixed value here is 1e9 times
// the free ones (omega in a y+ 0.2 wall cell against the outer boundary layer): with the
// former large-diagonal penalty (1e10 diag) and the fixed rows in the residual scale, the
// normalised residual started below the tolerance and the solver returned without an
// iteration, leaving the disturbance of the free cells in place.
TEST(LinearSolver, FixedCellValuesDoNotHideTheResidualOfTheFreeCells) {
  BoxSpec b;
  b.nx = 30, b.ny = 1, b.nz = 1;
  const Mesh m = make_box_mesh(b, {}, [](int dir, double s) { return dir == 0 ? std::pow(s, 2.0) : s; });
  const FvMesh fm(m);
  FvMatrix<double> M(m);
  const int ni = m.n_internal_faces();
  for (int f = 0; f < ni; ++f) {  // -laplacian, zero-gradient boundaries
    const int P = m.owner[f], N = m.neighbour[f];
    const double a = m.magSf[f] / (m.C[N] - m.C[P]).norm();
    M.diag[P] += a, M.diag[N] += a;
    M.upper[f] -= a, M.lower[f] -= a;
  }
  for (int c = 0; c < m.n_cells; ++c) {  // sink and source: 1 away from the fixed cell, as omega in the outer layer
    M.diag[c] += 1e4 * m.V[c];
    M.source[c] += 1e4 * m.V[c];
  }
  const FvMatrix<double> original = M;
  int wall = 0;
  for (int c = 0; c < m.n_cells; ++c)
    if (m.C[c].x() < m.C[wall].x()) wall = c;
  const double fixed = 1e9;
  M.set_values(m, {wall}, {fixed});
  FvMatrix<double> penalty = original;  // the former treatment, for comparison
  penalty.diag[wall] += 1e10 * original.diag[wall];
  penalty.source[wall] += 1e10 * original.diag[wall] * fixed;
  std::vector<double> x(m.n_cells, 1.0);
  x[wall] = fixed;
  // tolerance between the two initial residuals measured here (penalty 1.2e-11, set_values
  // 2.5e-10): one fixed cell of 30; on the SUBOFF wedge (160 wall cells of 17,600 and omega
  // up to 1e10) the penalty's residual was 1e-13 against the cases' tolerance of 1e-12
  auto solver = make_linear_solver(test::solver("pbicgstab", 5e-11, 1e-10, 1000));
  M.solve(fm, x, *solver);
  // a converged field disturbed away from the fixed cell (the next outer iteration)
  for (int c = 0; c < m.n_cells; ++c)
    if (m.C[c].x() > 0.5) x[c] *= 1.1;
  std::vector<double> xp = x;
  const auto perf_penalty = penalty.solve(fm, xp, *solver);
  EXPECT_LT(perf_penalty.initial_residual, 5e-11);  // looks converged: no iteration is done
  EXPECT_EQ(perf_penalty.iterations, 0);
  const auto perf = M.solve(fm, x, *solver);
  EXPECT_GT(perf.initial_residual, 5e-11);
  EXPECT_GT(perf.iterations, 0);
  EXPECT_EQ(x[wall], fixed);
  // the free cells satisfy their original equations with the fixed neighbour value
  double worst = 0;
  for (int c = 0; c < m.n_cells; ++c) {
    if (c == wall) continue;
    double r = original.source[c] - original.diag[c] * x[c];
    for (int k = m.cell_face_offsets[c]; k < m.cell_face_offsets[c + 1]; ++k) {
      const int f = m.cell_faces[k];
      if (f >= ni) continue;
      r -= m.owner[f] == c ? original.upper[f] * x[m.neighbour[f]] : original.lower[f] * x[m.owner[f]];
    }
    worst = std::max(worst, std::abs(r) / (original.diag[c] * std::abs(x[c])));
  }
  EXPECT_LT(worst, 1e-6);
}
