// Fuzz target: the captive-record CSV reader, behind a fixed valid sidecar (a static
// drift run of a 1.5 m body at 1 m/s), so that the fuzzed bytes reach the CSV parser.
#include <cstddef>
#include <cstdint>

#include "bench/fuzz/fuzz_support.hpp"
#include "freerun/input_error.hpp"
#include "identification/captive_record.hpp"

namespace {
const char* sidecar = R"({
  "freerun": "captive_record", "name": "fuzz", "csv": "fuzz.csv", "vehicle": "fuzz body",
  "reference_length_m": 1.5, "speed_mps": 1.0, "water_density_kgpm3": 998.0,
  "reference_point_aft_of_nose_m": 0.75, "reference_point_offset_m": [0.0, 0.0],
  "test": {"type": "static_drift", "speed_mps": 1.0, "drift_deg": 4.0, "duration_s": 1.0,
           "sample_rate_Hz": 10.0, "settle_s": 0.5}
})";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace freerun;
  static const std::string side = fuzz::write_file("record/fuzz.json", sidecar);
  fuzz::write_file("record/fuzz.csv", std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    (void)identification::read_record(side);
  } catch (const InputError&) {
  }
  return 0;
}
