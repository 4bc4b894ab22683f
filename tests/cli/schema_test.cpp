// The key table against the loaders and the schemas against the case files:
// - every key a loader reads from the files under cases/ and the test data is in the table,
//   and every table entry is read by some loader from those files and tests/core/data/keys/;
// - `freerun schema KIND` accepts every file of its kind under cases/ and the test data, and
//   a file the schema rejects (a value just outside a domain) is rejected by the loader too;
// - docs/reference/keys.md is what `freerun keys --markdown` writes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <iostream>
#include <regex>
#include <set>
#include <sstream>

#include "tests/support/run_cli.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using freerun::test_support::run_cli;

namespace {

const std::string source = FREERUN_SOURCE_DIR;
std::map<std::string, std::string> record_sidecars();

/// Every case file: cases/ and the tests' data folders, with its "freerun" kind.
std::map<std::string, std::string> case_files(bool with_key_corpus) {
  std::map<std::string, std::string> out;
  for (const char* dir : {"cases", "tests"}) {
    for (const auto& e : fs::recursive_directory_iterator(source + "/" + dir)) {
      if (e.path().extension() != ".json") continue;
      const std::string p = e.path().string();
      if (!with_key_corpus && p.find("/data/keys/") != std::string::npos) continue;
      if (p.find("/data/bad-input/") != std::string::npos) continue;  // the bad-input corpus (bad_input_test.cpp)
      if (e.path().filename().string().rfind(".schema-bad-", 0) == 0) continue;  // another test's
      std::ifstream in(p);
      json j;
      try {
        j = json::parse(in);
      } catch (const json::exception&) {
        continue;
      }
      if (j.is_object() && j.contains("freerun") && j["freerun"].is_string())
        out[p] = j["freerun"].get<std::string>();
    }
  }
  if (with_key_corpus) out.merge(record_sidecars());
  return out;
}

/// Record sidecars (no case file is one): the fast model's captive runs of the corpus
/// programme, whose sidecars together carry every key of a sidecar.
std::map<std::string, std::string> record_sidecars() {
  static const std::map<std::string, std::string> sidecars = [] {
    std::map<std::string, std::string> out;
    const fs::path dir = fs::path(::testing::TempDir()) / ("schema_records_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const auto r = run_cli("captive --model rom '" + source + "/tests/core/data/keys/records-programme.json'" +
                           " --coefficients '" + source + "/cases/bb2/coefficients-provisional.json' -o '" +
                           dir.string() + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().extension() != ".json" || e.path().filename() == "campaign.json") continue;
      std::ifstream in(e.path());
      const json j = json::parse(in);
      if (j.value("freerun", "") == "captive_record") out[e.path().string()] = "captive_record";
    }
    EXPECT_GE(out.size(), 4u);
    return out;
  }();
  return sidecars;
}

std::string file_list(const std::map<std::string, std::string>& files) {
  std::string s;
  for (const auto& [f, k] : files) s += " '" + f + "'";
  return s;
}

TEST(KeyTable, EveryKeyTheLoadersReadIsInTheTable) {
  const auto files = case_files(true);
  ASSERT_GT(files.size(), 50u);
  const auto r = run_cli("keys --unlisted" + file_list(files));
  EXPECT_EQ(r.status, 0) << r.output;
}

TEST(KeyTable, EveryTableEntryIsReadBySomeLoader) {
  const auto r = run_cli("keys --unread" + file_list(case_files(true)));
  EXPECT_EQ(r.status, 0) << r.output;
}

// A validator for the subset of JSON Schema that `freerun schema` writes: type, enum,
// minimum, maximum, exclusiveMinimum, exclusiveMaximum, required, properties,
// patternProperties, additionalProperties, items, minItems, maxItems, anyOf, allOf.
bool type_is(const json& v, const std::string& t) {
  if (t == "object") return v.is_object();
  if (t == "array") return v.is_array();
  if (t == "string") return v.is_string();
  if (t == "boolean") return v.is_boolean();
  if (t == "number") return v.is_number();
  if (t == "integer") return v.is_number_integer() || (v.is_number_float() && v.get<double>() == std::floor(v.get<double>()));
  if (t == "null") return v.is_null();
  return false;
}

