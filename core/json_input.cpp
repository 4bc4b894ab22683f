#include "freerun/json_input.hpp"
#include "freerun/input_files.hpp"

#include <mutex>

#include "freerun/json_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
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

namespace {

// A pass over the text before nlohmann parses it: the nesting depth (refused at once, so
// that nothing recursive ever sees a deep document), keys given twice in one object and
// numbers beyond a double, each with its line and JSON path.
class TextScan {
 public:
  TextScan(const std::string& text, const std::string& file) : t_(text), file_(file) {}

  void run() {
    while (i_ < t_.size()) {
      const char c = t_[i_];
      if (c == '\n') {
        ++line_;
        ++i_;
      } else if (c == '"') {
        const std::size_t begin = ++i_;
        bool escaped = false;
        for (; i_ < t_.size(); ++i_) {
          if (t_[i_] == '\n') ++line_;
          if (escaped) escaped = false;
          else if (t_[i_] == '\\') escaped = true;
          else if (t_[i_] == '"') break;
        }
        string_token(t_.substr(begin, i_ - begin));
        ++i_;
      } else if (c == '{' || c == '[') {
        if (static_cast<int>(stack_.size()) >= max_json_depth)
          throw InputError(file_, path() + " (line " + std::to_string(line_) + ")",
                           "objects and arrays nested at most " + std::to_string(max_json_depth) +
                               " deep",
                           "a deeper " + std::string(c == '{' ? "object" : "array"));
        stack_.push_back({c == '{', {}, "", 0, c == '{'});
        ++i_;
      } else if (c == '}' || c == ']') {
        if (!stack_.empty()) stack_.pop_back();
        ++i_;
      } else if (c == ',') {
        if (!stack_.empty()) {
          if (stack_.back().object) stack_.back().expect_key = true;
          else ++stack_.back().index;
        }
        ++i_;
      } else if (c == '-' || (c >= '0' && c <= '9')) {
        const std::size_t begin = i_;
        while (i_ < t_.size() && std::string_view("+-.eE0123456789").find(t_[i_]) != std::string_view::npos) ++i_;
        number_token(t_.substr(begin, i_ - begin));
      } else {
        ++i_;
      }
    }
  }
  const Diagnostics& problems() const { return problems_; }

 private:
  struct Frame {
    bool object;
    std::set<std::string, std::less<>> keys;
    std::string key;
    std::size_t index;
    bool expect_key;
  };

  std::string path() const {
    std::string p;
    for (const auto& f : stack_) p += "/" + (f.object ? f.key : std::to_string(f.index));
    return p.empty() ? "/" : p;
  }

  void string_token(const std::string& raw) {
    if (stack_.empty() || !stack_.back().object || !stack_.back().expect_key) return;
    std::string key = raw;
    if (raw.find('\\') != std::string::npos) {
      try {
        key = nlohmann::json::parse("\"" + raw + "\"").get<std::string>();
      } catch (const nlohmann::json::exception&) {
      }
    }
    auto& f = stack_.back();
    f.expect_key = false;
    f.key = key;
    if (!f.keys.insert(key).second)
      problems_.add(file_, path() + " (line " + std::to_string(line_) + ")",
                    "each key once in an object", "'" + key + "' given again");
  }

  void number_token(const std::string& token) {
    errno = 0;
    const double v = std::strtod(token.c_str(), nullptr);
    if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1.0))
      problems_.add(file_, path() + " (line " + std::to_string(line_) + ")",
                    "a finite number within the range of a double (magnitude below 1.8e308)",
                    token);
  }

  const std::string& t_;
  const std::string& file_;
  std::size_t i_ = 0;
  int line_ = 1;
  std::vector<Frame> stack_;
  Diagnostics problems_;
};

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  TextScan scan(text, file);
  scan.run();  // throws for a document nested too deep
  try {
    auto j = nlohmann::json::parse(text);
    scan.problems().throw_if_any();
    return j;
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
    throw InputError(file, "line " + std::to_string(line) + ", column " + std::to_string(col),
                     "valid JSON", pos == std::string::npos ? what : what.substr(pos));
  } catch (const nlohmann::json::exception& e) {
    scan.problems().throw_if_any();
    throw InputError(file, "", "valid JSON", e.what());
  }
}

