// The strict reader's file-level checks (duplicate keys, nesting depth, numbers beyond a
// double) and its value checks (integers beyond int, domains from the key table), each
// with a message naming the file, the JSON path (or line), what was expected and found.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "freerun/json_checks.hpp"
#include "freerun/key_table.hpp"
#include "freerun/manoeuvre.hpp"
#include "freerun/vehicle.hpp"

namespace freerun {
namespace {

std::string parse_error(const std::string& text, const std::string& file = "case.json") {
  try {
    parse_json_text(text, file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StrictReader, DuplicateKeyNamesFilePathAndLine) {
  const std::string m = parse_error("{\n \"a\": {\"x\": 1,\n  \"x\": 2}\n}");
  EXPECT_NE(m.find("case.json"), std::string::npos) << m;
  EXPECT_NE(m.find("/a/x (line 3)"), std::string::npos) << m;
  EXPECT_NE(m.find("each key once"), std::string::npos) << m;
  EXPECT_NE(m.find("'x' given again"), std::string::npos) << m;
  // the same name in sibling objects, and an escaped spelling of another key, are not duplicates
  EXPECT_EQ(parse_error(R"({"a": {"x": 1}, "b": {"x": 1}, "c": [{"x": 1}, {"x": 2}], "\u0064": 1})"), "");
  EXPECT_NE(parse_error(R"({"d": 1, "\u0064": 2})").find("'d' given again"), std::string::npos);
}

TEST(StrictReader, DeepNestingIsRefusedWithLineNotACrash) {
  const int depth = 100000;
  const std::string deep = std::string(depth, '[') + std::string(depth, ']');
  const std::string m = parse_error("\n" + deep);
  EXPECT_NE(m.find("nested at most 64 deep"), std::string::npos) << m.substr(0, 300);
  EXPECT_NE(m.find("(line 2)"), std::string::npos) << m.substr(0, 300);
  std::string nested;
  for (int i = 0; i < 65; ++i) nested += "{\"k\":";
  nested += "1";
  nested.append(65, '}');
  EXPECT_NE(parse_error(nested).find("a deeper object"), std::string::npos);
  // 64 levels are allowed
  EXPECT_EQ(parse_error(std::string(64, '[') + std::string(64, ']')), "");
}

TEST(StrictReader, NumbersBeyondADoubleNameFileAndLine) {
  const std::string m = parse_error("{\n\"mass_kg\": 1e400}");
  EXPECT_NE(m.find("case.json: /mass_kg (line 2)"), std::string::npos) << m;
  EXPECT_NE(m.find("within the range of a double"), std::string::npos) << m;
  EXPECT_NE(m.find("found 1e400"), std::string::npos) << m;
  EXPECT_NE(parse_error("{\"a\": [0, -2e308]}").find("/a/1"), std::string::npos);
  // tiny numbers underflow to zero, harmlessly
  EXPECT_EQ(parse_error("{\"a\": 1e-400}"), "");
}

TEST(StrictReader, NonFiniteLiteralsAreSyntaxErrorsWithLine) {
  for (const char* bad : {"NaN", "Infinity", "-Infinity", "nan"}) {
    const std::string m = parse_error(std::string("{\n\"a\": ") + bad + "}");
    EXPECT_NE(m.find("case.json: line 2"), std::string::npos) << m;
    EXPECT_NE(m.find("valid JSON"), std::string::npos) << m;
  }
}

TEST(StrictReader, NonFiniteValueInMemoryIsRefused) {
  Diagnostics d;
  nlohmann::json j = {{"x", std::nan("")}};
  JsonObjectReader r(j, "f.json", "", d);
  r.number("x");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items()[0].expected, "a finite number");
}

struct Read {
  std::string expected, found, path;
};
Read integer_read(const std::string& value) {
  Diagnostics d;
  const auto j = nlohmann::json::parse("{\"n\": " + value + "}");
  JsonObjectReader r(j, "f.json", "", d);
  r.integer("n");
  if (d.empty()) return {};
  return {d.items()[0].expected, d.items()[0].found, d.items()[0].path};
}

TEST(StrictReader, IntegersBeyondIntAndFractionsAreRefused) {
  auto r = integer_read("4294967297");
  EXPECT_EQ(r.path, "/n");
  EXPECT_EQ(r.expected, "an integer from -2147483648 to 2147483647");
  EXPECT_EQ(r.found, "4294967297");
  EXPECT_EQ(integer_read("-4294967297").found, "-4294967297");
  EXPECT_EQ(integer_read("2.5").expected, "an integer");
  EXPECT_EQ(integer_read("2147483647").expected, "");
}

const std::string source = FREERUN_SOURCE_DIR;

/// Load the case's vehicle with one key replaced; the error message (or "").
std::string vehicle_with(const std::string& pointer, const nlohmann::json& value) {
  auto j = load_json_file(source + "/cases/bb2/vehicle.json");
  j[nlohmann::json::json_pointer(pointer)] = value;
  Diagnostics d;
  parse_vehicle(j, "vehicle.json", d);
  std::string out;
  for (const auto& x : d.items()) out += x.message() + "\n";
  return out;
}

TEST(StrictReader, TableDomainsAreCheckedByTheReader) {
  const KeySpec* depth = find_key_spec("manoeuvre", "/initial/depth");
  ASSERT_NE(depth, nullptr);
  EXPECT_TRUE(depth->domain.min.has_value());
  // a negative mass: the message names the file, the key as written, the domain and the value
  const std::string m = vehicle_with("/mass_kg", -5.0);
  EXPECT_NE(m.find("vehicle.json: /mass_kg: expected a mass > 0 kg, found -5 kg"), std::string::npos) << m;
}

TEST(StrictReader, DomainsAreShownInTheUnitOfTheFile) {
  KeySpec s;
  s.type = KeyType::quantity;
  s.dimension = Dimension::angle;
  s.domain.min = -30 * deg;
  s.domain.max = 30 * deg;
  const auto u = find_unit("deg", Dimension::angle);
  ASSERT_TRUE(u);
  EXPECT_EQ(domain_text(s, &*u), "an angle in [-30, 30] deg");
  s.type = KeyType::integer;
  s.dimension.reset();
  s.domain = {};
  s.domain.min = 1;
  EXPECT_EQ(domain_text(s), "an integer >= 1");
}

TEST(StrictReader, LoadJsonFileNamesTheFile) {
  const std::string path = ::testing::TempDir() + "/strict_reader_dup.json";
  std::ofstream(path) << "{\"a\": 1,\n\"a\": 2}";
  try {
    load_json_file(path);
    FAIL() << "accepted a duplicate key";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).file, path);
    EXPECT_EQ(e.diagnostics().at(0).path, "/a (line 2)");
  }
}

}  // namespace
}  // namespace freerun
