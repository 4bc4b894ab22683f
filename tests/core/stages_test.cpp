// The pipeline's stage bookkeeping (freerun/stages.hpp): a stage is skipped when its key
// and outputs are unchanged; a stage with a resume directory finds the partial work of an
// interrupted run of the same key, and starts afresh when an input changed.
#include "freerun/stages.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;
using namespace freerun;

namespace {
fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("freerun-stages-test-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(Stages, ResumeDirectoryKeepsTheWorkOfTheSameKeyAndIsEmptiedForAnother) {
  const fs::path d = fresh("resume");
  const std::string input = (d / "input.txt").string(), work = (d / "work" / "run").string();
  std::ofstream(input) << "a";
  StageSpec s;
  s.name = "run";
  s.inputs = {input};
  s.outputs = {work};
  s.resume_dir = work;
  // an "interrupted" first attempt: the stage leaves partial work and throws
  int calls = 0;
  bool found_partial = false;
  s.run = [&] {
    ++calls;
    found_partial = fs::exists(work + "/partial.txt");
    if (calls == 1) {
      std::ofstream(work + "/partial.txt") << "half done";
      throw std::runtime_error("interrupted");
    }
    std::ofstream(work + "/result.txt") << "done";
  };
  StageRunner runner((d / "work").string());
  EXPECT_THROW(runner.run(s), std::runtime_error);
  EXPECT_FALSE(fs::exists(d / "work" / "stages" / "run.json"));  // no record: it runs again
  EXPECT_TRUE(StageRunner::holds_work_of(work, runner.key(s)));
  // the same inputs: the stage finds its partial work
  EXPECT_EQ(runner.run(s), StageOutcome::ran);
  EXPECT_TRUE(found_partial);
  EXPECT_EQ(read(work + "/result.txt"), "done");
  // up to date: skipped, not called
  EXPECT_EQ(runner.run(s), StageOutcome::skipped);
  EXPECT_EQ(calls, 2);
  // an input changes: the directory is emptied before the stage runs
  std::ofstream(input) << "b";
  EXPECT_FALSE(StageRunner::holds_work_of(work, runner.key(s)));
  EXPECT_EQ(runner.run(s), StageOutcome::ran);
  EXPECT_FALSE(found_partial);
  EXPECT_FALSE(fs::exists(work + "/partial.txt"));
  EXPECT_TRUE(StageRunner::holds_work_of(work, runner.key(s)));
  EXPECT_EQ(calls, 3);
}

TEST(Stages, ParametersAreInTheKey) {
  const fs::path d = fresh("params");
  StageSpec s;
  s.name = "p";
  s.parameters = {{"level", "coarse"}};
  s.outputs = {(d / "out.txt").string()};
  int calls = 0;
  s.run = [&] {
    ++calls;
    std::ofstream(d / "out.txt") << calls;
  };
  StageRunner runner(d.string());
  const std::string k1 = runner.key(s);
  runner.run(s);
  runner.run(s);
  EXPECT_EQ(calls, 1);
  s.parameters["level"] = "medium";
  EXPECT_NE(runner.key(s), k1);
  runner.run(s);
  EXPECT_EQ(calls, 2);
}
