// Harmonic analysis of PMM runs: exact first harmonics, the classical reduction against
// the time-domain fit, disagreement flagged.
#include "identification/harmonic_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "test_support.hpp"

namespace freerun::identification {
namespace {

using testing::bb2_programme;
using testing::bb2_truth;
using testing::virtual_records;

constexpr double pi = 3.14159265358979323846;

TEST(HarmonicAnalysis, FitRecoversATrigonometricPolynomialExactly) {
  const double w = 2 * pi * 0.3;
  std::vector<double> t, y;
  for (int i = 0; i < 3 * 40; ++i) {  // three periods, 40 samples each, starting off-phase
    const double ti = 1.7 + i * (1 / 0.3) / 40;
    t.push_back(ti);
    y.push_back(0.5 + 2 * std::cos(w * ti) - 3 * std::sin(w * ti) + 0.7 * std::cos(3 * w * ti) +
                0.2 * std::sin(5 * w * ti));
  }
  const auto f = harmonic_fit(t, y, w);
  EXPECT_NEAR(f.mean, 0.5, 1e-12);
  EXPECT_NEAR(f.in_phase, 2.0, 1e-12);
  EXPECT_NEAR(f.quadrature, -3.0, 1e-12);
  EXPECT_EQ(f.cycles, 3.0);
  EXPECT_LT(f.noise_sigma, 1e-12);
  // the first harmonic of cos|cos| is 8/(3 pi): the identity the reduction of the x|x|
  // terms rests on
  std::vector<double> z;
  for (double ti : t) z.push_back(std::cos(w * ti) * std::abs(std::cos(w * ti)));
  std::vector<double> tt, zz;
  for (int i = 0; i < 2000; ++i) {  // fine sampling: aliasing of the 1/k^3 tail below 1e-9
    tt.push_back(i * (1 / 0.3) / 1000);
    zz.push_back(std::cos(w * tt.back()) * std::abs(std::cos(w * tt.back())));
  }
  EXPECT_NEAR(harmonic_fit(tt, zz, w).in_phase, 8 / (3 * pi), 1e-8);
  EXPECT_THROW(harmonic_fit(std::span(t).first(30), std::span(y).first(30), w), std::invalid_argument);
}

TEST(HarmonicAnalysis, AgreesWithTheTimeDomainFitOnNoiseFreePmmData) {
  const auto records = virtual_records(bb2_programme(50.0));
  const auto fit = fit_coefficients(records);
  ASSERT_TRUE(fit.ok()) << fit.message;
  const auto h = harmonic_route(records);
  const auto cmp = compare_routes(h, fit);
  ASSERT_EQ(cmp.size(), h.estimates.size());
  // Y, K, N for sway (9 quantities), yaw (8: no K'r|r|) and roll (8: no N'p|p|); Z, M for
  // heave and pitch (6 each); X'udot and X'u|u| from surge
  EXPECT_EQ(cmp.size(), 39u);
  const auto truth = bb2_truth().values();
  double worst = 0;
  std::string worst_label;
  for (std::size_t i = 0; i < cmp.size(); ++i) {
    const auto& c = cmp[i];
    const double t = truth[h.estimates[i].combination.front().first];
    EXPECT_TRUE(c.agree) << c.label;
    if (t != 0) {
      const double rel = std::abs(c.difference) / std::abs(c.time_domain);
      if (rel > worst) worst = rel, worst_label = c.label;
      EXPECT_LT(rel, 1e-4) << c.label << ": harmonic " << c.harmonic << ", time domain " << c.time_domain;
    } else {
      // a term absent from the true set: both routes must give (nearly) zero
      EXPECT_LT(std::abs(c.difference), 1e-9) << c.label;
    }
  }
  std::cout << "[noise-free PMM] " << cmp.size() << " quantities; largest relative difference harmonic vs "
            << "time domain " << worst << " (" << worst_label << ")\n";
}

TEST(HarmonicAnalysis, OneAmplitudeGivesTheEquivalentLinearDerivative) {
  // the reduction's amplitude is that of the velocity, v0' = a omega / U: runs at one
  // displacement amplitude but two frequencies still give the straight line, a single run
  // only the equivalent linear derivative Y'v + (8/3pi) v0' Y'v|v|
  const std::string file = testing::source("cases/bb2/programme-standard.json");
  nlohmann::json j = load_json_file(file);
  j["tests"] = nlohmann::json::array(
      {{{"type", "pmm_pure_sway"}, {"speed_mps", 1.19}, {"amplitude_m", 0.2}, {"frequency_Hz", 0.15}}});
  Diagnostics d;
  const auto prog = parse_programme(j, file, d);
  ASSERT_TRUE(d.empty());
  const auto h = harmonic_route(virtual_records(prog));
  const HarmonicEstimate* yv = nullptr;
  for (const auto& e : h.estimates)
    if (e.label.rfind("Y'v + ", 0) == 0) yv = &e;
  ASSERT_NE(yv, nullptr);
  EXPECT_NE(yv->label.find("equivalent linear"), std::string::npos);
  const double x = 8 / (3 * pi) * 0.2 * 2 * pi * 0.15 / 1.19;
  ASSERT_EQ(yv->combination.size(), 2u);
  EXPECT_NEAR(yv->combination[1].second, x, 1e-12);
  EXPECT_NEAR(yv->value, bb2_truth().value("Yv") + x * bb2_truth().value("Yvabsv"), 1e-9);
}

TEST(HarmonicAnalysis, DisagreementIsFlagged) {
  // drop Y'v|v| from the time-domain fit: its Y'v absorbs the cross-flow force of the drift
  // and sway runs, while the harmonic route's straight line through the amplitudes
  // separates them, so the two Y'v disagree
  const auto records = virtual_records(bb2_programme(10.0), 0.02, 11);
  FitOptions o;
  o.drop_terms = {"Yvabsv"};
  const auto fit = fit_coefficients(records, o);
  ASSERT_TRUE(fit.ok()) << fit.message;
  const auto cmp = compare_routes(harmonic_route(records), fit);
  bool flagged = false;
  for (const auto& c : cmp)
    if (c.label == "Y'v") flagged = !c.agree;
  EXPECT_TRUE(flagged);
  // with the full structure the same data agree
  const auto fit2 = fit_coefficients(records);
  std::size_t disagree = 0;
  const auto cmp2 = compare_routes(harmonic_route(records), fit2);
  for (const auto& c : cmp2) disagree += !c.agree;
  EXPECT_LE(disagree, cmp2.size() / 10) << "of " << cmp2.size();
}

}  // namespace
}  // namespace freerun::identification
