// Fuzz target: the JSON case loaders. The first byte picks the loader (vehicle,
// manoeuvre, coefficients, captive programme, reference metrics, sweep); the rest is the
// file. Every bad file must give an InputError.
#include <cstddef>
#include <cstdint>

#include "bench/fuzz/fuzz_support.hpp"
#include "freerun/coefficients.hpp"
#include "freerun/input_error.hpp"
#include "freerun/manoeuvre.hpp"
#include "freerun/report.hpp"
#include "freerun/vehicle.hpp"
#include "identification/captive_programme.hpp"
#include "rom/sweep.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace freerun;
  if (size < 1) return 0;
  const std::string_view body(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::string f = fuzz::write_file("case.json", body);
  try {
    switch (data[0] % 6) {
      case 0: (void)load_vehicle(f); break;
      case 1: (void)load_manoeuvre(f); break;
      case 2: (void)load_coefficients(f); break;
      case 3: (void)identification::load_programme(f); break;
      case 4: (void)load_reference_data(f); break;
      case 5: (void)rom::sweep_cases(rom::load_sweep(f)); break;
    }
  } catch (const InputError&) {
  }
  return 0;
}
