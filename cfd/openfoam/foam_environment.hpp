#pragma once
// Where OpenFOAM is and how its applications are started (openfoam-debian12.md section 2):
// Debian's v1912 puts the applications in /usr/bin and needs only WM_PROJECT_DIR
// (/usr/share/openfoam) in the environment; Open MPI needs OMPI_ALLOW_RUN_AS_ROOT(_CONFIRM)
// when run as root. The bashrc is not sourced (it fails on the unpackaged bin/ scripts).
#include <optional>
#include <stdexcept>
#include <string>

namespace freerun::cfd::openfoam {

/// OpenFOAM cannot be used here, or a run could not be started (not bad input).
class FoamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FoamInstallation {
  std::string project_dir;  ///< WM_PROJECT_DIR (holds etc/controlDict)
  std::string bin_dir;      ///< directory of simpleFoam, pimpleFoam, decomposePar
  std::string mpirun;       ///< path of mpirun ("" if absent)
};

/// Find OpenFOAM: WM_PROJECT_DIR from the environment or /usr/share/openfoam, the
/// applications on PATH or in /usr/bin. nullopt, with the reason in `why`, if absent.
std::optional<FoamInstallation> find_openfoam(std::string* why = nullptr);

/// find_openfoam() or a FoamError naming what is missing and how to install it.
FoamInstallation require_openfoam(bool need_mpi);

/// Run `bash script` in `dir` with the OpenFOAM environment; stdout and stderr to `log`.
/// Returns the exit status (-1 if it could not be started).
int run_script(const FoamInstallation& foam, const std::string& dir, const std::string& script,
               const std::string& log);

}  // namespace freerun::cfd::openfoam
