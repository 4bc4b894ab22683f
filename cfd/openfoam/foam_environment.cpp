#include "cfd/openfoam/foam_environment.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace freerun::cfd::openfoam {
namespace {

namespace fs = std::filesystem;

std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream s(path ? path : "");
  std::string d;
  while (std::getline(s, d, ':')) {
    if (d.empty()) continue;
    const fs::path p = fs::path(d) / name;
    if (::access(p.c_str(), X_OK) == 0) return p.string();
  }
  const fs::path p = fs::path("/usr/bin") / name;
  return ::access(p.c_str(), X_OK) == 0 ? p.string() : "";
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::optional<FoamInstallation> find_openfoam(std::string* why) {
  FoamInstallation f;
  const char* env = std::getenv("WM_PROJECT_DIR");
  f.project_dir = env && *env ? env : "/usr/share/openfoam";
  if (!fs::exists(fs::path(f.project_dir) / "etc" / "controlDict")) {
    if (why) *why = "no OpenFOAM installation: " + f.project_dir + "/etc/controlDict does not exist";
    return std::nullopt;
  }
  for (const char* app : {"simpleFoam", "pimpleFoam", "decomposePar"}) {
    const std::string p = find_on_path(app);
    if (p.empty()) {
      if (why) *why = std::string("no OpenFOAM application '") + app + "' on PATH or in /usr/bin";
      return std::nullopt;
    }
    f.bin_dir = fs::path(p).parent_path().string();
  }
  f.mpirun = find_on_path("mpirun");
  return f;
}

FoamInstallation require_openfoam(bool need_mpi) {
  std::string why;
  const auto f = find_openfoam(&why);
  if (!f)
    throw FoamError(why +
                    "; install the Debian package openfoam (bash setup.sh deps does), or write the "
                    "cases with --write-only and run them where OpenFOAM is");
  if (need_mpi && f->mpirun.empty())
    throw FoamError("--np > 1 needs mpirun (Debian package openmpi-bin), which is not on PATH");
  return *f;
}

int run_script(const FoamInstallation& foam, const std::string& dir, const std::string& script,
               const std::string& log) {
  std::string cmd = "cd " + shell_quote(dir) + " && WM_PROJECT_DIR=" + shell_quote(foam.project_dir) +
                    " PATH=" + shell_quote(foam.bin_dir) + ":\"$PATH\" bash " + shell_quote(script) + " > " +
                    shell_quote(log) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc == -1) return -1;
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + (WIFSIGNALED(rc) ? WTERMSIG(rc) : 0);
}

}  // namespace freerun::cfd::openfoam
