// Output folders whole or absent (freerun/output_dir.hpp): a staged folder appears only at
// commit and replaces the previous one whole; an abandoned one leaves the previous result;
// a second writer is refused naming the holder; a dead holder's lock is taken over; a
// reader refuses a folder an in-place writer has not finished.
#include "freerun/output_dir.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "freerun/input_error.hpp"

namespace fs = std::filesystem;
using freerun::InputError;
using freerun::OutputDir;

namespace {

class OutputDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("freerun-output-dir-" + std::to_string(::getpid()) + "-" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static std::string host() {
    char b[256] = {};
    ::gethostname(b, sizeof b - 1);
    return b;
  }
  std::string message_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path root_;
};

TEST_F(OutputDirTest, StagedFolderAppearsWholeAtCommitAndReplacesThePrevious) {
  const fs::path out = root_ / "run";
  {
    OutputDir d(out.string(), OutputDir::Mode::staged);
    std::ofstream(fs::path(d.path()) / "a.txt") << "first";
    EXPECT_FALSE(fs::exists(out));  // nothing at the final path before commit
    EXPECT_TRUE(fs::exists(root_ / ".run.lock"));
    d.commit();
  }
  EXPECT_EQ(read(out / "a.txt"), "first");
  {
    OutputDir d(out.string(), OutputDir::Mode::staged);
    std::ofstream(fs::path(d.path()) / "b.txt") << "second";
    EXPECT_EQ(read(out / "a.txt"), "first");  // the previous result until commit
    d.commit();
  }
  EXPECT_FALSE(fs::exists(out / "a.txt"));  // replaced whole, not merged
  EXPECT_EQ(read(out / "b.txt"), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(root_), fs::directory_iterator()), 1);  // no lock, no partial
}

TEST_F(OutputDirTest, AnAbandonedWriteLeavesThePreviousResult) {
  const fs::path out = root_ / "run";
  {
    OutputDir d(out.string(), OutputDir::Mode::staged);
    std::ofstream(fs::path(d.path()) / "a.txt") << "first";
    d.commit();
  }
  {
    OutputDir d(out.string(), OutputDir::Mode::staged);
    std::ofstream(fs::path(d.path()) / "a.txt") << "half";
  }  // no commit: an exception, a failed run
  EXPECT_EQ(read(out / "a.txt"), "first");
  EXPECT_EQ(std::distance(fs::directory_iterator(root_), fs::directory_iterator()), 1);
}

TEST_F(OutputDirTest, ASecondWriterIsRefusedNamingTheHolder) {
  const fs::path out = root_ / "run";
  OutputDir first(out.string(), OutputDir::Mode::staged);
  const std::string msg = message_of([&] { OutputDir second(out.string(), OutputDir::Mode::staged); });
  EXPECT_NE(msg.find("being written by pid " + std::to_string(::getpid())), std::string::npos) << msg;
  EXPECT_NE(msg.find(host()), std::string::npos) << msg;
  EXPECT_NE(msg.find(".run.lock"), std::string::npos) << msg;
}

TEST_F(OutputDirTest, ALockOfADeadProcessIsTakenOver) {
  const fs::path out = root_ / "run";
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);  // a pid that no process has now
  std::ofstream(root_ / ".run.lock") << "pid " << child << "\nhost " << host() << "\nsince 2026-01-01T00:00:00Z\n";
  std::ofstream(root_ / (".run.partial-" + std::to_string(child)));  // its partial folder
  OutputDir d(out.string(), OutputDir::Mode::staged);
  d.commit();
  EXPECT_TRUE(fs::is_directory(out));
  EXPECT_FALSE(fs::exists(root_ / (".run.partial-" + std::to_string(child))));
}

TEST_F(OutputDirTest, InPlaceFolderIsMarkedUntilCommitAndReadersRefuseIt) {
  const fs::path out = root_ / "cfd";
  {
    OutputDir d(out.string(), OutputDir::Mode::in_place);
    EXPECT_EQ(d.path(), out.string());
    EXPECT_TRUE(fs::exists(out / freerun::incomplete_marker));
  }  // killed or failed: the marker stays, the checkpoints with it
  const std::string msg = message_of([&] { freerun::require_complete(out.string(), "a run directory"); });
  EXPECT_NE(msg.find("unfinished write by pid " + std::to_string(::getpid())), std::string::npos) << msg;
  {
    OutputDir d(out.string(), OutputDir::Mode::in_place);  // the rerun resumes in the same folder
    d.commit();
  }
  EXPECT_NO_THROW(freerun::require_complete(out.string(), "a run directory"));
}

TEST_F(OutputDirTest, AnOutputPathThatIsAFileIsBadInputNamingTheOption) {
  std::ofstream(root_ / "f") << "x";
  std::string msg = message_of([&] { OutputDir d((root_ / "f").string(), OutputDir::Mode::staged, "--output"); });
  EXPECT_NE(msg.find("--output"), std::string::npos) << msg;
  EXPECT_NE(msg.find("a file"), std::string::npos) << msg;
  msg = message_of([&] { OutputDir d((root_ / "f" / "sub").string(), OutputDir::Mode::staged); });
  EXPECT_NE(msg.find("is a file"), std::string::npos) << msg;
  msg = message_of([&] { freerun::check_output_file(root_.string(), "-o"); });
  EXPECT_NE(msg.find("a directory"), std::string::npos) << msg;
  EXPECT_EQ(std::distance(fs::directory_iterator(root_), fs::directory_iterator()), 1);  // only f
}

}  // namespace
