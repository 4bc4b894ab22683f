// `freerun cfd captive PROGRAMME --engine openfoam|native -o DIR`: a captive programme
// run by a CFD engine into captive records (issues 5 and 8).
//
//   --engine openfoam   one OpenFOAM v1912 case per test (cfd/openfoam/), run serially or
//                       under mpirun -np N; --write-only writes the cases and run scripts,
//                       --collect reads the results of cases run before
//   --engine native     freerun's own moving-frame solver (cfd/captive_runner.*)
//
// Both engines take the engine-neutral options of cfd/drivers/captive_options.hpp.
#include <iostream>

#include "app/commands.hpp"
#include "freerun/output_dir.hpp"
#include "freerun/input_error.hpp"

#ifdef FREERUN_HAVE_CFD
#include "cfd/drivers/captive_options.hpp"
#include "cfd/drivers/captive_runner.hpp"
#include "cfd/drivers/cfd_case.hpp"
#include "cfd/drivers/free_run.hpp"
#include "cfd/mesh/body_geometry.hpp"
#include "cfd/mesh/revolution_mesher.hpp"
#endif
#ifdef FREERUN_HAVE_OPENFOAM
#include "cfd/openfoam/foam_case.hpp"
#include "cfd/openfoam/foam_environment.hpp"
#include "cfd/openfoam/openfoam_captive.hpp"
#include "cfd/openfoam/snappy_mesh.hpp"
#endif

