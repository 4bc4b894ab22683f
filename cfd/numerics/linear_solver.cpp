#include "cfd/numerics/linear_solver.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "freerun/input_error.hpp"

namespace freerun::cfd {

CsrPattern::CsrPattern(const Mesh& m) {
  const int n = m.n_cells, ni = m.n_internal_faces(), nb = m.n_faces() - ni;
  // per row: (col, code) with code -1 diag, 2f upper, 2f+1 lower, -2 - k cyclic face k
  std::vector<std::vector<std::pair<int, int>>> rows(n);
  for (int c = 0; c < n; ++c) rows[c].push_back({c, -1});
  for (int f = 0; f < ni; ++f) {
    rows[m.owner[f]].push_back({m.neighbour[f], 2 * f});
    rows[m.neighbour[f]].push_back({m.owner[f], 2 * f + 1});
  }
  coupled_pos.assign(nb, -1);
  if (m.cyclic.any())
    for (int k = 0; k < nb; ++k)
      if (m.cyclic.coupled(k)) rows[m.owner[ni + k]].push_back({m.owner[m.cyclic.partner[k]], -2 - k});
  row_offsets.assign(n + 1, 0);
  diag_pos.resize(n);
  upper_pos.resize(ni);
  lower_pos.resize(ni);
  cols.clear();
  for (int c = 0; c < n; ++c) {
    std::sort(rows[c].begin(), rows[c].end());
    int last_col = -1;
    for (auto [col, code] : rows[c]) {
      if (col != last_col) cols.push_back(col);
      last_col = col;
      const int k = static_cast<int>(cols.size()) - 1;
      if (code == -1) diag_pos[c] = k;
      else if (code <= -2) coupled_pos[-2 - code] = k;
      else if (code % 2 == 0) upper_pos[code / 2] = k;
      else lower_pos[code / 2] = k;
    }
    row_offsets[c + 1] = static_cast<int>(cols.size());
  }
}

void CsrMatrix::multiply(const std::vector<double>& x, std::vector<double>& y) const {
  const int n = pattern->n();
  y.resize(n);
  const int* ro = pattern->row_offsets.data();
  const int* co = pattern->cols.data();
  const double* v = values.data();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    double s = 0;
    for (int k = ro[i]; k < ro[i + 1]; ++k) s += v[k] * x[co[k]];
    y[i] = s;
  }
}

double residual_norm_factor(const CsrMatrix& A, const std::vector<double>& x, const std::vector<double>& b,
                            const std::vector<double>& Ax) {
  const int n = A.pattern->n();
  const auto& ro = A.pattern->row_offsets;
  // Rows decoupled and satisfied (values fixed by FvMatrix::set_values) carry no residual
  // and are left out of the scale and of the mean: a fixed omega of 1e9 in the wall cells
  // beside free values of order 1 made every residual of the free cells look converged.
  std::vector<char> fixed(n, 0);
  double xbar = 0;
  int nfree = 0;
#pragma omp parallel for reduction(+ : xbar, nfree) schedule(static)
  for (int i = 0; i < n; ++i) {
    bool coupled = false;
    for (int k = ro[i]; k < ro[i + 1]; ++k) coupled = coupled || (A.pattern->cols[k] != i && A.values[k] != 0.0);
    fixed[i] = !coupled && Ax[i] == b[i];
    if (!fixed[i]) xbar += x[i], ++nfree;
  }
  xbar /= std::max(nfree, 1);
  double nf = 0;
#pragma omp parallel for reduction(+ : nf) schedule(static)
  for (int i = 0; i < n; ++i) {
    if (fixed[i]) continue;
    double rs = 0;
    for (int k = ro[i]; k < ro[i + 1]; ++k) rs += A.values[k];
    const double Axbar = rs * xbar;
    nf += std::abs(Ax[i] - Axbar) + std::abs(b[i] - Axbar);
  }
  return nf + 1e-20;
}

