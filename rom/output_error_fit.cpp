#include "rom/output_error_fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <atomic>
#include <cmath>
#include <thread>

namespace freerun::rom {

bool RefinementOptions::IsValid(std::string* e) const {
  auto fail = [&](const std::string& m) {
    if (e) *e = m;
    return false;
  };
  if (terms.empty()) return fail("at least one term to refine");
  for (const auto& t : terms)
    if (!term_index(t)) return fail("no hydrodynamic term named '" + t + "'");
  if (!(prior_relative_width > 0 && position_error_L > 0 && heading_error_deg > 0 && velocity_error > 0))
    return fail("positive prior width and expected errors");
  if (!(sample_interval > 0)) return fail("a positive sample interval");
  return true;
}

namespace {

constexpr int channels = 9;

void observe(const TrajectorySample& s, const Vec3& p0, double L, double U0, double* y) {
  y[0] = (s.p_N.x() - p0.x()) / L;
  y[1] = (s.p_N.y() - p0.y()) / L;
  y[2] = (s.p_N.z() - p0.z()) / L;
  y[3] = s.euler.psi;
  y[4] = s.nu(0) / U0;
  y[5] = s.nu(1) / U0;
  y[6] = s.nu(5) * L / U0;
  y[7] = s.nu(3) * L / U0;
  y[8] = s.euler.phi;
}

TrajectorySample interpolate(const std::vector<TrajectorySample>& s, double t) {
  std::size_t i = 0;
  while (i + 1 < s.size() && s[i + 1].t < t) ++i;
  if (i + 1 >= s.size()) return s.back();
  const double w = (t - s[i].t) / (s[i + 1].t - s[i].t);
  TrajectorySample x = s[i];
  x.t = t;
  x.p_N = (1 - w) * s[i].p_N + w * s[i + 1].p_N;
  x.nu = (1 - w) * s[i].nu + w * s[i + 1].nu;
  x.euler.phi = (1 - w) * s[i].euler.phi + w * s[i + 1].euler.phi;
  x.euler.theta = (1 - w) * s[i].euler.theta + w * s[i + 1].euler.theta;
  x.euler.psi = (1 - w) * s[i].euler.psi + w * s[i + 1].euler.psi;
  return x;
}

struct Problem {
  const Vehicle& v;
  const CoefficientSet& prior;
  const std::vector<RefinementTarget>& targets;
  const RefinementOptions& o;
  std::vector<std::size_t> idx;       // term indices
  std::vector<double> c0, s0;         // prior values and widths
  struct Obs {
    std::size_t target;
    double t;
    double y[channels];
  };
  std::vector<Obs> obs;
  std::vector<Vec3> p0;               // execute position per target
  std::vector<double> U0;
  double w[channels];
  std::size_t n_res() const { return obs.size() * channels + idx.size(); }

  CoefficientSet set_for(const double* z) const {
    CoefficientSet c = prior;
    for (std::size_t j = 0; j < idx.size(); ++j) {
      if (!c.entries[idx[j]]) c.entries[idx[j]] = CoefficientEntry{};
      c.entries[idx[j]]->value = c0[j] + s0[j] * z[j];
    }
    return c;
  }
  // residuals of one coefficient vector; false if a simulation failed
  bool residuals(const double* z, double* r) const {
    const CoefficientSet c = set_for(z);
    std::vector<SimulationResult> sims(targets.size());
    for (std::size_t k = 0; k < targets.size(); ++k) {
      sims[k] = simulate(v, c, targets[k].manoeuvre, o.simulation);
      if (sims[k].summary.status != RunStatus::completed) return false;
    }
    const double L = v.reference_length;
    std::size_t n = 0;
    for (const auto& ob : obs) {
      const auto& tr = sims[ob.target].trajectory.samples;
      // the simulation's own execute point
      const auto s0 = interpolate(tr, targets[ob.target].manoeuvre.execute_time);
      double y[channels];
      observe(interpolate(tr, ob.t), s0.p_N, L, U0[ob.target], y);
      for (int ch = 0; ch < channels; ++ch) r[n++] = w[ch] * (y[ch] - ob.y[ch]);
    }
    for (std::size_t j = 0; j < idx.size(); ++j) r[n++] = z[j];
    return true;
  }
};

class TrajectoryCost final : public ceres::CostFunction {
 public:
  TrajectoryCost(const Problem& p, unsigned threads) : p_(p), threads_(threads) {
    set_num_residuals(static_cast<int>(p.n_res()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(p.idx.size()));
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* z = parameters[0];
    const std::size_t n = p_.idx.size(), m = p_.n_res();
    if (!p_.residuals(z, residuals)) return false;
    if (!jacobians || !jacobians[0]) return true;
    const double h = 1e-2;  // in prior standard deviations
    std::vector<std::vector<double>> rp(n, std::vector<double>(m)), rm(n, std::vector<double>(m));
    std::vector<char> ok(2 * n, 1);
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
      for (std::size_t k = next++; k < 2 * n; k = next++) {
        std::vector<double> zz(z, z + n);
        zz[k / 2] += (k % 2 == 0 ? h : -h);
        ok[k] = p_.residuals(zz.data(), (k % 2 == 0 ? rp : rm)[k / 2].data());
      }
    };
    const unsigned t = threads_ ? threads_ : std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (unsigned i = 1; i < t; ++i) pool.emplace_back(worker);
    worker();
    for (auto& th : pool) th.join();
    for (char c : ok)
      if (!c) return false;
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = 0; j < n; ++j) jacobians[0][i * n + j] = (rp[j][i] - rm[j][i]) / (2 * h);
    return true;
  }

