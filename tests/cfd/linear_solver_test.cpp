// The linear solvers behind one interface solve the same SPD system (a graded 2-D
// Poisson matrix, Dirichlet-like boundary terms) to the requested normalised residual,
// and agree with each other; "amg" (hypre BoomerAMG + PCG) when the build has hypre.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cfd/linear_solver.hpp"
#include "cfd/mesh_builder.hpp"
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
