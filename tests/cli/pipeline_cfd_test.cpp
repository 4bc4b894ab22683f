// `freerun pipeline` with its CFD stages end to end, on the tiny laminar 6:1 spheroid
// (tests/cli/data/pipeline-spheroid: Re 300, 1,792 cells): native captive runs ->
// identification -> a 0.2 s straight run with the fast model and as a CFD free run -> the
// report with both. Asserts that the chain completes with records that identify, that the
// CFD free run is in the report beside the fast model (only for the manoeuvres free_runs
// lists) and agrees with it, that a second invocation skips every stage, that a change of
// the free-run settings or mesh level redoes only the free run and the comparison, that
// interrupted CFD stages resume (finished captive runs are not redone, the free run
// continues from its checkpoint), that the hybrid refinement stage fits the captive set to
// the CFD free run and flies every manoeuvre with the refined set (a change of its terms
// redoes only the refinement and what follows it), and that bad keys fail with exit status
// 2 before anything is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "freerun/json_input.hpp"
#include "tests/support/run_cli.hpp"

namespace fs = std::filesystem;

namespace {
using Result = freerun::test_support::CliResult;
Result run(const std::string& args) { return freerun::test_support::run_cli(args); }
std::string src(const std::string& p) { return std::string(FREERUN_SOURCE_DIR) + "/" + p; }
std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kMan = "thrust-60N";
const std::string kFastOnly = "thrust-65N";  // a manoeuvre of the level left out of free_runs.manoeuvres
const std::vector<std::string> kStages = {"captive",         "identify",          "fast-" + kMan, "cfd-" + kMan,
                                          "compare-" + kMan, "fast-" + kFastOnly, "compare-" + kFastOnly};

/// Stage name -> ran (true) or skipped (false), for the stages of this pipeline.
std::map<std::string, bool> stages(const std::string& out) {
  std::map<std::string, bool> ran;
  for (const auto& [name, r] : freerun::test_support::pipeline_stages(out))
    if (std::find(kStages.begin(), kStages.end(), name) != kStages.end()) ran[name] = r;
  return ran;
}

struct Case {
  fs::path dir;
  nlohmann::json pipeline;
  // one folder per test: ctest runs the tests of this file side by side
  Case()
      : dir(fs::path(testing::TempDir()) /
            ("pipeline-cfd-" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const auto& e : fs::directory_iterator(src("tests/cli/data/pipeline-spheroid")))
      fs::copy_file(e.path(), dir / e.path().filename());
    pipeline = freerun::load_json_file((dir / "pipeline.json").string());
    pipeline["vehicle"] = src("cases/spheroid/vehicle.json");
    auto m = freerun::load_json_file((dir / "manoeuvre-thrust.json").string());
    m["name"] = kFastOnly;
    m["propulsion"]["thrust_N"] = 65.0;
    std::ofstream(dir / "manoeuvre-65.json") << m.dump(2);
    pipeline["levels"]["tiny"]["manoeuvres"].push_back("manoeuvre-65.json");
    write();
  }
  void write() const { std::ofstream(dir / "pipeline.json") << pipeline.dump(2); }
  std::string command(const fs::path& work) const {
    return "pipeline " + (dir / "pipeline.json").string() + " --level tiny -o " + work.string();
  }
};
}  // namespace

