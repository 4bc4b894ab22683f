#pragma once
// Running the freerun executable from a test: its exit status and everything it printed
// (stdout and stderr together). FREERUN_BINARY (and FREERUN_SOURCE_DIR where the cases
// are read) is defined by the test's CMake target.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

namespace freerun::test_support {

struct CliResult {
  int status = -1;
  std::string output;
};

/// `freerun ARGS 2>&1`
inline CliResult run_cli(const std::string& args) {
  const std::string cmd = std::string(FREERUN_BINARY) + " " + args + " 2>&1";
  CliResult r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return {-1, "popen failed: " + cmd};
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
  const int rc = ::pclose(p);
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;  // -1: killed by a signal
  return r;
}

#ifdef FREERUN_SOURCE_DIR
/// PATH (relative to the source tree, e.g. "cases/bb2/vehicle.json") as an absolute path.
inline std::string source_path(const std::string& path) { return std::string(FREERUN_SOURCE_DIR) + "/" + path; }
#endif

/// NAME under gtest's temporary directory, removed if it exists (the run makes it).
inline std::filesystem::path fresh_dir(const std::string& name) {
  std::filesystem::path d = std::filesystem::path(testing::TempDir()) / name;
  std::filesystem::remove_all(d);
  return d;
}

/// The stage lines of `freerun pipeline` ("[k/N] <stage> ran in ..." or "[k/N] <stage>
/// up to date, skipped; ..."): stage -> whether it ran.
inline std::map<std::string, bool> pipeline_stages(const std::string& output) {
  std::map<std::string, bool> ran;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string name, what;
    l >> name;
    if (!name.empty() && name.front() == '[') l >> name;  // the "[k/N]" of the progress line
    l >> what;
    if (what == "ran" || what == "up") ran[name] = what == "ran";
  }
  return ran;
}

}  // namespace freerun::test_support
