// Captive records: exact round trip, and every kind of bad input reported with the file,
// line and column.
#include "identification/captive_record.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "freerun/vehicle.hpp"
#include "test_support.hpp"

namespace freerun::identification {
namespace {

namespace fs = std::filesystem;
using testing::bb2_programme;
using testing::source;
using testing::virtual_records;

class CaptiveRecordFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("freerun-records-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    records_ = virtual_records(bb2_programme(5.0), 0.02, 9);
  }
  void TearDown() override { fs::remove_all(dir_); }

  const CaptiveRecord& record(TestType t) const {
    for (const auto& r : records_)
      if (r.run.type == t) return r;
    throw std::logic_error("no such record");
  }
  /// Write a record, let `edit` change the CSV lines, return the sidecar path.
  std::string write_edited(const CaptiveRecord& r, const std::function<void(std::vector<std::string>&)>& edit) {
    const std::string side = write_record(dir_.string(), r);
    const std::string csv = (dir_ / (r.name + ".csv")).string();
    std::ifstream in(csv);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    in.close();
    edit(lines);
    std::ofstream out(csv);
    for (const auto& l : lines) out << l << "\n";
    return side;
  }
  static std::string error_of(const std::string& path) {
    try {
      read_record(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
  std::vector<CaptiveRecord> records_;
};

TEST_F(CaptiveRecordFiles, RoundTripIsExact) {
  for (TestType t : {TestType::pmm_pure_yaw, TestType::rotating_arm, TestType::plane_sweep}) {
    const auto& r = record(t);
    const std::string side = write_record(dir_.string(), r);
    for (const std::string& path : {side, (dir_ / (r.name + ".csv")).string()}) {
      const auto back = read_record(path);
      EXPECT_EQ(back.name, r.name);
      EXPECT_EQ(back.vehicle, r.vehicle);
      EXPECT_EQ(back.run.type, r.run.type);
      EXPECT_EQ(back.run.amplitude, r.run.amplitude);
      EXPECT_EQ(back.speed, r.speed);
      ASSERT_EQ(back.samples.size(), r.samples.size());
      for (std::size_t i = 0; i < r.samples.size(); ++i) {
        // degrees in the file: a round trip through deg and back is within one ulp or two
        EXPECT_EQ(back.samples[i].t, r.samples[i].t);
        EXPECT_EQ(back.samples[i].tau, r.samples[i].tau);
        EXPECT_LT((back.samples[i].nu - r.samples[i].nu).norm(), 1e-15 * (1 + r.samples[i].nu.norm()));
        EXPECT_NEAR(back.samples[i].delta_r, r.samples[i].delta_r, 1e-16);
      }
    }
  }
  // a directory expands to its records, sorted
  const auto paths = expand_record_paths({dir_.string()});
  EXPECT_EQ(paths.size(), 3u);
  EXPECT_TRUE(std::is_sorted(paths.begin(), paths.end()));
}

// The straight run of a drift or incidence sweep (beta = 0, alpha = 0) reads back: its
// test entry keeps the defining angle, which the programme format requires
TEST_F(CaptiveRecordFiles, DriftAndIncidenceAtZeroRoundTrip) {
  for (TestType t : {TestType::static_drift, TestType::static_incidence}) {
    CaptiveRecord r = record(t);
    r.run.drift = r.run.incidence = 0;
    r.name += "_zero";
    for (auto& s : r.samples) s.nu(1) = s.nu(2) = 0;
    const auto back = read_record(write_record(dir_.string(), r));
    EXPECT_EQ(back.run.type, t);
    EXPECT_EQ(back.run.drift, 0.0);
    EXPECT_EQ(back.run.incidence, 0.0);
  }
}

TEST_F(CaptiveRecordFiles, RecordsOfAnotherVehicleOrReferencePointAreRejected) {
  const Vehicle bb2 = load_vehicle(source("cases/bb2/vehicle.json"));
  CaptiveRecord r = record(TestType::static_drift);
  Diagnostics ok;
  check_record_against_vehicle(read_record(write_record(dir_.string(), r)), bb2, ok);
  EXPECT_TRUE(ok.empty());
  r.name = "other";
  r.vehicle = "DARPA SUBOFF bare hull (AFF-1), model 5470";
  r.reference_point.aft_of_nose = 2.013;
  r.reference_length = 4.356;
  const std::string side = write_record(dir_.string(), r);
  Diagnostics d;
  check_record_against_vehicle(read_record(side), bb2, d);
  ASSERT_EQ(d.size(), 3u);
  const std::string m0 = d.items()[0].message(), m1 = d.items()[1].message(), m2 = d.items()[2].message();
  EXPECT_NE(m0.find(side + ": /vehicle: expected a record of the vehicle 'BB2 model scale (1:18.348)'"),
            std::string::npos) << m0;
  EXPECT_NE(m1.find("/reference_length_m"), std::string::npos) << m1;
  EXPECT_NE(m2.find("/reference_point_aft_of_nose_m: expected moments about the body-axis origin"),
            std::string::npos) << m2;
  EXPECT_NE(m2.find("found 2.013 m aft of the nose"), std::string::npos) << m2;
}

TEST_F(CaptiveRecordFiles, MixedAndWrongUnitsAreNamedByColumn) {
  const auto& r = record(TestType::pmm_pure_yaw);
  // q in rad/s while the other angles are in degrees: values converted correctly would be
  // legal, but one record keeps one angle unit
  std::string side = write_edited(r, [](auto& l) {
    l[0].replace(l[0].find("q_degps"), 7, "q_radps");
  });
  std::string e = error_of(side);
  EXPECT_NE(e.find(r.name + ".csv: line 1, column 6 'q_radps': expected one angle unit in a record (column 'p_degps' is in deg)"),
            std::string::npos) << e;
  EXPECT_NE(e.find("(mixed units)"), std::string::npos);
  side = write_edited(r, [](auto& l) { l[0].replace(l[0].find("X_N"), 3, "X_Nm"); });
  e = error_of(side);
  EXPECT_NE(e.find("column 19 'X_Nm': expected force in N, kN, lbf, found 'Nm', a unit of moment"), std::string::npos) << e;
  side = write_edited(r, [](auto& l) { l[0].replace(l[0].find("u_mps"), 5, "u_kmh"); });
  EXPECT_NE(error_of(side).find("'u_kmh': expected velocity in mps, kn, ftps, found unknown unit 'kmh'"),
            std::string::npos) << error_of(side);
  side = write_edited(r, [](auto& l) { l[0].replace(l[0].find("N_Nm"), 4, "Y_kN"); });
  e = error_of(side);
  EXPECT_NE(e.find("'Y_kN': expected one force unit system in a record"), std::string::npos) << e;
  side = write_edited(r, [](auto& l) { l[0].replace(l[0].find("eta"), 3, "etta"); });
  EXPECT_NE(error_of(side).find("unknown column 'etta'"), std::string::npos) << error_of(side);
}

TEST_F(CaptiveRecordFiles, NonMonotonicTimeAndNaNRowsAreNamedByLine) {
  const auto& r = record(TestType::pmm_pure_sway);
  std::string side = write_edited(r, [](auto& l) { std::swap(l[4], l[5]); });
  std::string e = error_of(side);
  EXPECT_NE(e.find(r.name + ".csv: line 6 (data row 5), column t_s: expected time increasing from row to row"),
            std::string::npos) << e;
  side = write_edited(r, [](auto& l) {
    // Y_N of data row 6 becomes nan
    std::vector<std::string> f;
    std::stringstream s(l[6]);
    for (std::string x; std::getline(s, x, ',');) f.push_back(x);
    f[19] = "nan";
    std::string joined;
    for (std::size_t i = 0; i < f.size(); ++i) joined += (i ? "," : "") + f[i];
    l[6] = joined;
  });
  e = error_of(side);
  EXPECT_NE(e.find("line 7 (data row 6), column Y_N: expected a finite number, found 'nan'"), std::string::npos) << e;
  side = write_edited(r, [](auto& l) { l[9] = "1,2,3"; });
  EXPECT_NE(error_of(side).find("line 10 (data row 9): expected 24 fields like the header, found 3"), std::string::npos);
}

TEST_F(CaptiveRecordFiles, PmmRecordShorterThanOnePeriodIsRejected) {
  const auto& r = record(TestType::pmm_pure_heave);
  const std::size_t per_cycle = r.samples.size() / static_cast<std::size_t>(r.run.cycles);
  const std::string side = write_edited(r, [&](auto& l) { l.resize(1 + per_cycle - 3); });
  const std::string e = error_of(side);
  EXPECT_NE(e.find(r.name + ".csv: line " + std::to_string(per_cycle - 2) + " (data row " +
                   std::to_string(per_cycle - 3) + "), column t_s: expected a pmm_pure_heave record of at least one period"),
            std::string::npos) << e;
  // exactly one period is enough
  const std::string side2 = write_edited(r, [&](auto& l) { l.resize(1 + per_cycle); });
  EXPECT_EQ(error_of(side2), "");
}

TEST_F(CaptiveRecordFiles, SidecarProblemsAreReportedWithTheirPaths) {
  const auto& r = record(TestType::static_incidence);
  const std::string side = write_record(dir_.string(), r);
  nlohmann::json j = load_json_file(side);
  j["test"]["r_prime"] = 0.3;  // not a parameter of an incidence test
  j.erase("water_density_kgpm3");
  std::ofstream(side) << j.dump(1);
  const std::string e = error_of(side);
  EXPECT_NE(e.find(side + ": /test/r_prime: expected no such key here"), std::string::npos) << e;
  EXPECT_NE(e.find("water_density_<unit>"), std::string::npos) << e;
  j = load_json_file(side);
  j["test"].erase("r_prime");
  j["water_density_kgpm3"] = 1000.0;
  j["speed_mps"] = 2.0;  // not the test's speed
  std::ofstream(side) << j.dump(1);
  EXPECT_NE(error_of(side).find(side + ": /speed_mps: expected the speed of the test (/test/speed_mps = 1.19)"),
            std::string::npos) << error_of(side);
  EXPECT_NE(error_of((dir_ / "missing.json").string()).find("no such file"), std::string::npos);
}

}  // namespace
}  // namespace freerun::identification