TEST(PipelineCfd, CaptiveIdentifyFastAndCfdFreeRunChainSkipsAndRedoesWhatAChangeTouches) {
  Case c;
  const fs::path work = c.dir / "work";
  const std::string cmd = c.command(work);
  auto r = run(cmd);
  ASSERT_EQ(r.status, 0) << r.output;
  auto s = stages(r.output);
  ASSERT_EQ(s.size(), kStages.size()) << r.output;
  for (auto& [k, v] : s) EXPECT_TRUE(v) << k;

  // captive records of every run of the programme, from the native solver, with the resolved settings
  const auto campaign = freerun::load_json_file((work / "captive" / "campaign.json").string());
  ASSERT_EQ(campaign["runs"].size(), 5u);  // drift 0, 4, 8 deg; arm r' 0.2, 0.4
  for (const auto& run : campaign["runs"]) EXPECT_EQ(run["status"], "done") << run.dump();
  EXPECT_TRUE(campaign["settings"].contains("case"));
  EXPECT_TRUE(campaign.contains("version"));
  int records = 0;
  for (const auto& e : fs::directory_iterator(work / "captive"))
    if (e.path().extension() == ".json" && e.path().stem() != "campaign") {
      const auto j = freerun::load_json_file(e.path().string());
      EXPECT_EQ(j.value("freerun", ""), "captive_record") << e.path();
      EXPECT_TRUE(fs::exists(fs::path(e.path()).replace_extension(".csv")));
      ++records;
    }
  EXPECT_EQ(records, 5);
  // identified: the side force opposes the sway velocity and the yaw rate damps (Y'v, N'r < 0)
  const auto coeff = freerun::load_json_file((work / "coefficients.json").string());
  ASSERT_TRUE(coeff["terms"].contains("Yv")) << coeff.dump();
  EXPECT_LT(coeff["terms"]["Yv"]["value"].get<double>(), 0.0);
  EXPECT_LT(coeff["terms"]["Nr"]["value"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(work / "identification" / "report.md"));

  // the CFD free run: trajectory in the fast model's format with its resolved settings and version
  const fs::path cfd = work / "cfd" / kMan;
  ASSERT_TRUE(fs::exists(cfd / "trajectory.csv"));
  const auto side = freerun::load_json_file((cfd / "trajectory.json").string());
  EXPECT_NE(side.value("producer", "").find("URANS free run"), std::string::npos);
  EXPECT_TRUE(side.contains("freerun_version"));
  EXPECT_EQ(side["settings"]["case"]["mesh"]["level"], "medium");
  EXPECT_EQ(side["settings"]["coupling"]["tolerance"].get<double>(), 1e-5);
  const std::string traj = read(cfd / "trajectory.csv");
  EXPECT_EQ(traj.rfind("t_s,x_m,y_m,z_m", 0), 0u);
  EXPECT_GE(std::count(traj.begin(), traj.end(), '\n'), 5);  // header + t = 0, 0.05, ..., 0.2

  // the report puts the CFD free run beside the fast model, with the differences
  const std::string md = read(work / "report" / kMan / "report.md");
  EXPECT_NE(md.find("fast model"), std::string::npos);
  EXPECT_NE(md.find("CFD free run"), std::string::npos);
  EXPECT_NE(md.find("diff %"), std::string::npos);
  EXPECT_NE(read(work / "report" / kMan / "report.html").find("CFD free run"), std::string::npos);
  // a manoeuvre not in free_runs.manoeuvres: the fast model only
  EXPECT_FALSE(fs::exists(work / "cfd" / kFastOnly));
  EXPECT_EQ(read(work / "report" / kFastOnly / "report.md").find("CFD free run"), std::string::npos);
  EXPECT_NE(r.output.find(kMan + " (CFD)"), std::string::npos) << r.output;  // the closing metrics table
  // the fast model flies coefficients identified from the same solver's captive runs: under
  // the same thrust, from the same steady tow, both slow down (thrust 60 N below the
  // resistance, about 65 N at 1 m/s) to the same speed within 0.01 m/s after 0.2 s
  const auto fast_m = freerun::load_json_file((work / "fast" / kMan / "metrics.json").string());
  const auto cfd_m = freerun::load_json_file((cfd / "metrics.json").string());
  const double u_fast = fast_m["speed_mps"].get<double>(), u_cfd = cfd_m["speed_mps"].get<double>();
  EXPECT_LT(u_fast, 1.0);
  EXPECT_LT(u_cfd, 1.0);
  EXPECT_NEAR(u_cfd, u_fast, 0.01);

  // nothing changed: nothing runs
  r = run(cmd);
  ASSERT_EQ(r.status, 0) << r.output;
  s = stages(r.output);
  ASSERT_EQ(s.size(), kStages.size()) << r.output;
  for (auto& [k, v] : s) EXPECT_FALSE(v) << k;

  // the free-run settings change: only the free run and the comparison, the run started afresh
  auto fr = freerun::load_json_file((c.dir / "cfd-freerun.json").string());
  fr["coupling"]["tolerance"] = 2e-5;
  std::ofstream(c.dir / "cfd-freerun.json") << fr.dump(2);
  r = run(cmd);
  ASSERT_EQ(r.status, 0) << r.output;
  s = stages(r.output);
  EXPECT_FALSE(s["captive"]);
  EXPECT_FALSE(s["identify"]);
  EXPECT_FALSE(s["fast-" + kMan]);
  EXPECT_TRUE(s["cfd-" + kMan]);
  EXPECT_TRUE(s["compare-" + kMan]);
  EXPECT_FALSE(s["fast-" + kFastOnly]);
  EXPECT_FALSE(s["compare-" + kFastOnly]);
  EXPECT_EQ(r.output.find("resumed at step"), std::string::npos) << r.output;
  EXPECT_EQ(freerun::load_json_file((cfd / "trajectory.json").string())["settings"]["coupling"]["tolerance"].get<double>(),
            2e-5);

  // an interrupted free-run stage (no stage record, no trajectory) resumes from its checkpoint
  const std::string before = read(cfd / "trajectory.csv");
  fs::remove(work / "stages" / ("cfd-" + kMan + ".json"));
  fs::remove(cfd / "trajectory.csv");
  r = run(cmd);
  ASSERT_EQ(r.status, 0) << r.output;
  s = stages(r.output);
  EXPECT_TRUE(s["cfd-" + kMan]);
  EXPECT_FALSE(s["captive"]);
  EXPECT_NE(r.output.find("resumed at step"), std::string::npos) << r.output;
  EXPECT_EQ(read(cfd / "trajectory.csv"), before);

  // the free run's mesh level changes: the free run (on the coarser mesh) and the comparison
  const int cells = freerun::load_json_file((cfd / "trajectory.json").string())["mesh_cells"].get<int>();
  EXPECT_EQ(cells, 1792);
  c.pipeline["levels"]["tiny"]["free_runs"]["mesh_level"] = "coarse";
  c.write();
  r = run(cmd);
  ASSERT_EQ(r.status, 0) << r.output;
  s = stages(r.output);
  EXPECT_FALSE(s["captive"]);
  EXPECT_FALSE(s["identify"]);
  EXPECT_FALSE(s["fast-" + kMan]);
  EXPECT_TRUE(s["cfd-" + kMan]);
  EXPECT_TRUE(s["compare-" + kMan]);
  const auto coarse = freerun::load_json_file((cfd / "trajectory.json").string());
  EXPECT_LT(coarse["mesh_cells"].get<int>(), cells);
  EXPECT_EQ(coarse["settings"]["mesh_override"]["level"], "coarse");

  // an interrupted captive stage: the finished runs are kept, only the missing one is computed
  std::string gone;
  for (const auto& e : fs::directory_iterator(work / "captive"))
    if (e.path().extension() == ".csv" && gone.empty()) gone = e.path().stem().string();
  ASSERT_FALSE(gone.empty());
  fs::remove(work / "stages" / "captive.json");
  fs::remove(work / "captive" / (gone + ".json"));
  fs::remove(work / "captive" / (gone + ".csv"));
  r = run(cmd);
  ASSERT_EQ(r.status, 0) << r.output;
  s = stages(r.output);
  EXPECT_TRUE(s["captive"]);
  const auto again = freerun::load_json_file((work / "captive" / "campaign.json").string());
  int done = 0, skipped = 0;
  for (const auto& run : again["runs"]) {
    done += run["status"] == "done";
    skipped += run["status"] == "skipped";
    if (run["status"] == "done") {
      EXPECT_EQ(run["name"], gone);
    }
  }
  EXPECT_EQ(done, 1);
  EXPECT_EQ(skipped, 4);
  EXPECT_FALSE(s["cfd-" + kMan]);  // the free run does not depend on the captive campaign
}

// The refinement stage: the captive fit as prior, Xu|u| refined against the CFD free run of
// kMan; both manoeuvres flown with the refined set, the fitted one and the held-out one, and
// shown in their reports beside the captive fit and the CFD run.
TEST(PipelineCfd, RefineStageFitsTheCfdFreeRunAndAChangeOfItsTermsRedoesOnlyWhatFollowsIt) {
  Case c;
  c.pipeline["levels"]["tiny"]["refine"] = {
      {"fit_to", {"manoeuvre-thrust.json"}}, {"terms", {"Xuabsu"}}, {"sample_interval_s", 0.05}};
  c.write();
  const fs::path work = c.dir / "work";
  const std::string cmd = c.command(work);
  auto r = run(cmd);
  ASSERT_EQ(r.status, 0) << r.output;
  auto s = freerun::test_support::pipeline_stages(r.output);
  for (const std::string& n : std::vector<std::string>{"refine", "refined-" + kMan, "refined-" + kFastOnly}) {
    ASSERT_TRUE(s.count(n)) << n << "\n" << r.output;
    EXPECT_TRUE(s[n]) << n;
  }
  // the refinement record: the prior, the refined value, the misfit (which the fit cannot raise:
  // the prior term is zero at the start)
  const auto rec = freerun::load_json_file((work / "refine" / "refinement.json").string());
  EXPECT_TRUE(rec["converged"].get<bool>()) << rec.dump();
  ASSERT_EQ(rec["terms"].size(), 1u);
  EXPECT_EQ(rec["terms"][0]["term"], "Xuabsu");
  const double prior = rec["terms"][0]["prior"].get<double>(), refined = rec["terms"][0]["refined"].get<double>();
  const auto fitted = freerun::load_json_file((work / "coefficients.json").string());
  EXPECT_EQ(prior, fitted["terms"]["Xuabsu"]["value"].get<double>());
  EXPECT_LE(rec["misfit_weighted_rms"]["refined"].get<double>(), rec["misfit_weighted_rms"]["prior"].get<double>());
  const auto rc = freerun::load_json_file((work / "refine" / "coefficients.json").string());
  EXPECT_EQ(rc["terms"]["Xuabsu"]["value"].get<double>(), refined);
  EXPECT_TRUE(rc["provenance"].contains("refinement")) << rc.dump();
  // the refined runs, and the reports that show them with the fitted / held-out label
  for (const auto& m : {kMan, kFastOnly}) EXPECT_TRUE(fs::exists(work / "refined" / m / "trajectory.csv")) << m;
  EXPECT_NE(read(work / "report" / kMan / "report.md").find("refined (fitted to this CFD run)"), std::string::npos);
  EXPECT_NE(read(work / "report" / kFastOnly / "report.md").find("refined (held out: fitted to " + kMan + ")"),
            std::string::npos);
  EXPECT_NE(r.output.find(kFastOnly + " (refined, held out)"), std::string::npos) << r.output;

  // nothing changed: nothing runs
  r = run(cmd);
  ASSERT_EQ(r.status, 0) << r.output;
  for (const auto& [n, ran] : freerun::test_support::pipeline_stages(r.output)) EXPECT_FALSE(ran) << n;

  // another term set: the refinement, the refined runs and the reports; nothing before them
  c.pipeline["levels"]["tiny"]["refine"]["terms"] = {"Xuabsu", "Xudot"};
  c.write();
  r = run(cmd);
  ASSERT_EQ(r.status, 0) << r.output;
  for (const auto& [n, ran] : freerun::test_support::pipeline_stages(r.output)) {
    const bool after = n == "refine" || n.rfind("refined-", 0) == 0 || n.rfind("compare-", 0) == 0;
    EXPECT_EQ(ran, after) << n;
  }
  EXPECT_EQ(freerun::load_json_file((work / "refine" / "refinement.json").string())["terms"].size(), 2u);
}

// `freerun cfd gci --runs FINE MEDIUM COARSE -o FINE/uncertainty.json`: the grid uncertainty
// of every metric of three runs (here three copies of one fast-model turn whose tactical
// diameter is set to the values of Celik et al.'s example, cell counts 18000 / 8000 / 4500
// in 2-D: GCI_fine 2.17 %), which
// `freerun compare` then shows as the fine run's intervals.
TEST(CfdGci, ThreeRunsGiveMetricIntervalsThatTheReportShows) {
  const fs::path dir = fs::path(testing::TempDir()) / "cfd-gci-runs";
  fs::remove_all(dir);
  auto r = run("simulate " + src("cases/bb2/vehicle.json") + " " + src("cases/bb2/manoeuvres/turn-port-20.json") + " -o " +
               (dir / "base").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<std::string> names = {"fine", "medium", "coarse"};
  const std::vector<double> td = {6.063, 5.972, 5.863};
  const std::vector<int> cells = {18000, 8000, 4500};
  for (int k = 0; k < 3; ++k) {
    fs::copy(dir / "base", dir / names[k], fs::copy_options::recursive);
    auto m = freerun::load_json_file((dir / names[k] / "metrics.json").string());
    m["tactical_diameter_L"] = td[k];
    std::ofstream(dir / names[k] / "metrics.json") << m.dump(1);
    auto t = freerun::load_json_file((dir / names[k] / "trajectory.json").string());
    t["mesh_cells"] = cells[k];
    std::ofstream(dir / names[k] / "trajectory.json") << t.dump(1);
  }
  const fs::path out = dir / "fine" / "uncertainty.json";
  r = run("cfd gci --runs " + (dir / "fine").string() + " " + (dir / "medium").string() + " " + (dir / "coarse").string() +
          " --dim 2 -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto u = freerun::load_json_file(out.string());
  const auto& e = u["metrics"]["tactical_diameter_L"];
  EXPECT_EQ(e["kind"], "monotone");
  EXPECT_NEAR(e["p"].get<double>(), 1.53, 0.01);
  EXPECT_NEAR(e["gci_fine"].get<double>(), 0.0217, 0.0005);
  const double lo = u["metric_intervals"]["tactical_diameter_L"][0].get<double>();
  const double hi = u["metric_intervals"]["tactical_diameter_L"][1].get<double>();
  EXPECT_LT(lo, 6.063);
  EXPECT_GT(hi, 6.063);
  EXPECT_TRUE(u.contains("freerun_version"));
  r = run("compare " + (dir / "fine").string() + " --label \"CFD, grid uncertainty\" -o " + (dir / "report").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(read(dir / "report" / "report.md").find("6.063 ["), std::string::npos) << read(dir / "report" / "report.md");
  // the cell counts must fall from fine to coarse
  r = run("cfd gci --runs " + (dir / "coarse").string() + " " + (dir / "medium").string() + " " + (dir / "fine").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("decreasing cell counts"), std::string::npos) << r.output;
}

// Bad keys of the CFD stages: exit status 2, the message names the file, the JSON path, what
// was expected and what was found, and nothing is written (the work directory is not made).
TEST(PipelineCfd, BadKeysFailWithExitTwoBeforeAnythingIsWritten) {
  Case c;
  const nlohmann::json good = c.pipeline;
  struct Bad {
    std::string what;
    std::function<void(nlohmann::json&)> edit;
    std::string path, message;
  };
  const std::vector<Bad> bad = {
      {"unknown key", [](nlohmann::json& p) { p["levels"]["tiny"]["captive"]["mesh_levle"] = "medium"; },
       "/levels/tiny/captive/mesh_levle", "mesh_level"},
      {"wrong type", [](nlohmann::json& p) { p["levels"]["tiny"]["free_runs"]["threads"] = "two"; },
       "/levels/tiny/free_runs/threads", "\"two\""},
      {"missing file", [](nlohmann::json& p) { p["levels"]["tiny"]["free_runs"]["settings"] = "nope.json"; },
       "/levels/tiny/free_runs/settings", "no such file"},
      {"missing key", [](nlohmann::json& p) { p["levels"]["tiny"]["captive"].erase("settings"); },
       "/levels/tiny/captive/settings", "cfd_captive"},
      {"bad level", [](nlohmann::json& p) { p["levels"]["tiny"]["captive"]["mesh_level"] = "finest"; },
       "/levels/tiny/captive/mesh_level", "\"finest\""},
      {"key of another engine", [](nlohmann::json& p) { p["levels"]["tiny"]["captive"]["ranks_per_run"] = 2; },
       "/levels/tiny/captive/ranks_per_run", "ranks_per_run"},
      {"manoeuvre not of the level",
       [](nlohmann::json& p) { p["levels"]["tiny"]["free_runs"]["manoeuvres"] = {"cfd-mesh.json"}; },
       "/levels/tiny/free_runs/manoeuvres/0", "one of the level's manoeuvres"},
      {"refinement target without a CFD free run",
       [](nlohmann::json& p) {
         p["levels"]["tiny"]["refine"] = {{"fit_to", {"manoeuvre-65.json"}}, {"terms", {"Xuabsu"}}};
       },
       "/levels/tiny/refine/fit_to/0", "one of the level's CFD free runs"},
      {"refinement of an unknown term",
       [](nlohmann::json& p) {
         p["levels"]["tiny"]["refine"] = {{"fit_to", {"manoeuvre-thrust.json"}}, {"terms", {"Xuu"}}};
       },
       "/levels/tiny/refine/terms", "no hydrodynamic term named 'Xuu'"},
      {"numerical uncertainty out of range",
       [](nlohmann::json& p) { p["levels"]["tiny"]["identify"]["numerical_uncertainty"] = 2.0; },
       "/levels/tiny/identify/numerical_uncertainty", "a number in [0, 0.5]"},
      {"free-run key with engine none",
       [](nlohmann::json& p) { p["levels"]["tiny"]["free_runs"]["engine"] = "none"; },
       "/levels/tiny/free_runs/settings", "settings"},
  };
  for (const auto& b : bad) {
    c.pipeline = good;
    b.edit(c.pipeline);
    c.write();
    const fs::path work = c.dir / ("work-" + std::to_string(&b - bad.data()));
    const auto r = run(c.command(work));
    EXPECT_EQ(r.status, 2) << b.what << ": " << r.output;
    EXPECT_NE(r.output.find("pipeline.json"), std::string::npos) << b.what << ": " << r.output;
    EXPECT_NE(r.output.find(b.path), std::string::npos) << b.what << ": " << r.output;
    EXPECT_NE(r.output.find(b.message), std::string::npos) << b.what << ": " << r.output;
    EXPECT_FALSE(fs::exists(work)) << b.what;
  }
  // a settings file that does not fit the programme (another water density): exit 2 before
  // any stage runs, naming the case file and key
  c.pipeline = good;
  c.write();
  auto cc = freerun::load_json_file((c.dir / "cfd-captive-case.json").string());
  cc["fluid"]["density_kgpm3"] = 1025.0;
  std::ofstream(c.dir / "cfd-captive-case.json") << cc.dump(2);
  const fs::path work = c.dir / "work-density";
  const auto r = run(c.command(work));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("/fluid/density_kgpm3"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(work));
}
