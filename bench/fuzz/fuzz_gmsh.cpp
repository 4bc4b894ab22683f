// Fuzz target: the gmsh .msh reader.
#include <cstddef>
#include <cstdint>

#include "bench/fuzz/fuzz_support.hpp"
#include "cfd/mesh/mesh_io.hpp"
#include "freerun/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace freerun;
  const std::string f = fuzz::write_file("mesh.msh", std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    (void)cfd::read_gmsh(f);
  } catch (const InputError&) {
  }
  return 0;
}
