// `freerun pipeline` tells the user where it is: a numbered line as each stage starts and
// ends, and at the end the report page to open and the headline comparison with the
// reference data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include "freerun/json_input.hpp"
#include "tests/support/run_cli.hpp"

namespace fs = std::filesystem;

namespace {
std::string src(const std::string& p) { return std::string(FREERUN_SOURCE_DIR) + "/" + p; }
}  // namespace

TEST(CliProgress, PipelinePrintsStagesReportAndHeadline) {
  const fs::path dir = fs::path(testing::TempDir()) / "pipeline-progress";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* f : {"vehicle.json", "geometry.json", "coefficients-cfd-coarse.json", "coefficients-provisional.json", "programme-standard.json",
                        "marin-turning.json"})
    fs::copy_file(src(std::string("cases/bb2/") + f), dir / f);
  auto man = freerun::load_json_file(src("cases/bb2/manoeuvres/turn-port-20.json"));
  man["duration_s"] = 60.0;
  std::ofstream(dir / "turn.json") << man.dump(2);
  const nlohmann::json p = {
      {"freerun", "pipeline"}, {"name", "t"}, {"vehicle", "vehicle.json"}, {"reference", "marin-turning.json"},
      {"levels", {{"dry-run", {{"description", "test"},
                               {"captive", {{"engine", "rom"}, {"programme", "programme-standard.json"},
                                            {"coefficients", "coefficients-provisional.json"}, {"noise", 0.02}, {"seed", 1}}},
                               {"identify", {{"base", "coefficients-provisional.json"}}},
                               {"manoeuvres", {"turn.json"}},
                               {"montecarlo", {{"samples", 10}, {"seed", 1}}}}}}}};
  std::ofstream(dir / "p.json") << p.dump(2);
  const std::string work = (dir / "work").string();
  const std::string cmd = "pipeline " + (dir / "p.json").string() + " --level dry-run -o " + work;
  const auto r = freerun::test_support::run_cli(cmd);
  ASSERT_EQ(r.status, 0) << r.output;

  const std::vector<std::string> stages = {"captive", "identify", "fast-turn-port-20", "montecarlo-turn-port-20",
                                           "compare-turn-port-20"};
  std::size_t at = 0;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const std::string tag = "[" + std::to_string(k + 1) + "/5] " + stages[k];
    const auto s = r.output.find(tag + " started\n", at);
    ASSERT_NE(s, std::string::npos) << tag << "\n" << r.output;
    const auto e = r.output.find(tag + " ran in ", s);
    ASSERT_NE(e, std::string::npos) << tag << "\n" << r.output;
    at = e;
  }
  EXPECT_NE(r.output.find("[5/5] compare-turn-port-20 ran in ", at), std::string::npos);
  EXPECT_NE(r.output.find("; nothing left\n", at), std::string::npos) << r.output;

  const std::string page = work + "/report/turn-port-20/report.html";
  EXPECT_NE(r.output.find("report to open: " + page + "\n"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(page));

  // the headline: MARIN's tactical diameter, the fast model's (the Monte Carlo nominal) and their difference
  std::smatch m;
  const std::regex line(R"(turn-port-20 tactical_diameter_L: MARIN free running ([0-9.]+), fast model ([0-9.]+) \(([-+][0-9.]+) %\))");
  ASSERT_TRUE(std::regex_search(r.output, m, line)) << r.output;
  EXPECT_DOUBLE_EQ(std::stod(m[1]), 3.28);
  const double fast = freerun::load_json_file(work + "/montecarlo/turn-port-20/metrics.json")["tactical_diameter_L"].get<double>();
  EXPECT_NEAR(std::stod(m[2]), fast, 0.005 * fast);
  EXPECT_NEAR(std::stod(m[3]), 100 * (fast - 3.28) / 3.28, 0.051);

  // a rerun skips every stage and estimates from the times of this one
  const auto again = freerun::test_support::run_cli(cmd);
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(again.output.find(" started\n"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("[1/5] captive up to date, skipped; 4 stages left, about "), std::string::npos) << again.output;
}
