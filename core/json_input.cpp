#include "freerun/json_input.hpp"
#include "freerun/input_files.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace freerun {

std::string Diagnostic::message() const {
  std::string where = file.empty() ? std::string() : file;
  if (!path.empty()) where += (where.empty() ? "" : ": ") + path;
  std::string msg = where.empty() ? std::string() : where + ": ";
  msg += "expected " + expected;
  if (!found.empty()) msg += ", found " + found;
  return msg;
}

namespace {
std::string join_messages(const std::vector<Diagnostic>& ds) {
  std::string out;
  for (std::size_t i = 0; i < ds.size(); ++i) {
    if (i) out += "\n";
    out += ds[i].message();
  }
  return out;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join_messages(diagnostics)), diagnostics_(std::move(diagnostics)) {}

InputError::InputError(std::string file, std::string path, std::string expected,
                       std::string found)
    : InputError(std::vector<Diagnostic>{
          {std::move(file), std::move(path), std::move(expected), std::move(found)}}) {}

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string json_type_name(const nlohmann::json& j) {
  if (j.is_null()) return "null";
  if (j.is_boolean()) return "a boolean";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_array()) return "an array";
  if (j.is_object()) return "an object";
  return "an unknown value";
}

std::string json_excerpt(const nlohmann::json& j) {
  std::string s = j.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return json_type_name(j) + " " + s;
}

nlohmann::json load_json_file(const std::string& path) {
  if (const auto problem = file_problem(path)) throw InputError(path, "", "a readable JSON file", *problem);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "a readable JSON file", "unreadable");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < std::min<std::size_t>(e.byte ? e.byte - 1 : 0, text.size()); ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    std::string what = e.what();
    auto pos = what.find("syntax error");
    throw InputError(path, "line " + std::to_string(line) + ", column " + std::to_string(col),
                     "valid JSON", pos == std::string::npos ? what : what.substr(pos));
  }
}

JsonObjectReader::JsonObjectReader(const nlohmann::json& j, std::string file, std::string path,
                                   Diagnostics& diagnostics)
    : j_(&j), file_(std::move(file)), path_(std::move(path)), diag_(&diagnostics) {
  if (!j.is_object()) {
    valid_ = false;
    diag_->add(file_, path_.empty() ? "/" : path_, "an object", json_excerpt(j));
  }
}

std::string JsonObjectReader::path_of(std::string_view key) const {
  return path_ + "/" + std::string(key);
}

bool JsonObjectReader::has(std::string_view key) const {
  return valid_ && j_->contains(std::string(key));
}

std::vector<std::string> JsonObjectReader::keys() const {
  std::vector<std::string> out;
  if (!valid_) return out;
  for (auto it = j_->begin(); it != j_->end(); ++it) out.push_back(it.key());
  return out;
}

void JsonObjectReader::error(std::string_view key, const std::string& expected,
                             const std::string& found) const {
  diag_->add(file_, key.empty() ? (path_.empty() ? "/" : path_) : path_of(key), expected, found);
}

bool JsonObjectReader::require(bool ok, std::string_view key, const std::string& expected,
                               const std::string& found) const {
  if (!ok) error(key, expected, found);
  return ok;
}

const nlohmann::json* JsonObjectReader::get(std::string_view key, bool required,
                                            const char* expected) {
  if (!valid_) return nullptr;
  requested_.insert(std::string(key));
  auto it = j_->find(std::string(key));
  if (it == j_->end()) {
    if (required) error(key, std::string("key '") + std::string(key) + "' (" + expected + ")",
                        "it missing");
    return nullptr;
  }
  used_.insert(std::string(key));
  return &*it;
}

std::optional<double> JsonObjectReader::optional_number(std::string_view key) {
  const auto* v = get(key, false, "a number");
  if (!v) return std::nullopt;
  if (!v->is_number()) {
    error(key, "a number", json_excerpt(*v));
    return std::nullopt;
  }
  return v->get<double>();
}

double JsonObjectReader::number(std::string_view key, double fallback) {
  const auto* v = get(key, true, "a number");
  if (!v) return fallback;
  if (!v->is_number()) {
    error(key, "a number", json_excerpt(*v));
    return fallback;
  }
  return v->get<double>();
}

std::optional<int> JsonObjectReader::optional_integer(std::string_view key) {
  const auto* v = get(key, false, "an integer");
  if (!v) return std::nullopt;
  if (!v->is_number_integer()) {
    error(key, "an integer", json_excerpt(*v));
    return std::nullopt;
  }
  return v->get<int>();
}

int JsonObjectReader::integer(std::string_view key, int fallback) {
  if (!has(key)) {
    get(key, true, "an integer");
    return fallback;
  }
  return optional_integer(key).value_or(fallback);
}

