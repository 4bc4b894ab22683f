// `freerun propeller geometry` end to end: the surfaces and the report are written with the
// version and the resolved definition; a bad blade table exits 2 naming the file, the row
// and the value, and writes nothing; `freerun check` knows the propeller case files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "freerun/json_input.hpp"
#include "tests/support/run_cli.hpp"

namespace fs = std::filesystem;

namespace {
using freerun::test_support::fresh_dir;
using freerun::test_support::source_path;
}  // namespace

TEST(PropellerCli, GeometryWritesNamedClosedSolidsAndTheReport) {
  const auto out = fresh_dir("prop-geometry");
  const auto r = freerun::test_support::run_cli("propeller geometry " + source_path("cases/propellers/p4119.json") +
                                                " -o " + out.string() + " --chordwise 16 --spanwise 12");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("A_E/A_0"), std::string::npos) << r.output;
  std::ifstream stl(out / "propeller.stl");
  std::string line;
  std::vector<std::string> solids;
  while (std::getline(stl, line))
    if (line.rfind("solid ", 0) == 0) solids.push_back(line.substr(6));
  EXPECT_EQ(solids, (std::vector<std::string>{"blade_1", "blade_2", "blade_3", "hub"}));
  const auto j = freerun::load_json_file((out / "propeller.json").string());
  EXPECT_TRUE(j.contains("freerun_version"));
  EXPECT_EQ(j["propeller"]["blades"].get<int>(), 3);
  EXPECT_EQ(j["resolution"]["chordwise"].get<int>(), 16);
  for (const auto& s : j["solids"]) EXPECT_EQ(s["open_edges"].get<int>(), 0) << s["name"];
  EXPECT_EQ(j["sections"].size(), 14u);
}

TEST(PropellerCli, BadBladeTableExitsTwoNamesFileRowAndValueAndWritesNothing) {
  const auto dir = fresh_dir("prop-bad");
  fs::create_directories(dir);
  auto j = freerun::load_json_file(source_path("cases/propellers/b5-75.json"));
  j["blade"][2]["r_over_R"] = 0.25;
  j["blade"][4]["section"] = "b-series";
  std::ofstream(dir / "bad.json") << j.dump(2);
  const auto out = dir / "out";
  const auto r = freerun::test_support::run_cli("propeller geometry " + (dir / "bad.json").string() + " -o " +
                                                out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("bad.json: /blade/2/r_over_R"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("found 0.25"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bad.json: /blade/4/section"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("b-series"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  const auto c = freerun::test_support::run_cli("check " + source_path("cases/propellers/p4119.json") + " " +
                                                source_path("cases/propellers/b5-75.json"));
  EXPECT_EQ(c.status, 0) << c.output;
  EXPECT_NE(c.output.find("(propeller)"), std::string::npos) << c.output;
}
