#pragma once
// `freerun cfd captive PROGRAMME --engine openfoam` (issue 8): every test of a captive
// programme as an OpenFOAM v1912 case (foam_case.hpp), run here or on a batch system, its
// forces (foam_forces.hpp) read back into captive records (identification/
// captive_record.hpp) of the same format as every other producer's, so that `freerun
// identify` takes them unchanged. Producer {"name": "openfoam", "version": "v1912", ...}.
//
// Layout of the campaign directory DIR:
//   DIR/meshes/<label>/      polyMesh of each mesh used (wedge and/or full revolution)
//   DIR/cases/<run>/         one complete case per run, with run.sh
//   DIR/run-all.sh           runs every case's run.sh in turn, then collects
//   DIR/<run>.csv/.json      the records; DIR/campaign.json the summary
//
// Modes: default writes, runs (serially, one case after the other) and collects;
// write_only writes the cases and scripts only (no OpenFOAM needed); collect reads cases
// run before. Collection checks each case (freerun-status present with the case's id
// and exit 0, no "FOAM FATAL" in a log, one postProcessing start folder newer than the
// run's start, the end time or the steady convergence reached, forces finite and
// bounded, a steady force settled over the last window) and names every case that fails;
// a failed case gets no record, and a record of that name left by an earlier collection
// is removed (as it is when the case is written again).
//
// Records of steady runs hold the converged force at every sample time of the test
// (the steady solution of a test whose motion is steady). Wedge runs (straight tow):
// X = the wedge's X times 2 pi / wedge angle, the other components zero by axisymmetry.
// Moving-mesh runs: forces rotated into the body axes of each instant and moments taken
// about the reference point's position at that instant.
#include <iosfwd>
#include <string>
#include <vector>

#include "cfd/drivers/captive_options.hpp"
#include "cfd/openfoam/foam_case.hpp"
#include "identification/captive_programme.hpp"
#include "identification/captive_record.hpp"

namespace freerun::cfd::openfoam {

struct CampaignSummary {
  std::size_t runs = 0;
  std::vector<std::string> cases;     ///< case directories written or collected
  std::vector<std::string> records;   ///< record sidecars written
  std::vector<std::string> failed;    ///< "<run>: <why>", one per run without a record
  double wall_time_s = 0;             ///< sum of the runs' wall times (run mode)
};

/// Write, run and/or collect a campaign (see above). Bad input (programme, vehicle, mesh
/// spec, a test the backend cannot run) throws InputError before anything is written;
/// OpenFOAM missing throws FoamError before anything is written. Progress goes to `log`.
CampaignSummary run_captive_campaign(const CaptiveCfdOptions& o, std::ostream& log,
                                     const FoamNumerics& numerics = {});

/// What a case gave: a record, or the reason there is none.
struct CaseOutcome {
  bool ok = false;
  std::string reason;
  identification::CaptiveRecord record;
};

/// Check one case run before and read it into a record (name, vehicle, programme and
/// reference point from `meta`; the test, mesh and numerics from the case's case.json).
CaseOutcome collect_case(const std::string& case_dir, const identification::CaptiveRecord& meta);

}  // namespace freerun::cfd::openfoam