void validate(const json& s, const json& v, const std::string& path, std::vector<std::string>& errors) {
  auto fail = [&](const std::string& why) { errors.push_back(path + ": " + why); };
  static const std::set<std::string> known = {
      "$schema", "$id", "title", "description", "type", "enum", "minimum", "maximum",
      "exclusiveMinimum", "exclusiveMaximum", "required", "properties", "patternProperties",
      "additionalProperties", "items", "minItems", "maxItems", "anyOf", "allOf"};
  for (auto it = s.begin(); it != s.end(); ++it)
    if (!known.count(it.key())) fail("schema keyword '" + it.key() + "' outside the validator's subset");
  if (s.contains("type")) {
    bool ok = false;
    if (s["type"].is_string()) ok = type_is(v, s["type"]);
    else
      for (const auto& t : s["type"]) ok = ok || type_is(v, t);
    if (!ok) return fail("type " + s["type"].dump() + ", found " + v.dump().substr(0, 40));
  }
  if (s.contains("enum") && std::find(s["enum"].begin(), s["enum"].end(), v) == s["enum"].end())
    fail("one of " + s["enum"].dump());
  if (v.is_number()) {
    const double x = v.get<double>();
    if (s.contains("minimum") && !(x >= s["minimum"].get<double>())) fail("minimum " + s["minimum"].dump());
    if (s.contains("maximum") && !(x <= s["maximum"].get<double>())) fail("maximum " + s["maximum"].dump());
    if (s.contains("exclusiveMinimum") && !(x > s["exclusiveMinimum"].get<double>())) fail("exclusiveMinimum");
    if (s.contains("exclusiveMaximum") && !(x < s["exclusiveMaximum"].get<double>())) fail("exclusiveMaximum");
  }
  if (v.is_object()) {
    for (const auto& r : s.value("required", json::array()))
      if (!v.contains(r.get<std::string>())) fail("required " + r.dump());
    for (auto it = v.begin(); it != v.end(); ++it) {
      bool matched = false;
      if (s.contains("properties") && s["properties"].contains(it.key())) {
        matched = true;
        validate(s["properties"][it.key()], it.value(), path + "/" + it.key(), errors);
      }
      const json patterns = s.value("patternProperties", json::object());
      for (auto p = patterns.begin(); p != patterns.end(); ++p)
        if (std::regex_search(it.key(), std::regex(p.key()))) {
          matched = true;
          validate(p.value(), it.value(), path + "/" + it.key(), errors);
        }
      if (!matched && s.contains("additionalProperties")) {
        const auto& a = s["additionalProperties"];
        if (a.is_boolean()) {
          if (!a.get<bool>()) fail("no property '" + it.key() + "'");
        } else {
          validate(a, it.value(), path + "/" + it.key(), errors);
        }
      }
    }
  }
  if (v.is_array()) {
    if (s.contains("minItems") && v.size() < s["minItems"].get<std::size_t>()) fail("minItems");
    if (s.contains("maxItems") && v.size() > s["maxItems"].get<std::size_t>()) fail("maxItems");
    if (s.contains("items"))
      for (std::size_t i = 0; i < v.size(); ++i) validate(s["items"], v[i], path + "/" + std::to_string(i), errors);
  }
  for (const auto& sub : s.value("allOf", json::array())) validate(sub, v, path, errors);
  if (s.contains("anyOf")) {
    bool any = false;
    for (const auto& sub : s["anyOf"]) {
      std::vector<std::string> e;
      validate(sub, v, path, e);
      any = any || e.empty();
    }
    if (!any) fail("none of anyOf " + s["anyOf"].dump().substr(0, 80));
  }
}

std::map<std::string, json> schemas_of(const std::map<std::string, std::string>& files) {
  std::map<std::string, json> out;
  for (const auto& [f, kind] : files) {
    if (out.count(kind)) continue;
    const auto r = run_cli("schema " + kind + " 2>/dev/null");
    EXPECT_EQ(r.status, 0) << kind << ": " << r.output;
    out[kind] = json::parse(r.output);
  }
  return out;
}

