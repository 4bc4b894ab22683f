// Monte Carlo over the coefficient covariance: reproducible with a seed, bands that hold
// the nominal run, and a spread that matches first-order propagation of the standard
// error through the fast model's own sensitivity.
#include "rom/monte_carlo.hpp"

#include <gtest/gtest.h>

#include "rom/sensitivity.hpp"

using namespace freerun;
using namespace freerun::rom;

namespace {
std::string src(const std::string& p) { return std::string(FREERUN_SOURCE_DIR) + "/" + p; }
}

TEST(MonteCarlo, SpreadMatchesLinearPropagationAndIsReproducible) {
  const Vehicle v = load_vehicle(src("cases/bb2/vehicle.json"));
  CoefficientSet c = load_coefficients(src("cases/bb2/coefficients-provisional.json"));
  auto j = load_json_file(src("cases/bb2/manoeuvres/turn-port-20.json"));
  j["duration_s"] = 60.0;
  Diagnostics d;
  const Manoeuvre m = parse_manoeuvre(j, "turn", d);
  // one uncertain coefficient: N'r with a 5 % standard error
  const auto i = *term_index("Nr");
  c.entries[i]->std_error = 0.05 * std::abs(c.entries[i]->value);
  MonteCarloSettings mc;
  mc.samples = 120;
  mc.seed = 7;
  const auto a = monte_carlo(v, c, m, SimulationSettings{}, mc);
  const auto b = monte_carlo(v, c, m, SimulationSettings{}, mc);
  ASSERT_EQ(a.failed, 0);
  EXPECT_EQ(a.metric_statistics.dump(), b.metric_statistics.dump());
  const auto sens = metric_sensitivity(v, c, m, SimulationSettings{}, {"tactical_diameter_L"});
  // sensitivity is the change for +10 % of the coefficient; the standard error is 5 %
  const double linear_std = std::abs(sens["tactical_diameter_L"]["Nr"].get<double>()) * 0.5;
  const double mc_std = a.metric_statistics["tactical_diameter_L"]["std"].get<double>();
  EXPECT_NEAR(mc_std / linear_std, 1.0, 0.2) << mc_std << " vs " << linear_std;
  // the band holds the nominal trajectory
  const auto& nom = a.nominal.trajectory.samples;
  for (std::size_t k = 0; k < nom.size(); k += 10) {
    EXPECT_LE(a.band_low[k].p_N.y(), nom[k].p_N.y() + 1e-9);
    EXPECT_GE(a.band_high[k].p_N.y(), nom[k].p_N.y() - 1e-9);
  }
}

TEST(MonteCarlo, CovarianceFromCorrelation) {
  CoefficientSet c;
  c.set("Yv", -0.05);
  c.set("Nv", -0.02);
  c.entries[*term_index("Yv")]->std_error = 0.002;
  c.entries[*term_index("Nv")]->std_error = 0.001;
  c.provenance["correlation"] = {{"terms", {"Nv", "Yv"}}, {"matrix", {{1.0, 0.5}, {0.5, 1.0}}}};
  std::vector<std::size_t> terms;
  const auto cov = coefficient_covariance(c, &terms);
  ASSERT_EQ(terms.size(), 2u);
  EXPECT_NEAR(cov(0, 1), 0.5 * 0.002 * 0.001, 1e-15);
  EXPECT_NEAR(cov(0, 0), 0.002 * 0.002, 1e-15);
}
