// The freerun command end to end: a run writes its trajectory, sidecar and metrics with
// the version; bad input exits 2 naming file and key and writes nothing; a diverging run
// exits 3 naming time and state and writes nothing.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "freerun/json_input.hpp"
#include "tests/support/run_cli.hpp"

namespace fs = std::filesystem;

namespace {
using Result = freerun::test_support::CliResult;
Result run(const std::string& args) { return freerun::test_support::run_cli(args); }
using freerun::test_support::fresh_dir;
using freerun::test_support::source_path;
}  // namespace

TEST(Cli, SimulateWritesTrajectorySidecarAndMetrics) {
  const auto out = fresh_dir("sim");
  const auto r = run("simulate " + source_path("cases/bb2/vehicle.json") + " " +
                     source_path("cases/bb2/manoeuvres/turn-port-20.json") + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("tactical_diameter_L"), std::string::npos);
  ASSERT_TRUE(fs::exists(out / "trajectory.csv"));
  std::ifstream csv(out / "trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t_s,x_m,y_m,z_m,phi_deg,theta_deg,psi_deg,u_mps", 0), 0u);
  const auto side = freerun::load_json_file((out / "trajectory.json").string());
  EXPECT_TRUE(side.contains("freerun_version"));
  EXPECT_EQ(side["vehicle"]["mass_kg"].get<double>(), 703.976);
  const auto m = freerun::load_json_file((out / "metrics.json").string());
  for (const char* k : {"advance_L", "transfer_L", "tactical_diameter_L", "turning_radius_L"})
    EXPECT_TRUE(m[k].is_number()) << k;
  // the same case and version give the same numbers
  const auto out2 = fresh_dir("sim2");
  run("simulate " + source_path("cases/bb2/vehicle.json") + " " + source_path("cases/bb2/manoeuvres/turn-port-20.json") +
      " -o " + out2.string());
  std::ifstream a(out / "trajectory.csv"), b(out2 / "trajectory.csv");
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_EQ(sa.str(), sb.str());
}

