#include "identification/coefficient_fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <set>

#include "freerun/json_input.hpp"
#include "freerun/version.hpp"
#include "identification/term_selection.hpp"

namespace freerun::identification {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The regressors of one axis' structure terms over every fitted sample of every record.
struct AxisDesign {
  std::vector<std::size_t> terms;   ///< term-table indices
  RowMatrix A;                      ///< rows: samples of record 0, then record 1, ...
  Eigen::VectorXd b;                ///< measured prime force
  std::vector<std::size_t> offset;  ///< record k: rows [offset[k], offset[k+1])
  std::size_t rows(std::size_t k) const { return offset[k + 1] - offset[k]; }
};

/// One block of residuals weight * (A c - b), linear in the axis' coefficients c; the
/// Jacobian is weight * A.
class LinearBlockCost final : public ceres::CostFunction {
 public:
  LinearBlockCost(const double* A, const double* b, int rows, int cols, double weight)
      : A_(A), b_(b), rows_(rows), cols_(cols), weight_(weight) {
    set_num_residuals(rows);
    mutable_parameter_block_sizes()->push_back(cols);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    Eigen::Map<const RowMatrix> A(A_, rows_, cols_);
    Eigen::Map<const Eigen::VectorXd> b(b_, rows_), c(parameters[0], cols_);
    Eigen::Map<Eigen::VectorXd>(residuals, rows_) = weight_ * (A * c - b);
    if (jacobians && jacobians[0]) Eigen::Map<RowMatrix>(jacobians[0], rows_, cols_) = weight_ * A;
    return true;
  }

 private:
  const double* A_;
  const double* b_;
  int rows_, cols_;
  double weight_;
};

/// A block of samples reduced by its QR factorisation A = Q R: ||A c - b||^2 =
/// ||R c - Q^T b||^2 + rest, exactly, so the compressed block has the cost, gradient and
/// Gauss-Newton matrix of the samples it stands for.
struct CompressedBlock {
  RowMatrix R;
  Eigen::VectorXd qtb;
};

CompressedBlock compress(const AxisDesign& d, std::size_t k) {
  const auto n = static_cast<Eigen::Index>(d.rows(k));
  const auto p = d.A.cols();
  const Eigen::MatrixXd A = d.A.middleRows(static_cast<Eigen::Index>(d.offset[k]), n);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
  const Eigen::Index m = std::min(n, p);
  CompressedBlock c;
  c.R = qr.matrixQR().topRows(m).triangularView<Eigen::Upper>();
  const Eigen::VectorXd qtb =
      qr.householderQ().transpose() * d.b.segment(static_cast<Eigen::Index>(d.offset[k]), n);
  c.qtb = qtb.head(m);
  return c;
}

double median(std::vector<double> x) {
  if (x.empty()) return 0.0;
  const auto mid = x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2);
  std::nth_element(x.begin(), mid, x.end());
  return *mid;
}

std::string short_number(double v) {
  if (std::abs(v) < 1e-14) return "0";
  char b[32];
  std::snprintf(b, sizeof b, "%.2g", v);
  return b;
}

std::string issue_list(const std::vector<IdentifiabilityIssue>& issues) {
  std::string s;
  for (const auto& i : issues) s += (s.empty() ? "" : "; ") + i.message;
  return s;
}

}  // namespace

std::string_view fit_status_name(FitStatus s) {
  switch (s) {
    case FitStatus::converged: return "converged";
    case FitStatus::not_identifiable: return "not identifiable";
    case FitStatus::no_convergence: return "no convergence";
    case FitStatus::covariance_failed: return "covariance failed";
  }
  return "?";
}

bool FitOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (loss_scale < 0) return fail("loss_scale must be >= 0 (0: the loss' default)");
  if (reweight_passes < 0) return fail("reweight_passes must be >= 0");
  if (!(excitation_threshold > 0)) return fail("excitation_threshold must be > 0");
  if (!(collinearity_threshold > 0) || !(weak_threshold >= collinearity_threshold))
    return fail("need 0 < collinearity_threshold <= weak_threshold");
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  return true;
}

