#pragma once
// `freerun cfd run CASE`: the steady (SIMPLE) or transient (PIMPLE) run of a case file,
//   for each iteration: moveMesh(); simple/pimple step (momentumPredictor(); while
//   (pimple.correct()) pressureCorrector(); turbulence->correct()); forces; checks.
// Writes to the output directory: residuals.csv, forces.csv (per patch, pressure/viscous
// /total in N and as coefficients, body axes), forces.json sidecar (resolved case,
// freerun version), checkpoint.bin (every checkpoint_interval iterations, written to a
// temporary file and renamed, so the last good checkpoint survives a crash), fields.vtk.
// Restart from checkpoint.bin continues bit-for-bit (the state written is the complete
// solver state). Convergence: every residual below residual_tolerance, or the relative
// change of the total force magnitude over force_window iterations below
// force_tolerance. Divergence (a non-finite value, or |U| > 100 U_inf): the run stops
// with the iteration, cell, position and field, and keeps the last good checkpoint.
#include <string>

#include "cfd/cfd_case.hpp"
#include "cfd/forces.hpp"

namespace freerun::cfd {

enum class RunStatus { converged, max_iterations, diverged };

struct RunSummary {
  RunStatus status = RunStatus::max_iterations;
  std::string message;
  int iterations = 0;
  std::vector<PatchForces> forces;  ///< last iteration, body axes
  double wall_time_s = 0;
  int n_cells = 0;
};

struct RunOptions {
  bool restart = false;
  bool quiet = false;
  int max_iterations_override = -1;  ///< stop after this iteration number (tests)
};

RunSummary run_case(const CfdCase& c, const RunOptions& o);

}  // namespace freerun::cfd
