#include "freerun/stage_progress.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using freerun::StageOutcome;
using freerun::StageProgress;

namespace {
std::vector<std::string> lines(const std::ostringstream& o) {
  std::vector<std::string> v;
  std::istringstream in(o.str());
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}
}  // namespace

// Numbered lines, elapsed times from the clock, and an estimate from the stages of the same kind.
TEST(StageProgress, NumbersStagesAndEstimatesFromTheirKind) {
  double now = 0;
  std::ostringstream out;
  StageProgress p(out, {"captive", "cfd-a", "cfd-b", "compare-a"}, "", [&] { return now; });
  p.started("captive");
  now = 100;
  p.finished("captive", StageOutcome::ran);
  p.started("cfd-a");
  now = 160;
  p.finished("cfd-a", StageOutcome::ran);
  p.finished("cfd-b", StageOutcome::skipped);
  p.started("compare-a");
  now = 162.5;
  p.finished("compare-a", StageOutcome::ran);
  const auto l = lines(out);
  ASSERT_EQ(l.size(), 7u) << out.str();
  EXPECT_EQ(l[0], "[1/4] captive started");
  EXPECT_EQ(l[1], "[1/4] captive ran in 1 min 40 s; 3 stages left, not yet timed");
  EXPECT_EQ(l[2], "[2/4] cfd-a started");
  // cfd-b estimated by cfd-a's 60 s; compare-a has no time of its kind yet
  EXPECT_EQ(l[3], "[2/4] cfd-a ran in 1 min 00 s; 2 stages left, about 1 min 00 s and 1 not yet timed");
  EXPECT_EQ(l[4], "[3/4] cfd-b up to date, skipped; 1 stage left, not yet timed");
  EXPECT_EQ(l[6], "[4/4] compare-a ran in 2.5 s; nothing left");
}

// The times of an earlier invocation are kept in the times file and estimate the next one.
TEST(StageProgress, RemembersTimesBetweenInvocations) {
  const auto file = (fs::path(testing::TempDir()) / "stage-times.json").string();
  fs::remove(file);
  double now = 0;
  {
    std::ostringstream out;
    StageProgress p(out, {"a", "b"}, file, [&] { return now; });
    p.started("a");
    now = 3;
    p.finished("a", StageOutcome::ran);
    p.started("b");
    now = 10;
    p.finished("b", StageOutcome::ran);
  }
  std::ostringstream out;
  StageProgress p(out, {"a", "b"}, file, [&] { return now; });
  p.finished("a", StageOutcome::skipped);
  EXPECT_EQ(lines(out).at(0), "[1/2] a up to date, skipped; 1 stage left, about 7.0 s");
  EXPECT_DOUBLE_EQ(p.times().at("a"), 3.0);
  // an unreadable times file loses only the estimate
  std::ofstream(file) << "{not json";
  std::ostringstream out2;
  StageProgress q(out2, {"a", "b"}, file, [&] { return now; });
  q.finished("a", StageOutcome::skipped);
  EXPECT_EQ(lines(out2).at(0), "[1/2] a up to date, skipped; 1 stage left, not yet timed");
}

TEST(StageProgress, Durations) {
  EXPECT_EQ(StageProgress::duration(0.04), "0.0 s");
  EXPECT_EQ(StageProgress::duration(59.94), "59.9 s");
  EXPECT_EQ(StageProgress::duration(245), "4 min 05 s");
  EXPECT_EQ(StageProgress::duration(3725), "1 h 02 min");
}