const TermEstimate* FitResult::estimate(std::string_view term_name) const {
  const auto idx = term_index(term_name);
  if (!idx) return nullptr;
  for (const auto& e : estimates)
    if (e.term == *idx) return &e;
  return nullptr;
}

FitResult fit_coefficients(const std::vector<CaptiveRecord>& records, const FitOptions& o) {
  const auto t_start = Clock::now();
  FitResult out;
  std::string err;
  if (!o.IsValid(&err)) throw InputError("", "fit options", "valid fit options", err);
  if (records.empty()) throw InputError("", "records", "at least one captive record", "none");
  const auto table = hydrodynamic_terms();
  const std::size_t n_terms = table.size();

  // ---- the records must describe one vehicle in one prime system
  Diagnostics diag;
  for (const auto& r : records) {
    if (r.vehicle != records.front().vehicle)
      diag.add(r.label(), "/vehicle", "the vehicle of the other records ('" + records.front().vehicle + "')",
               "'" + r.vehicle + "'");
    if (std::abs(r.reference_length - records.front().reference_length) > 1e-9 * records.front().reference_length)
      diag.add(r.label(), "/reference_length_m",
               "the reference length of the other records (" + format_number(records.front().reference_length) + " m)",
               format_number(r.reference_length) + " m");
  }
  auto term_of = [&](const std::string& name, const char* option) -> std::optional<std::size_t> {
    const auto i = term_index(name);
    if (!i) diag.add("", option, "a term of the term table (freerun terms)", "'" + name + "'");
    return i;
  };
  std::set<std::size_t> added, dropped;
  for (const auto& n : o.add_terms)
    if (auto i = term_of(n, "--add-term")) added.insert(*i);
  for (const auto& n : o.drop_terms)
    if (auto i = term_of(n, "--drop-term")) dropped.insert(*i);
  diag.throw_if_any();

  std::vector<PrimeRecord> prime;
  prime.reserve(records.size());
  for (const auto& r : records) prime.push_back(to_prime(r));
  for (const auto& p : prime) out.samples += p.size();

  // ---- excitation of every term by every record
  std::vector<std::vector<std::size_t>> excited_by(n_terms);
  {
    std::vector<double> sum2(n_terms);
    for (std::size_t k = 0; k < prime.size(); ++k) {
      std::fill(sum2.begin(), sum2.end(), 0.0);
      for (const auto& m : prime[k].motion) {
        const auto f = factor_values(m);
        for (std::size_t j = 0; j < n_terms; ++j) {
          const double x = regressor(table[j], f);
          sum2[j] += x * x;
        }
      }
      const double n = static_cast<double>(std::max<std::size_t>(1, prime[k].size()));
      for (std::size_t j = 0; j < n_terms; ++j)
        if (std::sqrt(sum2[j] / n) > o.excitation_threshold) excited_by[j].push_back(k);
    }
  }

  // ---- model structure and the terms nobody excites
  std::vector<std::size_t> structure;
  std::map<std::string, std::vector<std::size_t>> unexcited;  // advice -> terms
  std::vector<std::string> advice_order;
  for (std::size_t j = 0; j < n_terms; ++j) {
    if (dropped.count(j)) continue;
    // an opt-in term (the planes' stall) joins only when named, excited or not; unnamed, it
    // is not taken from the base set either (a base's N'dr^3 beside a linear N'dr fitted
    // without it would count the stall twice)
    if (table[j].opt_in && !added.count(j)) continue;
    const bool excited = !excited_by[j].empty();
    const bool wanted = excited || is_core_term(table[j], o.planes) || added.count(j);
    if (!wanted) {
      if (o.base && o.base->entries[j]) out.from_base.push_back(j);  // keeps the output complete
      continue;
    }
    if (excited) {
      structure.push_back(j);
      continue;
    }
    if (o.base && o.base->entries[j]) {
      out.from_base.push_back(j);
      continue;
    }
    const std::string advice = exciting_test(term_variables(table[j]));
    if (!unexcited.count(advice)) advice_order.push_back(advice);
    unexcited[advice].push_back(j);
  }
  for (const auto& a : advice_order) {
    IdentifiabilityIssue is;
    is.kind = IdentifiabilityIssue::Kind::not_excited;
    is.terms = unexcited[a];
    is.advice = a;
    is.message = join_prime_names(is.terms) + (is.terms.size() > 1 ? " are" : " is") +
                 " not excited by any record: add " + a;
    out.issues.push_back(is);
  }
  if (!out.from_base.empty())
    out.warnings.push_back("not identified (no record excites them), taken from the base set: " +
                           join_prime_names(out.from_base));

  // ---- design matrices per axis
  std::array<AxisDesign, 6> design;
  for (auto j : structure) design[static_cast<int>(table[j].axis)].terms.push_back(j);
  for (int a = 0; a < 6; ++a) {
    auto& d = design[a];
    const auto p = static_cast<Eigen::Index>(d.terms.size());
    d.A.resize(static_cast<Eigen::Index>(out.samples), p);
    d.b.resize(static_cast<Eigen::Index>(out.samples));
    d.offset.assign(1, 0);
    for (const auto& pr : prime) d.offset.push_back(d.offset.back() + pr.size());
  }
  {
    Eigen::Index row = 0;
    for (const auto& pr : prime)
      for (std::size_t i = 0; i < pr.size(); ++i, ++row) {
        const auto f = factor_values(pr.motion[i]);
        for (int a = 0; a < 6; ++a) {
          auto& d = design[a];
          for (std::size_t c = 0; c < d.terms.size(); ++c)
            d.A(row, static_cast<Eigen::Index>(c)) = regressor(table[d.terms[c]], f);
          d.b(row) = pr.force[i][a];
        }
      }
  }

  // ---- block noise levels: first pass from the force level of each block
  const std::size_t K = prime.size();
  std::array<std::vector<double>, 6> sigma;
  std::array<double, 6> axis_level{};
  for (int a = 0; a < 6; ++a) {
    const auto& d = design[a];
    axis_level[a] = d.b.size() ? std::sqrt(d.b.squaredNorm() / static_cast<double>(d.b.size())) : 0.0;
    const double floor0 = axis_level[a] > 0 ? 1e-3 * axis_level[a] : 1.0;
    sigma[a].resize(K);
    for (std::size_t k = 0; k < K; ++k) {
      const auto n = static_cast<Eigen::Index>(d.rows(k));
      const double rms = n ? std::sqrt(d.b.segment(static_cast<Eigen::Index>(d.offset[k]), n).squaredNorm() /
                                       static_cast<double>(n))
                           : 0.0;
      sigma[a][k] = std::max(rms, floor0);
    }
  }

  // ---- identifiability: collinear terms in the weighted, column-normalised design
  for (int a = 0; a < 6; ++a) {
    const auto& d = design[a];
    const auto p = static_cast<Eigen::Index>(d.terms.size());
    if (p == 0) continue;
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(p, p);
    for (std::size_t k = 0; k < K; ++k) {
      const auto n = static_cast<Eigen::Index>(d.rows(k));
      if (!n) continue;
      const auto Ak = d.A.middleRows(static_cast<Eigen::Index>(d.offset[k]), n);
      G.noalias() += (Ak.transpose() * Ak) / (sigma[a][k] * sigma[a][k]);
    }
    const Eigen::VectorXd s = G.diagonal().cwiseSqrt();
    const Eigen::MatrixXd C = s.cwiseInverse().asDiagonal() * G * s.cwiseInverse().asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(C);
    out.min_eigenvalue[a] = es.eigenvalues()(0);
    for (Eigen::Index e = 0; e < p; ++e) {
      const double lambda = es.eigenvalues()(e);
      if (lambda >= o.weak_threshold) break;
      const Eigen::VectorXd vec = es.eigenvectors().col(e);
      std::vector<std::size_t> involved;
      std::uint32_t vars = 0;
      for (Eigen::Index c = 0; c < p; ++c)
        if (std::abs(vec(c)) > 0.25) {
          involved.push_back(d.terms[static_cast<std::size_t>(c)]);
          vars |= term_variables(table[d.terms[static_cast<std::size_t>(c)]]);
        }
      if (involved.size() < 2) {
        // one dominant term: report it with the strongest partner
        Eigen::Index c1 = 0, c2 = 0;
        vec.cwiseAbs().maxCoeff(&c1);
        Eigen::VectorXd rest = vec.cwiseAbs();
        rest(c1) = 0;
        rest.maxCoeff(&c2);
        involved = {d.terms[static_cast<std::size_t>(std::min(c1, c2))],
                    d.terms[static_cast<std::size_t>(std::max(c1, c2))]};
        vars = term_variables(table[involved[0]]) | term_variables(table[involved[1]]);
      }
      std::sort(involved.begin(), involved.end());
      const std::string advice = separating_test(vars);
      if (lambda < o.collinearity_threshold) {
        IdentifiabilityIssue is;
        is.kind = IdentifiabilityIssue::Kind::collinear;
        is.terms = involved;
        is.advice = advice;
        is.message = join_prime_names(involved) +
                     " are collinear in these records (they cannot be told apart; normalised "
                     "eigenvalue " + short_number(lambda) + "): add " + advice;
        out.issues.push_back(is);
      } else {
        out.warnings.push_back(join_prime_names(involved) + " are weakly separated (normalised eigenvalue " +
                               short_number(lambda) + "): their estimates are strongly correlated; " +
                               advice + " would separate them");
      }
    }
  }
  if (!out.issues.empty()) {
    out.status = FitStatus::not_identifiable;
    out.message = issue_list(out.issues);
    out.total_seconds = seconds_since(t_start);
    return out;
  }

  // ---- the Ceres problem, solved in passes with re-estimated block noise levels
  const bool robust = o.loss != Loss::none;
  std::array<std::vector<CompressedBlock>, 6> compressed;
  const bool compressed_blocks = !robust && o.compress_blocks;
  if (compressed_blocks)
    for (int a = 0; a < 6; ++a)
      if (!design[a].terms.empty()) {
        compressed[a].reserve(K);
        for (std::size_t k = 0; k < K; ++k) compressed[a].push_back(compress(design[a], k));
      }
  std::array<std::vector<double>, 6> c;
  for (int a = 0; a < 6; ++a) c[a].assign(design[a].terms.size(), 0.0);
  const double loss_scale =
      o.loss_scale > 0 ? o.loss_scale : (o.loss == Loss::huber ? 1.345 : 2.385);

  std::unique_ptr<ceres::Problem> problem;
  std::vector<std::unique_ptr<ceres::CostFunction>> costs;
  std::unique_ptr<ceres::LossFunction> loss;
  ceres::Solver::Summary summary;
  out.reweight_passes = o.reweight_passes;
  const int passes = 1 + o.reweight_passes;
  for (int pass = 0; pass < passes; ++pass) {
    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problem = std::make_unique<ceres::Problem>(po);
    costs.clear();
    if (o.loss == Loss::huber) loss = std::make_unique<ceres::HuberLoss>(loss_scale);
    if (o.loss == Loss::cauchy) loss = std::make_unique<ceres::CauchyLoss>(loss_scale);
    for (int a = 0; a < 6; ++a) {
      const auto& d = design[a];
      const int p = static_cast<int>(d.terms.size());
      if (p == 0) continue;
      problem->AddParameterBlock(c[a].data(), p);
      for (std::size_t k = 0; k < K; ++k) {
        const int n = static_cast<int>(d.rows(k));
        if (n == 0) continue;
        const double w = 1.0 / sigma[a][k];
        if (!robust && !compressed_blocks) {
          costs.push_back(std::make_unique<LinearBlockCost>(d.A.row(static_cast<Eigen::Index>(d.offset[k])).data(),
                                                            d.b.data() + d.offset[k], n, p, w));
          problem->AddResidualBlock(costs.back().get(), nullptr, c[a].data());
        } else if (!robust) {
          const auto& cb = compressed[a][k];
          costs.push_back(std::make_unique<LinearBlockCost>(cb.R.data(), cb.qtb.data(),
                                                            static_cast<int>(cb.R.rows()), p, w));
          problem->AddResidualBlock(costs.back().get(), nullptr, c[a].data());
        } else {
          for (int i = 0; i < n; ++i) {
            const auto row = static_cast<Eigen::Index>(d.offset[k]) + i;
            costs.push_back(std::make_unique<LinearBlockCost>(d.A.row(row).data(), d.b.data() + row, 1, p, w));
            problem->AddResidualBlock(costs.back().get(), loss.get(), c[a].data());
          }
        }
      }
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.num_threads = 1;
    so.max_num_iterations = o.max_iterations;
    so.initial_trust_region_radius = 1e12;  // a linear problem: start as Gauss-Newton
    so.function_tolerance = 1e-14;
    so.gradient_tolerance = 1e-16;
    so.parameter_tolerance = 1e-14;
    so.logging_type = ceres::SILENT;
    const auto t0 = Clock::now();
    ceres::Solve(so, problem.get(), &summary);
    out.solve_seconds += seconds_since(t0);
    out.iterations += static_cast<int>(summary.iterations.size());
    if (!summary.IsSolutionUsable() || summary.termination_type == ceres::NO_CONVERGENCE) {
      out.status = FitStatus::no_convergence;
      out.message = "Ceres: " + summary.message;
      out.ceres_report = summary.BriefReport();
      out.total_seconds = seconds_since(t_start);
      return out;
    }
    if (pass + 1 == passes) break;
    // re-estimate each block's noise level from its residuals, shrunk towards the axis'
    // pooled level so that short blocks do not get extreme weights
    constexpr double n0 = 10.0;  // pseudo-samples of the pooled level
    for (int a = 0; a < 6; ++a) {
      const auto& d = design[a];
      if (d.terms.empty()) continue;
      const Eigen::Map<const Eigen::VectorXd> ca(c[a].data(), static_cast<Eigen::Index>(c[a].size()));
      const Eigen::VectorXd r = d.A * ca - d.b;
      std::vector<double> level(K, 0.0);
      double pooled2 = 0.0;
      for (std::size_t k = 0; k < K; ++k) {
        const auto n = static_cast<Eigen::Index>(d.rows(k));
        if (!n) continue;
        const auto rk = r.segment(static_cast<Eigen::Index>(d.offset[k]), n);
        if (robust) {
          std::vector<double> ab(static_cast<std::size_t>(n));
          for (Eigen::Index i = 0; i < n; ++i) ab[static_cast<std::size_t>(i)] = std::abs(rk(i));
          level[k] = 1.4826 * median(ab);
        } else {
          level[k] = std::sqrt(rk.squaredNorm() / static_cast<double>(n));
        }
        pooled2 += level[k] * level[k] * static_cast<double>(n);
      }
      pooled2 /= static_cast<double>(std::max<Eigen::Index>(1, d.b.size()));
      const double floor = axis_level[a] > 0 ? 1e-9 * axis_level[a] : 1e-300;
      for (std::size_t k = 0; k < K; ++k) {
        const double n = static_cast<double>(d.rows(k));
        sigma[a][k] = std::max(std::sqrt((n * level[k] * level[k] + n0 * pooled2) / (n + n0)), floor);
      }
    }
  }
  out.ceres_report = summary.BriefReport();

  // ---- residual variance per axis, covariance from Ceres
  std::array<Eigen::VectorXd, 6> residual;
  for (int a = 0; a < 6; ++a) {
    const auto& d = design[a];
    if (d.terms.empty()) {
      residual[a] = -d.b;
      continue;
    }
    const Eigen::Map<const Eigen::VectorXd> ca(c[a].data(), static_cast<Eigen::Index>(c[a].size()));
    residual[a] = d.A * ca - d.b;
    // chi^2 of the weighted residuals; with a robust loss the Huber (1981) scale
    // sum psi(r)^2 / (m - p) / mean(psi'(r))^2 instead, so that outliers do not inflate it
    double chi2 = 0.0, dpsi = 0.0;
    for (std::size_t k = 0; k < K; ++k) {
      const auto n = static_cast<Eigen::Index>(d.rows(k));
      const auto rk = residual[a].segment(static_cast<Eigen::Index>(d.offset[k]), n);
      if (!robust) {
        chi2 += rk.squaredNorm() / (sigma[a][k] * sigma[a][k]);
        continue;
      }
      for (Eigen::Index i = 0; i < n; ++i) {
        const double r = rk(i) / sigma[a][k], c2 = loss_scale * loss_scale;
        if (o.loss == Loss::huber) {
          const double psi = std::clamp(r, -loss_scale, loss_scale);
          chi2 += psi * psi;
          dpsi += std::abs(r) < loss_scale ? 1.0 : 0.0;
        } else {
          const double q = 1.0 + r * r / c2;
          chi2 += r * r / (q * q);
          dpsi += (1.0 - r * r / c2) / (q * q);
        }
      }
    }
    const double m = static_cast<double>(d.b.size());
    const double dof = m - static_cast<double>(d.terms.size());
    out.residual_variance[a] = dof > 0 ? chi2 / dof : 0.0;
    if (robust && dpsi > 0) out.residual_variance[a] /= std::pow(dpsi / m, 2);
    out.residual_count += static_cast<std::size_t>(d.b.size());
  }

  const std::size_t P = structure.size();
  out.covariance = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(P), static_cast<Eigen::Index>(P));
  {
    const auto t0 = Clock::now();
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::SPARSE_QR;
    co.num_threads = 1;
    co.apply_loss_function = true;
    ceres::Covariance cov(co);
    std::vector<std::pair<const double*, const double*>> blocks;
    for (int a = 0; a < 6; ++a)
      if (!design[a].terms.empty()) blocks.emplace_back(c[a].data(), c[a].data());
    if (!cov.Compute(blocks, problem.get())) {
      out.status = FitStatus::covariance_failed;
      out.message = "ceres::Covariance could not invert the Gauss-Newton matrix (rank deficient)";
    } else {
      Eigen::Index off = 0;
      for (int a = 0; a < 6; ++a) {
        const auto p = static_cast<Eigen::Index>(design[a].terms.size());
        if (!p) continue;
        RowMatrix block(p, p);
        cov.GetCovarianceBlock(c[a].data(), c[a].data(), block.data());
        out.covariance.block(off, off, p, p) = block * out.residual_variance[a];
        off += p;
      }
    }
    out.covariance_seconds = seconds_since(t0);
  }

  // ---- estimates in term-table order, correlation
  {
    std::vector<std::pair<std::size_t, Eigen::Index>> order;  // term, index in covariance
    Eigen::Index off = 0;
    for (int a = 0; a < 6; ++a)
      for (std::size_t i = 0; i < design[a].terms.size(); ++i)
        order.emplace_back(design[a].terms[i], off++);
    std::sort(order.begin(), order.end());
    Eigen::MatrixXd cov(static_cast<Eigen::Index>(P), static_cast<Eigen::Index>(P));
    for (std::size_t i = 0; i < P; ++i)
      for (std::size_t j = 0; j < P; ++j)
        cov(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = out.covariance(order[i].second, order[j].second);
    out.covariance = cov;
    for (const auto& [term, idx] : order) {
      TermEstimate e;
      e.term = term;
      const int a = static_cast<int>(table[term].axis);
      const auto& terms = design[a].terms;
      const auto pos = static_cast<std::size_t>(std::find(terms.begin(), terms.end(), term) - terms.begin());
      e.value = c[a][pos];
      const auto i = static_cast<Eigen::Index>(out.estimates.size());
      e.std_error = out.status == FitStatus::covariance_failed ? std::nan("") : std::sqrt(std::max(0.0, cov(i, i)));
      for (auto k : excited_by[term]) e.records.push_back(records[k].name);
      out.estimates.push_back(e);
    }
    const Eigen::VectorXd se = cov.diagonal().cwiseMax(0.0).cwiseSqrt();
    out.correlation = Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(P), static_cast<Eigen::Index>(P));
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(P); ++i)
      for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(P); ++j)
        if (i != j && se(i) > 0 && se(j) > 0) out.correlation(i, j) = cov(i, j) / (se(i) * se(j));
  }

  // ---- residuals per record and axis, series for plots
  out.residuals.resize(K);
  out.series.resize(K);
  for (std::size_t k = 0; k < K; ++k) {
    auto& rr = out.residuals[k];
    rr.record = records[k].name;
    rr.type = records[k].run.type;
    rr.samples = prime[k].size();
    auto& s = out.series[k];
    s.t = prime[k].t;
    for (int a = 0; a < 6; ++a) {
      const auto& d = design[a];
      const auto n = static_cast<Eigen::Index>(d.rows(k));
      const auto off = static_cast<Eigen::Index>(d.offset[k]);
      const double scale = prime[k].axis_scale(a);
      const auto rk = residual[a].segment(off, n);
      const auto bk = d.b.segment(off, n);
      const double nn = static_cast<double>(std::max<Eigen::Index>(1, n));
      rr.rms_prime[a] = std::sqrt(rk.squaredNorm() / nn);
      rr.rms_si[a] = rr.rms_prime[a] * scale;
      rr.force_rms_si[a] = std::sqrt(bk.squaredNorm() / nn) * scale;
      rr.sigma_prime[a] = sigma[a][k];
      s.measured[a].assign(bk.data(), bk.data() + n);
      s.fitted[a].resize(static_cast<std::size_t>(n));
      for (Eigen::Index i = 0; i < n; ++i) s.fitted[a][static_cast<std::size_t>(i)] = bk(i) + rk(i);
    }
  }
  if (out.status == FitStatus::converged) out.message = "Ceres: " + summary.message;
  out.total_seconds = seconds_since(t_start);
  return out;
}

