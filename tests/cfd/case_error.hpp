#pragma once
// A case file that read_cfd_case must refuse, for the case-key tests.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cfd/drivers/cfd_case.hpp"
#include "freerun/input_error.hpp"

namespace freerun::cfd::test {

/// Writes `bad` to `file` and expects read_cfd_case to refuse it with an error that names `key`.
inline void expect_case_error(const std::filesystem::path& file, const nlohmann::json& bad, const std::string& key) {
  std::ofstream(file) << bad.dump(2);
  try {
    read_cfd_case(file.string());
    ADD_FAILURE() << "no error for " << key;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

}  // namespace freerun::cfd::test
