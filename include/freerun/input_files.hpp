#pragma once
// Files named by other files or by options (issue 27, item 2): checked where they are
// named, so that the error names the referencing file and key (or the option) and the
// missing or unreadable path, not only the path.
#include <optional>
#include <string>

#include "freerun/json_input.hpp"

namespace freerun {

/// Why `path` cannot be read as a file: "no such file", "a directory", "unreadable
/// (permission denied)"; std::nullopt when it is a readable file.
std::optional<std::string> file_problem(const std::string& path);

/// Check the file `path` that key `key` of `r` names (`what` says what it should be);
/// an error of `r` naming the key, the path as written (`as_written`) and the problem.
/// True when readable.
bool check_file_reference(const JsonObjectReader& r, std::string_view key, const std::string& path,
                          const std::string& as_written, const std::string& what);

/// The same for a file named outside a JSON object: throws InputError(file, key, ...).
void require_file_reference(const std::string& file, const std::string& key, const std::string& path,
                            const std::string& what);

}  // namespace freerun
