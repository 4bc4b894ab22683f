#pragma once
// Strict reading of JSON case files (STYLE.md practice 8): every key is read through a
// JsonObjectReader, which records the keys it consumed and reports the rest as unknown;
// quantities are found by their unit suffix (`mass_kg`) and converted to SI once, here.
// Problems become Diagnostics naming the file, the JSON path, what was expected and what
// was found; the reader carries on with a fallback value so that one pass reports every
// problem of a file.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "freerun/input_error.hpp"
#include "freerun/units.hpp"

namespace freerun {

/// Parse a JSON file; an unreadable file or a syntax error throws InputError with the
/// line and column.
nlohmann::json load_json_file(const std::string& path);

/// JSON type name for messages: "number", "string", "object", ...
std::string json_type_name(const nlohmann::json& j);
/// A short rendering of a JSON value for messages.
std::string json_excerpt(const nlohmann::json& j);

class JsonObjectReader {
 public:
  JsonObjectReader(const nlohmann::json& j, std::string file, std::string path,
                   Diagnostics& diagnostics);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  std::string path_of(std::string_view key) const;
  Diagnostics& diagnostics() const { return *diag_; }
  bool valid() const { return valid_; }
  bool has(std::string_view key) const;
  /// True when a quantity `name_<unit>` is present.
  bool has_quantity(std::string_view name) const;

  double number(std::string_view key, double fallback = 0.0);
  std::optional<double> optional_number(std::string_view key);
  int integer(std::string_view key, int fallback = 0);
  std::optional<int> optional_integer(std::string_view key);
  bool boolean(std::string_view key, bool fallback = false);
  std::optional<bool> optional_boolean(std::string_view key);
  std::string string(std::string_view key, std::string fallback = "");
  std::optional<std::string> optional_string(std::string_view key);
  /// A string that must be one of `options`.
  std::string choice(std::string_view key, const std::vector<std::string>& options);
  std::optional<std::string> optional_choice(std::string_view key,
                                             const std::vector<std::string>& options);

  /// A quantity with its unit in the key suffix: quantity("mass", Dimension::mass) reads
  /// `mass_kg` or `mass_lb` and returns kilograms.
  double quantity(std::string_view name, Dimension d, double fallback = 0.0);
  std::optional<double> optional_quantity(std::string_view name, Dimension d);
  Eigen::Vector3d quantity3(std::string_view name, Dimension d);
  std::optional<Eigen::Vector3d> optional_quantity3(std::string_view name, Dimension d);
  /// Array of quantities (`name_unit: [..]`).
  std::vector<double> quantity_array(std::string_view name, Dimension d);
  std::vector<double> number_array(std::string_view key);

  JsonObjectReader object(std::string_view key);
  std::optional<JsonObjectReader> optional_object(std::string_view key);
  /// Elements of an array of objects.
  std::vector<JsonObjectReader> object_array(std::string_view key);
  /// The raw value (marks the key as read); nullptr if absent.
  const nlohmann::json* raw(std::string_view key);
  /// Keys of the object (for maps such as the coefficient table).
  std::vector<std::string> keys() const;

  /// Record a problem with a key of this object.
  void error(std::string_view key, const std::string& expected, const std::string& found) const;
  /// Check a value; on failure record expected/found for the key.
  bool require(bool ok, std::string_view key, const std::string& expected,
               const std::string& found) const;
  /// Report every key that was not read. Call once the object is fully read.
  void finish();

 private:
  struct QuantityKey {
    std::string key;
    Unit unit;
  };
  std::optional<QuantityKey> find_quantity_key(std::string_view name, Dimension d, bool required);
  const nlohmann::json* get(std::string_view key, bool required, const char* expected);

  const nlohmann::json* j_;
  std::string file_;
  std::string path_;
  Diagnostics* diag_;
  bool valid_ = true;
  std::set<std::string, std::less<>> used_;
  std::set<std::string, std::less<>> requested_;  ///< every key asked for, for hints
};

/// Load a file and parse it with `parse(json, file, diagnostics)`; throws InputError with
/// every problem found. The one place the loaders' read-check-throw sequence lives.
template <class Parse>
auto load_checked(const std::string& path, Parse parse) {
  const auto j = load_json_file(path);
  Diagnostics diag;
  auto result = parse(j, path, diag);
  diag.throw_if_any();
  return result;
}

/// Format a double compactly for messages.
std::string format_number(double v);

}  // namespace freerun
