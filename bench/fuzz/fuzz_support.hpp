#pragma once
// Shared by the fuzz targets: the input bytes go to a file (the loaders read files),
// and bad input must come back as freerun::InputError; any other exception, a crash or a
// sanitizer report is a finding. Files go to a folder per process under /dev/shm (or
// TMPDIR) so that several fuzzers can run side by side.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace freerun::fuzz {

inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    const char* t = std::getenv("TMPDIR");
    std::filesystem::path base = std::filesystem::exists("/dev/shm") ? "/dev/shm" : (t ? t : "/tmp");
    auto d = base / ("freerun-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::string write_file(const std::string& name, std::string_view bytes) {
  const auto p = scratch() / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p.string();
}

}  // namespace freerun::fuzz
