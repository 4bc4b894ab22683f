// Captive programmes and the prescribed motion of each test type.
#include "identification/captive_programme.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "freerun/units.hpp"
#include "test_support.hpp"

namespace freerun::identification {
namespace {

using testing::source;

std::size_t total_samples(const CaptiveProgramme& p) {
  std::size_t n = 0;
  for (const auto& r : p.runs) n += r.sample_count();
  return n;
}

TEST(CaptiveProgramme, StandardProgrammesLoad) {
  const auto bb2 = load_programme(source("cases/bb2/programme-standard.json"));
  EXPECT_EQ(bb2.vehicle, "BB2 model scale (1:18.348)");
  EXPECT_EQ(bb2.runs.size(), 110u);
  EXPECT_GE(total_samples(bb2), 100000u);  // the benchmark's size
  const auto suboff = load_programme(source("cases/suboff/programme-standard.json"));
  EXPECT_EQ(suboff.vehicle, "DARPA SUBOFF bare hull (AFF-1), model 5470");
  EXPECT_DOUBLE_EQ(suboff.reference_length, 4.356);
  EXPECT_DOUBLE_EQ(suboff.reference_point.aft_of_nose, 2.013);
  EXPECT_GT(suboff.runs.size(), 50u);
  // names are unique and say what varies
  std::set<std::string> names;
  for (const auto& r : bb2.runs) names.insert(r.name);
  EXPECT_EQ(names.size(), bb2.runs.size());
  EXPECT_TRUE(names.count("arm_r-0.6_b8"));
  EXPECT_TRUE(names.count("tow_U0.73"));
  EXPECT_TRUE(names.count("yaw_a5deg_f0.2Hz"));
}

// A programme that extends another: the base's keys overridden, the base's tests first.
TEST(CaptiveProgramme, ExtendsAppendsTestsToTheBase) {
  const auto base = load_programme(source("cases/bb2/programme-standard.json"));
  const auto turns = load_programme(source("cases/bb2/programme-standard-turns.json"));
  ASSERT_EQ(turns.runs.size(), base.runs.size() + 10 + 4);
  for (std::size_t i = 0; i < base.runs.size(); ++i) EXPECT_EQ(turns.runs[i].name, base.runs[i].name);
  EXPECT_EQ(turns.runs[base.runs.size()].name, "arm-turn_r-0.9_b-16");
  EXPECT_EQ(turns.runs.back().name, "arm-turn-rudder_r0.9_dr20");
  EXPECT_EQ(turns.name, "bb2-standard-turns");
  EXPECT_EQ(turns.vehicle, base.vehicle);
  EXPECT_EQ(turns.reference_length, base.reference_length);
  EXPECT_FALSE(turns.resolved.contains("extends"));
  // the base is an input of whatever is keyed on the programme (a pipeline stage)
  ASSERT_EQ(turns.files.size(), 2u);
  EXPECT_EQ(std::filesystem::path(turns.files[1]).filename(), "programme-standard.json");
  EXPECT_EQ(base.files.size(), 1u);
  EXPECT_EQ(turns.resolved.at("tests").size(), base.resolved.at("tests").size() + 2);

  const std::string dir = ::testing::TempDir();
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name) << text;
    return dir + "/" + name;
  };
  const std::string missing = write("extends-missing.json", R"({"freerun": "captive_programme", "extends": "nowhere.json", "tests": []})");
  try {
    load_programme(missing);
    FAIL() << "a missing base must be an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere.json"), std::string::npos) << e.what();
  }
  const std::string cycle = write("extends-cycle.json", R"({"freerun": "captive_programme", "extends": "extends-cycle.json", "tests": []})");
  try {
    load_programme(cycle);
    FAIL() << "a programme that extends itself must be an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cycle"), std::string::npos) << e.what();
  }
  write("not-a-programme.json", R"({"freerun": "vehicle"})");
  const std::string wrong = write("extends-wrong.json", R"({"freerun": "captive_programme", "extends": "not-a-programme.json", "tests": []})");
  try {
    load_programme(wrong);
    FAIL() << "a base that is not a programme must be an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not-a-programme.json"), std::string::npos) << e.what();
  }
  const std::string bad = write("extends-bad.json", R"({"freerun": "captive_programme", "extends": 3, "tests": []})");
  try {
    load_programme(bad);
    FAIL() << "a non-string base must be an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/extends"), std::string::npos) << e.what();
  }
}

CaptiveRun run_of(const nlohmann::json& test, double L = 4.0) {
  Diagnostics d;
  auto r = parse_single_run(test, "test.json", "/test", L, d);
  EXPECT_TRUE(d.empty()) << (d.empty() ? "" : d.items().front().message());
  return r;
}

TEST(CaptiveProgramme, StaticMotionsFollowTheirDefinitions) {
  const double U = 2.0, L = 4.0;
  const auto drift = run_of({{"type", "static_drift"}, {"speed_mps", U}, {"drift_deg", 10}}, L);
  auto m = prescribed_motion(drift, 1.3);
  EXPECT_NEAR(std::atan2(-m.nu(1), m.nu(0)), 10 * deg, 1e-15);  // ITTC drift, as in trajectories
  EXPECT_NEAR(m.nu.head<3>().norm(), U, 1e-15);
  EXPECT_EQ(m.nu_dot, Vec6::Zero());
  const auto inc = run_of({{"type", "static_incidence"}, {"speed_mps", U}, {"incidence_deg", -6}}, L);
  m = prescribed_motion(inc, 0.0);
  EXPECT_NEAR(std::atan2(m.nu(2), m.nu(0)), -6 * deg, 1e-15);
  const auto arm = run_of({{"type", "rotating_arm"}, {"speed_mps", U}, {"r_prime", 0.4}, {"drift_deg", 5},
                           {"rudder_deg", 10}}, L);
  m = prescribed_motion(arm, 2.0);
  EXPECT_NEAR(m.nu(5) * L / U, 0.4, 1e-15);  // arm radius L / r'
  EXPECT_NEAR(m.delta_r, 10 * deg, 1e-15);
  const auto varm = run_of({{"type", "rotating_arm"}, {"speed_mps", U}, {"q_prime", -0.2}}, L);
  EXPECT_NEAR(prescribed_motion(varm, 0).nu(4) * L / U, -0.2, 1e-15);
}

