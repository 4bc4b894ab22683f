#include "identification/fit_report.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <iomanip>
#include <sstream>

#include "freerun/version.hpp"
#include "identification/term_selection.hpp"

namespace freerun::identification {
namespace {

std::string num(double v, int precision = 4) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

std::string pct(double part, double whole) {
  if (!(whole > 0)) return "-";
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << 100.0 * part / whole << " %";
  return s.str();
}

}  // namespace

std::string fit_report_markdown(const ReportInputs& in) {
  const auto& fit = *in.fit;
  const auto& records = *in.records;
  const auto table = hydrodynamic_terms();
  std::ostringstream md;
  md << "# Coefficient identification report\n\n";
  md << "freerun " << version() << (in.command.empty() ? "" : ", `" + in.command + "`") << "\n\n";
  std::map<std::string, int> types;
  for (const auto& r : records) ++types[std::string(test_type_name(r.run.type))];
  md << "| | |\n|---|---|\n";
  md << "| vehicle | " << (records.empty() ? "" : records.front().vehicle) << " (" << in.vehicle_file << ") |\n";
  md << "| reference length | " << (records.empty() ? 0.0 : records.front().reference_length) << " m |\n";
  md << "| records | " << records.size() << ": ";
  bool first = true;
  for (const auto& [t, n] : types) md << (first ? "" : ", ") << n << " " << t, first = false;
  md << " |\n";
  md << "| samples fitted | " << fit.samples << " (x 6 axes) |\n";
  md << "| status | **" << fit_status_name(fit.status) << "**: " << fit.message << " |\n";
  if (!fit.ceres_report.empty()) md << "| Ceres | " << fit.ceres_report << " |\n";
  md << "| time | " << num(fit.total_seconds, 3) << " s (Ceres solve " << num(fit.solve_seconds, 3)
     << " s, covariance " << num(fit.covariance_seconds, 3) << " s) |\n";
  if (!in.coefficients_file.empty()) md << "| coefficients | `" << in.coefficients_file << "` |\n";
  md << "\n";

  md << "## Method\n\n"
        "Least squares (Ceres) over all records jointly on the prime forces X'..N' of the Gertler & Hagen "
        "system, each record non-dimensionalised with its own speed, the regressors those of freerun's term "
        "table. ";
  if (fit.reweight_passes > 0)
    md << "Residuals of each record and axis are weighted by the inverse of their noise level, "
          "re-estimated from the residuals (feasible generalised least squares, "
       << fit.reweight_passes << " passes after a first weighted by the force level). ";
  else
    md << "Residuals of each record and axis are weighted by the inverse of the RMS of that record's force on "
          "that axis, and not re-estimated (`--reweight-passes 0`): a relative-error fit. ";
  md << "Standard errors: "
        "`ceres::Covariance` of the weighted problem, scaled by the residual variance of each axis "
        "(weighted residual variance: ";
  for (int a = 0; a < 6; ++a) md << (a ? ", " : "") << axis_names[a] << " " << num(fit.residual_variance[a], 3);
  md << "). Terms: every term some record excites (the opt-in stall terms only when named), plus the core "
        "linear derivatives, plus `--add-term`, minus `--drop-term`.\n\n";

  md << "## Identifiability\n\n";
  if (fit.issues.empty() && fit.warnings.empty()) md << "Every term of the structure is excited and separable.\n";
  for (const auto& i : fit.issues) md << "- **" << i.message << "**\n";
  for (const auto& w : fit.warnings) md << "- " << w << "\n";
  {
    std::set<std::size_t> in_fit;
    for (const auto& e : fit.estimates) in_fit.insert(e.term);
    for (auto j : fit.from_base) in_fit.insert(j);
    for (const auto& i : fit.issues)
      for (auto j : i.terms) in_fit.insert(j);
    std::string rest, opt_in;
    for (std::size_t j = 0; j < table.size(); ++j) {
      if (in_fit.count(j)) continue;
      std::string& list = table[j].opt_in ? opt_in : rest;
      list += (list.empty() ? "" : ", ") + prime_name(table[j]);
    }
    if (!rest.empty())
      md << "\nTerms of the table that no record excites (not fitted; absent from the output unless a base set "
            "gives them): "
         << rest << ".\n";
    if (!opt_in.empty())
      md << "\nOpt-in terms not named by `--add-term` (not fitted, absent from the output): " << opt_in << ".\n";
  }
  md << "\n";

  // harmonic route by term, for the coefficient table
  std::map<std::size_t, const RouteComparison*> by_term;
  if (in.comparison && in.harmonic)
    for (std::size_t i = 0; i < in.comparison->size(); ++i) {
      // comparisons follow the estimates they come from, in order, skipping unfitted ones
      for (const auto& e : in.harmonic->estimates)
        if (e.label == (*in.comparison)[i].label && e.combination.size() == 1)
          by_term[e.combination.front().first] = &(*in.comparison)[i];
    }

  if (!fit.estimates.empty()) {
    md << "## Coefficients (prime)\n\n";
    md << "| term | regressor | value | std error | rel. SE | harmonic route | records |\n";
    md << "|---|---|---:|---:|---:|---|---:|\n";
    for (const auto& e : fit.estimates) {
      const auto& t = table[e.term];
      md << "| " << prime_name(t) << " | " << t.regressor_text() << " | " << num(e.value, 6) << " | "
         << num(e.std_error, 3) << " | " << (e.value != 0 ? pct(e.std_error, std::abs(e.value)) : "-") << " | ";
      if (auto it = by_term.find(e.term); it != by_term.end())
        md << num(it->second->harmonic, 6) << " +- " << num(it->second->harmonic_se, 2)
           << (it->second->agree ? "" : " **DISAGREES**");
      md << " | " << e.records.size() << " |\n";
    }
    for (auto j : fit.from_base)
      md << "| " << prime_name(table[j]) << " | " << table[j].regressor_text()
         << " | (base set) | | | | 0 |\n";
    md << "\n";

    // strongest correlations
    std::vector<std::tuple<double, std::size_t, std::size_t>> rho;
    for (Eigen::Index i = 0; i < fit.correlation.rows(); ++i)
      for (Eigen::Index j = i + 1; j < fit.correlation.cols(); ++j)
        if (std::abs(fit.correlation(i, j)) > 0.9)
          rho.emplace_back(std::abs(fit.correlation(i, j)), static_cast<std::size_t>(i), static_cast<std::size_t>(j));
    std::sort(rho.rbegin(), rho.rend());
    md << "## Correlations above 0.9\n\n";
    if (rho.empty()) md << "None.\n";
    for (std::size_t n = 0; n < std::min<std::size_t>(rho.size(), 20); ++n) {
      const auto [r, i, j] = rho[n];
      md << "- " << prime_name(table[fit.estimates[i].term]) << " / " << prime_name(table[fit.estimates[j].term])
         << ": " << num(fit.correlation(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)), 4) << "\n";
    }
    md << "\n";
  }

