#pragma once
// Shared inputs of the identification tests: the provisional BB2 set (the synthetic
// truth), the standard programme thinned to a test-sized sample rate, virtual records.
#include <string>

#include "freerun/coefficients.hpp"
#include "freerun/json_input.hpp"
#include "identification/captive_programme.hpp"
#include "rom/virtual_captive.hpp"

namespace freerun::identification::testing {

inline std::string source(const std::string& rel) { return std::string(FREERUN_SOURCE_DIR) + "/" + rel; }

inline const CoefficientSet& bb2_truth() {
  static const CoefficientSet c = load_coefficients(source("cases/bb2/coefficients-provisional.json"));
  return c;
}

/// The standard BB2 programme at `rate` Hz (the file's own is 100 Hz), optionally with some
/// test entries removed by name.
inline CaptiveProgramme bb2_programme(double rate, const std::vector<std::string>& without = {}) {
  const std::string file = source("cases/bb2/programme-standard.json");
  nlohmann::json j = load_json_file(file);
  j["sample_rate_Hz"] = rate;
  nlohmann::json kept = nlohmann::json::array();
  for (const auto& t : j["tests"])
    if (std::find(without.begin(), without.end(), t.value("name", "")) == without.end()) kept.push_back(t);
  j["tests"] = kept;
  Diagnostics d;
  auto p = parse_programme(j, file, d);
  d.throw_if_any();
  return p;
}

inline std::vector<CaptiveRecord> virtual_records(const CaptiveProgramme& p, double noise = 0.0,
                                                  std::uint64_t seed = 1) {
  rom::CaptiveNoise n;
  n.fraction = noise;
  n.seed = seed;
  return rom::run_virtual_captive(p, bb2_truth(), n, "cases/bb2/coefficients-provisional.json");
}

}  // namespace freerun::identification::testing
