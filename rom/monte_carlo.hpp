#pragma once
// Uncertainty carried through the fast model: coefficient sets drawn from the
// multivariate normal distribution of the identified coefficients (values, standard
// errors and the correlation matrix of the fit, coefficients.hpp provenance), each flown
// through the same manoeuvre; the spread of the results gives central intervals on the
// ITTC metrics and pointwise bands on the trajectory. Seeded, so a run is reproducible.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <vector>

#include "rom/simulator.hpp"

namespace freerun::rom {

struct MonteCarloSettings {
  int samples = 200;
  unsigned seed = 1;
  unsigned threads = 0;      ///< 0: all cores
  double coverage = 0.95;    ///< central interval
  bool IsValid(std::string* error) const;
};

struct MonteCarloResult {
  SimulationResult nominal;
  std::vector<nlohmann::json> sample_metrics;       ///< null for a failed sample
  int failed = 0;
  nlohmann::json metric_intervals;                  ///< metric -> [low, high]
  nlohmann::json metric_statistics;                 ///< metric -> {mean, std, low, high, n}
  std::vector<TrajectorySample> band_low, band_high;  ///< pointwise quantiles, nominal's times
};

/// Covariance (prime) of the coefficients with a standard error, in term-table indices
/// `terms`; correlations from the set's provenance when present, else independent.
Eigen::MatrixXd coefficient_covariance(const CoefficientSet& c, std::vector<std::size_t>* terms);

MonteCarloResult monte_carlo(const Vehicle& v, const CoefficientSet& c, const Manoeuvre& m,
                             const SimulationSettings& s, const MonteCarloSettings& mc);

}  // namespace freerun::rom