  if (in.comparison && in.harmonic) {
    md << "## Harmonic analysis of the PMM runs beside the time-domain fit\n\n";
    md << "First-harmonic in-phase and quadrature components of each PMM run, classical reduction "
          "(identification/harmonic_analysis.hpp). Tolerance: 2 sqrt(SE_h^2 + SE_t^2) + 1e-4 |value| + 1e-9.\n\n";
    if (in.comparison->empty()) md << "No PMM runs.\n";
    else {
      md << "| quantity | harmonic | SE | time domain | SE | difference | tolerance | |\n";
      md << "|---|---:|---:|---:|---:|---:|---:|---|\n";
      for (const auto& c : *in.comparison)
        md << "| " << c.label << " | " << num(c.harmonic, 6) << " | " << num(c.harmonic_se, 2) << " | "
           << num(c.time_domain, 6) << " | " << num(c.time_domain_se, 2) << " | " << num(c.difference, 2)
           << " | " << num(c.tolerance, 2) << " | " << (c.agree ? "agree" : "**DISAGREE**") << " |\n";
    }
    for (const auto& n : in.harmonic->notes) md << "\n- " << n;
    md << "\n\n";
  }

  if (!fit.residuals.empty()) {
    md << "## Residuals per record\n\n";
    md << "Residual RMS in N (forces) and N m (moments), and as a fraction of the record's RMS force on "
          "that axis.\n\n";
    md << "| record | test | samples |";
    for (int a = 0; a < 6; ++a) md << " " << axis_names[a] << " |";
    md << "\n|---|---|---:|";
    for (int a = 0; a < 6; ++a) md << "---:|";
    md << "\n";
    for (const auto& r : fit.residuals) {
      md << "| " << r.record << " | " << test_type_name(r.type) << " | " << r.samples << " |";
      for (int a = 0; a < 6; ++a) md << " " << num(r.rms_si[a], 3) << " (" << pct(r.rms_si[a], r.force_rms_si[a]) << ") |";
      md << "\n";
    }
    md << "\n";
  }
  if (!in.svg_file.empty()) md << "## Measured and fitted forces\n\n![measured and fitted prime forces, residuals](" << in.svg_file << ")\n";
  return md.str();
}

