// `freerun captive --model rom` and `freerun identify`: issue 3.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "freerun/coefficients.hpp"
#include "freerun/json_input.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/vehicle.hpp"
#include "freerun/version.hpp"
#include "identification/captive_programme.hpp"
#include "identification/captive_record.hpp"
#include "identification/coefficient_fit.hpp"
#include "identification/fit_report.hpp"
#include "identification/harmonic_analysis.hpp"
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
  rom::CaptiveNoise noise;
  noise.fraction = o.noise;
  noise.seed = o.seed;
  noise.reference = o.noise_reference == "record" ? rom::CaptiveNoise::Reference::record
                                                  : rom::CaptiveNoise::Reference::programme;
  const auto records = rom::run_virtual_captive(prog, c, noise, o.coefficients);
  std::size_t samples = 0;
  for (const auto& r : records) {
    write_record(o.out, r);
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
  write_json_atomic((fs::path(o.out) / "campaign.json").string(), summary);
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
  bool no_harmonic = false;
};

std::string format_value(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

void identify_action(const IdentifyOptions& o, const std::string& command) {
  // read and check every input before any fitting
  const Vehicle v = load_vehicle(o.vehicle);
  std::vector<CaptiveRecord> records;
  Diagnostics diag;
  for (const auto& p : expand_record_paths(o.records)) {
    try {
      records.push_back(read_record(p));
      check_record_against_vehicle(records.back(), v, diag);
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) diag.add(d);
    }
  }
  std::optional<CoefficientSet> base;
  if (!o.base.empty()) {
    try {
      base = load_coefficients(o.base);
      base->provenance["file"] = o.base;
      if (std::abs(base->reference_length - v.reference_length) > 1e-9 * v.reference_length)
        diag.add(o.base, "/reference_length_m",
                 "the reference length of " + v.file + " (" + format_number(v.reference_length) + " m)",
                 format_number(base->reference_length) + " m");
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) diag.add(d);
    }
  }
  diag.throw_if_any();

  FitOptions fo;
  fo.add_terms = o.add;
  fo.drop_terms = o.drop;
  fo.loss = o.loss == "huber" ? Loss::huber : (o.loss == "cauchy" ? Loss::cauchy : Loss::none);
  fo.loss_scale = o.loss_scale;
  fo.planes = plane_set(v.planes);
  fo.base = base ? &*base : nullptr;
  const FitResult fit = fit_coefficients(records, fo);

  HarmonicRoute harmonic;
  std::vector<RouteComparison> comparison;
  if (fit.ok() && !o.no_harmonic) {
    harmonic = harmonic_route(records);
    comparison = compare_routes(harmonic, fit);
  }
  const std::string svg = o.report.empty() ? "" : fs::path(o.report).replace_extension(".svg").string();
  if (!o.report.empty()) {
    ReportInputs in;
    in.records = &records;
    in.fit = &fit;
    in.harmonic = fit.ok() && !o.no_harmonic ? &harmonic : nullptr;
    in.comparison = fit.ok() && !o.no_harmonic ? &comparison : nullptr;
    in.vehicle_file = o.vehicle;
    in.coefficients_file = fit.ok() ? o.out : "";
    in.svg_file = fit.ok() ? fs::path(svg).filename().string() : "";
    in.command = command;
    write_text_atomic(o.report, fit_report_markdown(in));
    if (fit.ok()) write_text_atomic(svg, residual_plot_svg(fit, records));
  }
  if (!fit.ok()) {
    std::string msg = std::string(fit_status_name(fit.status)) + ": ";
    for (const auto& i : fit.issues) msg += "\n  " + i.message;
    if (fit.issues.empty()) msg += fit.message;
    msg += "\nno coefficient file written" + (o.report.empty() ? std::string() : "; report: " + o.report);
    throw RunFailure(msg);
  }
  CoefficientSet c = fitted_coefficients(fit, records, fo);
  if (!comparison.empty()) {
    nlohmann::json h = nlohmann::json::array();
    for (const auto& x : comparison)
      h.push_back({{"quantity", x.label}, {"harmonic", x.harmonic}, {"harmonic_std_error", x.harmonic_se},
                   {"time_domain", x.time_domain}, {"time_domain_std_error", x.time_domain_se},
                   {"agree", x.agree}});
    c.provenance["harmonic_route"] = h;
  }
  if (!o.report.empty()) c.provenance["report"] = o.report;
  write_json_atomic(o.out, to_json(c));

  const auto table = hydrodynamic_terms();
  std::cout << v.name << ": " << fit.estimates.size() << " terms from " << records.size() << " records ("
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
    cmd->add_option("programme", o.programme, "captive programme JSON")->required()->check(CLI::ExistingFile);
    cmd->add_option("--coefficients", o.coefficients, "coefficient file of the fast model")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", o.out, "output directory: <run>.csv + <run>.json per run, campaign.json")
        ->required();
    cmd->add_option("--noise", o.noise,
                    "Gaussian force noise, sigma as a fraction of the RMS force of each channel (0.02 = 2 %)")
        ->capture_default_str();
    cmd->add_option("--seed", o.seed, "seed of the noise")->capture_default_str();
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
    cmd->add_option("--vehicle", o.vehicle, "vehicle JSON the records belong to")->required()->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", o.out, "coefficient file to write")->required();
    cmd->add_option("--add-term", o.add, "fit this term as well (repeatable)");
    cmd->add_option("--drop-term", o.drop, "never fit this term (repeatable)");
    cmd->add_option("--loss", o.loss, "robust loss: none, huber or cauchy")
        ->check(CLI::IsMember({"none", "huber", "cauchy"}))
        ->capture_default_str();
    cmd->add_option("--loss-scale", o.loss_scale, "robust-loss scale in noise standard deviations (0: default)");
    cmd->add_option("--report", o.report, "fit report (markdown; the plot goes beside it as .svg)");
    cmd->add_option("--base", o.base,
                    "coefficient file giving the terms no record excites (marked as not identified)")
        ->check(CLI::ExistingFile);
    cmd->add_flag("--no-harmonic", o.no_harmonic, "skip the harmonic analysis of the PMM runs");
    set_action(cmd, [] {
      std::string command = "freerun identify";
      for (const auto& r : o.records) command += " " + r;
      command += " --vehicle " + o.vehicle + " -o " + o.out;
      for (const auto& t : o.add) command += " --add-term " + t;
      for (const auto& t : o.drop) command += " --drop-term " + t;
      if (o.loss != "none") command += " --loss " + o.loss;
      if (!o.base.empty()) command += " --base " + o.base;
      if (!o.report.empty()) command += " --report " + o.report;
      identify_action(o, command);
    });
  }
}

}  // namespace freerun::cli
