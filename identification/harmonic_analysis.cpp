#include "identification/harmonic_analysis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "identification/prime_record.hpp"
#include "identification/term_selection.hpp"

namespace freerun::identification {
namespace {

constexpr double two_pi = 2.0 * 3.14159265358979323846;
const double first_harmonic_of_x_abs_x = 8.0 / (3.0 * 3.14159265358979323846);

struct PmmTerms {
  std::optional<std::size_t> lin, nl, acc;
  double lin_factor = 1.0;  ///< Fc_1 / x0' per unit c_lin (2 for surge's u|u|)
};

bool has_factors(const HydroTerm& t, Factor a, Factor b) {
  return t.n_factors == 2 &&
         ((t.factors[0] == a && t.factors[1] == b) || (t.factors[0] == b && t.factors[1] == a));
}

PmmTerms pmm_terms(int k, Axis axis) {
  PmmTerms out;
  const auto table = hydrodynamic_terms();
  const auto fx = static_cast<Factor>(k);
  const auto facc = static_cast<Factor>(static_cast<int>(Factor::udot) + k);
  const auto fabs = static_cast<Factor>(static_cast<int>(Factor::abs_u) + k);
  for (std::size_t j = 0; j < table.size(); ++j) {
    const auto& t = table[j];
    if (t.axis != axis) continue;
    if (t.n_factors == 1 && t.factors[0] == facc) out.acc = j;
    if (k == 0) {
      if (has_factors(t, Factor::u, Factor::abs_u)) out.lin = j, out.lin_factor = 2.0;
      continue;
    }
    if (has_factors(t, Factor::u, fx)) out.lin = j;
    if ((k <= 2 && has_factors(t, fx, Factor::Vvw)) || (k > 2 && has_factors(t, fx, fabs))) out.nl = j;
  }
  return out;
}

std::string number(double v, int precision = 4) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

struct Point {
  double x, y, var;
  std::string record;
};

/// Weighted mean of y.
void weighted_mean(const std::vector<Point>& pts, double& value, double& se) {
  double vmax = 0;
  for (const auto& p : pts) vmax = std::max(vmax, p.var);
  const double floor = std::max(vmax * 1e-12, 1e-300);
  double sw = 0, swy = 0;
  for (const auto& p : pts) {
    const double w = 1.0 / std::max(p.var, floor);
    sw += w;
    swy += w * p.y;
  }
  value = swy / sw;
  se = vmax > 0 ? std::sqrt(1.0 / sw) : 0.0;
}

/// Weighted straight line y = a + b x: intercept, slope, their standard errors, chi^2.
void weighted_line(const std::vector<Point>& pts, double& a, double& b, double& se_a, double& se_b,
                   double& chi2) {
  double vmax = 0;
  for (const auto& p : pts) vmax = std::max(vmax, p.var);
  const double floor = std::max(vmax * 1e-12, 1e-300);
  Eigen::Matrix2d N = Eigen::Matrix2d::Zero();
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  for (const auto& p : pts) {
    const double w = 1.0 / std::max(p.var, floor);
    N(0, 0) += w;
    N(0, 1) += w * p.x;
    N(1, 1) += w * p.x * p.x;
    r(0) += w * p.y;
    r(1) += w * p.x * p.y;
  }
  N(1, 0) = N(0, 1);
  const Eigen::Matrix2d Ni = N.inverse();
  const Eigen::Vector2d c = Ni * r;
  a = c(0);
  b = c(1);
  se_a = vmax > 0 ? std::sqrt(Ni(0, 0)) : 0.0;
  se_b = vmax > 0 ? std::sqrt(Ni(1, 1)) : 0.0;
  chi2 = 0;
  for (const auto& p : pts) chi2 += std::pow(p.y - a - b * p.x, 2) / std::max(p.var, floor);
}

}  // namespace

HarmonicFit harmonic_fit(std::span<const double> t, std::span<const double> y, double omega,
                         int max_harmonics) {
  const std::size_t n = t.size();
  if (n < 4 || y.size() != n || !(omega > 0))
    throw std::invalid_argument("harmonic_fit: need at least 4 samples and omega > 0");
  const double dt = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
  const double T = two_pi / omega;
  const double t_end = t[n - 1] + dt;
  const double cycles = std::floor((t_end - t[0]) / T + 1e-6);
  if (cycles < 1) throw std::invalid_argument("harmonic_fit: less than one period of data");
  const double start = t_end - cycles * T;
  std::size_t i0 = 0;
  while (i0 < n && t[i0] < start - 0.5 * dt) ++i0;
  const std::size_t m = n - i0;
  const int H = std::clamp(static_cast<int>(std::floor(T / dt / 2.0)) - 1, 1, max_harmonics);
  const int cols = 2 * H + 1;
  if (static_cast<int>(m) <= cols) throw std::invalid_argument("harmonic_fit: too few samples per period");
  Eigen::MatrixXd A(static_cast<Eigen::Index>(m), cols);
  Eigen::VectorXd b(static_cast<Eigen::Index>(m));
  for (std::size_t i = 0; i < m; ++i) {
    const double ti = t[i0 + i];
    const auto r = static_cast<Eigen::Index>(i);
    A(r, 0) = 1.0;
    for (int h = 1; h <= H; ++h) {
      A(r, 2 * h - 1) = std::cos(h * omega * ti);
      A(r, 2 * h) = std::sin(h * omega * ti);
    }
    b(r) = y[i0 + i];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  const Eigen::VectorXd c = qr.solve(b);
  const double rss = (A * c - b).squaredNorm();
  const double s2 = rss / static_cast<double>(static_cast<int>(m) - cols);
  const Eigen::MatrixXd Ni = (A.transpose() * A).inverse();
  HarmonicFit f;
  f.mean = c(0);
  f.in_phase = c(1);
  f.quadrature = c(2);
  f.var_in_phase = s2 * Ni(1, 1);
  f.var_quadrature = s2 * Ni(2, 2);
  f.noise_sigma = std::sqrt(s2);
  f.harmonics = H;
  f.cycles = cycles;
  f.samples = m;
  return f;
}

HarmonicRoute harmonic_route(const std::vector<CaptiveRecord>& records) {
  HarmonicRoute out;
  const auto table = hydrodynamic_terms();
  // channels grouped by (test type, axis)
  std::map<std::pair<int, int>, std::vector<std::size_t>> groups;
  for (const auto& r : records) {
    const int k = pmm_variable(r.run.type);
    if (k < 0) continue;
    const PrimeRecord p = to_prime(r);
    const double U = r.speed, L = r.reference_length, w = r.run.omega();
    const double x0 = r.run.amplitude * w * (k < 3 ? 1.0 / U : L / U);
    for (int a = 0; a < 6; ++a) {
      const PmmTerms terms = pmm_terms(k, static_cast<Axis>(a));
      if (!terms.lin && !terms.acc) continue;
      if (k == 0 && a != 0) continue;  // surge: the X reduction only
      std::vector<double> y(p.size());
      for (std::size_t i = 0; i < p.size(); ++i) y[i] = p.force[i][a];
      PmmChannel ch;
      ch.record = r.name;
      ch.type = r.run.type;
      ch.axis = a;
      ch.amplitude_prime = x0;
      ch.omega_prime = w * L / U;
      try {
        ch.fit = harmonic_fit(p.t, y, w);
      } catch (const std::invalid_argument& e) {
        out.notes.push_back(r.label() + ": " + e.what());
        continue;
      }
      groups[{static_cast<int>(r.run.type), a}].push_back(out.channels.size());
      out.channels.push_back(ch);
    }
  }
  for (const auto& [key, idx] : groups) {
    const auto type = static_cast<TestType>(key.first);
    const int a = key.second;
    const int k = pmm_variable(type);
    const PmmTerms terms = pmm_terms(k, static_cast<Axis>(a));
    std::vector<std::string> recs;
    for (auto i : idx) recs.push_back(out.channels[i].record);
    const std::string tname(test_type_name(type));
    if (terms.acc) {
      std::vector<Point> pts;
      for (auto i : idx) {
        const auto& ch = out.channels[i];
        const double d = ch.amplitude_prime * ch.omega_prime;
        pts.push_back({0.0, -ch.fit.quadrature / d, ch.fit.var_quadrature / (d * d), ch.record});
      }
      HarmonicEstimate e;
      e.combination = {{*terms.acc, 1.0}};
      e.label = prime_name(table[*terms.acc]);
      weighted_mean(pts, e.value, e.std_error);
      e.records = recs;
      e.method = tname + ": quadrature first harmonic, -F's1/(x0' omega'), weighted mean over " +
                 std::to_string(pts.size()) + " runs";
      out.estimates.push_back(e);
    }
    if (terms.lin) {
      std::vector<Point> pts;
      for (auto i : idx) {
        const auto& ch = out.channels[i];
        const double d = ch.amplitude_prime * terms.lin_factor;
        pts.push_back({first_harmonic_of_x_abs_x * ch.amplitude_prime, ch.fit.in_phase / d,
                       ch.fit.var_in_phase / (d * d), ch.record});
      }
      std::vector<double> amps;
      for (const auto& p : pts)
        if (std::none_of(amps.begin(), amps.end(), [&](double x) { return std::abs(x - p.x) <= 1e-9 * std::abs(p.x); }))
          amps.push_back(p.x);
      const std::string lin = prime_name(table[*terms.lin]);
      if (terms.nl && amps.size() >= 2) {
        double c0, c1, s0, s1, chi2;
        weighted_line(pts, c0, c1, s0, s1, chi2);
        HarmonicEstimate el, en;
        el.combination = {{*terms.lin, 1.0}};
        el.label = lin;
        el.value = c0;
        el.std_error = s0;
        el.records = recs;
        el.method = tname + ": in-phase first harmonic F'c1/x0' against (8/3pi) x0' over " +
                    std::to_string(amps.size()) + " amplitudes, intercept";
        en.combination = {{*terms.nl, 1.0}};
        en.label = prime_name(table[*terms.nl]);
        en.value = c1;
        en.std_error = s1;
        en.records = recs;
        en.method = tname + ": the same straight line, slope";
        out.estimates.push_back(el);
        out.estimates.push_back(en);
        const double dof = static_cast<double>(pts.size()) - 2.0;
        if (dof > 0 && chi2 / dof > 4.0 && s0 > 0)
          out.notes.push_back(tname + " " + std::string(axis_names[a]) +
                              ": the runs scatter about the straight line by more than their noise (chi^2/dof = " +
                              number(chi2 / dof) + "): frequency dependence or unmodelled terms");
      } else if (!terms.nl) {
        HarmonicEstimate e;
        e.combination = {{*terms.lin, 1.0}};
        e.label = lin;
        weighted_mean(pts, e.value, e.std_error);
        e.records = recs;
        e.method = tname + ": in-phase first harmonic F'c1/(" + (k == 0 ? "2 " : "") + "x0'), weighted mean over " +
                   std::to_string(pts.size()) + " runs (no x|x| term on this axis)";
        out.estimates.push_back(e);
      } else {
        // one amplitude: only the equivalent linear derivative at that amplitude
        for (double x : amps) {
          std::vector<Point> at;
          for (const auto& p : pts)
            if (std::abs(p.x - x) <= 1e-9 * std::abs(x)) at.push_back(p);
          HarmonicEstimate e;
          e.combination = {{*terms.lin, 1.0}};
          e.label = lin;
          if (terms.nl) {
            e.combination.push_back({*terms.nl, x});
            e.label = lin + " + " + number(x) + " " + prime_name(table[*terms.nl]) +
                      " (equivalent linear at x0' = " + number(x / first_harmonic_of_x_abs_x) + ")";
          }
          weighted_mean(at, e.value, e.std_error);
          e.records.clear();
          for (const auto& p : at) e.records.push_back(p.record);
          e.method = tname + ": in-phase first harmonic F'c1/x0', weighted mean over " +
                     std::to_string(at.size()) + " runs at one amplitude";
          out.estimates.push_back(e);
        }
      }
    }
  }
  return out;
}

std::vector<RouteComparison> compare_routes(const HarmonicRoute& h, const FitResult& fit,
                                            double relative_floor) {
  std::vector<RouteComparison> out;
  std::map<std::size_t, Eigen::Index> index;
  for (std::size_t i = 0; i < fit.estimates.size(); ++i) index[fit.estimates[i].term] = static_cast<Eigen::Index>(i);
  for (const auto& e : h.estimates) {
    bool all = true;
    for (const auto& [term, w] : e.combination) all = all && index.count(term);
    if (!all) continue;
    RouteComparison c;
    c.label = e.label;
    c.harmonic = e.value;
    c.harmonic_se = e.std_error;
    double var = 0.0;
    for (const auto& [ti, wi] : e.combination) {
      c.time_domain += wi * fit.estimates[static_cast<std::size_t>(index[ti])].value;
      for (const auto& [tj, wj] : e.combination)
        if (fit.covariance.size()) var += wi * wj * fit.covariance(index[ti], index[tj]);
    }
    c.time_domain_se = std::sqrt(std::max(0.0, var));
    c.difference = c.harmonic - c.time_domain;
    c.tolerance = 2.0 * std::hypot(c.harmonic_se, c.time_domain_se) + relative_floor * std::abs(c.time_domain) + 1e-9;
    c.agree = std::abs(c.difference) <= c.tolerance;
    out.push_back(c);
  }
  return out;
}

}  // namespace freerun::identification
