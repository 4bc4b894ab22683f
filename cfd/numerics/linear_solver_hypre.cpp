// hypre BoomerAMG (Falgout & Yang 2002) as the preconditioner of hypre's PCG, behind the
// LinearSolver interface ("amg"). One MPI rank: the CSR matrix is handed to hypre's IJ
// interface as it is; MPI is initialised on first use if the program has not done so.
// Convergence as EigenCg: hypre stops on ||r||_2 / ||b||_2, so the OpenFOAM-normalised
// targets are translated through the initial state, and the OpenFOAM residual is
// recomputed after the solve.
#ifdef FREERUN_HAVE_HYPRE
#include <mpi.h>

#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <stdexcept>

#include "cfd/numerics/linear_solver.hpp"

namespace freerun::cfd {

namespace {

void ensure_mpi_and_hypre() {
  static bool done = false;
  if (done) return;
  int init = 0;
  MPI_Initialized(&init);
  if (!init) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    std::atexit([] {
      int fin = 0;
      MPI_Finalized(&fin);
      if (!fin) MPI_Finalize();
    });
  }
  HYPRE_Init();
  done = true;
}

class Amg final : public LinearSolver {
 public:
  explicit Amg(LinearSolverSettings s) : LinearSolver(std::move(s)) { ensure_mpi_and_hypre(); }

  SolverPerformance solve(const CsrMatrix& A, std::vector<double>& x, const std::vector<double>& b) override {
    const int n = A.pattern->n();
    SolverPerformance perf;
    std::vector<double> Ax;
    A.multiply(x, Ax);
    const double nf = residual_norm_factor(A, x, b, Ax) + 1e-300;
    double r0 = 0, r2 = 0, b2 = 0;
    for (int i = 0; i < n; ++i) {
      r0 += std::abs(b[i] - Ax[i]);
      r2 += (b[i] - Ax[i]) * (b[i] - Ax[i]);
      b2 += b[i] * b[i];
    }
    perf.initial_residual = r0 / nf;
    if (perf.initial_residual <= s_.tolerance || b2 == 0) {
      perf.final_residual = perf.initial_residual;
      perf.converged = true;
      return perf;
    }
    // relative 2-norm target equivalent to the normalised targets at the initial state
    const double rel0 = std::sqrt(r2 / b2);
    const double target = rel0 * std::max(s_.tolerance / perf.initial_residual, s_.rel_tol);

    HYPRE_IJMatrix ij;
    HYPRE_IJMatrixCreate(MPI_COMM_WORLD, 0, n - 1, 0, n - 1, &ij);
    HYPRE_IJMatrixSetObjectType(ij, HYPRE_PARCSR);
    const auto& ro = A.pattern->row_offsets;
    std::vector<HYPRE_Int> ncols(n), rows(n), cols(A.pattern->cols.begin(), A.pattern->cols.end());
    std::vector<HYPRE_Int> sizes(n);
    for (int i = 0; i < n; ++i) rows[i] = i, ncols[i] = ro[i + 1] - ro[i];
    HYPRE_IJMatrixSetRowSizes(ij, ncols.data());
    HYPRE_IJMatrixInitialize(ij);
    HYPRE_IJMatrixSetValues(ij, n, ncols.data(), rows.data(), cols.data(), A.values.data());
    HYPRE_IJMatrixAssemble(ij);
    HYPRE_ParCSRMatrix par;
    HYPRE_IJMatrixGetObject(ij, reinterpret_cast<void**>(&par));

    auto vec = [&](const std::vector<double>& v, HYPRE_IJVector& iv) {
      HYPRE_IJVectorCreate(MPI_COMM_WORLD, 0, n - 1, &iv);
      HYPRE_IJVectorSetObjectType(iv, HYPRE_PARCSR);
      HYPRE_IJVectorInitialize(iv);
      HYPRE_IJVectorSetValues(iv, n, rows.data(), v.data());
      HYPRE_IJVectorAssemble(iv);
      HYPRE_ParVector pv;
      HYPRE_IJVectorGetObject(iv, reinterpret_cast<void**>(&pv));
      return pv;
    };
    HYPRE_IJVector ib, ix;
    HYPRE_ParVector pb = vec(b, ib), px = vec(x, ix);

    HYPRE_Solver pcg, amg;
    HYPRE_ParCSRPCGCreate(MPI_COMM_WORLD, &pcg);
    HYPRE_PCGSetMaxIter(pcg, s_.max_iter);
    HYPRE_PCGSetTol(pcg, std::clamp(target, 1e-14, 1.0));
    HYPRE_PCGSetTwoNorm(pcg, 1);
    HYPRE_PCGSetPrintLevel(pcg, 0);
    HYPRE_BoomerAMGCreate(&amg);
    HYPRE_BoomerAMGSetCoarsenType(amg, 10);  // HMIS
    HYPRE_BoomerAMGSetInterpType(amg, 6);    // extended+i
    HYPRE_BoomerAMGSetPMaxElmts(amg, 4);
    HYPRE_BoomerAMGSetStrongThreshold(amg, 0.25);
    HYPRE_BoomerAMGSetRelaxType(amg, 6);  // symmetric hybrid Gauss-Seidel
    HYPRE_BoomerAMGSetNumSweeps(amg, 1);
    HYPRE_BoomerAMGSetMaxIter(amg, 1);
    HYPRE_BoomerAMGSetTol(amg, 0.0);
    HYPRE_BoomerAMGSetPrintLevel(amg, 0);
    HYPRE_PCGSetPrecond(pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                        reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg);
    HYPRE_ParCSRPCGSetup(pcg, par, pb, px);
    HYPRE_ParCSRPCGSolve(pcg, par, pb, px);
    HYPRE_Int its = 0;
    HYPRE_PCGGetNumIterations(pcg, &its);
    HYPRE_IJVectorGetValues(ix, n, rows.data(), x.data());
    HYPRE_BoomerAMGDestroy(amg);
    HYPRE_ParCSRPCGDestroy(pcg);
    HYPRE_IJVectorDestroy(ib);
    HYPRE_IJVectorDestroy(ix);
    HYPRE_IJMatrixDestroy(ij);
    HYPRE_ClearAllErrors();

    perf.iterations = static_cast<int>(its);
    A.multiply(x, Ax);
    double r1 = 0;
    for (int i = 0; i < n; ++i) r1 += std::abs(b[i] - Ax[i]);
    perf.final_residual = r1 / nf;
    perf.converged = perf.final_residual <= std::max(s_.tolerance, s_.rel_tol * perf.initial_residual) * 1.0001 ||
                     its < s_.max_iter;
    return perf;
  }
};

}  // namespace

std::unique_ptr<LinearSolver> make_amg_solver(const LinearSolverSettings& s) { return std::make_unique<Amg>(s); }

}  // namespace freerun::cfd
#endif