nlohmann::json fit_summary_json(const FitResult& fit) {
  nlohmann::json j;
  j["status"] = std::string(fit_status_name(fit.status));
  j["message"] = fit.message;
  j["samples"] = fit.samples;
  j["residuals"] = fit.residual_count;
  j["terms_fitted"] = fit.estimates.size();
  j["ceres"] = fit.ceres_report;
  j["iterations"] = fit.iterations;
  nlohmann::json rv;
  for (int a = 0; a < 6; ++a) rv[std::string(axis_names[a])] = fit.residual_variance[a];
  j["weighted_residual_variance"] = rv;
  j["seconds"] = {{"solve", fit.solve_seconds}, {"covariance", fit.covariance_seconds}, {"total", fit.total_seconds}};
  if (!fit.warnings.empty()) j["warnings"] = fit.warnings;
  nlohmann::json issues = nlohmann::json::array();
  for (const auto& i : fit.issues) issues.push_back(i.message);
  if (!issues.empty()) j["identifiability"] = issues;
  return j;
}

nlohmann::json add_numerical_uncertainty(FitResult& fit, const std::vector<CaptiveRecord>& records, const FitOptions& o,
                                         const NumericalUncertainty& u) {
  const auto p = static_cast<Eigen::Index>(fit.estimates.size());
  if (!fit.ok() || !(u.relative > 0) || u.refits < 2 || p == 0) return nlohmann::json();
  std::mt19937_64 rng(u.seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd V(u.refits, p);
  int used = 0, left_out = 0;
  for (int k = 0; k < u.refits; ++k) {
    std::vector<CaptiveRecord> perturbed = records;
    for (auto& r : perturbed) {
      Vec6 f;
      for (int c = 0; c < 6; ++c) f(c) = 1.0 + u.relative * normal(rng);
      for (auto& s : r.samples) s.tau = s.tau.cwiseProduct(f);
    }
    const FitResult fk = fit_coefficients(perturbed, o);
    bool same = fk.ok() && fk.estimates.size() == fit.estimates.size();
    for (Eigen::Index i = 0; same && i < p; ++i) same = fk.estimates[i].term == fit.estimates[i].term;
    if (!same) {
      ++left_out;
      continue;
    }
    for (Eigen::Index i = 0; i < p; ++i) V(used, i) = fk.estimates[i].value;
    ++used;
  }
  if (used < 2) return {{"relative", u.relative}, {"refits", u.refits}, {"used", used}, {"left_out", left_out},
                        {"note", "too few refits succeeded: the covariance is the statistical one"}};
  const Eigen::MatrixXd Vu = V.topRows(used);
  const Eigen::MatrixXd D = Vu.rowwise() - Vu.colwise().mean();
  const Eigen::MatrixXd numerical = D.transpose() * D / static_cast<double>(used - 1);
  if (fit.covariance.rows() != p) fit.covariance = Eigen::MatrixXd::Zero(p, p);
  fit.covariance += numerical;
  fit.correlation = Eigen::MatrixXd::Identity(p, p);
  for (Eigen::Index i = 0; i < p; ++i) fit.estimates[i].std_error = std::sqrt(fit.covariance(i, i));
  for (Eigen::Index i = 0; i < p; ++i)
    for (Eigen::Index j = 0; j < p; ++j)
      if (i != j && fit.covariance(i, i) > 0 && fit.covariance(j, j) > 0)
        fit.correlation(i, j) = fit.covariance(i, j) / std::sqrt(fit.covariance(i, i) * fit.covariance(j, j));
  return {{"relative", u.relative}, {"refits", u.refits}, {"used", used}, {"left_out", left_out}, {"seed", u.seed},
          {"note", "standard errors include the scatter of refits with each record's force channels scaled by "
                   "(1 + relative N(0, 1)), systematic within a record, independent between records and channels, "
                   "added to the statistical covariance"}};
}

CoefficientSet fitted_coefficients(const FitResult& fit, const std::vector<CaptiveRecord>& records,
                                   const FitOptions& o) {
  const auto table = hydrodynamic_terms();
  CoefficientSet c;
  if (!records.empty()) {
    c.vehicle = records.front().vehicle;
    c.reference_length = records.front().reference_length;
  }
  std::set<std::string> programmes;
  for (const auto& r : records)
    if (!r.programme.empty()) programmes.insert(r.programme);
  std::string progs;
  for (const auto& p : programmes) progs += (progs.empty() ? "" : ", ") + p;
  c.description = "Fitted by freerun identify (Ceres time-domain least squares) from " +
                  std::to_string(records.size()) + " captive records" +
                  (progs.empty() ? std::string() : " of programme " + progs) + ".";
  const std::string method = "freerun identify " + std::string(version()) +
                             ": Ceres least squares on prime forces over " +
                             std::to_string(records.size()) +
                             " records; standard error from ceres::Covariance scaled by the residual variance";
  for (const auto& e : fit.estimates) {
    CoefficientEntry ce;
    ce.value = e.value;
    if (std::isfinite(e.std_error)) ce.std_error = e.std_error;
    ce.source = method;
    ce.records = e.records;
    c.entries[e.term] = ce;
  }
  for (auto j : fit.from_base) {
    CoefficientEntry ce = *o.base->entries[j];
    ce.source = "not identified (no record excites " + prime_name(table[j]) + "): taken from the base set" +
                (o.base->provenance.contains("file") ? " " + o.base->provenance.value("file", "") : "") +
                (ce.source.empty() ? std::string() : "; its source: " + ce.source);
    ce.records.clear();
    c.entries[j] = ce;
  }
  nlohmann::json prov;
  prov["method"] = method;
  prov["freerun_version"] = version();
  nlohmann::json names = nlohmann::json::array();
  for (const auto& r : records) names.push_back(r.file.empty() ? r.name : r.file);
  prov["records"] = names;
  prov["fit"] = fit_summary_json(fit);
  nlohmann::json terms = nlohmann::json::array();
  for (const auto& e : fit.estimates) terms.push_back(std::string(table[e.term].name));
  nlohmann::json corr = nlohmann::json::array();
  for (Eigen::Index i = 0; i < fit.correlation.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < fit.correlation.cols(); ++j)
      row.push_back(std::round(fit.correlation(i, j) * 1e6) / 1e6);
    corr.push_back(row);
  }
  prov["correlation"] = {{"terms", terms}, {"matrix", corr},
                         {"note", "covariance(i, j) = correlation(i, j) std_error(i) std_error(j)"}};
  c.provenance = prov;
  return c;
}

}  // namespace freerun::identification
