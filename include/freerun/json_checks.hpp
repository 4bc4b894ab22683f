#pragma once
// The strict reader's checks that go with the key table (issue 27 item 1): the file-level
// checks of load_json_file (nesting depth, duplicate keys, numbers beyond a double, each
// with its line and JSON path) and the observer of the keys the JsonObjectReaders read.
// Every JsonObjectReader of a file whose root carries a "freerun" tag checks the numbers it
// reads against that kind's entries of the key table (key_table.hpp).
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "freerun/json_input.hpp"
#include "freerun/key_table.hpp"

namespace freerun {

/// Objects and arrays nested deeper than this are refused before anything recursive runs.
constexpr int max_json_depth = 64;

/// load_json_file's checks on text already read; `file` names it in messages. Throws
/// InputError for a syntax error (line and column), nesting deeper than max_json_depth, a
/// key given twice in one object, and a number beyond the range of a double (line and
/// JSON path).
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

/// One key read by a JsonObjectReader, for an observer (`freerun keys` records the keys
/// the loaders read and finds those the key table lacks).
struct KeyRead {
  std::string file;
  std::string kind;  ///< the file kind ("" when the file has none)
  std::string path;  ///< concrete JSON path; a quantity without its unit suffix
  KeyType type;      ///< how the loader read it
  std::optional<Dimension> dimension;
  bool required;
  const KeySpec* spec;  ///< the table's entry, nullptr when the table lacks it
};
/// Install (or, with an empty function, remove) the observer of every key read.
void set_key_read_observer(std::function<void(const KeyRead&)> observer);

/// The file kind of a reader (the "freerun" tag of its file's root), "" if none.
std::string reader_kind(const JsonObjectReader& r);

/// Check a number the loader read through raw() against the table's domain of `key`;
/// records the problem with the reader and returns false when it lies outside.
bool check_key_domain(const JsonObjectReader& r, std::string_view key, double value);

}  // namespace freerun