std::optional<bool> JsonObjectReader::optional_boolean(std::string_view key) {
  const auto* v = get(key, false, "true or false");
  if (!v) return std::nullopt;
  if (!v->is_boolean()) {
    error(key, "true or false", json_excerpt(*v));
    return std::nullopt;
  }
  return v->get<bool>();
}

bool JsonObjectReader::boolean(std::string_view key, bool fallback) {
  if (!has(key)) {
    get(key, true, "true or false");
    return fallback;
  }
  return optional_boolean(key).value_or(fallback);
}

std::optional<std::string> JsonObjectReader::optional_string(std::string_view key) {
  const auto* v = get(key, false, "a string");
  if (!v) return std::nullopt;
  if (!v->is_string()) {
    error(key, "a string", json_excerpt(*v));
    return std::nullopt;
  }
  return v->get<std::string>();
}

std::string JsonObjectReader::string(std::string_view key, std::string fallback) {
  if (!has(key)) {
    get(key, true, "a string");
    return fallback;
  }
  return optional_string(key).value_or(fallback);
}

namespace {
std::string quoted_list(const std::vector<std::string>& options) {
  std::string s;
  for (std::size_t i = 0; i < options.size(); ++i) s += (i ? ", " : "") + ("\"" + options[i] + "\"");
  return s;
}
}  // namespace

std::optional<std::string> JsonObjectReader::optional_choice(
    std::string_view key, const std::vector<std::string>& options) {
  auto s = optional_string(key);
  if (!s) return std::nullopt;
  if (std::find(options.begin(), options.end(), *s) == options.end()) {
    error(key, "one of " + quoted_list(options), "\"" + *s + "\"");
    return std::nullopt;
  }
  return s;
}

std::string JsonObjectReader::choice(std::string_view key,
                                     const std::vector<std::string>& options) {
  if (!has(key)) {
    get(key, true, ("one of " + quoted_list(options)).c_str());
    return options.front();
  }
  return optional_choice(key, options).value_or(options.front());
}

std::optional<JsonObjectReader::QuantityKey> JsonObjectReader::find_quantity_key(
    std::string_view name, Dimension d, bool required) {
  if (!valid_) return std::nullopt;
  const std::string prefix = std::string(name) + "_";
  requested_.insert(prefix + std::string(accepted_units(d).substr(0, accepted_units(d).find(','))));
  std::vector<QuantityKey> found;
  bool bare = false;
  for (auto it = j_->begin(); it != j_->end(); ++it) {
    const std::string& k = it.key();
    if (k == name) bare = true;
    if (k.size() <= prefix.size() || k.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string suffix = k.substr(prefix.size());
    if (suffix.find('_') != std::string::npos) continue;  // a longer name, not a unit
    used_.insert(k);
    auto unit = find_unit(suffix, d);
    if (!unit) {
      error(k, std::string(dimension_name(d)) + " in one of the units " + accepted_units(d),
            "unknown unit '" + suffix + "'");
      return std::nullopt;
    }
    found.push_back({k, *unit});
  }
  if (found.size() > 1) {
    error(found[1].key, "'" + std::string(name) + "' given once", "it also given as '" +
                                                                     found[0].key + "'");
    return std::nullopt;
  }
  if (found.empty()) {
    if (bare) {
      used_.insert(std::string(name));
      error(name, "'" + std::string(name) + "_<unit>' with a unit (" + accepted_units(d) + ")",
            "'" + std::string(name) + "' without a unit");
    } else if (required) {
      error(prefix + "<unit>",
            "key '" + std::string(name) + "_<unit>' (" + std::string(dimension_name(d)) +
                " in " + accepted_units(d) + ")",
            "it missing");
    }
    return std::nullopt;
  }
  return found.front();
}

std::optional<double> JsonObjectReader::optional_quantity(std::string_view name, Dimension d) {
  auto qk = find_quantity_key(name, d, false);
  if (!qk) return std::nullopt;
  const auto& v = (*j_)[qk->key];
  if (!v.is_number()) {
    error(qk->key, "a number", json_excerpt(v));
    return std::nullopt;
  }
  return v.get<double>() * qk->unit.to_si;
}

double JsonObjectReader::quantity(std::string_view name, Dimension d, double fallback) {
  auto qk = find_quantity_key(name, d, true);
  if (!qk) return fallback;
  const auto& v = (*j_)[qk->key];
  if (!v.is_number()) {
    error(qk->key, "a number", json_excerpt(v));
    return fallback;
  }
  return v.get<double>() * qk->unit.to_si;
}

bool JsonObjectReader::has_quantity(std::string_view name) const {
  if (!valid_) return false;
  const std::string prefix = std::string(name) + "_";
  for (auto it = j_->begin(); it != j_->end(); ++it) {
    const std::string& k = it.key();
    if (k.size() > prefix.size() && k.compare(0, prefix.size(), prefix) == 0 &&
        k.substr(prefix.size()).find('_') == std::string::npos)
      return true;
  }
  return false;
}

std::vector<double> JsonObjectReader::quantity_array(std::string_view name, Dimension d) {
  auto qk = find_quantity_key(name, d, true);
  if (!qk) return {};
  const auto& v = (*j_)[qk->key];
  std::vector<double> out;
  if (!v.is_array()) {
    error(qk->key, "an array of numbers", json_excerpt(v));
    return out;
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number()) {
      diag_->add(file_, path_of(qk->key) + "/" + std::to_string(i), "a number",
                 json_excerpt(v[i]));
      continue;
    }
    out.push_back(v[i].get<double>() * qk->unit.to_si);
  }
  return out;
}

