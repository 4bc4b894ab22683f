#include "freerun/input_files.hpp"

#include <unistd.h>

#include <filesystem>

namespace freerun {
namespace fs = std::filesystem;

std::optional<std::string> file_problem(const std::string& path) {
  std::error_code ec;
  if (path.empty()) return "an empty path";
  const auto st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return "no such file";
  if (fs::is_directory(st)) return "a directory";
  if (::access(path.c_str(), R_OK) != 0) return "unreadable (permission denied)";
  return std::nullopt;
}

bool check_file_reference(const JsonObjectReader& r, std::string_view key, const std::string& path,
                          const std::string& as_written, const std::string& what) {
  const auto problem = file_problem(path);
  if (!problem) return true;
  r.error(key, what, "\"" + as_written + "\" (" + path + "): " + *problem);
  return false;
}

void require_file_reference(const std::string& file, const std::string& key, const std::string& path,
                            const std::string& what) {
  if (const auto problem = file_problem(path))
    throw InputError(file, key, what, "\"" + path + "\": " + *problem);
}

}  // namespace freerun
