#pragma once
// Which coefficients drive a metric: the change of each ITTC metric for a +10 % change of
// each non-zero coefficient, 0.1 d(metric)/d(ln c), by central differences of the fast
// model (runs in parallel).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rom/simulator.hpp"

namespace freerun::rom {

nlohmann::json metric_sensitivity(const Vehicle& v, const CoefficientSet& c, const Manoeuvre& m,
                                  const SimulationSettings& s, const std::vector<std::string>& metrics,
                                  double relative_step = 0.05, unsigned threads = 0);

}  // namespace freerun::rom
