// `freerun schema KIND` (a JSON Schema, draft 2020-12, per file kind) and `freerun keys`
// (the key reference, and the check of the key table against the loaders), both generated
// from the one key table (include/freerun/key_table.hpp).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "app/commands.hpp"
#include "freerun/input_error.hpp"
#include "freerun/json_checks.hpp"
#include "freerun/key_table.hpp"

namespace freerun::cli {

namespace {
std::string kind_path(const KeySpec& s) { return s.kind + " " + s.path.substr(1); }
}  // namespace

CLI::Validator key_domain(const std::string& kind, const std::string& path) {
  const KeySpec* spec = find_key_spec(kind, path);
  if (!spec) throw std::logic_error("key_domain: no key table entry " + kind + " " + path);
  const std::string text = domain_text(*spec);
  return CLI::Validator(
      [spec, text](std::string& v) -> std::string {
        double x = 0;
        std::size_t used = 0;
        try {
          x = std::stod(v, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != v.size()) return "expected " + text + ", found '" + v + "'";
        if (spec->type == KeyType::integer && x != std::floor(x)) return "expected " + text + ", found " + v;
        if (!spec->domain.contains(x)) return "expected " + text + " (as " + kind_path(*spec) + "), found " + v;
        return "";
      },
      text);
}

namespace {

using nlohmann::json;

/// The table's entries of one kind as a tree of path segments.
struct Node {
  const KeySpec* spec = nullptr;
  std::map<std::string, std::unique_ptr<Node>> children;  // in key order; "*" for any
};

Node key_tree(const std::string& kind) {
  Node root;
  for (const auto& s : key_table()) {
    if (s.kind != kind) continue;
    Node* n = &root;
    std::size_t pos = 1;
    while (pos <= s.path.size()) {
      const auto end = std::min(s.path.find('/', pos), s.path.size());
      auto& child = n->children[s.path.substr(pos, end - pos)];
      if (!child) child = std::make_unique<Node>();
      n = child.get();
      pos = end + 1;
    }
    n->spec = &s;
  }
  return root;
}

std::string unit_list(Dimension d) {
  std::string out;
  for (const auto& u : units_of(d)) out += (out.empty() ? "" : ", ") + std::string(u.suffix);
  return out;
}

std::string description(const KeySpec& s) {
  std::string d = s.description;
  if (s.dimension)
    d += " (" + std::string(dimension_name(*s.dimension)) +
         (s.dimension2 ? " or " + std::string(dimension_name(*s.dimension2)) : "") + ")";
  if (!s.default_text.empty()) d += "; default " + s.default_text;
  return d;
}

json number_schema(const KeySpec& s, double to_si) {
  json j;
  j["type"] = s.type == KeyType::integer ? "integer" : "number";
  const auto& d = s.domain;
  if (d.min) j[d.min_exclusive ? "exclusiveMinimum" : "minimum"] = *d.min / to_si;
  if (d.max) j[d.max_exclusive ? "exclusiveMaximum" : "maximum"] = *d.max / to_si;
  return j;
}

json object_schema(const Node& n, bool typed = true);

json value_schema(const Node& n) {
  const KeySpec& s = *n.spec;
  json j;
  switch (s.type) {
    case KeyType::number:
    case KeyType::integer:
      j = number_schema(s, 1.0);
      if (s.one_or_many) {
        j["items"] = number_schema(s, 1.0);
        j["type"] = {j["type"], "array"};
      }
      break;
    case KeyType::boolean: j["type"] = "boolean"; break;
    case KeyType::string: j["type"] = "string"; break;
    case KeyType::choice:
      j["type"] = "string";
      j["enum"] = s.options;
      break;
    case KeyType::number_array:
      j["type"] = "array";
      j["items"] = number_schema(s, 1.0);
      break;
    case KeyType::string_array:
      j["type"] = "array";
      j["items"] = {{"type", "string"}};
      break;
    case KeyType::object: j = object_schema(n); break;
    case KeyType::object_array: {
      j["type"] = "array";
      auto it = n.children.find("*");
      j["items"] = it == n.children.end() ? json{{"type", "object"}} : object_schema(*it->second);
      break;
    }
    case KeyType::map: {
      j["type"] = "object";
      auto it = n.children.find("*");
      if (it == n.children.end()) it = n.children.find("**");
      if (it != n.children.end() && it->second->spec) j["additionalProperties"] = value_schema(*it->second);
      break;
    }
    case KeyType::any:
      if (!s.options.empty()) j["type"] = s.options;
      if (!n.children.empty()) {
        auto o = object_schema(n, false);
        for (auto& [k, v] : o.items()) j[k] = v;
      }
      break;
    default: break;
  }
  j["description"] = description(s);
  return j;
}

json object_schema(const Node& n, bool typed) {
  json j;
  if (typed) j["type"] = "object";
  json props = json::object(), required = json::array(), all_of = json::array();
  for (const auto& [name, child] : n.children) {
    if (!child->spec) continue;
    const KeySpec& s = *child->spec;
    if (s.type == KeyType::quantity || s.type == KeyType::quantity3 ||
        s.type == KeyType::quantity_array) {
      json any_of = json::array();
      auto units = units_of(*s.dimension);
      if (s.dimension2) {
        const auto more = units_of(*s.dimension2);
        units.insert(units.end(), more.begin(), more.end());
      }
      for (const auto& u : units) {
        if (u.suffix.empty()) continue;
        const std::string key = name + "_" + std::string(u.suffix);
        json num = number_schema(s, u.to_si);
        json v;
        if (s.type == KeyType::quantity && s.one_or_many) {
          v = num;
          v["type"] = {"number", "array"};
          v["items"] = num;
        } else if (s.type == KeyType::quantity) {
          v = num;
        } else {
          v["type"] = "array";
          v["items"] = num;
          if (s.type == KeyType::quantity3) v["minItems"] = v["maxItems"] = 3;
        }
        v["description"] = description(s) + " in " + std::string(u.label);
        props[key] = v;
        any_of.push_back({{"required", {key}}});
      }
      if (s.required) all_of.push_back({{"anyOf", any_of}});
      continue;
    }
    props[name] = value_schema(*child);
    if (s.required) required.push_back(name);
  }
  for (const char* free_text : {"source", "comment"})
    if (!props.contains(free_text)) props[free_text] = {{"description", "free text"}};
  j["properties"] = props;
  j["patternProperties"] = {{"^note", {{"description", "free text"}}}};
  j["additionalProperties"] = false;
  if (!required.empty()) j["required"] = required;
  if (!all_of.empty()) j["allOf"] = all_of;
  return j;
}

void require_kind(const std::string& kind) {
  const auto kinds = key_kinds();
  if (std::find(kinds.begin(), kinds.end(), kind) != kinds.end()) return;
  std::string list;
  for (const auto& k : kinds) list += (list.empty() ? "" : ", ") + k;
  throw InputError("", "freerun schema KIND", "a file kind: " + list, "\"" + kind + "\"");
}

json schema_of(const std::string& kind) {
  require_kind(kind);
  const Node tree = key_tree(kind);
  json j = object_schema(tree);
  json out;
  out["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  out["$id"] = "https://freerun.invalid/schema/" + kind + ".json";
  out["title"] = "freerun " + kind;
  out["description"] = key_kind_description(kind);
  for (auto& [k, v] : j.items()) out[k] = v;
  return out;
}

std::string type_text(const KeySpec& s) {
  switch (s.type) {
    case KeyType::choice: {
      std::string o;
      for (const auto& x : s.options) o += (o.empty() ? "" : ", ") + ("`" + x + "`");
      return "one of " + o;
    }
    case KeyType::any: {
      std::string o;
      for (const auto& x : s.options) o += (o.empty() ? "" : " or ") + x;
      return o.empty() ? "any" : o;
    }
    default: return std::string(key_type_name(s.type)) + (s.one_or_many ? " or array" : "");
  }
}

std::string limits_text(const KeySpec& s) {
  if (s.domain.empty()) return "";
  const auto units = s.dimension ? units_of(*s.dimension) : std::vector<Unit>{};
  const Unit* first = units.empty() ? nullptr : &units.front();
  std::string t = domain_text(s, first);
  // "a length > 0 m" -> "> 0 m"
  for (const char* lead : {" in ", " >= ", " > ", " <= ", " < "}) {
    auto p = t.find(lead);
    if (p != std::string::npos) return t.substr(p + (std::string(lead) == " in " ? 4 : 1));
  }
  return t;
}

std::string cell(std::string s) {
  for (std::size_t p = 0; (p = s.find('|', p)) != std::string::npos; p += 2) s.replace(p, 1, "\\|");
  return s;
}

void markdown() {
  std::cout << "# Case-file keys\n\n"
               "Generated by `freerun keys --markdown` from the key table "
               "(`core/key_table_data.cpp`); do not edit. `freerun schema KIND` writes the "
               "same table as a JSON Schema. A path's `*` is any array index or map key. A "
               "quantity `name` is written with its unit as the key's suffix (`name_m`, "
               "`name_ft`); its limits are shown in the first unit listed. Keys starting "
               "with `note`, and `source` and `comment`, are free text everywhere.\n";
  for (const auto& kind : key_kinds()) {
    std::cout << "\n## " << kind << "\n\n" << key_kind_description(kind) << " (`\"freerun\": \""
              << kind << "\"`)\n\n| key | type | unit | required / default | limits | description |\n"
              << "|---|---|---|---|---|---|\n";
    for (const auto& s : key_table()) {
      if (s.kind != kind) continue;
      std::cout << "| `" << s.path.substr(1) << "` | " << cell(type_text(s)) << " | "
                << (s.dimension ? unit_list(*s.dimension) : "")
                << (s.dimension2 ? "; " + unit_list(*s.dimension2) : "") << " | "
                << cell(s.required ? "required" : s.default_text) << " | " << cell(limits_text(s))
                << " | " << cell(s.description) << " |\n";
    }
  }
}

std::string pattern_of(const std::string& path) {
  std::string out;
  std::size_t pos = 1;
  while (pos <= path.size()) {
    const auto end = std::min(path.find('/', pos), path.size());
    const std::string seg = path.substr(pos, end - pos);
    out += "/" + (!seg.empty() && std::all_of(seg.begin(), seg.end(), ::isdigit) ? "*" : seg);
    pos = end + 1;
  }
  return out;
}

/// Keys starting with "note", and "source" and "comment", are free text in every object.
bool free_text(const std::string& path) {
  const std::string last = path.substr(path.rfind('/') + 1);
  return last.rfind("note", 0) == 0 || last == "source" || last == "comment";
}

/// Load every file as `freerun check` does, recording the keys the loaders read.
std::vector<KeyRead> reads_of(const std::vector<std::string>& files) {
  std::vector<KeyRead> reads;
  set_key_read_observer([&](const KeyRead& r) { reads.push_back(r); });
  try {
    check_files(files);
  } catch (const InputError& e) {
    set_key_read_observer({});
    throw;
  }
  set_key_read_observer({});
  return reads;
}

void keys_action(bool md, bool reads, bool unlisted, bool unread,
                 const std::vector<std::string>& files) {
  if (md) return markdown();
  const auto rs = reads_of(files);
  if (reads) {
    std::set<std::string> seen;
    for (const auto& r : rs) {
      std::string line = r.kind + " " + pattern_of(r.path) + " " + std::string(key_type_name(r.type)) +
                         (r.dimension ? ":" + std::string(dimension_name(*r.dimension)) : "") +
                         (r.required ? " required" : "");
      if (seen.insert(line).second) std::cout << line << "\n";
    }
    return;
  }
  Diagnostics d;
  if (unlisted) {
    std::set<std::string> seen;
    for (const auto& r : rs)
      if (!r.spec && !free_text(r.path) && seen.insert(r.kind + r.path).second)
        d.add(r.file, r.path, "a key of the key table (kind \"" + r.kind + "\")",
              "a " + std::string(key_type_name(r.type)) + " the loader reads");
  }
  if (unread) {
    std::set<const KeySpec*> used;
    for (const auto& r : rs) used.insert(r.spec);
    for (const auto& s : key_table())
      if (!used.count(&s) && s.description.find("merged before the keys are read") == std::string::npos)
        d.add("key table", s.kind + " " + s.path, "a key some loader reads from the given files",
              "no file read it");
  }
  d.throw_if_any();
  std::cout << "ok: " << rs.size() << " keys read from " << files.size() << " files\n";
}

}  // namespace

void add_schema_commands(CLI::App& app) {
  {
    static std::string kind;
    auto* cmd = app.add_subcommand("schema", "Write the JSON Schema (draft 2020-12) of a file kind");
    cmd->add_option("kind", kind, "file kind (the file's \"freerun\" tag)")->required();
    set_action(cmd, [] { std::cout << schema_of(kind).dump(2) << "\n"; });
  }
  {
    static bool md = false, reads = false, unlisted = false, unread = false;
    static std::vector<std::string> files;
    auto* cmd = app.add_subcommand(
        "keys", "The case-file key reference, or the check of the key table against the loaders");
    cmd->add_flag("--markdown", md, "write the key reference (docs/reference/keys.md)");
    cmd->add_flag("--reads", reads, "list the keys the loaders read from FILES");
    cmd->add_flag("--unlisted", unlisted, "fail on a key read from FILES that the table lacks");
    cmd->add_flag("--unread", unread, "fail on a table entry that no loader read from FILES");
    cmd->add_option("files", files, "case files, loaded as `freerun check` loads them");
    set_action(cmd, [] { keys_action(md, reads, unlisted, unread, files); });
  }
}

}  // namespace freerun::cli
