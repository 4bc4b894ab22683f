// Hybrid refinement: from a prior set, an output-error fit to one "free-running"
// trajectory (here the fast model flown with a known, different set: the synthetic
// truth) moves the coefficients towards the truth and predicts held-out manoeuvres
// better than the prior.
#include "rom/output_error_fit.hpp"

#include <gtest/gtest.h>

using namespace freerun;
using namespace freerun::rom;

namespace {
std::string src(const std::string& p) { return std::string(FREERUN_SOURCE_DIR) + "/" + p; }
Manoeuvre load(const std::string& f, double duration) {
  auto j = load_json_file(src(f));
  j["duration_s"] = duration;
  Diagnostics d;
  auto m = parse_manoeuvre(j, f, d);
  d.throw_if_any();
  return m;
}
}  // namespace

TEST(OutputErrorFit, RefinementOnOneTurnPredictsHeldOutManoeuvresBetter) {
  const Vehicle v = load_vehicle(src("cases/bb2/vehicle.json"));
  const CoefficientSet prior = load_coefficients(src("cases/bb2/coefficients-provisional.json"));
  CoefficientSet truth = prior;
  truth.entries[*term_index("Nr")]->value *= 1.3;
  truth.entries[*term_index("Ndr")]->value *= 0.8;
  truth.entries[*term_index("Yv")]->value *= 1.15;
  const Manoeuvre turn20 = load("cases/bb2/manoeuvres/turn-port-20.json", 70);
  RefinementTarget t{turn20, simulate(v, truth, turn20).trajectory};
  RefinementOptions o;
  o.terms = {"Yv", "Yr", "Nv", "Nr", "Ndr"};
  o.sample_interval = 1.0;
  const auto r = refine_coefficients(v, prior, {t}, o);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LT(r.final_rms, 0.2 * r.initial_rms) << r.message;
  const double Nr_true = truth.value("Nr"), Nr_prior = prior.value("Nr"), Nr_fit = r.refined.value("Nr");
  EXPECT_LT(std::abs(Nr_fit - Nr_true), std::abs(Nr_prior - Nr_true));
  // held out: the 30 deg turn and the 20/20 zig-zag
  for (const auto& [file, metric, dur] : {std::tuple{"cases/bb2/manoeuvres/turn-port-30.json", "tactical_diameter_L", 70.0},
                                          std::tuple{"cases/bb2/manoeuvres/zigzag-20-20.json", "overshoot1_deg", 60.0}}) {
    const Manoeuvre m = load(file, dur);
    const double x_true = simulate(v, truth, m).metrics[metric].get<double>();
    const double x_prior = simulate(v, prior, m).metrics[metric].get<double>();
    const double x_fit = simulate(v, r.refined, m).metrics[metric].get<double>();
    EXPECT_LT(std::abs(x_fit - x_true), 0.5 * std::abs(x_prior - x_true))
        << metric << ": truth " << x_true << ", prior " << x_prior << ", refined " << x_fit;
  }
  for (const auto& term : r.terms) EXPECT_GT(term.posterior_std_error, 0) << term.name;
}
