// Bad input: every problem of a file is reported at once, naming the file, the JSON path,
// what was expected and what was found.
#include <gtest/gtest.h>

#include <fstream>

#include "freerun/coefficients.hpp"
#include "freerun/manoeuvre.hpp"
#include "freerun/vehicle.hpp"

using namespace freerun;
using nlohmann::json;

namespace {
json bb2() { return load_json_file(std::string(FREERUN_SOURCE_DIR) + "/cases/bb2/vehicle.json"); }

std::vector<Diagnostic> vehicle_errors(const json& j) {
  Diagnostics d;
  parse_vehicle(j, "v.json", d);
  return d.items();
}

bool has(const std::vector<Diagnostic>& ds, const std::string& path, const std::string& text) {
  for (const auto& d : ds)
    if (d.path == path && (d.expected + " " + d.found).find(text) != std::string::npos) return true;
  return false;
}
std::string dump(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += d.message() + "\n";
  return s;
}
}  // namespace

TEST(Input, TheShippedCasesAreValid) {
  EXPECT_TRUE(vehicle_errors(bb2()).empty()) << dump(vehicle_errors(bb2()));
}

TEST(Input, EveryErrorOfAVehicleIsReportedWithItsPath) {
  json j = bb2();
  j["mass_kg"] = -1.0;                      // non-physical
  j["reference_length_furlong"] = 1.0;      // unknown unit (and an unknown key)
  j.erase("reference_length_m");
  j["water_density_kgpm3"] = "fresh";       // wrong type
  j["inertia"]["Ixx_kgm2"] = 2000.0;        // fails the triangle inequality
  j["stern"]["angle_limt_deg"] = 30;        // typo: unknown key with a hint
  j["autopilot"].erase("Pz_degpm");         // missing key
  const auto e = vehicle_errors(j);
  EXPECT_TRUE(has(e, "/mass_kg", "a mass > 0 kg -1 kg")) << dump(e);
  EXPECT_TRUE(has(e, "/reference_length_furlong", "unknown unit 'furlong'")) << dump(e);
  EXPECT_TRUE(has(e, "/water_density_kgpm3", "a number")) << dump(e);
  EXPECT_TRUE(has(e, "/inertia", "triangle inequality")) << dump(e);
  EXPECT_TRUE(has(e, "/stern/angle_limt_deg", "did you mean 'angle_limit_deg'")) << dump(e);
  EXPECT_TRUE(has(e, "/autopilot/Pz_<unit>", "missing")) << dump(e);
  EXPECT_GE(e.size(), 6u);
  for (const auto& d : e) EXPECT_EQ(d.file, "v.json");
}

TEST(Input, InertiaMustBePositiveDefinite) {
  json j = bb2();
  j["inertia"]["Ixy_kgm2"] = 500.0;  // Ixx = 30.8: the tensor is indefinite
  const auto e = vehicle_errors(j);
  EXPECT_TRUE(has(e, "/inertia", "positive definite")) << dump(e);
}

TEST(Input, QuantityWithoutUnitIsAnError) {
  json j = bb2();
  j.erase("mass_kg");
  j["mass"] = 700;
  EXPECT_TRUE(has(vehicle_errors(j), "/mass", "without a unit"));
}

TEST(Input, ManoeuvreChecksAgainstTheVehicle) {
  const Vehicle v = load_vehicle(std::string(FREERUN_SOURCE_DIR) + "/cases/bb2/vehicle.json");
  json m = load_json_file(std::string(FREERUN_SOURCE_DIR) + "/cases/bb2/manoeuvres/turn-port-20.json");
  m["turning_circle"]["rudder_deg"] = 35.0;
  m["initial"]["speed_mps"] = 0.0;
  Diagnostics d;
  const Manoeuvre man = parse_manoeuvre(m, "m.json", d);
  check_manoeuvre_against_vehicle(man, v, d);
  EXPECT_TRUE(has(d.items(), "/initial/speed_mps", "a velocity > 0 m/s 0 m/s")) << dump(d.items());
  EXPECT_TRUE(has(d.items(), "/turning_circle/rudder_deg", "within the plane limit")) << dump(d.items());
}

TEST(Input, UnknownCoefficientTermIsNamed) {
  json c = {{"freerun", "coefficients"}, {"vehicle", "x"}, {"reference_length_m", 1.0},
            {"form", "prime"}, {"plane_sign_convention", "freerun"},
            {"terms", {{"Nrr", -0.01}, {"Yv", {{"value", -0.05}, {"std_error", 0.001}, {"source", "t"}}}}}};
  Diagnostics d;
  const auto set = parse_coefficients(c, "c.json", d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items()[0].path, "/terms/Nrr");
  EXPECT_DOUBLE_EQ(set.value("Yv"), -0.05);
}

TEST(Input, SnameAndDimensionalCoefficientsAreConverted) {
  json c = {{"freerun", "coefficients"}, {"vehicle", "x"}, {"reference_length_m", 2.0},
            {"form", "dimensional"}, {"density_kgpm3", 1000.0}, {"length_m", 2.0},
            {"plane_sign_convention", "sname"},
            {"terms", {{"Ndr", -8.0}, {"Xdrdr", -4.0}, {"Nr", -16.0}}}};
  Diagnostics d;
  const auto set = parse_coefficients(c, "c.json", d);
  ASSERT_TRUE(d.empty());
  EXPECT_DOUBLE_EQ(set.value("Ndr"), 8.0 / (500.0 * 8.0));    // L^3, sign flipped
  EXPECT_DOUBLE_EQ(set.value("Xdrdr"), -4.0 / (500.0 * 4.0)); // even in delta_r: kept
  EXPECT_DOUBLE_EQ(set.value("Nr"), -16.0 / (500.0 * 16.0));  // L^4
}

TEST(Input, JsonSyntaxErrorNamesLineAndColumn) {
  const std::string path = testing::TempDir() + "/bad.json";
  { std::ofstream(path) << "{\n  \"a\": 1,\n  \"b\": ]\n}\n"; }
  try {
    load_json_file(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics()[0].path, "line 3, column 8");
  }
}

TEST(Input, SailGeometryIsCheckedAndResolved) {
  json j = bb2();
  ASSERT_TRUE(j.contains("sail"));
  Diagnostics d0;
  const Vehicle v = parse_vehicle(j, "v.json", d0);
  ASSERT_TRUE(d0.empty()) << dump(d0.items());
  ASSERT_TRUE(v.sail.has_value());
  EXPECT_DOUBLE_EQ(v.sail->chord, 0.5992);
  EXPECT_DOUBLE_EQ(v.sail->leading_edge_root.z(), -0.3107);
  EXPECT_DOUBLE_EQ(v.resolved.at("sail").at("height_m").get<double>(), 0.3052);
  j["sail"]["chord_m"] = -0.6;
  j["sail"]["thickness_ratio"] = 1.5;
  j["sail"]["span_m"] = 0.3;  // unknown key
  const auto e = vehicle_errors(j);
  EXPECT_TRUE(has(e, "/sail/chord_m", "a length > 0 m -0.6 m")) << dump(e);
  EXPECT_TRUE(has(e, "/sail/thickness_ratio", "a number in (0, 1) 1.5")) << dump(e);
  EXPECT_TRUE(has(e, "/sail/span_m", "")) << dump(e);
  json bare = bb2();
  bare.erase("sail");
  Diagnostics d1;
  EXPECT_FALSE(parse_vehicle(bare, "v.json", d1).sail.has_value());
}
