#pragma once
// Running the freerun executable from a test: its exit status and everything it printed
// (stdout and stderr together). FREERUN_BINARY is defined by the test's CMake target.
#include <sys/wait.h>

#include <cstdio>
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

}  // namespace freerun::test_support
