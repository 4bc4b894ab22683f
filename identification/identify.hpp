#pragma once
// The identification step as one call, shared by `freerun identify` and the pipeline:
// read and check the records against the vehicle, fit (coefficient_fit.hpp), run the
// harmonic route on the PMM records and compare, write the coefficient file and the fit
// report. Bad input throws InputError before any fitting; a fit that cannot identify or
// converge is a status of the outcome, and then no coefficient file is written.
#include <optional>
#include <string>
#include <vector>

#include "identification/coefficient_fit.hpp"
#include "identification/harmonic_analysis.hpp"

namespace freerun::identification {

struct IdentifyRequest {
  std::vector<std::string> records;  ///< sidecars, CSVs or directories
  std::string vehicle;               ///< vehicle file
  std::string out;                   ///< coefficient file to write
  std::string report;                ///< markdown report ("" none); the plot goes beside it as .svg
  std::string base;                  ///< coefficients for unexcited terms ("" none)
  std::vector<std::string> add, drop;
  Loss loss = Loss::none;
  double loss_scale = 0.0;
  /// Passes that re-estimate each record's noise level from its residuals after the first,
  /// which weights each record and axis by its force level (0: that first pass only).
  int reweight_passes = 2;
  bool harmonic = true;
  /// The records' numerical uncertainty, relative, carried into the covariance
  /// (add_numerical_uncertainty; 0: the statistical covariance only), and its refits.
  double numerical_uncertainty = 0.0;
  int numerical_refits = 200;
  std::string command;               ///< for the report
  /// Fit the records that can be read and list the others (IdentifyOutcome::skipped)
  /// instead of refusing a damaged, truncated, empty or missing record or sidecar.
  bool skip_bad_records = false;
};

struct IdentifyOutcome {
  FitResult fit;
  std::vector<RouteComparison> comparison;
  std::optional<CoefficientSet> coefficients;  ///< written when the fit succeeded
  std::size_t records = 0;
  std::string vehicle_name;
  std::string svg;                             ///< residual plot written ("" none)
  std::vector<Diagnostic> skipped;              ///< with skip_bad_records: what was left out, and why
};

IdentifyOutcome identify(const IdentifyRequest& r);

}  // namespace freerun::identification
