#include "freerun/key_table.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "freerun/json_input.hpp"
#include "key_table_rows.hpp"

namespace freerun {

using key_rows::Kind;
using key_rows::Row;

namespace {

std::optional<Dimension> dimension_named(std::string_view n) {
  for (int i = 0; i <= static_cast<int>(Dimension::angle_per_angular_rate); ++i) {
    const auto d = static_cast<Dimension>(i);
    if (dimension_name(d) == n) return d;
  }
  return std::nullopt;
}

std::string trim(std::string s) {
  while (!s.empty() && s.front() == ' ') s.erase(s.begin());
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

[[noreturn]] void bad_row(const KeySpec& s, const std::string& why) {
  throw std::logic_error("key table: " + s.kind + " " + s.path + ": " + why);
}

KeyDomain parse_domain(const KeySpec& s, std::string text) {
  KeyDomain d;
  text = trim(text);
  if (text.empty()) return d;
  double scale = 1.0;
  if (const auto sp = text.find_last_of(' '); sp != std::string::npos && s.dimension) {
    const std::string suffix = text.substr(sp + 1);
    if (std::isalpha(static_cast<unsigned char>(suffix.front()))) {
      const auto u = find_unit(suffix, *s.dimension);
      if (!u) bad_row(s, "unknown unit " + suffix);
      scale = u->to_si;
      text = trim(text.substr(0, sp));
    }
  }
  auto num = [&](const std::string& t) { return std::stod(trim(t)) * scale; };
  if (text[0] == '[' || text[0] == '(') {
    const auto comma = text.find(',');
    if (comma == std::string::npos || (text.back() != ']' && text.back() != ')'))
      bad_row(s, "domain " + text);
    d.min_exclusive = text[0] == '(';
    d.max_exclusive = text.back() == ')';
    d.min = num(text.substr(1, comma - 1));
    d.max = num(text.substr(comma + 1, text.size() - comma - 2));
  } else if (text.rfind(">=", 0) == 0) {
    d.min = num(text.substr(2));
  } else if (text.rfind("<=", 0) == 0) {
    d.max = num(text.substr(2));
  } else if (text[0] == '>') {
    d.min = num(text.substr(1));
    d.min_exclusive = true;
  } else if (text[0] == '<') {
    d.max = num(text.substr(1));
    d.max_exclusive = true;
  } else {
    bad_row(s, "domain " + text);
  }
  return d;
}

KeySpec make_spec(const char* kind, const Row& r) {
  KeySpec s;
  s.kind = kind;
  s.path = r.path;
  s.description = r.text;
  std::string type = r.type;
  if (!type.empty() && type.back() == '+') {
    s.one_or_many = true;
    type.pop_back();
  }
  const auto colon = type.find(':');
  const std::string base = type.substr(0, colon);
  const std::string arg = colon == std::string::npos ? "" : type.substr(colon + 1);
  static const std::map<std::string, KeyType> names = {
      {"number", KeyType::number},     {"integer", KeyType::integer},
      {"boolean", KeyType::boolean},   {"string", KeyType::string},
      {"choice", KeyType::choice},     {"quantity", KeyType::quantity},
      {"quantity3", KeyType::quantity3}, {"quantity_array", KeyType::quantity_array},
      {"number_array", KeyType::number_array}, {"string_array", KeyType::string_array},
      {"object", KeyType::object},     {"object_array", KeyType::object_array},
      {"map", KeyType::map},           {"any", KeyType::any}};
  const auto it = names.find(base);
  if (it == names.end()) bad_row(s, "type " + type);
  s.type = it->second;
  if (s.type == KeyType::choice || (s.type == KeyType::any && !arg.empty())) {
    std::stringstream ss(arg);
    for (std::string o; std::getline(ss, o, '|');) s.options.push_back(o);
    if (s.options.empty()) bad_row(s, "a choice without options");
  } else if (s.type == KeyType::quantity || s.type == KeyType::quantity3 ||
             s.type == KeyType::quantity_array) {
    const auto slash = arg.find('/');
    s.dimension = dimension_named(arg.substr(0, slash));
    if (!s.dimension) bad_row(s, "dimension " + arg);
    if (slash != std::string::npos) {
      s.dimension2 = dimension_named(arg.substr(slash + 1));
      if (!s.dimension2) bad_row(s, "dimension " + arg);
    }
  }
  const std::string need = r.need;
  s.required = need == "required";
  if (!s.required) s.default_text = need;
  s.domain = parse_domain(s, r.domain);
  return s;
}

struct Table {
  std::vector<KeySpec> specs;
  std::vector<std::string> kinds;
  std::map<std::string, std::string, std::less<>> kind_text;
  std::map<std::string, std::vector<std::size_t>, std::less<>> by_kind;
};

const Table& table() {
  static const Table t = [] {
    Table t;
    for (const auto& k : key_rows::rows()) {
      t.kinds.push_back(k.kind);
      t.kind_text[k.kind] = k.text;
      for (const auto& r : k.rows) {
        t.by_kind[k.kind].push_back(t.specs.size());
        t.specs.push_back(make_spec(k.kind, r));
      }
    }
    return t;
  }();
  return t;
}

bool matches(std::string_view pattern, std::string_view path) {
  while (true) {
    if (pattern.empty() || path.empty()) return pattern.empty() && path.empty();
    if (pattern[0] != '/' || path[0] != '/') return false;
    pattern.remove_prefix(1);
    path.remove_prefix(1);
    const auto pe = std::min(pattern.find('/'), pattern.size());
    const auto qe = std::min(path.find('/'), path.size());
    if (pattern.substr(0, pe) == "**") return true;  // a map key that holds '/' (a JSON pointer)
    if (!(pattern.substr(0, pe) == "*" || pattern.substr(0, pe) == path.substr(0, qe)))
      return false;
    pattern.remove_prefix(pe);
    path.remove_prefix(qe);
  }
}

}  // namespace

std::string_view key_type_name(KeyType t) {
  switch (t) {
    case KeyType::number: return "number";
    case KeyType::integer: return "integer";
    case KeyType::boolean: return "boolean";
    case KeyType::string: return "string";
    case KeyType::choice: return "choice";
    case KeyType::quantity: return "quantity";
    case KeyType::quantity3: return "quantity [x, y, z]";
    case KeyType::quantity_array: return "quantity array";
    case KeyType::number_array: return "number array";
    case KeyType::string_array: return "string array";
    case KeyType::object: return "object";
    case KeyType::object_array: return "array of objects";
    case KeyType::map: return "map";
    case KeyType::any: return "any";
  }
  return "?";
}

bool KeyDomain::contains(double v) const {
  if (min && (min_exclusive ? !(v > *min) : !(v >= *min))) return false;
  if (max && (max_exclusive ? !(v < *max) : !(v <= *max))) return false;
  return true;
}

const std::vector<KeySpec>& key_table() { return table().specs; }

std::vector<std::string> key_kinds() { return table().kinds; }

std::string key_kind_description(std::string_view kind) {
  const auto& t = table();
  auto it = t.kind_text.find(kind);
  return it == t.kind_text.end() ? std::string() : it->second;
}

const KeySpec* find_key_spec(std::string_view kind, std::string_view path) {
  if (kind.empty()) return nullptr;
  const auto& t = table();
  auto it = t.by_kind.find(kind);
  if (it == t.by_kind.end()) return nullptr;
  const KeySpec* wildcard = nullptr;
  for (std::size_t i : it->second) {
    const KeySpec& s = t.specs[i];
    if (s.path == path) return &s;
    if (!wildcard && matches(s.path, path)) wildcard = &s;
  }
  return wildcard;
}

std::vector<Unit> units_of(Dimension d) {
  std::vector<Unit> out;
  std::stringstream ss(accepted_units(d));
  for (std::string u; std::getline(ss, u, ',');) {
    u = trim(u);
    if (auto unit = find_unit(u == "(none)" ? "" : u, d)) out.push_back(*unit);
  }
  return out;
}

std::string domain_text(const KeySpec& s, const Unit* unit) {
  std::string what = s.type == KeyType::integer ? "an integer" : "a number";
  if (s.dimension) {
    const std::string n(dimension_name(*s.dimension));
    what = (std::string("aeiou").find(n[0]) != std::string::npos ? "an " : "a ") + n;
  }
  const auto& d = s.domain;
  if (d.empty()) return what;
  const double to = unit ? unit->to_si : 1.0;
  const std::string u = unit && !unit->label.empty() ? " " + std::string(unit->label) : "";
  auto f = [&](double v) { return format_number(v / to); };
  if (d.min && d.max)
    return what + " in " + (d.min_exclusive ? "(" : "[") + f(*d.min) + ", " + f(*d.max) +
           (d.max_exclusive ? ")" : "]") + u;
  if (d.min) return what + (d.min_exclusive ? " > " : " >= ") + f(*d.min) + u;
  return what + (d.max_exclusive ? " < " : " <= ") + f(*d.max) + u;
}

}  // namespace freerun
