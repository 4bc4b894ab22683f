// Fuzz target: the OpenFOAM polyMesh reader. The input is split at lines "@@@" into the
// files points, faces, owner, neighbour and boundary (missing parts are empty files).
#include <array>
#include <cstddef>
#include <cstdint>

#include "bench/fuzz/fuzz_support.hpp"
#include "cfd/mesh/mesh_io.hpp"
#include "freerun/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace freerun;
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  static const std::array<const char*, 5> names = {"points", "faces", "owner", "neighbour", "boundary"};
  std::size_t pos = 0;
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::size_t end = in.find("\n@@@\n", pos);
    if (end == std::string_view::npos) end = in.size();
    fuzz::write_file(std::string("polyMesh/") + names[k], pos < in.size() ? in.substr(pos, end - pos) : "");
    pos = std::min(in.size(), end + 5);
  }
  try {
    (void)cfd::read_polymesh((fuzz::scratch() / "polyMesh").string());
  } catch (const InputError&) {
  }
  return 0;
}
