// `freerun cfd captive`: exit status and messages of the command (README exit codes).
#include <array>
#include <cstdio>
#include <string>

#include "test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace freerun::cfd::openfoam {
namespace {

using namespace testing;

using Result = freerun::test_support::CliResult;
Result run(const std::string& args) { return freerun::test_support::run_cli(args); }

std::string common(const fs::path& out) {
  return data("spheroid-tow.json") + " --vehicle " + data("spheroid-vehicle.json") + " --mesh " +
         data("spheroid-mesh.json") + " --level coarse -o " + out.string();
}

TEST(CfdCaptiveCommand, NativeEngineWithoutItsSettingsFileIsBadInputExit2) {
  // the native engine (cfd/captive_runner) needs its numerics: --settings or
  // cfd-captive.json beside the vehicle; the test vehicle has none
  const fs::path d = scratch();
  const Result r = run("cfd captive --engine native " + common(d / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("cfd_captive"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(CfdCaptiveCommand, OpenFoamMissingExit3NothingWritten) {
  const fs::path d = scratch();
  const Result m = [&] {
    ScopedEnv env("WM_PROJECT_DIR", "/nonexistent-openfoam");
    return run("cfd captive --engine openfoam " + common(d / "out"));
  }();
  EXPECT_EQ(m.status, 3) << m.output;
  EXPECT_NE(m.output.find("no OpenFOAM installation"), std::string::npos) << m.output;
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(CfdCaptiveCommand, BadSettingsFileIsBadInputExit2) {
  const fs::path d = scratch();
  write_file(d / "settings.json", R"({"freerun": "openfoam_settings", "steady_iteration": 100})");
  const Result r = run("cfd captive --engine openfoam --write-only --settings " + (d / "settings.json").string() + " " +
                       common(d / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("steady_iteration"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "out" / "cases"));
}

TEST(CfdCaptiveCommand, WriteOnlyThenCollectNamesTheCaseThatDidNotRun) {
  const fs::path d = scratch();
  ScopedEnv env("WM_PROJECT_DIR", "/nonexistent-openfoam");  // neither mode needs OpenFOAM
  const Result w = run("cfd captive --engine openfoam --write-only " + common(d / "out"));
  ASSERT_EQ(w.status, 0) << w.output;
  EXPECT_TRUE(fs::exists(d / "out" / "run-all.sh"));
  const Result c = run("cfd captive --engine openfoam --collect " + common(d / "out"));
  EXPECT_EQ(c.status, 3) << c.output;
  EXPECT_NE(c.output.find("tow: not run"), std::string::npos) << c.output;
  EXPECT_FALSE(fs::exists(d / "out" / "tow.json"));
}

}  // namespace
}  // namespace freerun::cfd::openfoam