nlohmann::json load_json_file(const std::string& path) {
  if (const auto problem = file_problem(path)) throw InputError(path, "", "a readable JSON file", *problem);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "a readable JSON file", "unreadable");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_json_text(buffer.str(), path);
}

namespace {
std::function<void(const KeyRead&)>& key_read_observer() {
  static std::function<void(const KeyRead&)> observer;
  return observer;
}

// The kind of each file read (its root's "freerun" tag): the readers of nested objects
// take their kind from their file.
std::mutex kinds_mutex;
std::map<std::string, std::string, std::less<>>& file_kinds() {
  static std::map<std::string, std::string, std::less<>> kinds;
  return kinds;
}
std::string kind_of_file(std::string_view file) {
  std::lock_guard<std::mutex> lock(kinds_mutex);
  auto it = file_kinds().find(file);
  return it == file_kinds().end() ? std::string() : it->second;
}

// How the loader reads a quantity (quantity, quantity3, array), for the observer.
thread_local KeyType quantity_read_type = KeyType::quantity;

KeyType type_of_expected(std::string_view expected) {
  if (expected == "a number") return KeyType::number;
  if (expected == "an integer") return KeyType::integer;
  if (expected == "true or false") return KeyType::boolean;
  if (expected == "a string") return KeyType::string;
  if (expected.rfind("one of", 0) == 0) return KeyType::choice;
  if (expected == "an object") return KeyType::object;
  if (expected == "an array of objects") return KeyType::object_array;
  if (expected == "an array of numbers") return KeyType::number_array;
  return KeyType::any;
}

void note_read(const std::string& file, const std::string& path, KeyType type, bool required,
               std::optional<Dimension> d) {
  const auto& obs = key_read_observer();
  if (!obs) return;
  const std::string kind = kind_of_file(file);
  const KeySpec* spec = find_key_spec(kind, path);
  if (!spec && type == KeyType::any) {
    // a raw look at a quantity's key as written (`speed_mps`): the quantity's entry
    const auto us = path.rfind('_');
    if (us != std::string::npos && us > path.rfind('/')) {
      const KeySpec* q = find_key_spec(kind, path.substr(0, us));
      const std::string unit = path.substr(us + 1);
      if (q && q->dimension &&
          (find_unit(unit, *q->dimension) || (q->dimension2 && find_unit(unit, *q->dimension2))))
        spec = q;
    }
  }
  obs(KeyRead{file, kind, path, type, d, required, spec});
}

/// Domain check of a value (SI) at `path`, shown in `unit` (nullptr: none).
bool check_value(Diagnostics& diag, const std::string& file, const std::string& spec_path,
                 const std::string& path, double si, const Unit* unit) {
  if (!std::isfinite(si)) {
    diag.add(file, path, "a finite number", format_number(si));
    return false;
  }
  const KeySpec* spec = find_key_spec(kind_of_file(file), spec_path);
  if (!spec || spec->domain.contains(si)) return true;
  diag.add(file, path, domain_text(*spec, unit),
           format_number(unit ? si / unit->to_si : si) +
               (unit ? " " + std::string(unit->label) : std::string()));
  return false;
}
}  // namespace

void set_key_read_observer(std::function<void(const KeyRead&)> observer) {
  key_read_observer() = std::move(observer);
}

std::string reader_kind(const JsonObjectReader& r) { return kind_of_file(r.file()); }

bool check_key_domain(const JsonObjectReader& r, std::string_view key, double value) {
  return check_value(r.diagnostics(), r.file(), r.path_of(key), r.path_of(key), value, nullptr);
}

