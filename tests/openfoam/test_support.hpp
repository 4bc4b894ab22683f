#pragma once
// Shared inputs of the OpenFOAM backend tests: the spheroid vehicle, mesh spec and
// programmes of tests/openfoam/data, a scratch directory per test, and helpers that
// fabricate the outputs of an OpenFOAM run (for the robustness tests, which need no
// OpenFOAM).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "cfd/drivers/captive_options.hpp"
#include "freerun/json_input.hpp"

namespace freerun::cfd::openfoam::testing {

namespace fs = std::filesystem;

inline std::string source(const std::string& rel) { return std::string(FREERUN_SOURCE_DIR) + "/" + rel; }
inline std::string data(const std::string& f) { return source("tests/openfoam/data/" + f); }

/// A fresh scratch directory named after the running test.
inline fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() / "freerun-openfoam-tests" /
                     (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline void write_file(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

/// The spheroid programme with its tests replaced by `tests` (a JSON array), written to dir.
inline std::string programme(const fs::path& dir, const std::string& tests) {
  nlohmann::json j = load_json_file(data("spheroid-tow.json"));
  j["tests"] = nlohmann::json::parse(tests);
  const fs::path p = dir / "programme.json";
  std::ofstream(p) << j.dump(2);
  return p.string();
}

inline CaptiveCfdOptions options(const std::string& programme_file, const fs::path& out) {
  CaptiveCfdOptions o;
  o.programme = programme_file;
  o.vehicle = data("spheroid-vehicle.json");
  o.mesh = data("spheroid-mesh.json");
  o.level = "coarse";
  o.out = out.string();
  return o;
}

/// Sets an environment variable for the scope of the object.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    ::setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (had_) ::setenv(name_.c_str(), old_.c_str(), 1);
    else ::unsetenv(name_.c_str());
  }

 private:
  std::string name_, old_;
  bool had_ = false;
};

/// force.dat / moment.dat rows in the v1912 layout (header as written by v1912).
inline std::string dat_header(const char* what) {
  return std::string("# ") + what + "\n# CofR                : (7.5000000000e-01 0.0000000000e+00 0.0000000000e+00)\n#\n"
         "# Time            \t(total_x total_y total_z)\t(pressure_x pressure_y pressure_z)\t"
         "(viscous_x viscous_y viscous_z)\n";
}

}  // namespace freerun::cfd::openfoam::testing
