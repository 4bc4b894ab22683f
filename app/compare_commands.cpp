// `freerun compare`: side-by-side report of runs (fast model, CFD, experiment).
#include <iostream>

#include "app/commands.hpp"
#include "freerun/coefficients.hpp"
#include "freerun/json_input.hpp"
#include "freerun/manoeuvre.hpp"
#include "freerun/output_dir.hpp"
#include "freerun/report.hpp"
#include "freerun/vehicle.hpp"
#include "rom/sensitivity.hpp"

namespace freerun::cli {
namespace {

void compare_action(const std::vector<std::string>& runs, std::vector<std::string> labels,
                    const std::string& reference, const std::string& title, bool sensitivity,
                    const std::string& out) {
  Report rep;
  rep.title = title;
  Diagnostics diag;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    try {
      require_complete(runs[i], "a run directory");
      rep.runs.push_back(load_report_run(runs[i], i < labels.size() ? labels[i] : runs[i]));
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) diag.add(d);
    }
  }
  if (!reference.empty()) {
    try {
      rep.reference = load_reference_data(reference);
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) diag.add(d);
    }
  }
  if (labels.size() > runs.size())
    diag.add("", "--label", "at most one label per run (" + std::to_string(runs.size()) + ")",
             std::to_string(labels.size()) + " labels");
  diag.throw_if_any();
  if (rep.title.empty()) rep.title = "freerun comparison: " + run_manoeuvre(rep.runs.front());
  if (sensitivity) {
    for (auto& r : rep.runs) {
      if (!r.sidecar.is_object() || r.sidecar.value("producer", std::string()).rfind("freerun rom", 0) != 0) continue;
      const Vehicle v = load_vehicle(r.sidecar["vehicle"]["file"].get<std::string>());
      const Manoeuvre m = load_manoeuvre(r.sidecar["manoeuvre"]["file"].get<std::string>());
      const CoefficientSet c = load_coefficients(r.sidecar["coefficients"]["file"].get<std::string>());
      std::vector<std::string> keys;
      for (auto it = r.metrics.begin(); it != r.metrics.end(); ++it)
        if (it->is_number() && (it.key().find("_L") != std::string::npos || it.key().rfind("overshoot", 0) == 0 ||
                                it.key() == "period_s" || it.key() == "time_to_execute_s"))
          keys.push_back(it.key());
      r.sensitivity = rom::metric_sensitivity(v, c, m, rom::SimulationSettings{}, keys);
    }
  }
  OutputDir dir(out, OutputDir::Mode::staged);
  write_report(rep, dir.path());
  dir.commit();
  std::cout << report_markdown(rep, "report").substr(0, report_markdown(rep, "report").find("## Figures"));
  std::cout << "written to " << out << "/report.html and report.md\n";
}

}  // namespace

void add_compare_commands(CLI::App& app) {
  auto* cmd = app.add_subcommand("compare", "Side-by-side report of runs: HTML page and markdown with SVG plots");
  static std::vector<std::string> runs, labels;
  static std::string reference, title, out;
  static bool sensitivity = false;
  cmd->add_option("runs", runs, "run directories (trajectory.csv + trajectory.json + metrics.json) or trajectory CSVs")
      ->required();
  cmd->add_option("--label", labels, "a label per run, in order");
  cmd->add_option("--reference", reference, "reference metrics JSON (e.g. cases/bb2/marin-turning.json)");
  cmd->add_option("--title", title, "report title");
  cmd->add_flag("--sensitivity", sensitivity, "compute the sensitivity of each metric to each coefficient (fast-model runs)");
  cmd->add_option("-o,--output", out, "output directory")->required();
  set_action(cmd, [] { compare_action(runs, labels, reference, title, sensitivity, out); });
}

}  // namespace freerun::cli