std::string residual_plot_svg(const FitResult& fit, const std::vector<CaptiveRecord>& records) {
  const double W = 1100, left = 70, right = 20, ph = 130, rh = 60, gap = 34, top = 30;
  const double width = W - left - right;
  std::size_t total = 0;
  for (const auto& s : fit.series) total += s.t.size();
  const std::size_t stride = std::max<std::size_t>(1, total / 1500);
  std::ostringstream svg;
  svg << std::fixed << std::setprecision(1);
  const double H = top + 6 * (ph + rh + gap) + 10;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
      << "' font-family='sans-serif' font-size='11'>\n<rect width='100%' height='100%' fill='white'/>\n";
  svg << "<text x='" << left << "' y='18' font-size='13'>Measured (grey) and fitted (blue) prime forces; residuals (red) "
      << "below each, on their own scale. Records side by side in sample order.</text>\n";
  for (int a = 0; a < 6; ++a) {
    const double y0 = top + a * (ph + rh + gap);
    double lo = 0, hi = 0, rmax = 0;
    for (const auto& s : fit.series)
      for (std::size_t i = 0; i < s.t.size(); ++i) {
        lo = std::min({lo, s.measured[a][i], s.fitted[a][i]});
        hi = std::max({hi, s.measured[a][i], s.fitted[a][i]});
        rmax = std::max(rmax, std::abs(s.measured[a][i] - s.fitted[a][i]));
      }
    if (hi - lo <= 0) hi = lo + 1;
    if (rmax <= 0) rmax = 1;
    auto X = [&](double idx) { return left + width * idx / static_cast<double>(std::max<std::size_t>(1, total)); };
    auto Y = [&](double v) { return y0 + ph * (1 - (v - lo) / (hi - lo)); };
    auto R = [&](double v) { return y0 + ph + 8 + (rh - 8) * 0.5 * (1 - v / rmax); };
    svg << "<rect x='" << left << "' y='" << y0 << "' width='" << width << "' height='" << ph
        << "' fill='none' stroke='#888'/>\n";
    svg << "<rect x='" << left << "' y='" << y0 + ph + 8 << "' width='" << width << "' height='" << rh - 8
        << "' fill='none' stroke='#888'/>\n";
    svg << "<text x='8' y='" << y0 + ph / 2 << "' font-size='13'>" << axis_names[a] << "'</text>\n";
    svg << "<text x='" << left - 4 << "' y='" << y0 + 10 << "' text-anchor='end'>" << num(hi, 3) << "</text>\n";
    svg << "<text x='" << left - 4 << "' y='" << y0 + ph << "' text-anchor='end'>" << num(lo, 3) << "</text>\n";
    svg << "<text x='" << left - 4 << "' y='" << y0 + ph + 18 << "' text-anchor='end' fill='#c00'>+" << num(rmax, 2)
        << "</text>\n";
    std::ostringstream pm, pf, pr, sep;
    for (auto* o : {&pm, &pf, &pr, &sep}) *o << std::fixed << std::setprecision(1);
    std::size_t base = 0;
    for (std::size_t k = 0; k < fit.series.size(); ++k) {
      const auto& s = fit.series[k];
      if (k) sep << "M" << X(static_cast<double>(base)) << " " << y0 << "V" << y0 + ph + rh;
      bool start = true;
      for (std::size_t i = 0; i < s.t.size(); i += stride) {
        const double x = X(static_cast<double>(base + i));
        const char* c = start ? "M" : "L";
        pm << c << x << " " << Y(s.measured[a][i]);
        pf << c << x << " " << Y(s.fitted[a][i]);
        pr << c << x << " " << R(s.measured[a][i] - s.fitted[a][i]);
        start = false;
      }
      base += s.t.size();
    }
    svg << "<path d='" << sep.str() << "' stroke='#ddd' stroke-width='0.5' fill='none'/>\n";
    svg << "<path d='" << pm.str() << "' stroke='#999' stroke-width='1.2' fill='none'/>\n";
    svg << "<path d='" << pf.str() << "' stroke='#1f5fbf' stroke-width='0.7' fill='none'/>\n";
    svg << "<path d='" << pr.str() << "' stroke='#c00' stroke-width='0.6' fill='none'/>\n";
  }
  (void)records;
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace freerun::identification
