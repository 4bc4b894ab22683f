// `freerun captive --model rom` and `freerun identify` end to end: files written, exit
// codes 0 / 2 (bad input, nothing written) / 3 (not identifiable, nothing written).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "freerun/coefficients.hpp"
#include "freerun/json_input.hpp"
#include "tests/support/run_cli.hpp"

namespace fs = std::filesystem;

namespace {
using Result = freerun::test_support::CliResult;
Result run(const std::string& args) { return freerun::test_support::run_cli(args); }
std::string src(const std::string& p) { return std::string(FREERUN_SOURCE_DIR) + "/" + p; }

class CliIdentify : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir = fs::path(testing::TempDir()) / ("freerun-cli-identify-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    // the standard programme at a test-sized sample rate
    nlohmann::json j = freerun::load_json_file(src("cases/bb2/programme-standard.json"));
    j["sample_rate_Hz"] = 5.0;
    std::ofstream(dir / "programme.json") << j.dump(1);
    captive = run("captive --model rom " + (dir / "programme.json").string() + " --coefficients " +
                  src("cases/bb2/coefficients-provisional.json") + " -o " + (dir / "records").string() +
                  " --noise 0.02 --seed 3");
  }
  static void TearDownTestSuite() { fs::remove_all(dir); }
  static inline fs::path dir;
  static inline Result captive;
};

TEST_F(CliIdentify, CaptiveWritesOneRecordPerRun) {
  ASSERT_EQ(captive.status, 0) << captive.output;
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir / "records")) n += e.path().extension() == ".csv";
  EXPECT_EQ(n, 110u);
  const auto side = freerun::load_json_file((dir / "records" / "sway_a0.1m_f0.2Hz.json").string());
  EXPECT_EQ(side["producer"]["noise"]["fraction"].get<double>(), 0.02);
  EXPECT_TRUE(side.contains("freerun_version"));
  EXPECT_TRUE(fs::exists(dir / "records" / "campaign.json"));
}

TEST_F(CliIdentify, IdentifyWritesCoefficientsTheSimulatorReadsAndAReport) {
  ASSERT_EQ(captive.status, 0) << captive.output;
  const auto out = dir / "fit" / "coefficients.json";
  const auto report = dir / "fit" / "report.md";
  const auto r = run("identify " + (dir / "records").string() + " --vehicle " + src("cases/bb2/vehicle.json") +
                     " -o " + out.string() + " --report " + report.string() + " --base " +
                     src("cases/bb2/coefficients-provisional.json"));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto c = freerun::load_coefficients(out.string());
  EXPECT_EQ(c.vehicle, "BB2 model scale (1:18.348)");
  const auto& yv = *c.entries[*freerun::term_index("Yv")];
  EXPECT_NEAR(yv.value, -0.0557, 0.001);
  ASSERT_TRUE(yv.std_error.has_value());
  EXPECT_GT(*yv.std_error, 0.0);
  EXPECT_GE(yv.records.size(), 20u);
  EXPECT_NE(c.entries[*freerun::term_index("Npq")]->source.find("not identified"), std::string::npos);
  EXPECT_TRUE(c.provenance.contains("correlation"));
  std::ifstream md(report);
  const std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text.find("## Coefficients (prime)"), std::string::npos);
  EXPECT_NE(text.find("## Harmonic analysis of the PMM runs"), std::string::npos);
  std::ifstream svg(dir / "fit" / "report.svg");
  std::string head;
  std::getline(svg, head);
  EXPECT_EQ(head.rfind("<svg", 0), 0u);
  // the fitted set runs in the simulator
  const auto s = run("simulate " + src("cases/bb2/vehicle.json") + " " + src("cases/bb2/manoeuvres/turn-port-20.json") +
                     " --coefficients " + out.string());
  EXPECT_EQ(s.status, 0) << s.output;
}

// --numerical-uncertainty: the records' relative numerical uncertainty (a grid study's) widens
// the standard errors of the written set, which records how; the values stay the nominal fit's.
TEST_F(CliIdentify, NumericalUncertaintyWidensTheWrittenStandardErrors) {
  ASSERT_EQ(captive.status, 0) << captive.output;
  const std::string common = "identify " + (dir / "records").string() + " --vehicle " + src("cases/bb2/vehicle.json") +
                             " --base " + src("cases/bb2/coefficients-provisional.json") + " --no-harmonic -o ";
  const auto plain = dir / "num" / "plain.json", wide = dir / "num" / "wide.json";
  ASSERT_EQ(run(common + plain.string()).status, 0);
  const auto r = run(common + wide.string() + " --numerical-uncertainty 0.05 --numerical-refits 40");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto a = freerun::load_coefficients(plain.string()), b = freerun::load_coefficients(wide.string());
  for (const char* t : {"Yv", "Nv", "Nr", "Mw", "Ydr"}) {
    const auto& ea = *a.entries[*freerun::term_index(t)];
    const auto& eb = *b.entries[*freerun::term_index(t)];
    EXPECT_EQ(ea.value, eb.value) << t;
    EXPECT_GT(*eb.std_error, 2.0 * *ea.std_error) << t;  // 5 % of the force against 2 % noise over hundreds of samples
  }
  ASSERT_TRUE(b.provenance.contains("numerical_uncertainty"));
  EXPECT_EQ(b.provenance["numerical_uncertainty"]["relative"].get<double>(), 0.05);
  EXPECT_EQ(b.provenance["numerical_uncertainty"]["used"].get<int>(), 40);
  EXPECT_EQ(run(common + (dir / "num" / "bad.json").string() + " --numerical-uncertainty 2").status, 2);
}

TEST_F(CliIdentify, ProgrammeWithoutArmOrYawExits3NamingTheTerms) {
  ASSERT_EQ(captive.status, 0) << captive.output;
  const auto part = dir / "no-yaw";
  fs::create_directories(part);
  for (const auto& e : fs::directory_iterator(dir / "records")) {
    const std::string n = e.path().filename().string();
    if (n.rfind("arm_", 0) == 0 || n.rfind("arm-rudder", 0) == 0 || n.rfind("yaw", 0) == 0 || n == "campaign.json")
      continue;
    fs::copy_file(e.path(), part / n, fs::copy_options::overwrite_existing);
  }
  const auto out = dir / "no-yaw.json";
  const auto r = run("identify " + part.string() + " --vehicle " + src("cases/bb2/vehicle.json") + " -o " + out.string());
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("Y'r, K'r and N'r are not excited by any record: add a rotating-arm or PMM pure-yaw test"),
            std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliIdentify, RecordsOfAnotherVehicleExit2AndWriteNothing) {
  ASSERT_EQ(captive.status, 0) << captive.output;
  const auto out = dir / "wrong.json";
  const std::string rec = (dir / "records" / "drift_b4.json").string();
  const auto r = run("identify " + rec + " --vehicle " + src("cases/suboff/vehicle.json") + " -o " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(rec + ": /vehicle: expected a record of the vehicle 'DARPA SUBOFF"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(rec + ": /reference_point_aft_of_nose_m"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}
}  // namespace
