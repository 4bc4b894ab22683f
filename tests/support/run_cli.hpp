#pragma once
// Running the freerun executable from a test: its exit status and everything it printed
// (stdout and stderr together). FREERUN_BINARY is defined by the test's CMake target.
#include <sys/wait.h>

#include <cstdio>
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