namespace freerun::cli {

bool check_cfd_file(const std::string& tag, const std::string& file) {
#ifdef FREERUN_HAVE_CFD
  if (tag == "cfd_case") return (void)cfd::read_cfd_case(file), true;
  if (tag == "cfd_mesh") return (void)cfd::read_revolution_mesh_spec(file), true;
  if (tag == "cfd_freerun") return (void)cfd::read_cfd_free_run_settings(file), true;
  if (tag == "cfd_captive") return (void)cfd::read_captive_cfd_settings(file), true;
  if (tag == "body_geometry") return (void)cfd::read_body_geometry(file), true;
#endif
#ifdef FREERUN_HAVE_OPENFOAM
  if (tag == "openfoam_settings") return (void)cfd::openfoam::read_foam_numerics(file), true;
  if (tag == "openfoam_snappy_mesh") return (void)cfd::openfoam::read_snappy_mesh_spec(file), true;
#endif
  (void)tag, (void)file;
  return false;
}

#ifdef FREERUN_HAVE_CFD
namespace {

void cfd_captive_action(cfd::CaptiveCfdOptions o, const std::string& engine) {
  o.engine = engine == "native" ? cfd::CaptiveEngine::native : cfd::CaptiveEngine::openfoam;
  std::string why;
  if (!o.IsValid(&why)) throw InputError("", "freerun cfd captive", "valid options", why);
  if (o.engine == cfd::CaptiveEngine::native) {
    const auto setup = cfd::prepare_native_captive(o);  // every input checked before anything is written
    OutputDir dir(o.out, OutputDir::Mode::in_place);   // finished runs are skipped, interrupted ones resumed
    const auto summary = cfd::run_captive_programme(setup.programme, setup.settings, setup.options);
    const int failed = summary.count(cfd::CaptiveRunStatus::failed);
    if (failed > 0) {
      std::string msg = std::to_string(failed) + " of " + std::to_string(summary.runs.size()) + " runs gave no record:";
      for (const auto& r : summary.runs)
        if (r.status == cfd::CaptiveRunStatus::failed) msg += "\n  " + r.name + ": " + r.message;
      throw RunFailure(msg);
    }
    dir.commit();
    return;
  }
#ifdef FREERUN_HAVE_OPENFOAM
  cfd::openfoam::CampaignSummary summary;
  if (!o.write_only && !o.collect) {  // the installation before the campaign folder is made
    try {
      (void)cfd::openfoam::require_openfoam(o.np > 1);
    } catch (const cfd::openfoam::FoamError& e) {
      throw RunFailure(std::string("no campaign written: ") + e.what());
    }
  }
  OutputDir dir(o.out, OutputDir::Mode::in_place);
  try {
    summary = cfd::openfoam::run_captive_campaign(o, std::cout);
  } catch (const cfd::openfoam::FoamError& e) {
    throw RunFailure(e.what());
  }
  if (!summary.failed.empty()) {
    std::string msg = std::to_string(summary.failed.size()) + " of " + std::to_string(summary.runs) +
                      " runs gave no record:";
    for (const auto& f : summary.failed) msg += "\n  " + f;
    throw RunFailure(msg);
  }
  dir.commit();
#else
  throw RunFailure("--engine openfoam: this build has no OpenFOAM backend (cfd/openfoam)");
#endif
}

}  // namespace
#endif

void add_cfd_captive_command(CLI::App& cfd_group) {
#ifdef FREERUN_HAVE_CFD
  auto* cmd = cfd_group.add_subcommand("captive", "Run a captive programme with a CFD engine into captive records");
  static cfd::CaptiveCfdOptions o;
  static std::string engine;
  cmd->add_option("programme", o.programme, "captive programme JSON")->required()->check(readable_file());
  cmd->add_option("--engine", engine, "CFD engine: openfoam (OpenFOAM v1912 cases) or native (freerun's solver)")
      ->required()
      ->check(CLI::IsMember({"openfoam", "native"}));
  cmd->add_option("--vehicle", o.vehicle, "vehicle JSON (name, reference length and point must match the programme)")
      ->required()
      ->check(readable_file());
  cmd->add_option("--mesh", o.mesh,
                  "mesh spec: body of revolution (\"cfd_mesh\"; default: cfd-mesh.json beside the vehicle) or, "
                  "OpenFOAM only, an appended hull for snappyHexMesh (\"openfoam_snappy_mesh\", naming its appendages)");
  cmd->add_option("--level", o.level, "mesh level")
      ->check(CLI::IsMember({"coarse", "medium", "fine"}))
      ->capture_default_str();
  cmd->add_option("--cells-theta", o.cells_theta,
                  "sectors round the axis (medium level) for tests that need a full-revolution mesh")
      ->check(key_domain("pipeline", "/levels/*/captive/cells_theta"))
      ->capture_default_str();
  cmd->add_option("--settings", o.settings,
                  "engine numerics file (openfoam: \"freerun\": \"openfoam_settings\"; native: \"cfd_captive\", default cfd-captive.json beside the vehicle); default: the engine's defaults")
      ->check(readable_file());
  cmd->add_option("--np", o.np, "ranks per run (decomposePar + mpirun -np N; native: OpenMP threads per run)")
      ->check(key_domain("pipeline", "/levels/*/captive/ranks_per_run"))
      ->capture_default_str();
  cmd->add_option("--parallel-runs", o.parallel_runs, "native: runs side by side, each with --np threads")
      ->check(key_domain("pipeline", "/levels/*/captive/parallel_runs"))
      ->capture_default_str();
  cmd->add_flag("--write-only", o.write_only,
                "write the cases and one run script per test plus run-all.sh; run nothing");
  cmd->add_flag("--collect", o.collect, "read the results of cases run before and write the records");
  cmd->add_option("-o,--output", o.out, "campaign directory: cases/<run>/, <run>.csv + <run>.json, campaign.json")
      ->required();
  set_action(cmd, [] {
    cfd::CaptiveCfdOptions opts = o;
    opts.command = "freerun cfd captive " + o.programme + " --engine " + engine + " --vehicle " + o.vehicle +
                   (o.mesh.empty() ? "" : " --mesh " + o.mesh) +
                   (o.settings.empty() ? "" : " --settings " + o.settings) + " --level " + o.level +
                   " --np " + std::to_string(o.np) +
                   (o.parallel_runs > 1 ? " --parallel-runs " + std::to_string(o.parallel_runs) : "") + (o.write_only ? " --write-only" : "") +
                   (o.collect ? " --collect" : "") + " -o " + o.out;
    cfd_captive_action(opts, engine);
  });
#else
  (void)cfd_group;
#endif
}

}  // namespace freerun::cli
