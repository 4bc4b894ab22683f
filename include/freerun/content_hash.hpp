#pragma once
// Content hashes for provenance and for the pipeline's up-to-date checks: 64-bit FNV-1a
// over bytes, printed as 16 hex digits. Not cryptographic; it detects changes.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace freerun {

std::string content_hash(std::string_view bytes);
/// Hash of a JSON value in canonical form (sorted keys, no whitespace).
std::string json_hash(const nlohmann::json& j);
/// Hash of a file's bytes ("" if unreadable).
std::string file_hash(const std::string& path);

}  // namespace freerun
