#pragma once
// The key table: every key of every case-file kind, stated once (issue 27 item 1, issue 26
// items 2 and 3). An entry names the file kind (the file's "freerun" tag), the JSON path
// pattern of the key ("*" stands for any array index or map key; a quantity is named
// without its unit suffix, `/planes/*/chord` for `chord_m`), its type, its dimension, whether
// it is required, its default, its domain and a one-line description.
//
// The strict reader (json_input.hpp) looks up the entry of every key it reads and checks
// the value against the entry's domain, so that loaders do not restate ranges; `freerun
// schema KIND` and `freerun keys --markdown` are generated from the same table.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "freerun/units.hpp"

namespace freerun {

enum class KeyType {
  number,          ///< a JSON number
  integer,         ///< a JSON integer (int range)
  boolean,         ///< true or false
  string,          ///< a string
  choice,          ///< a string from `options`
  quantity,        ///< `name_<unit>`: a number with its unit in the key
  quantity3,       ///< `name_<unit>`: [x, y, z]
  quantity_array,  ///< `name_<unit>`: an array of numbers
  number_array,    ///< an array of numbers
  string_array,    ///< an array of strings
  object,          ///< an object (its keys are entries of their own)
  object_array,    ///< an array of objects (`path/*/key` entries)
  map,             ///< an object whose keys are names (`path/*` entries)
  any,             ///< a value whose form the loader checks itself (documented only)
};

std::string_view key_type_name(KeyType t);

/// Numeric domain of a key, in SI units for quantities.
struct KeyDomain {
  std::optional<double> min, max;
  bool min_exclusive = false, max_exclusive = false;
  bool empty() const { return !min && !max; }
  bool contains(double v) const;
};

struct KeySpec {
  std::string kind;  ///< the file kind: "vehicle", "cfd_case", ...
  std::string path;  ///< JSON path pattern: "/planes/*/chord"
  KeyType type = KeyType::number;
  std::optional<Dimension> dimension;  ///< for quantities
  std::optional<Dimension> dimension2;  ///< a second dimension it may have ("length/angle")
  std::vector<std::string> options;    ///< for choices
  bool one_or_many = false;  ///< a number (quantity) or an array of them ("number+" in a row)
  bool required = false;
  std::string default_text;  ///< the default when absent (free text; "" if none or required)
  KeyDomain domain;
  std::string description;  ///< one line; says the unit for plain numbers
};

/// Every entry, ordered by kind then path.
const std::vector<KeySpec>& key_table();
/// The file kinds of the table, in order.
std::vector<std::string> key_kinds();
/// One line about a file kind (for the schema's and the reference's titles).
std::string key_kind_description(std::string_view kind);
/// The entry for a concrete JSON path (array indices and map keys matched by "*"), or
/// nullptr. `path` names a quantity without its unit suffix.
const KeySpec* find_key_spec(std::string_view kind, std::string_view path);

/// "an integer >= 1", "a number in (0, 1]", "a length > 0 m" ...; `unit` is the unit the
/// bounds are shown in (nullptr: SI).
std::string domain_text(const KeySpec& spec, const Unit* unit = nullptr);

/// The units accepted for a dimension.
std::vector<Unit> units_of(Dimension d);

}  // namespace freerun