namespace {

double sum_abs_residual(const std::vector<double>& r) {
  double s = 0;
  const int n = static_cast<int>(r.size());
#pragma omp parallel for reduction(+ : s) schedule(static)
  for (int i = 0; i < n; ++i) s += std::abs(r[i]);
  return s;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  const int n = static_cast<int>(a.size());
#pragma omp parallel for reduction(+ : s) schedule(static)
  for (int i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

/// Diagonal incomplete LU (DIC for symmetric matrices): M = (D + L) D^-1 (D + U) with the
/// strict triangles of A and D chosen so that diag(M) = diag(A).
class DiagonalIlu {
 public:
  explicit DiagonalIlu(const CsrMatrix& A) : A_(A) {
    const CsrPattern& p = *A.pattern;
    const int n = p.n();
    rD_.resize(n);
    for (int i = 0; i < n; ++i) rD_[i] = A.values[p.diag_pos[i]];
    // faces in upper-triangular order: owner rows final when used (rows sorted by column)
    for (int i = 0; i < n; ++i) {
      for (int k = p.row_offsets[i]; k < p.row_offsets[i + 1]; ++k) {
        const int j = p.cols[k];
        if (j >= i) continue;
        // a_ij (this row, k) and a_ji (row j): find in row j
        const int* b = p.cols.data() + p.row_offsets[j];
        const int* e = p.cols.data() + p.row_offsets[j + 1];
        const int* it = std::lower_bound(b, e, i);
        const double aji = A.values[it - p.cols.data()];
        rD_[i] -= A.values[k] * aji / rD_[j];
      }
      if (std::abs(rD_[i]) < 1e-300) rD_[i] = 1e-300;
    }
    for (auto& d : rD_) d = 1.0 / d;
  }
  void apply(const std::vector<double>& r, std::vector<double>& z) const {
    const CsrPattern& p = *A_.pattern;
    const int n = p.n();
    z.resize(n);
    for (int i = 0; i < n; ++i) {
      double s = r[i];
      for (int k = p.row_offsets[i]; k < p.diag_pos[i]; ++k) s -= A_.values[k] * z[p.cols[k]];
      z[i] = s * rD_[i];
    }
    for (int i = n - 1; i >= 0; --i) {
      double s = 0;
      for (int k = p.diag_pos[i] + 1; k < p.row_offsets[i + 1]; ++k) s += A_.values[k] * z[p.cols[k]];
      z[i] -= s * rD_[i];
    }
  }

 private:
  const CsrMatrix& A_;
  std::vector<double> rD_;
};

class Pcg final : public LinearSolver {
 public:
  explicit Pcg(LinearSolverSettings s) : LinearSolver(std::move(s)) {}
  SolverPerformance solve(const CsrMatrix& A, std::vector<double>& x, const std::vector<double>& b) override {
    SolverPerformance perf;
    const int n = A.pattern->n();
    std::vector<double> Ax(n), r(n), z(n), p(n), q(n);
    A.multiply(x, Ax);
    for (int i = 0; i < n; ++i) r[i] = b[i] - Ax[i];
    const double nf = residual_norm_factor(A, x, b, Ax);
    perf.initial_residual = perf.final_residual = sum_abs_residual(r) / nf;
    if (perf.initial_residual < s_.tolerance) {
      perf.converged = true;
      return perf;
    }
    DiagonalIlu M(A);
    double rho_old = 1;
    for (int it = 0; it < s_.max_iter; ++it) {
      M.apply(r, z);
      const double rho = dot(r, z);
      if (it == 0) {
        p = z;
      } else {
        const double beta = rho / rho_old;
        for (int i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
      }
      A.multiply(p, q);
      const double alpha = rho / dot(p, q);
      for (int i = 0; i < n; ++i) {
        x[i] += alpha * p[i];
        r[i] -= alpha * q[i];
      }
      rho_old = rho;
      perf.iterations = it + 1;
      perf.final_residual = sum_abs_residual(r) / nf;
      if (perf.final_residual < s_.tolerance || perf.final_residual < s_.rel_tol * perf.initial_residual) {
        perf.converged = true;
        break;
      }
    }
    return perf;
  }
};

class PBiCGStab final : public LinearSolver {
 public:
  explicit PBiCGStab(LinearSolverSettings s) : LinearSolver(std::move(s)) {}
  SolverPerformance solve(const CsrMatrix& A, std::vector<double>& x, const std::vector<double>& b) override {
    SolverPerformance perf;
    const int n = A.pattern->n();
    std::vector<double> Ax(n), r(n), r0(n), p(n, 0.0), v(n, 0.0), y(n), s(n), z(n), t(n);
    A.multiply(x, Ax);
    for (int i = 0; i < n; ++i) r[i] = b[i] - Ax[i];
    const double nf = residual_norm_factor(A, x, b, Ax);
    perf.initial_residual = perf.final_residual = sum_abs_residual(r) / nf;
    if (perf.initial_residual < s_.tolerance) {
      perf.converged = true;
      return perf;
    }
    DiagonalIlu M(A);
    r0 = r;
    double rho = 1, alpha = 1, omega = 1;
    for (int it = 0; it < s_.max_iter; ++it) {
      const double rho_new = dot(r0, r);
      if (std::abs(rho_new) < 1e-300) break;
      const double beta = (rho_new / rho) * (alpha / omega);
      rho = rho_new;
      for (int i = 0; i < n; ++i) p[i] = r[i] + beta * (p[i] - omega * v[i]);
      M.apply(p, y);
      A.multiply(y, v);
      alpha = rho / dot(r0, v);
      for (int i = 0; i < n; ++i) s[i] = r[i] - alpha * v[i];
      perf.iterations = it + 1;
      const double sres = sum_abs_residual(s) / nf;
      if (sres < s_.tolerance || sres < s_.rel_tol * perf.initial_residual) {
        for (int i = 0; i < n; ++i) x[i] += alpha * y[i];
        perf.final_residual = sres;
        perf.converged = true;
        break;
      }
      M.apply(s, z);
      A.multiply(z, t);
      const double tt = dot(t, t);
      omega = tt > 0 ? dot(t, s) / tt : 0.0;
      for (int i = 0; i < n; ++i) {
        x[i] += alpha * y[i] + omega * z[i];
        r[i] = s[i] - omega * t[i];
      }
      perf.final_residual = sum_abs_residual(r) / nf;
      if (perf.final_residual < s_.tolerance || perf.final_residual < s_.rel_tol * perf.initial_residual) {
        perf.converged = true;
        break;
      }
      if (omega == 0) break;
    }
    return perf;
  }
};

class GaussSeidel final : public LinearSolver {
 public:
  explicit GaussSeidel(LinearSolverSettings s) : LinearSolver(std::move(s)) {}
  SolverPerformance solve(const CsrMatrix& A, std::vector<double>& x, const std::vector<double>& b) override {
    SolverPerformance perf;
    const CsrPattern& p = *A.pattern;
    const int n = p.n();
    std::vector<double> Ax(n), r(n);
    auto residual = [&]() {
      A.multiply(x, Ax);
      for (int i = 0; i < n; ++i) r[i] = b[i] - Ax[i];
      return sum_abs_residual(r) / residual_norm_factor(A, x, b, Ax);
    };
    perf.initial_residual = perf.final_residual = residual();
    if (perf.initial_residual < s_.tolerance) {
      perf.converged = true;
      return perf;
    }
    auto sweep = [&](int i) {
      double s = b[i];
      for (int k = p.row_offsets[i]; k < p.row_offsets[i + 1]; ++k)
        if (k != p.diag_pos[i]) s -= A.values[k] * x[p.cols[k]];
      x[i] = s / A.values[p.diag_pos[i]];
    };
    for (int it = 0; it < s_.max_iter; ++it) {
      for (int i = 0; i < n; ++i) sweep(i);
      for (int i = n - 1; i >= 0; --i) sweep(i);
      perf.iterations = it + 1;
      perf.final_residual = residual();
      if (perf.final_residual < s_.tolerance || perf.final_residual < s_.rel_tol * perf.initial_residual) {
        perf.converged = true;
        break;
      }
    }
    return perf;
  }
};

class EigenCg final : public LinearSolver {
 public:
  explicit EigenCg(LinearSolverSettings s) : LinearSolver(std::move(s)) {}
  SolverPerformance solve(const CsrMatrix& A, std::vector<double>& x, const std::vector<double>& b) override {
    SolverPerformance perf;
    const CsrPattern& p = *A.pattern;
    const int n = p.n();
    std::vector<double> Ax(n);
    A.multiply(x, Ax);
    const double nf = residual_norm_factor(A, x, b, Ax);
    double r0 = 0;
    for (int i = 0; i < n; ++i) r0 += std::abs(b[i] - Ax[i]);
    perf.initial_residual = r0 / nf;
    if (perf.initial_residual < s_.tolerance) {
      perf.converged = true;
      perf.final_residual = perf.initial_residual;
      return perf;
    }
    Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor>> M(n, n, p.cols.size(), p.row_offsets.data(),
                                                                       p.cols.data(), A.values.data());
    Eigen::SparseMatrix<double> Mc = M;  // column major for the IC factorisation
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                             Eigen::IncompleteCholesky<double>>
        cg;
    cg.setMaxIterations(s_.max_iter);
    // Eigen stops on ||r||_2 / ||b||_2; use the target translated through the initial state
    const double target = std::max(s_.tolerance / std::max(perf.initial_residual, 1e-300), s_.rel_tol);
    cg.setTolerance(std::clamp(target, 1e-14, 1.0));
    cg.compute(Mc);
    Eigen::Map<const Eigen::VectorXd> bb(b.data(), n);
    Eigen::Map<Eigen::VectorXd> xx(x.data(), n);
    Eigen::VectorXd guess = xx;
    xx = cg.solveWithGuess(bb, guess);
    perf.iterations = static_cast<int>(cg.iterations());
    A.multiply(x, Ax);
    double r1 = 0;
    for (int i = 0; i < n; ++i) r1 += std::abs(b[i] - Ax[i]);
    perf.final_residual = r1 / nf;
    perf.converged = cg.info() == Eigen::Success;
    return perf;
  }
};

}  // namespace

std::unique_ptr<LinearSolver> make_amg_solver(const LinearSolverSettings& s);  // linear_solver_hypre.cpp

std::vector<std::string> linear_solver_types() {
  std::vector<std::string> t = {"pcg", "pbicgstab", "gauss_seidel", "eigen_cg"};
#ifdef FREERUN_HAVE_HYPRE
  t.push_back("amg");
#endif
  return t;
}

std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSettings& s) {
  if (s.type == "pcg") return std::make_unique<Pcg>(s);
  if (s.type == "pbicgstab") return std::make_unique<PBiCGStab>(s);
  if (s.type == "gauss_seidel") return std::make_unique<GaussSeidel>(s);
  if (s.type == "eigen_cg") return std::make_unique<EigenCg>(s);
#ifdef FREERUN_HAVE_HYPRE
  if (s.type == "amg") return make_amg_solver(s);
#endif
  std::string all;
  for (const auto& n : linear_solver_types()) all += (all.empty() ? "" : ", ") + n;
  throw InputError("", "", "a linear solver (" + all + ")", "'" + s.type + "'");
}

}  // namespace freerun::cfd
