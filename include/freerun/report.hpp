#pragma once
// Side-by-side reports (DESIGN.md "compare/report"): the same manoeuvre from the fast
// model, the CFD free run and experiment, with x-y trajectories and time histories
// overlaid, the ITTC metrics with their differences in percent (as the seed's Table 5-7),
// the sensitivity of each metric to each coefficient, uncertainty bands where a Monte
// Carlo run gave them, and the provenance of every run. Written as a self-contained HTML
// page (inline SVG) and as markdown with the SVGs beside it.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "freerun/svg_plot.hpp"
#include "freerun/trajectory.hpp"

namespace freerun {

struct ReportRun {
  std::string label;         ///< legend and column name
  std::string source;        ///< directory or file it came from
  Trajectory trajectory;
  nlohmann::json sidecar;    ///< trajectory.json (may be null for external data)
  nlohmann::json metrics;    ///< metrics.json
  /// Optional uncertainty band of the trajectory (pointwise quantiles of a Monte Carlo).
  std::vector<TrajectorySample> band_low, band_high;
  nlohmann::json metric_intervals;  ///< {metric: [low, high]}
  nlohmann::json sensitivity;       ///< {metric: {term: d(metric)/d(ln coefficient)}}
};

/// Metrics known without a time history (e.g. MARIN's turning data), per manoeuvre name.
struct ReferenceData {
  std::string name;    ///< "MARIN free running (Overpelt et al. 2015; seed Table 5-7)"
  std::string source;
  std::map<std::string, nlohmann::json> metrics;  ///< manoeuvre name -> metrics
};

struct Report {
  std::string title;
  std::vector<ReportRun> runs;
  /// Things the reader must know first, e.g. a run that diverged and so is not shown.
  std::vector<std::string> notes;
  std::optional<ReferenceData> reference;
};

/// A run from a directory written by `freerun simulate` (trajectory.csv, trajectory.json,
/// metrics.json) or from a trajectory CSV alone (metrics then taken from a metrics.json
/// beside it, if any).
ReportRun load_report_run(const std::string& path, const std::string& label);
ReferenceData load_reference_data(const std::string& path);

/// The manoeuvre name of a run (from its sidecar or metrics), or "".
std::string run_manoeuvre(const ReportRun& r);

/// The figures of a report: x-y track, then time histories.
std::vector<std::pair<std::string, Plot>> report_plots(const Report& r);
std::string report_html(const Report& r);
/// Markdown; figures referenced as `<stem>-<figure>.svg` (written by write_report).
std::string report_markdown(const Report& r, const std::string& stem);
/// Write `<dir>/<stem>.html`, `<dir>/<stem>.md` and the SVG files.
void write_report(const Report& r, const std::string& dir, const std::string& stem = "report");

}  // namespace freerun