Eigen::Vector3d JsonObjectReader::quantity3(std::string_view name, Dimension d) {
  if (!has_quantity(name)) {
    find_quantity_key(name, d, true);
    return Eigen::Vector3d::Zero();
  }
  return optional_quantity3(name, d).value_or(Eigen::Vector3d::Zero());
}

std::optional<Eigen::Vector3d> JsonObjectReader::optional_quantity3(std::string_view name,
                                                                    Dimension d) {
  auto qk = find_quantity_key(name, d, false);
  if (!qk) return std::nullopt;
  const auto& v = (*j_)[qk->key];
  if (!v.is_array() || v.size() != 3 ||
      !std::all_of(v.begin(), v.end(), [](const auto& e) { return e.is_number(); })) {
    error(qk->key, "an array of 3 numbers [x, y, z]", json_excerpt(v));
    return std::nullopt;
  }
  return Eigen::Vector3d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>()) *
         qk->unit.to_si;
}

std::vector<double> JsonObjectReader::number_array(std::string_view key) {
  std::vector<double> out;
  const auto* v = get(key, true, "an array of numbers");
  if (!v) return out;
  if (!v->is_array()) {
    error(key, "an array of numbers", json_excerpt(*v));
    return out;
  }
  for (std::size_t i = 0; i < v->size(); ++i) {
    if (!(*v)[i].is_number()) {
      diag_->add(file_, path_of(key) + "/" + std::to_string(i), "a number",
                 json_excerpt((*v)[i]));
      continue;
    }
    out.push_back((*v)[i].get<double>());
  }
  return out;
}

JsonObjectReader JsonObjectReader::object(std::string_view key) {
  static const nlohmann::json empty = nlohmann::json::object();
  const auto* v = get(key, true, "an object");
  if (!v) {
    JsonObjectReader r(empty, file_, path_of(key), *diag_);
    r.valid_ = false;
    return r;
  }
  return JsonObjectReader(*v, file_, path_of(key), *diag_);
}

std::optional<JsonObjectReader> JsonObjectReader::optional_object(std::string_view key) {
  const auto* v = get(key, false, "an object");
  if (!v) return std::nullopt;
  return JsonObjectReader(*v, file_, path_of(key), *diag_);
}

std::vector<JsonObjectReader> JsonObjectReader::object_array(std::string_view key) {
  std::vector<JsonObjectReader> out;
  const auto* v = get(key, true, "an array of objects");
  if (!v) return out;
  if (!v->is_array()) {
    error(key, "an array of objects", json_excerpt(*v));
    return out;
  }
  for (std::size_t i = 0; i < v->size(); ++i)
    out.emplace_back((*v)[i], file_, path_of(key) + "/" + std::to_string(i), *diag_);
  return out;
}

const nlohmann::json* JsonObjectReader::raw(std::string_view key) { return get(key, false, ""); }

void JsonObjectReader::finish() {
  if (!valid_) return;
  std::vector<std::string> known(requested_.begin(), requested_.end());
  for (auto it = j_->begin(); it != j_->end(); ++it) {
    if (used_.count(it.key())) continue;
    if (it.key().rfind("note", 0) == 0 || it.key() == "source" || it.key() == "comment")
      continue;  // free-text documentation keys are always allowed
    std::string hint;
    std::size_t best = 4;
    for (const auto& k : known) {
      auto dist = edit_distance(it.key(), k);
      if (dist < best) {
        best = dist;
        hint = k;
      }
    }
    error(it.key(), hint.empty() ? "no such key here" : "no such key here (did you mean '" +
                                                            hint + "'?)",
          "unknown key '" + it.key() + "'");
  }
}

}  // namespace freerun
