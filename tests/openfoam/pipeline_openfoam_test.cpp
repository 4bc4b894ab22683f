// `freerun pipeline` with the OpenFOAM captive engine (the path of `freerun cfd captive
// --engine openfoam`): a one-run campaign (the coarse spheroid tow of the CI test) run by
// OpenFOAM into records that identify, then the fast model; a second invocation skips
// every stage (the first test, skipped when OpenFOAM is not installed); an OpenFOAM
// installation that is missing stops the pipeline with exit status 3 before anything is
// written (the second, which needs no OpenFOAM).
#include <cstdio>
#include <map>
#include <sstream>

#include "cfd/openfoam/foam_environment.hpp"
#include "test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace freerun::cfd::openfoam {
namespace {

using namespace testing;

using Result = freerun::test_support::CliResult;
Result run(const std::string& args) { return freerun::test_support::run_cli(args); }

std::map<std::string, bool> stages(const std::string& out) {
  std::map<std::string, bool> ran;
  for (const auto& [name, r] : freerun::test_support::pipeline_stages(out))
    if (name == "captive" || name == "identify" || name.rfind("fast-", 0) == 0 || name.rfind("compare-", 0) == 0)
      ran[name] = r;
  return ran;
}

/// The pipeline case in `dir`: the tow through OpenFOAM, the tiny pipeline's base set (with
/// the static derivatives a tow cannot give), a 0.2 s straight run with the fast model.
std::string write_case(const fs::path& dir) {
  auto base = load_json_file(source("tests/cli/data/pipeline-spheroid/coefficients-base.json"));
  base["vehicle"] = "6:1 prolate spheroid";
  for (const auto& [t, v] : std::map<std::string, double>{{"Yv", -0.1217}, {"Nv", -0.0226}, {"Yr", -0.0129}, {"Nr", -0.0088}, {"Kv", 0.0}, {"Kr", 0.0}})
    base["terms"][t] = {{"value", v}, {"std_error", nullptr}, {"source", "the tiny pipeline test's identified value"}};
  std::ofstream(dir / "base.json") << base.dump(2);
  std::ofstream(dir / "manoeuvre.json") << load_json_file(source("tests/cli/data/pipeline-spheroid/manoeuvre-thrust.json")).dump(2);
  write_file(dir / "openfoam-settings.json",
             R"({"freerun": "openfoam_settings", "note": "as the CI tow test: the drag settles within ~150 iterations",
                 "steady_iterations": 200, "force_window": 50})");
  const nlohmann::json p = {
      {"freerun", "pipeline"},
      {"name", "of"},
      {"vehicle", data("spheroid-vehicle.json")},
      {"levels",
       {{"tow",
         {{"captive",
           {{"engine", "openfoam"}, {"programme", data("spheroid-tow.json")}, {"settings", "openfoam-settings.json"},
            {"mesh", data("spheroid-mesh.json")}, {"mesh_level", "coarse"}, {"ranks_per_run", 1}}},
          {"identify",
           {{"base", "base.json"}, {"drop_terms", {"Ystar", "Zstar", "Kstar", "Mstar", "Nstar"}}}},
          {"manoeuvres", {"manoeuvre.json"}}}}}}};
  std::ofstream(dir / "pipeline.json") << p.dump(2);
  return (dir / "pipeline.json").string();
}

TEST(PipelineOpenFoam, TowCampaignIdentifiesAndIsSkippedWhenUpToDate) {
  std::string why;
  if (!find_openfoam(&why)) GTEST_SKIP() << "OpenFOAM is not installed (" << why << "): bash setup.sh deps";
  const fs::path d = scratch();
  const std::string cmd = "pipeline " + write_case(d) + " --level tow -o " + (d / "work").string();
  auto r = run(cmd);
  ASSERT_EQ(r.status, 0) << r.output;
  auto s = stages(r.output);
  ASSERT_EQ(s.size(), 4u) << r.output;
  for (auto& [k, v] : s) EXPECT_TRUE(v) << k;
  // the record is OpenFOAM's, and the tow gives the resistance term
  const auto rec = load_json_file((d / "work" / "captive" / "tow.json").string());
  EXPECT_EQ(rec["producer"]["name"], "openfoam");
  const auto c = load_json_file((d / "work" / "coefficients.json").string());
  EXPECT_LT(c["terms"]["Xuabsu"]["value"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(d / "work" / "report" / "thrust-60N" / "report.html"));
  r = run(cmd);
  ASSERT_EQ(r.status, 0) << r.output;
  s = stages(r.output);
  ASSERT_EQ(s.size(), 4u) << r.output;
  for (auto& [k, v] : s) EXPECT_FALSE(v) << k;
}

TEST(PipelineOpenFoam, MissingOpenFoamIsExit3BeforeAnythingIsWritten) {
  const fs::path d = scratch();
  const std::string cmd = "pipeline " + write_case(d) + " --level tow -o " + (d / "work").string();
  const Result r = [&] {
    ScopedEnv env("WM_PROJECT_DIR", "/nonexistent-openfoam");
    return run(cmd);
  }();
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("no OpenFOAM installation"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "work"));
}

}  // namespace
}  // namespace freerun::cfd::openfoam
