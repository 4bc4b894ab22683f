#pragma once
// The fit report of `freerun identify`: a markdown file with the fitted coefficients
// (value, standard error, records), the identifiability findings, the strongest
// correlations, the harmonic route beside the time-domain fit with disagreements flagged,
// the residual RMS per record and axis, and an SVG of measured vs fitted prime forces and
// residuals (written by hand, no plotting dependency).
#include <string>
#include <vector>

#include "identification/captive_record.hpp"
#include "identification/coefficient_fit.hpp"
#include "identification/harmonic_analysis.hpp"

namespace freerun::identification {

struct ReportInputs {
  const std::vector<CaptiveRecord>* records = nullptr;
  const FitResult* fit = nullptr;
  const HarmonicRoute* harmonic = nullptr;         ///< may be null
  const std::vector<RouteComparison>* comparison = nullptr;  ///< may be null
  std::string vehicle_file;
  std::string coefficients_file;                    ///< the output, if written
  std::string svg_file;                             ///< name of the plot beside the report
  std::string command;                              ///< the command line, for the record
};

std::string fit_report_markdown(const ReportInputs& in);

/// Measured (grey) and fitted (blue) prime forces of every record, one panel per axis with
/// the residual below it; samples of all records side by side, records separated by
/// thin lines.
std::string residual_plot_svg(const FitResult& fit, const std::vector<CaptiveRecord>& records);

}  // namespace freerun::identification