TEST(Schema, EveryCaseFileIsValidAgainstTheSchemaOfItsKind) {
  const auto files = case_files(true);
  const auto schemas = schemas_of(files);
  for (const auto& [f, kind] : files) {
    std::ifstream in(f);
    const json j = json::parse(in);
    std::vector<std::string> errors;
    validate(schemas.at(kind), j, "", errors);
    std::string all;
    for (const auto& e : errors) all += "\n  " + e;
    EXPECT_TRUE(errors.empty()) << f << " (" << kind << "):" << all;
  }
}

TEST(Schema, UnknownKindIsBadInput) {
  const auto r = run_cli("schema no_such_kind");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("a file kind: "), std::string::npos) << r.output;
}

/// The numeric keys of a file that the schema bounds: (JSON pointer, just-outside value).
void bounded_values(const json& s, const json& v, const std::string& ptr,
                    std::vector<std::pair<std::string, double>>& out) {
  if (v.is_number()) {
    if (s.contains("minimum")) out.push_back({ptr, s["minimum"].get<double>() - 1.0});
    else if (s.contains("exclusiveMinimum")) out.push_back({ptr, s["exclusiveMinimum"].get<double>()});
    if (s.contains("maximum")) out.push_back({ptr, s["maximum"].get<double>() + 1.0});
    else if (s.contains("exclusiveMaximum")) out.push_back({ptr, s["exclusiveMaximum"].get<double>()});
  } else if (v.is_object() && s.contains("properties")) {
    for (auto it = v.begin(); it != v.end(); ++it)
      if (s["properties"].contains(it.key()))
        bounded_values(s["properties"][it.key()], it.value(), ptr + "/" + it.key(), out);
  } else if (v.is_array() && s.contains("items") && !v.empty()) {
    bounded_values(s["items"], v[0], ptr + "/0", out);
  }
}

TEST(Schema, AValueOutsideTheSchemaIsRefusedByTheLoaderToo) {
  const auto files = case_files(false);
  const auto schemas = schemas_of(files);
  const fs::path dir = fs::path(::testing::TempDir()) / ("schema_bad_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::map<std::string, int> per_kind;
  std::vector<std::string> written;
  for (const auto& [f, kind] : files) {
    if (per_kind[kind] >= 6) continue;
    std::ifstream in(f);
    const json j = json::parse(in);
    std::vector<std::pair<std::string, double>> bounded;
    bounded_values(schemas.at(kind), j, "", bounded);
    for (std::size_t i = 0; i < bounded.size() && per_kind[kind] < 6; i += 1 + bounded.size() / 3) {
      json bad = j;
      bad[json::json_pointer(bounded[i].first)] = bounded[i].second;
      std::vector<std::string> errors;
      validate(schemas.at(kind), bad, "", errors);
      ASSERT_FALSE(errors.empty()) << f << bounded[i].first;
      // the bad file sits beside the original, so that its relative references resolve
      const fs::path out = fs::path(f).parent_path() /
                           (".schema-bad-" + std::to_string(::getpid()) + "-" + std::to_string(written.size()) + ".json");
      std::ofstream(out) << bad.dump(1);
      written.push_back(out.string() + " " + bounded[i].first);
      ++per_kind[kind];
    }
  }
  int refused = 0;
  for (const auto& w : written) {
    const std::string file = w.substr(0, w.find(' '));
    const auto r = run_cli("check '" + file + "'");
    fs::remove(file);
    EXPECT_EQ(r.status, 2) << w << "\n" << r.output;
    const std::string key = w.substr(w.rfind('/') + 1);
    EXPECT_NE(r.output.find(key), std::string::npos) << w << "\n" << r.output;
    refused += r.status == 2;
  }
  EXPECT_GT(written.size(), 30u);
  std::cout << refused << " of " << written.size() << " files outside their schema refused by the loader\n";
}

TEST(KeyReference, CommittedPageIsTheGeneratedOne) {
  const auto r = run_cli("keys --markdown 2>/dev/null");
  ASSERT_EQ(r.status, 0);
  std::ifstream in(source + "/docs/reference/keys.md");
  std::stringstream committed;
  committed << in.rdbuf();
  EXPECT_TRUE(committed.str() == r.output)
      << "docs/reference/keys.md differs from `freerun keys --markdown`; regenerate it with\n"
         "  build/freerun keys --markdown > docs/reference/keys.md";
}

}  // namespace
