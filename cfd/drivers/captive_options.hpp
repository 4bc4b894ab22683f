#pragma once
// Engine-neutral options of a CFD captive campaign (`freerun cfd captive`, issues 5 and
// 8): which programme, which vehicle and mesh, how many ranks, and whether the campaign
// is run here, only written for a batch system, or only collected afterwards. Both
// engines (the native moving-frame solver, cfd/captive_runner.*, and the OpenFOAM
// backend, cfd/openfoam/) take this struct; engine-specific numerics live with each
// engine. Header only, so that either engine can include it without the other.
#include <string>

namespace freerun::cfd {

enum class CaptiveEngine { native, openfoam };

struct CaptiveCfdOptions {
  CaptiveEngine engine = CaptiveEngine::openfoam;
  std::string programme;      ///< captive programme JSON ("freerun": "captive_programme")
  std::string vehicle;        ///< vehicle JSON; its name and reference point must be the programme's
  std::string mesh;           ///< body-of-revolution mesh spec ("cfd_mesh"); "" = cfd-mesh.json beside the vehicle
  std::string level = "medium";  ///< coarse | medium | fine (the mesh spec's levels)
  /// Sectors round the axis (at the medium level; scaled with the level) when a test is
  /// not axisymmetric and the mesh spec is a wedge: the run uses a full revolution.
  int cells_theta = 24;
  int np = 1;                 ///< ranks per run (1: serial)
  int parallel_runs = 1;      ///< native engine: runs side by side (each with np threads)
  std::string settings;       ///< engine-specific numerics file ("" = the engine's documented defaults)
  bool write_only = false;    ///< write the cases and run scripts, run nothing
  bool collect = false;       ///< read the results of cases run before, write the records
  std::string out;            ///< campaign directory: cases/<run>/, records, campaign.json
  std::string command;        ///< the command line, for the campaign summary

  bool IsValid(std::string* error) const {
    auto fail = [&](const std::string& m) {
      if (error) *error = m;
      return false;
    };
    if (programme.empty()) return fail("no captive programme given");
    if (out.empty()) return fail("no output directory given (-o)");
    if (level != "coarse" && level != "medium" && level != "fine")
      return fail("--level must be coarse, medium or fine, not '" + level + "'");
    if (np < 1) return fail("--np must be at least 1, not " + std::to_string(np));
    if (parallel_runs < 1) return fail("parallel runs must be at least 1, not " + std::to_string(parallel_runs));
    if (parallel_runs > 1 && engine != CaptiveEngine::native)
      return fail("runs side by side (parallel runs " + std::to_string(parallel_runs) + ") are for the native engine only");
    if (cells_theta < 3) return fail("--cells-theta must be at least 3, not " + std::to_string(cells_theta));
    if (write_only && collect) return fail("--write-only and --collect exclude each other");
    return true;
  }
};

}  // namespace freerun::cfd
