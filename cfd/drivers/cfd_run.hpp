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
#include <optional>
#include <string>

#include <memory>

#include "cfd/drivers/cfd_case.hpp"
#include "cfd/numerics/forces.hpp"
#include "cfd/models/ssg_lrr_model.hpp"
#include "cfd/models/sst_model.hpp"

namespace freerun::cfd {

enum class RunStatus { converged, max_iterations, diverged };

struct RunSummary {
  RunStatus status = RunStatus::max_iterations;
  std::string message;
  int iterations = 0;
  std::vector<PatchForces> forces;  ///< last iteration, body axes
  std::optional<Vec3> trip_wire_N;   ///< the trip wire's force, body axes, if the case has one
  double wall_time_s = 0;
  /// Process CPU time of the iterations alone (the solver steps, the forces and the
  /// histories of every iteration; not the mesh, the setup, the potential start or the
  /// end-of-run output): the cost per cell-iteration of bench/cfd/polymesh_bench.cpp.
  double iterations_cpu_s = 0;
  int n_cells = 0;
};

struct RunOptions {
  bool restart = false;
  bool quiet = false;
  int max_iterations_override = -1;  ///< stop after this iteration number (tests)
};

RunSummary run_case(const CfdCase& c, const RunOptions& o);

/// The initial fields, boundary conditions and turbulence model of a case on its mesh.
/// earth_frame = false: U_inf = speed x direction past a fixed mesh. earth_frame = true (a
/// vehicle moving through water at rest, moving_frame.hpp): U is the earth-frame velocity,
/// 0 initially and on inflow faces; the no-slip walls (`walls`) are to be handed to
/// IncompressibleFlow::set_frame as moving walls. k and omega inflow values from the
/// case's speed either way.
struct CaseFields {
  FlowState state;
  std::unique_ptr<TurbulenceModel> turbulence;
  SstModel* sst = nullptr;  ///< the turbulence model if it is k-omega SST
  SsgLrrModel* rsm = nullptr;  ///< the turbulence model if it is SSG/LRR-omega
  std::vector<int> walls;   ///< no-slip wall patches
};
CaseFields make_case_fields(const CfdCase& c, const FvMesh& fm, bool earth_frame);

/// 2 pi / wedge angle for a wedge mesh (two wedge patches), else 1.
double wedge_scale(const Mesh& m);

}  // namespace freerun::cfd
