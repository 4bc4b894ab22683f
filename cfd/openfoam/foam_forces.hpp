#pragma once
// The output of OpenFOAM's `forces` function object (v1912, openfoam-debian12.md section
// 6.9): postProcessing/<name>/<startTime>/force.dat and moment.dat, comment lines starting
// with '#', the last of them the column header ("# Time total_x total_y total_z
// pressure_x ... viscous_z"), data rows with the vectors in parentheses. Columns are found
// by the header's names, not by position. Forces in N (rho = rhoInf), moments in N m about
// the function object's CofR, in the mesh's global axes.
//
// A folder that holds more than one start time, or a force_0.dat beside force.dat (what
// OpenFOAM writes when it runs again into an existing folder), is stale output: reading it
// is refused (FoamError), so that no record is made from forces of an earlier run.
#include <string>
#include <vector>

#include "freerun/kinematics.hpp"

namespace freerun::cfd::openfoam {

struct ForceHistory {
  std::vector<double> time;                      ///< s (steady runs: iteration)
  std::vector<Vec3> force, pressure_force, viscous_force;  ///< N, mesh axes
  std::vector<Vec3> moment, pressure_moment, viscous_moment;  ///< N m about CofR, mesh axes
  std::string force_file, moment_file;
};

/// Read one .dat file: rows of time and the named vector groups. Throws FoamError naming
/// the file and line when the header or a row is not what is expected.
struct VectorTable {
  std::vector<double> time;
  std::vector<Vec3> total, pressure, viscous;
};
VectorTable read_vector_table(const std::string& file);

/// The force and moment history of postProcessing/<function_name>/ in `case_dir`.
ForceHistory read_force_history(const std::string& case_dir, const std::string& function_name = "forces");

}  // namespace freerun::cfd::openfoam
