// `freerun captive --model rom` and `freerun identify`: issue 3.
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "freerun/coefficients.hpp"
#include "freerun/json_input.hpp"
#include "freerun/output_dir.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/vehicle.hpp"
#include "freerun/version.hpp"
#include "identification/captive_programme.hpp"
#include "identification/captive_record.hpp"
#include "identification/coefficient_fit.hpp"
#include "identification/fit_report.hpp"
#include "identification/harmonic_analysis.hpp"
#include "identification/identify.hpp"
#include "identification/term_selection.hpp"
#include "rom/virtual_captive.hpp"

namespace freerun::cli {
namespace {

namespace fs = std::filesystem;
using namespace freerun::identification;

struct CaptiveOptions {
  std::string model = "rom";
  std::string programme, coefficients, out;
  double noise = 0.0;
  std::uint64_t seed = 1;
  std::string noise_reference = "programme";
};

void captive_action(const CaptiveOptions& o) {
  const CaptiveProgramme prog = load_programme(o.programme);
  if (o.coefficients.empty())
    throw InputError("", "--coefficients", "a coefficient file for the fast model", "none");
  CoefficientSet c = load_coefficients(o.coefficients);
  if (!(std::isfinite(o.noise) && o.noise >= 0 && o.noise < 1))
    throw InputError("", "--noise", "a force noise from 0 to 1 (a fraction of each channel's RMS)", format_number(o.noise));
  rom::CaptiveNoise noise;
  noise.fraction = o.noise;
  noise.seed = o.seed;
  noise.reference = o.noise_reference == "record" ? rom::CaptiveNoise::Reference::record
                                                  : rom::CaptiveNoise::Reference::programme;
  const auto records = rom::run_virtual_captive(prog, c, noise, o.coefficients);
  OutputDir dir(o.out, OutputDir::Mode::staged);
  std::size_t samples = 0;
  for (const auto& r : records) {
    write_record(dir.path(), r);
    samples += r.samples.size();
  }
  nlohmann::json summary;
  summary["freerun"] = "captive_campaign";
  summary["freerun_version"] = version();
  summary["programme_file"] = o.programme;
  summary["programme"] = prog.resolved;
  summary["model"] = "rom";
  summary["coefficients"] = o.coefficients;
  summary["noise"] = rom::to_json(noise);
  nlohmann::json names = nlohmann::json::array();
  for (const auto& r : records) names.push_back(r.name);
  summary["records"] = names;
  write_json_atomic((fs::path(dir.path()) / "campaign.json").string(), summary);
  dir.commit();
  std::cout << prog.name << " (" << prog.vehicle << "): " << records.size() << " virtual captive records, "
            << samples << " samples, fast model with " << o.coefficients;
  if (o.noise > 0) std::cout << ", noise " << o.noise << " (" << o.noise_reference << " RMS, seed " << o.seed << ")";
  std::cout << "\nwritten to " << o.out << "\n";
}

struct IdentifyOptions {
  std::vector<std::string> records;
  std::string vehicle, out, report, base, loss = "none";
  std::vector<std::string> add, drop;
  double loss_scale = 0.0;
  int reweight_passes = 2;
  bool no_harmonic = false;
  bool skip_bad_records = false;
  double numerical_uncertainty = 0.0;
  int numerical_refits = 200;
};

std::string format_value(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

void identify_action(const IdentifyOptions& o, const std::string& command) {
  if (!(o.numerical_uncertainty >= 0 && o.numerical_uncertainty <= 0.5))
    throw InputError("", "--numerical-uncertainty", "a relative uncertainty of the records' forces from 0 to 0.5",
                     format_value(o.numerical_uncertainty));
  if (o.reweight_passes < 0 || o.reweight_passes > 20)
    throw InputError("", "--reweight-passes", "0 to 20 passes", std::to_string(o.reweight_passes));
  if (o.numerical_refits < 2)
    throw InputError("", "--numerical-refits", "at least 2 refits", std::to_string(o.numerical_refits));
  check_output_file(o.out, "-o");
  if (!o.report.empty()) check_output_file(o.report, "--report");
  IdentifyRequest rq;
  rq.skip_bad_records = o.skip_bad_records;
  rq.records = o.records;
  rq.vehicle = o.vehicle;
  rq.out = o.out;
  rq.report = o.report;
  rq.base = o.base;
  rq.add = o.add;
  rq.drop = o.drop;
  rq.loss = o.loss == "huber" ? Loss::huber : (o.loss == "cauchy" ? Loss::cauchy : Loss::none);
  rq.loss_scale = o.loss_scale;
  rq.reweight_passes = o.reweight_passes;
  rq.harmonic = !o.no_harmonic;
  rq.numerical_uncertainty = o.numerical_uncertainty;
  rq.numerical_refits = o.numerical_refits;
  rq.command = command;
  const IdentifyOutcome res = identify(rq);
  for (const auto& d : res.skipped) std::cout << "skipped: " << d.message() << "\n";
  if (!res.skipped.empty())
    std::cout << res.skipped.size() << " problem(s) skipped (--skip-bad-records); listed in the coefficient file's provenance\n";
  const FitResult& fit = res.fit;
  const auto& comparison = res.comparison;
  if (!fit.ok()) {
    std::string msg = std::string(fit_status_name(fit.status)) + ": ";
    for (const auto& i : fit.issues) msg += "\n  " + i.message;
    if (fit.issues.empty()) msg += fit.message;
    msg += "\nno coefficient file written" + (o.report.empty() ? std::string() : "; report: " + o.report);
    throw RunFailure(msg);
  }
  const std::string svg = res.svg;
  const std::size_t n_records = res.records;
  const std::string vehicle_name = res.vehicle_name;
  const auto table = hydrodynamic_terms();
  std::cout << vehicle_name << ": " << fit.estimates.size() << " terms from " << n_records << " records ("
            << fit.samples << " samples) in " << std::setprecision(3) << fit.total_seconds << " s\n"
            << std::left << std::setw(12) << "term" << std::setw(16) << "value" << "std error\n";
  for (const auto& e : fit.estimates)
    std::cout << std::setw(12) << prime_name(table[e.term]) << std::setw(16) << format_value(e.value)
              << format_value(e.std_error) << "\n";
  for (const auto& w : fit.warnings) std::cout << "warning: " << w << "\n";
  std::size_t flagged = 0;
  for (const auto& x : comparison)
    if (!x.agree) {
      ++flagged;
      std::cout << "harmonic route disagrees: " << x.label << ": " << format_value(x.harmonic) << " vs "
                << format_value(x.time_domain) << " (tolerance " << format_value(x.tolerance) << ")\n";
    }
  if (!comparison.empty())
    std::cout << "harmonic route: " << comparison.size() - flagged << " of " << comparison.size()
              << " quantities agree with the time-domain fit\n";
  std::cout << "written " << o.out << (o.report.empty() ? "" : ", " + o.report + ", " + svg) << "\n";
}

}  // namespace

void add_identification_commands(CLI::App& app) {
  {
    auto* cmd = app.add_subcommand("captive", "Run a captive programme on a model and write captive records");
    static CaptiveOptions o;
    cmd->add_option("--model", o.model, "the model that produces the forces: rom (the fast coefficient model)")
        ->required()
        ->check(CLI::IsMember({"rom"}));
    cmd->add_option("programme", o.programme, "captive programme JSON")->required()->check(readable_file());
    cmd->add_option("--coefficients", o.coefficients, "coefficient file of the fast model")
        ->required()
        ->check(readable_file());
    cmd->add_option("-o,--output", o.out, "output directory: <run>.csv + <run>.json per run, campaign.json")
        ->required();
    cmd->add_option("--noise", o.noise,
                    "Gaussian force noise, sigma as a fraction of the RMS force of each channel (0.02 = 2 %)")
        ->check(key_domain("pipeline", "/levels/*/captive/noise"))
        ->capture_default_str();
    cmd->add_option("--seed", o.seed, "seed of the noise")
        ->check(key_domain("pipeline", "/levels/*/captive/seed"))
        ->capture_default_str();
    cmd->add_option("--noise-reference", o.noise_reference,
                    "RMS the noise refers to: programme (each channel over every record) or record")
        ->check(CLI::IsMember({"programme", "record"}))
        ->capture_default_str();
    set_action(cmd, [] { captive_action(o); });
  }
  {
    auto* cmd = app.add_subcommand("identify", "Fit hydrodynamic coefficients to captive records (Ceres)");
    static IdentifyOptions o;
    cmd->add_option("records", o.records, "captive records: sidecars (.json), CSVs or directories")->required();
    cmd->add_option("--vehicle", o.vehicle, "vehicle JSON the records belong to")->required()->check(readable_file());
    cmd->add_option("-o,--output", o.out, "coefficient file to write")->required();
    cmd->add_option("--add-term", o.add, "fit this term as well (repeatable)");
    cmd->add_option("--drop-term", o.drop, "never fit this term (repeatable)");
    cmd->add_option("--loss", o.loss, "robust loss: none, huber or cauchy")
        ->check(CLI::IsMember({"none", "huber", "cauchy"}))
        ->capture_default_str();
    cmd->add_option("--loss-scale", o.loss_scale, "robust-loss scale in noise standard deviations (0: default)");
    cmd->add_option("--reweight-passes", o.reweight_passes,
                    "passes that re-estimate each record's noise level from its residuals (feasible GLS) after the "
                    "first, which weights each record and axis by its force level; 0: that relative-error fit only")
        ->capture_default_str();
    cmd->add_option("--report", o.report, "fit report (markdown; the plot goes beside it as .svg)");
    cmd->add_option("--base", o.base,
                    "coefficient file giving the terms no record excites (marked as not identified)")
        ->check(readable_file());
    cmd->add_flag("--no-harmonic", o.no_harmonic, "skip the harmonic analysis of the PMM runs");
    cmd->add_flag("--skip-bad-records", o.skip_bad_records,
                  "fit the records that can be read and list the damaged, truncated, empty or missing ones "
                  "(default: refuse them)");
    cmd->add_option("--numerical-uncertainty", o.numerical_uncertainty,
                    "relative numerical uncertainty of each record's forces (e.g. a CFD grid study's GCI), carried "
                    "into the standard errors by refits of perturbed records (0: statistical only)");
    cmd->add_option("--numerical-refits", o.numerical_refits, "refits for --numerical-uncertainty")
        ->capture_default_str();
    set_action(cmd, [] {
      std::string command = "freerun identify";
      for (const auto& r : o.records) command += " " + r;
      command += " --vehicle " + o.vehicle + " -o " + o.out;
      for (const auto& t : o.add) command += " --add-term " + t;
      for (const auto& t : o.drop) command += " --drop-term " + t;
      if (o.loss != "none") command += " --loss " + o.loss;
      if (o.reweight_passes != 2) command += " --reweight-passes " + std::to_string(o.reweight_passes);
      if (!o.base.empty()) command += " --base " + o.base;
      if (!o.report.empty()) command += " --report " + o.report;
      identify_action(o, command);
    });
  }
}

}  // namespace freerun::cli
