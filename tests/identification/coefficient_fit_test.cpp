// The Ceres fit: exact recovery without noise, calibrated uncertainty with noise, turning
// circles from a noisy fit, identifiability failures named with the test that fixes them.
#include "identification/coefficient_fit.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "freerun/manoeuvre.hpp"
#include "freerun/vehicle.hpp"
#include "identification/term_selection.hpp"
#include "rom/simulator.hpp"
#include "test_support.hpp"

namespace freerun::identification {
namespace {

using testing::bb2_programme;
using testing::bb2_truth;
using testing::source;
using testing::virtual_records;

double relative_error(double value, double truth) {
  return truth != 0 ? std::abs(value - truth) / std::abs(truth) : std::abs(value);
}

TEST(CoefficientFit, NoiseFreeStandardProgrammeRecoversEveryExcitedCoefficient) {
  const auto records = virtual_records(bb2_programme(10.0));
  ASSERT_GE(records.size(), 50u);
  const auto fit = fit_coefficients(records);
  ASSERT_TRUE(fit.ok()) << fit.message;
  const auto table = hydrodynamic_terms();
  const auto truth = bb2_truth().values();
  double worst = 0;
  std::string worst_term;
  for (const auto& e : fit.estimates) {
    // terms absent from the true set are zero: there the error is absolute (prime values
    // of the set are 1e-5 .. 1e-1)
    const double err = relative_error(e.value, truth[e.term]);
    if (truth[e.term] != 0 && err > worst) worst = err, worst_term = std::string(table[e.term].name);
    EXPECT_LT(err, truth[e.term] != 0 ? 1e-6 : 1e-10) << table[e.term].name << " fitted " << e.value
                                                      << " true " << truth[e.term];
  }
  // every non-zero term of the true set is fitted, except the four roll couplings that
  // need roll combined with another motion, which no standard test gives
  std::vector<std::string> missing;
  for (std::size_t j = 0; j < table.size(); ++j)
    if (truth[j] != 0 && !fit.estimate(table[j].name)) missing.push_back(std::string(table[j].name));
  EXPECT_EQ(missing, (std::vector<std::string>{"Ywp", "Zvp", "Mrp", "Npq"}));
  std::cout << "[noise-free] " << fit.estimates.size() << " terms fitted from " << records.size()
            << " records, " << fit.samples << " samples; worst relative error of the non-zero true terms "
            << worst << " (" << worst_term << ")\n";
}

TEST(CoefficientFit, SuboffProgrammeIdentifiesEveryCoreTermOfABareHull) {
  // no SUBOFF coefficients exist yet (the CFD will give them): a stand-in set, the BB2 one
  // without its plane terms on SUBOFF's reference length, checks that the programme
  // excites and separates every core term of a hull without planes, with the settling
  // times of its CFD runs cut off
  const auto prog = load_programme(source("cases/suboff/programme-standard.json"));
  CoefficientSet c = bb2_truth();
  c.reference_length = prog.reference_length;
  for (std::size_t j = 0; j < c.entries.size(); ++j)
    if (term_variables(hydrodynamic_terms()[j]) & (var_dr | var_ds | var_db)) c.entries[j].reset();
  const auto records = rom::run_virtual_captive(prog, c);
  const Vehicle v = load_vehicle(source("cases/suboff/vehicle.json"));
  FitOptions o;
  o.planes = plane_set(v.planes);
  EXPECT_FALSE(o.planes.rudder || o.planes.sternplanes || o.planes.sail_planes);
  Diagnostics d;
  for (const auto& r : records) check_record_against_vehicle(r, v, d);
  EXPECT_TRUE(d.empty()) << (d.empty() ? "" : d.items().front().message());
  const auto fit = fit_coefficients(records, o);
  ASSERT_TRUE(fit.ok()) << fit.message;
  const auto truth = c.values();
  for (const auto& e : fit.estimates)
    EXPECT_LT(relative_error(e.value, truth[e.term]), truth[e.term] != 0 ? 1e-6 : 1e-10)
        << hydrodynamic_terms()[e.term].name;
  std::size_t fitted = 0;
  for (const auto& r : records) {
    fitted += r.samples.size() - r.first_fitted();
    ASSERT_GT(r.run.settle, 0.0);
    EXPECT_NEAR(r.samples[r.first_fitted()].t, r.run.settle, 1e-9) << r.name;  // the transient is cut off
    if (is_pmm(r.run.type))  // and whole periods remain
      EXPECT_NEAR((r.samples.size() - r.first_fitted()) * r.run.sample_interval, r.run.cycles * r.run.period(), 1e-9);
  }
  EXPECT_EQ(fit.samples, fitted);
}

TEST(CoefficientFit, JacobianIsTheDerivativeOfTheTermWrench) {
  // the fit hands Ceres the regressors as the Jacobian; they must be exactly the derivative
  // of the term table's wrench, which ceres::Jet differentiates automatically
  const auto records = virtual_records(bb2_programme(10.0, {}), 0.0);
  const auto& rec = records[40];
  const auto prime = to_prime(rec);
  const auto table = hydrodynamic_terms();
  constexpr int N = 4;
  using Jet = ceres::Jet<double, N>;
  const std::size_t probe[N] = {*term_index("Yv"), *term_index("Nrabsr"), *term_index("Xudot"),
                                *term_index("Mwabsw")};
  const auto truth = bb2_truth().values();
  for (std::size_t i = 0; i < prime.size(); i += 7) {
    std::vector<Jet> c(table.size());
    for (std::size_t j = 0; j < table.size(); ++j) c[j] = Jet(truth[j]);
    for (int k = 0; k < N; ++k) c[probe[k]] = Jet(truth[probe[k]], k);
    MotionVariables<Jet> m;
    const auto& x = prime.motion[i];
    m.u = Jet(x.u); m.v = Jet(x.v); m.w = Jet(x.w); m.p = Jet(x.p); m.q = Jet(x.q); m.r = Jet(x.r);
    m.udot = Jet(x.udot); m.vdot = Jet(x.vdot); m.wdot = Jet(x.wdot);
    m.pdot = Jet(x.pdot); m.qdot = Jet(x.qdot); m.rdot = Jet(x.rdot);
    m.dr = Jet(x.dr); m.ds = Jet(x.ds); m.db = Jet(x.db); m.eta = Jet(x.eta);
    const auto tau = term_wrench(c.data(), m);
    const auto f = factor_values(x);
    for (int k = 0; k < N; ++k) {
      const auto& t = table[probe[k]];
      EXPECT_EQ(tau[static_cast<int>(t.axis)].v[k], regressor(t, f)) << t.name;
    }
    // and the record's prime force is the wrench of the true set (the -M_A nu_dot included)
    const auto tau0 = term_wrench(truth.data(), x);
    for (int a = 0; a < 6; ++a)
      EXPECT_NEAR(tau[a].a, prime.force[i][a], 1e-12 * (1 + std::abs(tau0[a])));
  }
}

TEST(CoefficientFit, ProgrammeWithoutRotatingArmOrPureYawNamesNrAndYr) {
  const auto records = virtual_records(bb2_programme(5.0, {"arm", "arm-rudder", "yaw"}));
  const auto fit = fit_coefficients(records);
  ASSERT_EQ(fit.status, FitStatus::not_identifiable);
  EXPECT_TRUE(fit.estimates.empty());
  const IdentifiabilityIssue* yaw = nullptr;
  for (const auto& i : fit.issues)
    if (i.message.find("N'r ") != std::string::npos) yaw = &i;
  ASSERT_NE(yaw, nullptr) << fit.message;
  EXPECT_NE(yaw->message.find("Y'r"), std::string::npos);
  EXPECT_NE(yaw->message.find("not excited"), std::string::npos);
  EXPECT_NE(yaw->message.find("rotating-arm or PMM pure-yaw test"), std::string::npos);
  EXPECT_NE(fit.message.find("Y'rdot, K'rdot and N'rdot are not excited by any record: add a PMM pure-yaw test"),
            std::string::npos)
      << fit.message;
  std::cout << "[no arm, no yaw] " << fit.message << "\n";
}

TEST(CoefficientFit, CollinearTermsAreNamedWithTheTestThatSeparatesThem) {
  // one rotating-arm rate and no pure yaw: u r and r |r| are constant in the only record
  // that has r, so Y'r and Y'r|r| (and N'r, N'r|r|) cannot be told apart
  const std::string file = source("cases/bb2/programme-standard.json");
  nlohmann::json j = load_json_file(file);
  j["sample_rate_Hz"] = 5.0;
  nlohmann::json tests = nlohmann::json::array();
  for (auto t : j["tests"]) {
    const std::string name = t["name"];
    if (name == "yaw" || name == "arm-rudder") continue;
    if (name == "arm") {
      t["r_prime"] = 0.3;
      t.erase("drift_deg");
    }
    tests.push_back(t);
  }
  j["tests"] = tests;
  Diagnostics d;
  const auto prog = parse_programme(j, file, d);
  ASSERT_TRUE(d.empty());
  FitOptions o;
  o.drop_terms = {"Yrdot", "Krdot", "Nrdot", "Xrr", "Zrr", "Mrr"};
  const auto fit = fit_coefficients(virtual_records(prog), o);
  ASSERT_EQ(fit.status, FitStatus::not_identifiable);
  bool y = false, n = false;
  for (const auto& i : fit.issues) {
    if (i.kind != IdentifiabilityIssue::Kind::collinear) continue;
    const bool col = i.message.find("are collinear") != std::string::npos;
    y = y || (col && i.terms == std::vector<std::size_t>{*term_index("Yrabsr"), *term_index("Yr")} &&
              i.message.find("Y'rabsr and Y'r are collinear") != std::string::npos);
    n = n || (col && i.terms == std::vector<std::size_t>{*term_index("Nrabsr"), *term_index("Nr")} &&
              i.message.find("N'rabsr and N'r are collinear") != std::string::npos);
    EXPECT_NE(i.message.find("rotating-arm or PMM pure-yaw test at more amplitudes"), std::string::npos)
        << i.message;
  }
  EXPECT_TRUE(y && n) << fit.message;
  std::cout << "[one arm rate] " << fit.message << "\n";
}

TEST(CoefficientFit, AddedTermsAreCheckedAndUnknownNamesRejected) {
  const auto records = virtual_records(bb2_programme(5.0));
  FitOptions o;
  o.add_terms = {"Yvw"};
  const auto fit = fit_coefficients(records, o);
  ASSERT_EQ(fit.status, FitStatus::not_identifiable);
  EXPECT_NE(fit.message.find("Y'vw is not excited by any record: add a combined drift and incidence test"),
            std::string::npos)
      << fit.message;
  o.add_terms = {"Yvv_typo"};
  EXPECT_THROW(fit_coefficients(records, o), InputError);
  // a base set fills terms nobody excites instead of failing
  o.add_terms = {"Yvw"};
  CoefficientSet base = bb2_truth();
  base.set("Yvw", 0.001, "test");
  o.base = &base;
  const auto fit2 = fit_coefficients(records, o);
  ASSERT_TRUE(fit2.ok()) << fit2.message;
  ASSERT_EQ(fit2.from_base.size(), 5u);  // Ywp, Yvw, Zvp, Mrp, Npq
  const auto c = fitted_coefficients(fit2, records, o);
  EXPECT_EQ(c.value("Yvw"), 0.001);
  EXPECT_FALSE(c.entries[*term_index("Yvw")]->std_error);
  EXPECT_NE(c.entries[*term_index("Ywp")]->source.find("not identified"), std::string::npos);
}

TEST(CoefficientFit, RecordsOfDifferentVehiclesAreRejected) {
  auto records = virtual_records(bb2_programme(5.0));
  records[3].vehicle = "another boat";
  records[3].file = "records/another.json";
  try {
    fit_coefficients(records);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("records/another.json: /vehicle"), std::string::npos) << e.what();
  }
}

/// 2 % noise, 50 seeded repeats of the standard programme at `rate`: the reported
/// standard errors against the scatter of the estimates, and the coverage of +-2 SE.
void calibration_study(double rate) {
  const auto prog = bb2_programme(rate);
  const auto truth = bb2_truth().values();
  const auto table = hydrodynamic_terms();
  constexpr int repeats = 50;
  std::vector<std::vector<double>> value, se;
  std::vector<std::size_t> terms;
  std::size_t samples = 0;
  for (int k = 0; k < repeats; ++k) {
    const auto fit = fit_coefficients(virtual_records(prog, 0.02, 1000 + k));
    ASSERT_TRUE(fit.ok()) << fit.message;
    if (value.empty()) {
      value.resize(fit.estimates.size());
      se.resize(fit.estimates.size());
      for (const auto& e : fit.estimates) terms.push_back(e.term);
      samples = fit.samples;
    }
    ASSERT_EQ(fit.estimates.size(), value.size());
    for (std::size_t i = 0; i < fit.estimates.size(); ++i) {
      value[i].push_back(fit.estimates[i].value);
      se[i].push_back(fit.estimates[i].std_error);
    }
  }
  double lo = 1e9, hi = 0, inside = 0, total = 0;
  std::string lo_term, hi_term;
  for (std::size_t i = 0; i < value.size(); ++i) {
    double mean = 0, ms_se = 0;
    for (int k = 0; k < repeats; ++k) mean += value[i][k] / repeats, ms_se += se[i][k] * se[i][k] / repeats;
    double var = 0;
    for (int k = 0; k < repeats; ++k) var += std::pow(value[i][k] - mean, 2) / (repeats - 1);
    const double ratio = std::sqrt(var) / std::sqrt(ms_se);  // scatter / reported SE
    if (ratio < lo) lo = ratio, lo_term = std::string(table[terms[i]].name);
    if (ratio > hi) hi = ratio, hi_term = std::string(table[terms[i]].name);
    EXPECT_GT(ratio, 1 / 1.5) << table[terms[i]].name;
    EXPECT_LT(ratio, 1.5) << table[terms[i]].name;
    for (int k = 0; k < repeats; ++k, ++total) inside += std::abs(value[i][k] - truth[terms[i]]) <= 2 * se[i][k];
  }
  const double coverage = inside / total;
  EXPECT_GE(coverage, 0.90);
  std::cout << "[2 % noise, " << repeats << " repeats, " << value.size() << " terms, " << samples
            << " samples] scatter / reported SE from " << lo << " (" << lo_term << ") to " << hi << " ("
            << hi_term << "); " << 100 * coverage << " % of the estimates within 2 SE of the truth\n";
}

TEST(CoefficientFit, StandardErrorsMatchTheScatterOverFiftyNoisyRepeats) { calibration_study(5.0); }

// The same at the programme's own 100 Hz (122 080 samples per repeat, about 30 s): run with
// --gtest_also_run_disabled_tests --gtest_filter='*FullResolution*'.
TEST(CoefficientFit, DISABLED_StandardErrorsMatchTheScatterFullResolution) { calibration_study(100.0); }

TEST(CoefficientFit, TurningCirclesFromANoisyFitMatchTheTrueSet) {
  const Vehicle v = load_vehicle(source("cases/bb2/vehicle.json"));
  const auto records = virtual_records(bb2_programme(10.0), 0.02, 77);
  FitOptions o;
  o.base = &bb2_truth();  // the four roll couplings no test excites: kept at their true values
  o.planes = plane_set(v.planes);
  const auto fit = fit_coefficients(records, o);
  ASSERT_TRUE(fit.ok()) << fit.message;
  const CoefficientSet fitted = fitted_coefficients(fit, records, o);
  double worst = 0;
  for (const char* name : {"turn-port-20", "turn-port-30", "turn-starboard-20"}) {
    const Manoeuvre m = load_manoeuvre(source(std::string("cases/bb2/manoeuvres/") + name + ".json"));
    const auto a = rom::simulate(v, bb2_truth(), m);
    const auto b = rom::simulate(v, fitted, m);
    ASSERT_EQ(a.summary.status, rom::RunStatus::completed);
    ASSERT_EQ(b.summary.status, rom::RunStatus::completed);
    for (const char* k : {"advance_L", "transfer_L", "tactical_diameter_L", "turning_radius_L"}) {
      ASSERT_TRUE(a.metrics[k].is_number() && b.metrics[k].is_number()) << name << " " << k;
      const double x = a.metrics[k], y = b.metrics[k];
      const double d = std::abs(y - x) / std::abs(x);
      worst = std::max(worst, d);
      EXPECT_LT(d, 0.02) << name << " " << k << ": true set " << x << ", fitted " << y;
    }
  }
  std::cout << "[turning circles, 2 % noise] largest metric difference fitted vs true set: " << 100 * worst
            << " %\n";
}

TEST(CoefficientFit, HuberLossResistsOutliers) {
  auto records = virtual_records(bb2_programme(5.0), 0.02, 5);
  // every 50th sample of the drift and sway records carries a spike of 3 times of the record's
  // force level on Y and N (gross errors)
  std::mt19937 rng(3);
  for (auto& r : records) {
    if (r.run.type != TestType::static_drift && r.run.type != TestType::pmm_pure_sway) continue;
    double y2 = 0, n2 = 0;
    for (const auto& s : r.samples) y2 += s.tau(1) * s.tau(1), n2 += s.tau(5) * s.tau(5);
    const double ny = std::sqrt(y2 / static_cast<double>(r.samples.size()));
    const double nn = std::sqrt(n2 / static_cast<double>(r.samples.size()));
    for (std::size_t i = 0; i < r.samples.size(); i += 50) {
      r.samples[i].tau(1) += 3.0 * ny;
      r.samples[i].tau(5) -= 3.0 * nn;
    }
  }
  const auto truth = bb2_truth().values();
  FitOptions plain, huber;
  huber.loss = Loss::huber;
  const auto a = fit_coefficients(records, plain);
  const auto b = fit_coefficients(records, huber);
  ASSERT_TRUE(a.ok() && b.ok());
  const auto table = hydrodynamic_terms();
  double za = 0, zb = 0;
  for (std::size_t i = 0; i < a.estimates.size(); ++i) {
    const auto& ta = a.estimates[i];
    const auto& tb = b.estimates[i];
    ASSERT_EQ(ta.term, tb.term);
    const auto axis = table[ta.term].axis;
    if (axis != Axis::Y && axis != Axis::N) continue;
    za = std::max(za, std::abs(ta.value - truth[ta.term]) / ta.std_error);
    zb = std::max(zb, std::abs(tb.value - truth[tb.term]) / tb.std_error);
  }
  EXPECT_GT(za, 4.0);  // plain least squares is pulled away by the spikes
  EXPECT_LT(zb, 3.0);  // the Huber fit is not, and its standard errors still hold
  for (const char* t : {"Yv", "Yvabsv", "Nv", "Nvabsv"})
    EXPECT_LT(std::abs(b.estimate(t)->value - truth[*term_index(t)]),
              0.2 * std::abs(a.estimate(t)->value - truth[*term_index(t)]))
        << t;
  std::cout << "[outliers] largest |error| / SE on Y and N: least squares " << za << ", Huber " << zb << "\n";
}

// Records the term set cannot follow (model-form error, which CFD records carry far above
// their noise): the rudder sweep's side force and yaw moment soften with the rudder
// angle, as planes that stall do, f = 1 - 0.33 (delta / 30 deg)^2. The feasible-GLS passes
// weight each record by its own residual, so the sweep's records that the linear rudder
// terms miss most lose weight and those it follows decide; without them
// (reweight_passes = 0) every record keeps the weight of its force level, and the misfit is
// shared. Measured by the largest relative N residual over the sweep.
TEST(CoefficientFit, WithoutReweightingAModelFormErrorIsSharedByTheRecords) {
  auto records = virtual_records(bb2_programme(5.0), 0.002, 7);  // 0.2 % noise: no record fits exactly
  constexpr double pi = 3.14159265358979323846;
  int softened = 0;
  for (auto& r : records) {
    if (r.run.type != TestType::plane_sweep || r.name.rfind("rudder", 0) != 0) continue;
    ++softened;
    for (auto& s : r.samples) {
      const double x = s.delta_r / (30 * pi / 180);
      const double f = 1 - 0.33 * x * x;
      s.tau(1) *= f;
      s.tau(5) *= f;
    }
  }
  ASSERT_EQ(softened, 8);
  FitOptions fgls, relative;
  relative.reweight_passes = 0;
  const auto a = fit_coefficients(records, fgls);
  const auto b = fit_coefficients(records, relative);
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_TRUE(b.ok()) << b.message;
  EXPECT_EQ(a.reweight_passes, 2);
  EXPECT_EQ(b.reweight_passes, 0);
  auto worst_sweep_N = [](const FitResult& f) {
    double w = 0;
    for (const auto& rr : f.residuals)
      if (rr.type == TestType::plane_sweep && rr.record.rfind("rudder", 0) == 0)
        w = std::max(w, rr.rms_si[5] / rr.force_rms_si[5]);
    return w;
  };
  const double truth = bb2_truth().values()[*term_index("Ndr")];
  std::cout << "[model-form error] worst relative N residual of the rudder sweep: FGLS " << worst_sweep_N(a)
            << ", relative-error fit " << worst_sweep_N(b) << "; N'dr: FGLS " << a.estimate("Ndr")->value
            << ", relative-error fit " << b.estimate("Ndr")->value << ", small-angle truth " << truth << "\n";
  EXPECT_LT(worst_sweep_N(b), worst_sweep_N(a));
}

// The planes' stall as an opt-in term. Virtual records from a truth whose rudder and
// sternplane forces and moments fall below the linear line as delta^3, a third short at
// 30 deg (Y'dr^3 = -Y'dr / (3 delta_30^2), and so on). The default fit leaves the cubic
// terms out although the plane sweeps excite them, so a fit's standard structure does not
// change when the table grows, and it does not take them from a base set that has them
// (that would count the stall twice beside a linear term fitted without it). Named with
// --add-term, they are fitted, and the fit recovers the truth's linear and cubic plane
// terms, which the linear-only fit cannot (its N'dr absorbs the stall).
TEST(CoefficientFit, TheStallTermsJoinOnlyWhenNamedAndThenRecoverTheTruth) {
  constexpr double pi = 3.14159265358979323846;
  const double d30 = 30 * pi / 180;
  CoefficientSet truth = bb2_truth();
  const std::vector<std::pair<const char*, const char*>> cubic_of = {
      {"Ydrdrdr", "Ydr"}, {"Ndrdrdr", "Ndr"}, {"Zdsdsds", "Zds"}, {"Mdsdsds", "Mds"}};
  for (const auto& [cubic, linear] : cubic_of) {
    ASSERT_FALSE(truth.has(cubic));
    truth.set(cubic, -truth.value(linear) / (3 * d30 * d30), "test truth");
  }
  rom::CaptiveNoise noise;
  noise.fraction = 0.002;
  noise.seed = 11;
  const auto records = rom::run_virtual_captive(bb2_programme(5.0), truth, noise);
  FitOptions standard, from_base, stall;
  from_base.base = &truth;
  for (const auto& [cubic, linear] : cubic_of) stall.add_terms.push_back(cubic);
  const auto a = fit_coefficients(records, standard);
  const auto b = fit_coefficients(records, stall);
  const auto c = fit_coefficients(records, from_base);
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_TRUE(b.ok()) << b.message;
  ASSERT_TRUE(c.ok()) << c.message;
  for (const auto& [cubic, linear] : cubic_of) {
    EXPECT_EQ(a.estimate(cubic), nullptr) << cubic;
    EXPECT_EQ(c.estimate(cubic), nullptr) << cubic;
    const auto idx = *term_index(cubic);
    EXPECT_EQ(std::count(c.from_base.begin(), c.from_base.end(), idx), 0) << cubic << " taken from the base set";
    for (const char* t : {cubic, linear}) {
      ASSERT_NE(b.estimate(t), nullptr) << t;
      const double want = truth.value(t), got = b.estimate(t)->value;
      std::cout << "[stall] " << t << ": truth " << want << ", fit with the stall terms " << got << " +- "
                << b.estimate(t)->std_error << "\n";
      EXPECT_NEAR(got, want, 0.01 * std::abs(want)) << t;
    }
  }
  const double linear_only = a.estimate("Ndr")->value;
  std::cout << "[stall] N'dr of the linear-only fit " << linear_only << "\n";
  // the linear-only fit's N'dr is the secant through the swept angles, not the slope
  EXPECT_GT(std::abs(linear_only - truth.value("Ndr")), 0.05 * std::abs(truth.value("Ndr")));
}

// The records' numerical uncertainty carried into the covariance. Four noise-free straight
// tows at 0.73 to 1.4 m/s give X'u|u| alone, each record the same prime force with the same
// weight, so a relative error u, systematic within a record and independent between records,
// moves the fit by the mean of four such errors: standard error u |X'u|u|| / sqrt(4) to first
// order in u. It grows linearly with u (the same draws twice the size: twice the standard
// error, to second order, since the fit weights each record by its own force level), and
// u = 0 leaves the statistical covariance as it was.
TEST(CoefficientFit, NumericalUncertaintyOfTheRecordsEntersTheStandardErrors) {
  const auto records = virtual_records(bb2_programme(10.0, {"drift", "incidence", "arm", "arm-vertical", "arm-rudder",
                                                            "rudder", "sternplane", "sailplane", "drift-rudder",
                                                            "incidence-sternplane", "incidence-sailplane", "sway", "yaw",
                                                            "heave", "pitch", "roll", "surge"}));
  ASSERT_EQ(records.size(), 4u);
  FitOptions o;
  o.base = &bb2_truth();  // the terms a tow does not excite; those the set lacks dropped
  o.drop_terms = {"Yrdot", "Krdot", "Ypdot", "Npdot", "Zqdot", "Zdb", "Mdb", "Kvdot", "Nvdot", "Mwdot",
                  // the offsets, which no tow separates from one another
                  "Ystar", "Zstar", "Kstar", "Mstar", "Nstar"};
  // no second pass: the re-weighting by each record's residual would add its own
  // nonlinearity (the refits use whatever estimator the fit uses)
  o.reweight_passes = 0;
  FitResult fit = fit_coefficients(records, o);
  ASSERT_TRUE(fit.ok()) << fit.message;
  ASSERT_EQ(fit.estimates.size(), 1u);
  ASSERT_EQ(hydrodynamic_terms()[fit.estimates[0].term].name, "Xuabsu");
  const double value = fit.estimates[0].value, se0 = fit.estimates[0].std_error;
  EXPECT_LT(se0, 1e-9 * std::abs(value));  // noise-free: the statistical part vanishes
  FitResult unchanged = fit;
  EXPECT_TRUE(add_numerical_uncertainty(unchanged, records, o, {0.0, 100, 1}).is_null());
  EXPECT_EQ(unchanged.estimates[0].std_error, se0);
  FitResult a = fit, b = fit;
  const auto note = add_numerical_uncertainty(a, records, o, {0.01, 4000, 7});
  EXPECT_EQ(note["used"].get<int>(), 4000);
  const double expected = 0.01 * std::abs(value) / 2.0;
  // the sample standard deviation of 4000 draws is within 3 % of the true one (2.5 sigma)
  EXPECT_NEAR(a.estimates[0].std_error / expected, 1.0, 0.03) << a.estimates[0].std_error << " against " << expected;
  EXPECT_NEAR(a.estimates[0].value, value, 0.0);  // the estimate itself is the nominal fit's
  add_numerical_uncertainty(b, records, o, {0.02, 4000, 7});
  EXPECT_NEAR(b.estimates[0].std_error / a.estimates[0].std_error, 2.0, 0.03);
}

}  // namespace
}  // namespace freerun::identification