JsonObjectReader::JsonObjectReader(const nlohmann::json& j, std::string file, std::string path,
                                   Diagnostics& diagnostics)
    : j_(&j), file_(std::move(file)), path_(std::move(path)), diag_(&diagnostics) {
  if (!j.is_object()) {
    valid_ = false;
    diag_->add(file_, path_.empty() ? "/" : path_, "an object", json_excerpt(j));
    return;
  }
  if (path_.empty() && !file_.empty()) {
    auto it = j.find("freerun");
    if (it != j.end() && it->is_string()) {
      std::lock_guard<std::mutex> lock(kinds_mutex);
      file_kinds()[file_] = it->get<std::string>();
    }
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
  note_read(file_, path_of(key), type_of_expected(expected), required, std::nullopt);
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

namespace {
// The checks of a value found under `key`, shared by the required and optional reads.
std::optional<double> number_value(const JsonObjectReader& r, std::string_view key,
                                   const nlohmann::json* v) {
  if (!v) return std::nullopt;
  if (!v->is_number()) {
    r.error(key, "a number", json_excerpt(*v));
    return std::nullopt;
  }
  const double x = v->get<double>();
  if (!check_value(r.diagnostics(), r.file(), r.path_of(key), r.path_of(key), x, nullptr))
    return std::nullopt;
  return x;
}

std::optional<int> integer_value(const JsonObjectReader& r, std::string_view key,
                                 const nlohmann::json* v) {
  if (!v) return std::nullopt;
  constexpr auto lo = std::numeric_limits<int>::min();
  constexpr auto hi = std::numeric_limits<int>::max();
  if (!v->is_number_integer()) {
    r.error(key, "an integer", json_excerpt(*v));
    return std::nullopt;
  }
  const bool fits = v->is_number_unsigned()
                        ? v->get<std::uint64_t>() <= static_cast<std::uint64_t>(hi)
                        : (v->get<std::int64_t>() >= lo && v->get<std::int64_t>() <= hi);
  if (!fits) {
    r.error(key, "an integer from " + std::to_string(lo) + " to " + std::to_string(hi), v->dump());
    return std::nullopt;
  }
  const int x = v->get<int>();
  if (!check_value(r.diagnostics(), r.file(), r.path_of(key), r.path_of(key), x, nullptr))
    return std::nullopt;
  return x;
}

std::optional<bool> boolean_value(const JsonObjectReader& r, std::string_view key,
                                  const nlohmann::json* v) {
  if (!v) return std::nullopt;
  if (!v->is_boolean()) {
    r.error(key, "true or false", json_excerpt(*v));
    return std::nullopt;
  }
  return v->get<bool>();
}

std::optional<std::string> string_value(const JsonObjectReader& r, std::string_view key,
                                        const nlohmann::json* v) {
  if (!v) return std::nullopt;
  if (!v->is_string()) {
    r.error(key, "a string", json_excerpt(*v));
    return std::nullopt;
  }
  return v->get<std::string>();
}

std::string quoted_list(const std::vector<std::string>& options) {
  std::string s;
  for (std::size_t i = 0; i < options.size(); ++i) s += (i ? ", " : "") + ("\"" + options[i] + "\"");
  return s;
}

std::optional<std::string> choice_value(const JsonObjectReader& r, std::string_view key,
                                        const nlohmann::json* v,
                                        const std::vector<std::string>& options) {
  if (!v) return std::nullopt;
  if (!v->is_string()) {
    r.error(key, "one of " + quoted_list(options), json_excerpt(*v));
    return std::nullopt;
  }
  auto s = v->get<std::string>();
  if (std::find(options.begin(), options.end(), s) == options.end()) {
    r.error(key, "one of " + quoted_list(options), "\"" + s + "\"");
    return std::nullopt;
  }
  return s;
}
}  // namespace

std::optional<double> JsonObjectReader::optional_number(std::string_view key) {
  return number_value(*this, key, get(key, false, "a number"));
}

double JsonObjectReader::number(std::string_view key, double fallback) {
  return number_value(*this, key, get(key, true, "a number")).value_or(fallback);
}

std::optional<int> JsonObjectReader::optional_integer(std::string_view key) {
  return integer_value(*this, key, get(key, false, "an integer"));
}

int JsonObjectReader::integer(std::string_view key, int fallback) {
  return integer_value(*this, key, get(key, true, "an integer")).value_or(fallback);
}

std::optional<bool> JsonObjectReader::optional_boolean(std::string_view key) {
  return boolean_value(*this, key, get(key, false, "true or false"));
}

bool JsonObjectReader::boolean(std::string_view key, bool fallback) {
  return boolean_value(*this, key, get(key, true, "true or false")).value_or(fallback);
}

std::optional<std::string> JsonObjectReader::optional_string(std::string_view key) {
  return string_value(*this, key, get(key, false, "a string"));
}

std::string JsonObjectReader::string(std::string_view key, std::string fallback) {
  return string_value(*this, key, get(key, true, "a string")).value_or(std::move(fallback));
}

std::optional<std::string> JsonObjectReader::optional_choice(
    std::string_view key, const std::vector<std::string>& options) {
  return choice_value(*this, key, get(key, false, ("one of " + quoted_list(options)).c_str()),
                      options);
}

std::string JsonObjectReader::choice(std::string_view key,
                                     const std::vector<std::string>& options) {
  return choice_value(*this, key, get(key, true, ("one of " + quoted_list(options)).c_str()),
                      options)
      .value_or(options.front());
}

std::optional<JsonObjectReader::QuantityKey> JsonObjectReader::find_quantity_key(
    std::string_view name, Dimension d, bool required) {
  if (!valid_) return std::nullopt;
  note_read(file_, path_of(name), quantity_read_type, required, d);
  quantity_read_type = KeyType::quantity;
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
  const double si = v.get<double>() * qk->unit.to_si;
  if (!check_value(*diag_, file_, path_of(name), path_of(qk->key), si, &qk->unit))
    return std::nullopt;
  return si;
}

double JsonObjectReader::quantity(std::string_view name, Dimension d, double fallback) {
  if (!has_quantity(name)) {
    find_quantity_key(name, d, true);
    return fallback;
  }
  return optional_quantity(name, d).value_or(fallback);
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
  quantity_read_type = KeyType::quantity_array;
  auto qk = find_quantity_key(name, d, true);
  if (!qk) return {};
  const auto& v = (*j_)[qk->key];
  std::vector<double> out;
  if (!v.is_array()) {
    error(qk->key, "an array of numbers", json_excerpt(v));
    return out;
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string p = path_of(qk->key) + "/" + std::to_string(i);
    if (!v[i].is_number()) {
      diag_->add(file_, p, "a number", json_excerpt(v[i]));
      continue;
    }
    const double si = v[i].get<double>() * qk->unit.to_si;
    if (check_value(*diag_, file_, path_of(name), p, si, &qk->unit)) out.push_back(si);
  }
  return out;
}

Eigen::Vector3d JsonObjectReader::quantity3(std::string_view name, Dimension d) {
  if (!has_quantity(name)) {
    quantity_read_type = KeyType::quantity3;
    find_quantity_key(name, d, true);
    return Eigen::Vector3d::Zero();
  }
  return optional_quantity3(name, d).value_or(Eigen::Vector3d::Zero());
}

std::optional<Eigen::Vector3d> JsonObjectReader::optional_quantity3(std::string_view name,
                                                                    Dimension d) {
  quantity_read_type = KeyType::quantity3;
  auto qk = find_quantity_key(name, d, false);
  if (!qk) return std::nullopt;
  const auto& v = (*j_)[qk->key];
  if (!v.is_array() || v.size() != 3 ||
      !std::all_of(v.begin(), v.end(), [](const auto& e) { return e.is_number(); })) {
    error(qk->key, "an array of 3 numbers [x, y, z]", json_excerpt(v));
    return std::nullopt;
  }
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    out[i] = v[i].get<double>() * qk->unit.to_si;
    if (!check_value(*diag_, file_, path_of(name), path_of(qk->key) + "/" + std::to_string(i),
                     out[i], &qk->unit))
      return std::nullopt;
  }
  return out;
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
    const std::string p = path_of(key) + "/" + std::to_string(i);
    if (!(*v)[i].is_number()) {
      diag_->add(file_, p, "a number", json_excerpt((*v)[i]));
      continue;
    }
    const double x = (*v)[i].get<double>();
    if (check_value(*diag_, file_, path_of(key), p, x, nullptr)) out.push_back(x);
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