TEST(CaptiveProgramme, PmmMotionsAreSinusoidsWithTheirExactDerivatives) {
  const double U = 1.5, L = 4.0, f = 0.2, w = 2 * pi * f;
  struct Case {
    const char* type;
    const char* amplitude_key;
    double amplitude;
    int k;  // oscillating component of nu
    double a_si;
  };
  for (const Case c : {Case{"pmm_pure_sway", "amplitude_m", 0.1, 1, 0.1},
                       Case{"pmm_pure_heave", "amplitude_m", 0.1, 2, 0.1},
                       Case{"pmm_pure_surge", "amplitude_m", 0.1, 0, 0.1},
                       Case{"pmm_pure_roll", "amplitude_deg", 5, 3, 5 * deg},
                       Case{"pmm_pure_pitch", "amplitude_deg", 5, 4, 5 * deg},
                       Case{"pmm_pure_yaw", "amplitude_deg", 5, 5, 5 * deg}}) {
    const auto r = run_of({{"type", c.type}, {"speed_mps", U}, {c.amplitude_key, c.amplitude}, {"frequency_Hz", f},
                           {"cycles", 2}}, L);
    EXPECT_EQ(r.sample_count(), 2u * static_cast<std::size_t>(std::llround(50 / f)));  // whole periods, no closing sample
    for (double t : {0.0, 0.37, 1.9, 4.4}) {
      const auto m = prescribed_motion(r, t);
      // displacement xi = a sin(omega t): velocity a omega cos, acceleration -a omega^2 sin
      EXPECT_NEAR(m.nu(c.k) - (c.k == 0 ? U : 0.0), c.a_si * w * std::cos(w * t), 1e-14) << c.type;
      const double h = 1e-5;
      const Vec6 fd = (prescribed_motion(r, t + h).nu - prescribed_motion(r, t - h).nu) / (2 * h);
      EXPECT_LT((fd - m.nu_dot).norm(), 1e-8) << c.type;
      if (c.k != 0) EXPECT_EQ(m.nu(0), U);
      for (int i = 1; i < 6; ++i)
        if (i != c.k) EXPECT_EQ(m.nu(i), 0.0) << c.type << " " << i;  // pure: v = 0 in pure yaw, w = 0 in pure pitch
    }
  }
}

TEST(CaptiveProgramme, ArraysAreSweptAsEveryCombination) {
  const std::string file = source("cases/bb2/programme-standard.json");
  const auto bb2 = load_programme(file);
  int arm = 0, sway = 0;
  for (const auto& r : bb2.runs) {
    arm += r.type == TestType::rotating_arm && r.q_prime == 0 && r.delta_r == 0;
    sway += r.type == TestType::pmm_pure_sway;
  }
  EXPECT_EQ(arm, 12);  // 4 r' x 3 drift angles
  EXPECT_EQ(sway, 6);  // 3 amplitudes x 2 frequencies
  // a record's test entry reproduces its run
  for (const auto& r : bb2.runs) {
    Diagnostics d;
    const auto back = parse_single_run(test_entry(r), file, "/test", bb2.reference_length, d);
    ASSERT_TRUE(d.empty()) << r.name;
    EXPECT_EQ(back.type, r.type);
    EXPECT_EQ(back.sample_count(), r.sample_count()) << r.name;
    EXPECT_DOUBLE_EQ(back.sample_interval, r.sample_interval) << r.name;
    for (double t : {0.0, 1.234})
      EXPECT_EQ(prescribed_motion(back, t).nu, prescribed_motion(r, t).nu) << r.name;
  }
}

TEST(CaptiveProgramme, BadProgrammesAreReportedWithTheirJsonPaths) {
  nlohmann::json j = {{"freerun", "captive_programme"},
                      {"name", "bad"},
                      {"vehicle", "x"},
                      {"reference_length_m", 3.0},
                      {"water_density_kgpm3", 1000},
                      {"reference_point_aft_of_nose_m", 1.0},
                      {"tests",
                       {{{"type", "straight_tow"}, {"speed_mps", 1.0}, {"drift_deg", 4}},
                        {{"type", "pmm_pure_sway"}, {"speed_mps", 1.0}, {"frequency_Hz", 0.0}},
                        {{"type", "plane_sweep"}, {"speed_mps", 1.0}, {"rudder_deg", 5}, {"sternplane_deg", 5}},
                        {{"type", "spiral"}, {"speed_mps", 1.0}}}}};
  Diagnostics d;
  parse_programme(j, "bad.json", d);
  std::string all;
  for (const auto& x : d.items()) all += x.message() + "\n";
  EXPECT_NE(all.find("bad.json: /tests/0/drift_deg: expected no such key here"), std::string::npos) << all;
  EXPECT_NE(all.find("/tests/1/amplitude_<unit>"), std::string::npos) << all;
  EXPECT_NE(all.find("/tests/1/frequency_Hz: expected a positive frequency"), std::string::npos) << all;
  EXPECT_NE(all.find("/tests/2/rudder_deg: expected exactly one of"), std::string::npos) << all;
  EXPECT_NE(all.find("/tests/3/type: expected a captive test type"), std::string::npos) << all;
}

}  // namespace
}  // namespace freerun::identification