 private:
  const Problem& p_;
  unsigned threads_;
};

}  // namespace

RefinementResult refine_coefficients(const Vehicle& v, const CoefficientSet& prior,
                                     const std::vector<RefinementTarget>& targets, const RefinementOptions& o) {
  std::string err;
  if (!o.IsValid(&err)) throw std::invalid_argument("refinement options: " + err);
  if (targets.empty()) throw std::invalid_argument("refinement needs at least one target trajectory");
  Problem P{v, prior, targets, o, {}, {}, {}, {}, {}, {}, {}};
  for (const auto& t : o.terms) {
    const std::size_t i = *term_index(t);
    P.idx.push_back(i);
    const double c = prior.entries[i] ? prior.entries[i]->value : 0.0;
    double s = prior.entries[i] && prior.entries[i]->std_error ? *prior.entries[i]->std_error : 0.0;
    if (!(s > 0)) s = o.prior_relative_width * std::max(std::abs(c), 1e-5);
    P.c0.push_back(c);
    P.s0.push_back(s);
  }
  const double deg = 3.14159265358979323846 / 180;
  const double wp = 1.0 / o.position_error_L, wa = 1.0 / (o.heading_error_deg * deg), wv = 1.0 / o.velocity_error;
  const double weights[channels] = {wp, wp, wp, wa, wv, wv, wv, wv, wa};
  std::copy(weights, weights + channels, P.w);
  const double L = v.reference_length;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const auto& s = targets[k].trajectory.samples;
    const double te = targets[k].manoeuvre.execute_time;
    const auto s0 = interpolate(s, te);
    P.p0.push_back(s0.p_N);
    P.U0.push_back(targets[k].manoeuvre.initial_speed);
    for (double t = te + o.sample_interval; t <= std::min(s.back().t, targets[k].manoeuvre.duration) + 1e-9;
         t += o.sample_interval) {
      Problem::Obs ob;
      ob.target = k;
      ob.t = t;
      observe(interpolate(s, t), s0.p_N, L, P.U0.back(), ob.y);
      P.obs.push_back(ob);
    }
  }
  std::vector<double> z(P.idx.size(), 0.0);
  ceres::Problem problem;
  problem.AddResidualBlock(new TrajectoryCost(P, o.threads), nullptr, z.data());
  ceres::Solver::Options so;
  so.max_num_iterations = o.max_iterations;
  so.linear_solver_type = ceres::DENSE_QR;
  so.function_tolerance = 1e-7;   // the misfit and the prior are O(1) per residual
  so.parameter_tolerance = 1e-6;  // in prior standard deviations
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);

  RefinementResult res;
  res.converged = sum.termination_type == ceres::CONVERGENCE;
  res.message = sum.BriefReport();
  res.iterations = static_cast<int>(sum.iterations.size());
  res.initial_cost = sum.initial_cost;
  res.final_cost = sum.final_cost;
  const double m_traj = static_cast<double>(P.obs.size() * channels);
  // trajectory part of the misfit before and after
  std::vector<double> r(P.n_res());
  std::vector<double> zero(P.idx.size(), 0.0);
  auto traj_rms = [&](const std::vector<double>& zz) {
    if (!P.residuals(zz.data(), r.data())) return std::nan("");
    double ss = 0;
    for (std::size_t i = 0; i < P.obs.size() * channels; ++i) ss += r[i] * r[i];
    return std::sqrt(ss / m_traj);
  };
  res.initial_rms = traj_rms(zero);
  res.final_rms = traj_rms(z);
  // posterior covariance from the Gauss-Newton matrix at the solution
  Eigen::MatrixXd J(static_cast<Eigen::Index>(P.n_res()), static_cast<Eigen::Index>(P.idx.size()));
  {
    std::vector<double> jac(P.n_res() * P.idx.size());
    double* jp[1] = {jac.data()};
    const double* pp[1] = {z.data()};
    TrajectoryCost(P, o.threads).Evaluate(pp, r.data(), jp);
    for (Eigen::Index i = 0; i < J.rows(); ++i)
      for (Eigen::Index j = 0; j < J.cols(); ++j) J(i, j) = jac[i * J.cols() + j];
  }
  const Eigen::MatrixXd cov_z = (J.transpose() * J).inverse();
  res.refined = P.set_for(z.data());
  for (std::size_t j = 0; j < P.idx.size(); ++j) {
    RefinedTerm t;
    t.name = std::string(hydrodynamic_terms()[P.idx[j]].name);
    t.prior = P.c0[j];
    t.prior_std_error = P.s0[j];
    t.refined = P.c0[j] + P.s0[j] * z[j];
    t.posterior_std_error = P.s0[j] * std::sqrt(cov_z(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)));
    auto& e = *res.refined.entries[P.idx[j]];
    e.std_error = t.posterior_std_error;
    e.source = "refined by output-error fit to free-running trajectories (prior: " +
               (e.source.empty() ? std::string("captive fit") : e.source) + ")";
    res.terms.push_back(t);
  }
  res.refined.provenance["refinement"] = {{"targets", targets.size()}, {"terms", o.terms},
                                          {"ceres", res.message}, {"initial_rms", res.initial_rms},
                                          {"final_rms", res.final_rms}};
  return res;
}

}  // namespace freerun::rom