TEST(Cli, BadInputExitsTwoNamesTheKeyAndWritesNothing) {
  const auto dir = fresh_dir("bad");
  fs::create_directories(dir);
  auto j = freerun::load_json_file(source_path("cases/bb2/manoeuvres/turn-port-20.json"));
  j["turning_circle"]["rudder_deg"] = 40.0;
  j["initial"]["depht_m"] = 3.0;
  std::ofstream(dir / "m.json") << j.dump();
  const auto out = dir / "out";
  const auto r = run("simulate " + source_path("cases/bb2/vehicle.json") + " " + (dir / "m.json").string() +
                     " -o " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("/turning_circle/rudder_deg"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/initial/depht_m"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("m.json"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, CheckReportsEveryErrorOfEveryFile) {
  const auto dir = fresh_dir("check");
  fs::create_directories(dir);
  auto v = freerun::load_json_file(source_path("cases/bb2/vehicle.json"));
  v["mass_kg"] = 0.0;
  v["inertia"]["Izz_kgm2"] = -1.0;
  std::ofstream(dir / "v.json") << v.dump();
  std::ofstream(dir / "m.json") << R"({"freerun": "manoeuvre", "name": 3})";
  const auto r = run("check " + (dir / "v.json").string() + " " + (dir / "m.json").string() + " " +
                     source_path("cases/bb2/manoeuvres/zigzag-20-20.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("/mass_kg"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/inertia"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/name"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/type"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ok      " + source_path("cases/bb2/manoeuvres/zigzag-20-20.json")), std::string::npos);
}

// Every case file of the project passes `freerun check`, the CFD, OpenFOAM and pipeline
// files too; a CFD mesh spec with keys missing is bad input naming each key.
// A captive rig cannot set a plane beyond its stop: a programme whose rudder run mixes onto
// a plane beyond the vehicle's 30 deg limit is refused by `check --vehicle` (as by the
// captive campaigns and the pipeline), naming the programme, the run and the plane.
TEST(Cli, CheckRefusesAProgrammeBeyondTheVehiclesPlaneLimits) {
  const auto dir = fresh_dir("check-prog-limit");
  fs::create_directories(dir);
  auto p = freerun::load_json_file(source_path("cases/bb2/programme-standard.json"));
  nlohmann::json kept = nlohmann::json::array();
  for (const auto& t : p["tests"])
    if (t["name"] == "rudder") kept.push_back(t);
  ASSERT_EQ(kept.size(), 1u);
  kept[0]["rudder_deg"] = {10, 90};
  p["tests"] = kept;
  std::ofstream(dir / "programme.json") << p.dump();
  auto r = run("check " + (dir / "programme.json").string() + " --vehicle " + source_path("cases/bb2/vehicle.json"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("programme.json: /tests (run rudder_dr90)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("+/- 30 deg"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("rudder_dr10"), std::string::npos) << r.output;  // within the limit
  kept[0]["rudder_deg"] = {10, 30};
  p["tests"] = kept;
  std::ofstream(dir / "programme.json") << p.dump();
  r = run("check " + (dir / "programme.json").string() + " --vehicle " + source_path("cases/bb2/vehicle.json"));
  EXPECT_EQ(r.status, 0) << r.output;
}

TEST(Cli, CheckKnowsEveryCaseFileType) {
  std::string files;
  int n = 0;
  for (const auto& d : fs::directory_iterator(source_path("cases")))
    for (const auto& e : fs::directory_iterator(d.path()))
      if (e.path().extension() == ".json") files += " " + e.path().string(), ++n;
  auto r = run("check" + files);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("(cfd_mesh)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(pipeline)"), std::string::npos) << r.output;
  EXPECT_GE(n, 40);
  const auto dir = fresh_dir("check-cfd");
  fs::create_directories(dir);
  std::ofstream(dir / "mesh.json") << R"({"freerun": "cfd_mesh", "hull": "suboff"})";
  r = run("check " + (dir / "mesh.json").string());
  EXPECT_EQ(r.status, 2);
  for (const char* key : {"/topology", "/refinement_ratio", "/first_cell"})
    EXPECT_NE(r.output.find(key), std::string::npos) << key << "\n" << r.output;
}

TEST(Cli, DivergingRunExitsThreeNamesTimeAndStateAndWritesNothing) {
  const auto dir = fresh_dir("diverge");
  fs::create_directories(dir);
  auto c = freerun::load_json_file(source_path("cases/bb2/coefficients-provisional.json"));
  c["terms"]["Xuabsu"]["value"] = 0.05;  // thrust-like "drag": the speed runs away
  std::ofstream(dir / "c.json") << c.dump();
  auto m = freerun::load_json_file(source_path("cases/bb2/manoeuvres/straight-1_19.json"));
  m["propulsion"] = {{"mode", "fixed_rpm"}, {"speed_rpm", 270.0}};
  std::ofstream(dir / "m.json") << m.dump();
  const auto out = dir / "out";
  const auto r = run("simulate " + source_path("cases/bb2/vehicle.json") + " " +
                     (dir / "m.json").string() + " --coefficients " +
                     (dir / "c.json").string() + " -o " + out.string());
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("t = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nu = ("), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("nan"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, HelpEverywhere) {
  for (const char* c : {"", "simulate", "sweep", "check", "terms"}) {
    const auto r = run(std::string(c) + " --help");
    EXPECT_EQ(r.status, 0) << c;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << c;
  }
}

// The comparison report opens in a real browser and every plot in it is drawn: the page
// itself counts the SVG plots whose data elements have a non-empty bounding box.
TEST(Cli, CompareReportRendersInHeadlessChromium) {
  const char* browsers[] = {"/usr/bin/chromium", "/usr/bin/chromium-browser"};
  std::string browser;
  for (const char* b : browsers)
    if (fs::exists(b)) browser = b;
  if (browser.empty()) GTEST_SKIP() << "chromium is not installed (setup.sh installs it)";
  const auto dir = fresh_dir("report");
  const auto r1 = run("simulate " + source_path("cases/bb2/vehicle.json") + " " + source_path("cases/bb2/manoeuvres/turn-port-20.json") +
                      " -o " + (dir / "a").string());
  ASSERT_EQ(r1.status, 0) << r1.output;
  const auto r2 = run("compare " + (dir / "a").string() + " --label fast --reference " +
                      source_path("cases/bb2/marin-turning.json") + " -o " + (dir / "rep").string());
  ASSERT_EQ(r2.status, 0) << r2.output;
  EXPECT_TRUE(fs::exists(dir / "rep" / "report.md"));
  const std::string cmd = browser +
                          " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                          "--disable-background-networking --disable-component-update --disable-sync "
                          "--user-data-dir=" + (dir / "profile").string() +
                          " --virtual-time-budget=5000 --dump-dom file://" + (dir / "rep" / "report.html").string() +
                          " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  std::string dom;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) dom.append(buf, n);
  pclose(p);
  const auto pos = dom.find("plots drawn: ");
  ASSERT_NE(pos, std::string::npos) << "the page's check did not run";
  int drawn = 0, total = 0;
  ASSERT_EQ(std::sscanf(dom.c_str() + pos, "plots drawn: %d of %d", &drawn, &total), 2);
  EXPECT_GE(total, 10);
  EXPECT_EQ(drawn, total);
}

// The pipeline skips up-to-date stages and redoes exactly the stages a change reaches.
TEST(Cli, PipelineRedoesOnlyWhatAChangeTouches) {
  const auto dir = fresh_dir("pipeline");
  fs::create_directories(dir / "manoeuvres");
  for (const char* f : {"vehicle.json", "geometry.json", "coefficients-cfd-coarse.json", "coefficients-provisional.json", "programme-standard.json",
                        "marin-turning.json"})
    fs::copy_file(source_path(std::string("cases/bb2/") + f), dir / f);
  auto man = freerun::load_json_file(source_path("cases/bb2/manoeuvres/turn-port-20.json"));
  man["duration_s"] = 60.0;
  std::ofstream(dir / "manoeuvres" / "turn.json") << man.dump(2);
  auto zz = freerun::load_json_file(source_path("cases/bb2/manoeuvres/zigzag-20-20.json"));
  zz["duration_s"] = 60.0;
  std::ofstream(dir / "manoeuvres" / "zigzag.json") << zz.dump(2);
  nlohmann::json p = {{"freerun", "pipeline"}, {"name", "t"}, {"vehicle", "vehicle.json"}, {"reference", "marin-turning.json"},
                      {"levels", {{"dry-run", {{"description", "test"},
                                               {"captive", {{"engine", "rom"}, {"programme", "programme-standard.json"},
                                                            {"coefficients", "coefficients-provisional.json"},
                                                            {"noise", 0.02}, {"seed", 1}}},
                                               {"identify", {{"base", "coefficients-provisional.json"}}},
                                               {"manoeuvres", {"manoeuvres/turn.json", "manoeuvres/zigzag.json"}},
                                               {"montecarlo", {{"samples", 12}, {"seed", 1}}}}}}}};
  auto write_pipeline = [&] { std::ofstream(dir / "p.json") << p.dump(2); };
  write_pipeline();
  const auto stages = freerun::test_support::pipeline_stages;
  const std::string cmd = "pipeline " + (dir / "p.json").string() + " --level dry-run -o " + (dir / "work").string();
  auto r = run(cmd);
  ASSERT_EQ(r.status, 0) << r.output;
  auto s = stages(r.output);
  ASSERT_EQ(s.size(), 8u) << r.output;
  for (auto& [k, v] : s) EXPECT_TRUE(v) << k;
  EXPECT_TRUE(fs::exists(dir / "work" / "report" / "turn-port-20" / "report.html"));
  // nothing changed: nothing runs
  r = run(cmd);
  for (auto& [k, v] : stages(r.output)) EXPECT_FALSE(v) << k;
  // a manoeuvre changes: only its own stages
  man["duration_s"] = 65.0;
  std::ofstream(dir / "manoeuvres" / "turn.json") << man.dump(2);
  s = stages(run(cmd).output);
  EXPECT_FALSE(s["captive"]);
  EXPECT_FALSE(s["identify"]);
  EXPECT_TRUE(s["fast-turn-port-20"]);
  EXPECT_TRUE(s["montecarlo-turn-port-20"]);
  EXPECT_TRUE(s["compare-turn-port-20"]);
  EXPECT_FALSE(s["fast-zigzag-20-20"]);
  EXPECT_FALSE(s["compare-zigzag-20-20"]);
  // the captive campaign changes (another noise seed): everything downstream
  p["levels"]["dry-run"]["captive"]["seed"] = 2;
  write_pipeline();
  s = stages(run(cmd).output);
  for (auto& [k, v] : s) EXPECT_TRUE(v) << k;
  // an interrupted stage (its record missing) runs again, the rest is kept
  fs::remove(dir / "work" / "stages" / "compare-zigzag-20-20.json");
  s = stages(run(cmd).output);
  EXPECT_TRUE(s["compare-zigzag-20-20"]);
  EXPECT_FALSE(s["identify"]);
}
