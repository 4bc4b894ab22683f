#include "rom/monte_carlo.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <map>
#include <cmath>
#include <random>
#include <thread>

namespace freerun::rom {

bool MonteCarloSettings::IsValid(std::string* error) const {
  if (samples < 10) {
    if (error) *error = "at least 10 samples";
    return false;
  }
  if (!(coverage > 0 && coverage < 1)) {
    if (error) *error = "a coverage in (0, 1)";
    return false;
  }
  return true;
}

Eigen::MatrixXd coefficient_covariance(const CoefficientSet& c, std::vector<std::size_t>* terms_out) {
  std::vector<std::size_t> terms;
  for (std::size_t i = 0; i < c.entries.size(); ++i)
    if (c.entries[i] && c.entries[i]->std_error && *c.entries[i]->std_error > 0) terms.push_back(i);
  const auto n = static_cast<Eigen::Index>(terms.size());
  Eigen::MatrixXd corr = Eigen::MatrixXd::Identity(n, n);
  if (c.provenance.is_object() && c.provenance.contains("correlation")) {
    const auto& cj = c.provenance["correlation"];
    const auto names = cj.value("terms", std::vector<std::string>());
    const auto& M = cj["matrix"];
    std::vector<int> pos(names.size(), -1);
    for (std::size_t a = 0; a < names.size(); ++a)
      for (std::size_t k = 0; k < terms.size(); ++k)
        if (hydrodynamic_terms()[terms[k]].name == names[a]) pos[a] = static_cast<int>(k);
    for (std::size_t a = 0; a < names.size(); ++a)
      for (std::size_t b = 0; b < names.size(); ++b)
        if (pos[a] >= 0 && pos[b] >= 0 && a != b) corr(pos[a], pos[b]) = M[a][b].get<double>();
  }
  Eigen::MatrixXd cov(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      cov(i, j) = corr(i, j) * *c.entries[terms[i]]->std_error * *c.entries[terms[j]]->std_error;
  if (terms_out) *terms_out = terms;
  return cov;
}

namespace {
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  const double f = pos - i;
  return i + 1 < v.size() ? (1 - f) * v[i] + f * v[i + 1] : v[i];
}

// The channels of a sample that the bands cover, as a flat vector.
constexpr int channels = 3 + 3 + 6 + 2 + 2;
void flatten(const TrajectorySample& s, double* x) {
  int k = 0;
  for (int i = 0; i < 3; ++i) x[k++] = s.p_N(i);
  x[k++] = s.euler.phi, x[k++] = s.euler.theta, x[k++] = s.euler.psi;
  for (int i = 0; i < 6; ++i) x[k++] = s.nu(i);
  x[k++] = s.actual.delta_r, x[k++] = s.actual.delta_s;
  x[k++] = s.rps, x[k++] = s.thrust;
}
TrajectorySample unflatten(const TrajectorySample& like, const double* x) {
  TrajectorySample s = like;
  int k = 0;
  for (int i = 0; i < 3; ++i) s.p_N(i) = x[k++];
  s.euler.phi = x[k++], s.euler.theta = x[k++], s.euler.psi = x[k++];
  for (int i = 0; i < 6; ++i) s.nu(i) = x[k++];
  s.actual.delta_r = x[k++], s.actual.delta_s = x[k++];
  s.rps = x[k++], s.thrust = x[k++];
  return s;
}
}  // namespace

MonteCarloResult monte_carlo(const Vehicle& v, const CoefficientSet& c, const Manoeuvre& m,
                             const SimulationSettings& s, const MonteCarloSettings& mc) {
  std::string err;
  if (!mc.IsValid(&err)) throw std::invalid_argument("Monte Carlo settings: " + err);
  MonteCarloResult out;
  out.nominal = simulate(v, c, m, s);
  std::vector<std::size_t> terms;
  const Eigen::MatrixXd cov = coefficient_covariance(c, &terms);
  // a square root of the covariance that also works when it is only semi-definite
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(cov);
  const Eigen::MatrixXd root = es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  std::mt19937_64 rng(mc.seed);
  std::normal_distribution<double> normal;
  std::vector<CoefficientSet> sets(mc.samples, c);
  for (auto& k : sets) {
    Eigen::VectorXd z(static_cast<Eigen::Index>(terms.size()));
    for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = normal(rng);
    const Eigen::VectorXd d = root * z;
    for (std::size_t i = 0; i < terms.size(); ++i) k.entries[terms[i]]->value += d(static_cast<Eigen::Index>(i));
  }
  std::vector<SimulationResult> runs(sets.size());
  unsigned threads = mc.threads ? mc.threads : std::max(1u, std::thread::hardware_concurrency());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < sets.size(); i = next++) runs[i] = simulate(v, sets[i], m, s);
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();

  const double lo = 0.5 * (1 - mc.coverage), hi = 1 - lo;
  std::map<std::string, std::vector<double>> values;
  for (auto& r : runs) {
    const bool ok = r.summary.status == RunStatus::completed;
    out.failed += !ok;
    out.sample_metrics.push_back(ok ? r.metrics : nlohmann::json());
    if (!ok) continue;
    for (auto it = r.metrics.begin(); it != r.metrics.end(); ++it)
      if (it->is_number()) values[it.key()].push_back(it->get<double>());
  }
  for (auto& [k, x] : values) {
    double mean = 0, var = 0;
    for (double a : x) mean += a / x.size();
    for (double a : x) var += (a - mean) * (a - mean) / std::max<std::size_t>(1, x.size() - 1);
    out.metric_intervals[k] = {quantile(x, lo), quantile(x, hi)};
    out.metric_statistics[k] = {{"mean", mean}, {"std", std::sqrt(var)}, {"low", quantile(x, lo)},
                                {"high", quantile(x, hi)}, {"n", x.size()}};
  }
  // pointwise bands on the nominal's output times (every run has the same times)
  const auto& nom = out.nominal.trajectory.samples;
  std::vector<double> col;
  out.band_low.resize(nom.size());
  out.band_high.resize(nom.size());
  for (std::size_t i = 0; i < nom.size(); ++i) {
    double lo_x[channels], hi_x[channels];
    for (int ch = 0; ch < channels; ++ch) {
      col.clear();
      for (const auto& r : runs) {
        if (r.summary.status != RunStatus::completed || r.trajectory.samples.size() <= i) continue;
        double x[channels];
        flatten(r.trajectory.samples[i], x);
        col.push_back(x[ch]);
      }
      lo_x[ch] = quantile(col, lo);
      hi_x[ch] = quantile(col, hi);
    }
    out.band_low[i] = unflatten(nom[i], lo_x);
    out.band_high[i] = unflatten(nom[i], hi_x);
  }
  return out;
}

}  // namespace freerun::rom
