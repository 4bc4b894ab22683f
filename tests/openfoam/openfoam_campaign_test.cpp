// The campaign without OpenFOAM: write-only cases, bad input, OpenFOAM missing, and the
// collection of fabricated run outputs (not run, failed, diverged, stale, cut short,
// unsettled, good): every failure named, no record made from it.
#include "cfd/openfoam/openfoam_captive.hpp"

#include <regex>
#include <sstream>

#include "cfd/openfoam/foam_environment.hpp"
#include "test_support.hpp"

namespace freerun::cfd::openfoam {
namespace {

using namespace testing;

const char* tow = R"([{"type": "straight_tow", "name": "tow", "speed_mps": 1.0, "duration_s": 1.0}])";

/// The message of the InputError that reading the settings file throws ("" and a failure
/// when it reads).
std::string settings_error(const fs::path& settings) {
  try {
    read_foam_numerics(settings.string());
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << settings;
  return "";
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Fabricate the outputs of a steady run of `case_dir`: status with the case's id, logs,
/// force.dat / moment.dat with body drag `drag` (mesh +x) for `iterations` rows.
void fake_run(const fs::path& case_dir, int exit_code, int iterations, double drag, const std::string& log = "End\n",
              bool converged = false, double wobble = 0) {
  const auto cj = load_json_file((case_dir / "case.json").string());
  write_file(case_dir / "freerun-started", "");
  std::string f = dat_header("Force"), m = dat_header("Moment");
  for (int i = 1; i <= iterations; ++i) {
    std::ostringstream r;
    r.precision(12);
    const double d = drag * (1 + wobble * ((i % 2) ? 1 : -1));
    r << i << "\t(" << d << " 0.1 0.2)\t(" << 0.3 * d << " 0.1 0.2)\t(" << 0.7 * d << " 0 0)\n";
    f += r.str();
    m += std::to_string(i) + "\t(0.01 0.02 0.03)\t(0.01 0.02 0.03)\t(0 0 0)\n";
  }
  write_file(case_dir / "postProcessing" / "forces" / "0" / "force.dat", f);
  write_file(case_dir / "postProcessing" / "forces" / "0" / "moment.dat", m);
  write_file(case_dir / "log.simpleFoam",
             log + (converged ? "SIMPLE solution converged in " + std::to_string(iterations) + " iterations\n" : ""));
  write_file(case_dir / "freerun-status",
             "case_id=" + cj["case_id"].get<std::string>() + " exit=" + std::to_string(exit_code) + "\n");
}

struct Written {
  fs::path dir, out, case_dir;
  std::string programme;
  CaptiveCfdOptions o;
};

Written write_tow() {
  Written w;
  w.dir = scratch();
  w.out = w.dir / "campaign";
  w.programme = programme(w.dir, tow);
  w.o = options(w.programme, w.out);
  w.o.write_only = true;
  std::ostringstream log;
  run_captive_campaign(w.o, log);
  w.case_dir = w.out / "cases" / "tow";
  w.o.write_only = false;
  w.o.collect = true;
  return w;
}

CampaignSummary collect(const Written& w) {
  std::ostringstream log;
  return run_captive_campaign(w.o, log);
}

TEST(OpenFoamCampaign, WriteOnlyWritesCompleteCasesWithLiteralNumbersAndNeedsNoOpenFoam) {
  ScopedEnv no_foam("WM_PROJECT_DIR", "/nonexistent-openfoam");
  const fs::path dir = scratch();
  auto o = options(programme(dir, R"([
      {"type": "straight_tow", "name": "tow", "speed_mps": 1.0, "duration_s": 1.0},
      {"type": "static_drift", "name": "drift", "speed_mps": 1.0, "drift_deg": 6, "duration_s": 1.0},
      {"type": "pmm_pure_yaw", "name": "yaw", "speed_mps": 1.0, "amplitude_deg": 5, "frequency_Hz": 1.0, "cycles": 1}])"),
                   dir / "out");
  o.write_only = true;
  o.np = 2;
  std::ostringstream log;
  const auto s = run_captive_campaign(o, log);
  ASSERT_EQ(s.cases.size(), 3u);
  EXPECT_TRUE(s.records.empty());
  EXPECT_TRUE(fs::exists(dir / "out" / "run-all.sh"));
  for (const auto& c : s.cases) {
    for (const char* f : {"run.sh", "case.json", "system/controlDict", "system/fvSchemes", "system/fvSolution",
                          "system/decomposeParDict", "constant/polyMesh/owner", "constant/transportProperties",
                          "constant/turbulenceProperties", "initial/U", "initial/p", "initial/k", "initial/omega",
                          "initial/nut"})
      EXPECT_TRUE(fs::exists(fs::path(c) / f)) << c << "/" << f;
    for (const auto& e : fs::recursive_directory_iterator(c)) {
      if (!e.is_regular_file()) continue;
      const std::string t = read_all(e.path());
      for (const char* banned : {"#codeStream", "#calc", "coded"})
        EXPECT_EQ(t.find(banned), std::string::npos) << e.path() << " uses " << banned;
    }
    const std::string sh = read_all(fs::path(c) / "run.sh");
    EXPECT_NE(sh.find("decomposePar"), std::string::npos);
    EXPECT_NE(sh.find("-np 2"), std::string::npos);
  }
  // the straight tow runs on the wedge, the others on a full revolution
  EXPECT_NE(read_all(fs::path(s.cases[0]) / "constant/polyMesh/boundary").find("wedge"), std::string::npos);
  EXPECT_EQ(read_all(fs::path(s.cases[1]) / "constant/polyMesh/boundary").find("wedge"), std::string::npos);
  // drift: inflow (U cos b, U sin b, 0) in mesh axes (x aft): the flow comes from port
  const auto dj = load_json_file((fs::path(s.cases[1]) / "case.json").string());
  EXPECT_NEAR(dj["inflow_mesh_mps"][0].get<double>(), std::cos(6 * 3.14159265358979 / 180), 1e-12);
  EXPECT_NEAR(dj["inflow_mesh_mps"][1].get<double>(), std::sin(6 * 3.14159265358979 / 180), 1e-12);
  // the PMM case moves its mesh through a table of literal poses
  EXPECT_NE(read_all(fs::path(s.cases[2]) / "constant/dynamicMeshDict").find("tabulated6DoFMotion"), std::string::npos);
  EXPECT_TRUE(fs::exists(fs::path(s.cases[2]) / "constant/motion.dat"));
}

// A PMM case with a steady precursor and relaxed PIMPLE: precursor/ is a simpleFoam case of
// the straight tow (the hull at rest, noSlip) on the same mesh, run.sh runs it and maps it
// onto the start; the relaxation spares the final outer corrector. A factor outside (0, 1]
// is bad input naming the file and key.
TEST(OpenFoamCampaign, PmmWithAPrecursorAndRelaxedPimple) {
  ScopedEnv no_foam("WM_PROJECT_DIR", "/nonexistent-openfoam");
  const fs::path dir = scratch();
  auto o = options(programme(dir, R"([{"type": "pmm_pure_yaw", "name": "yaw", "speed_mps": 1.0, "amplitude_deg": 5,
                                       "frequency_Hz": 1.0, "cycles": 1}])"),
                   dir / "out");
  o.write_only = true;
  const fs::path settings = dir / "settings.json";
  write_file(settings, R"({"freerun": "openfoam_settings", "steady_start_iterations": 150, "outer_correctors": 4,
                           "pimple_relaxation_U": 0.7, "pimple_relaxation_p": 0.3})");
  std::ostringstream log;
  const auto s = run_captive_campaign(o, log, read_foam_numerics(settings.string()));
  ASSERT_EQ(s.cases.size(), 1u);
  const fs::path c = s.cases[0];
  const std::string pre = read_all(c / "precursor" / "system" / "controlDict");
  EXPECT_NE(pre.find("application     simpleFoam;"), std::string::npos) << pre;
  EXPECT_NE(pre.find("endTime         150;"), std::string::npos) << pre;
  EXPECT_FALSE(fs::exists(c / "precursor" / "constant" / "dynamicMeshDict"));
  EXPECT_NE(read_all(c / "precursor" / "initial" / "U").find("noSlip"), std::string::npos);
  EXPECT_NE(read_all(c / "initial" / "U").find("movingWallVelocity"), std::string::npos);
  const std::string sh = read_all(c / "run.sh");
  EXPECT_LT(sh.find("bash precursor/run.sh"), sh.find("mapFields precursor -consistent"));
  EXPECT_LT(sh.find("mapFields precursor -consistent"), sh.find("step pimpleFoam"));
  const std::string fv = read_all(c / "system" / "fvSolution");
  EXPECT_NE(fv.find("p               0.3;"), std::string::npos) << fv;
  EXPECT_NE(fv.find("U               0.7;"), std::string::npos) << fv;
  EXPECT_NE(fv.find("\"(U|k|omega)Final\" 1;"), std::string::npos) << fv;
  EXPECT_EQ(load_json_file((c / "case.json").string())["precursor"]["iterations"], 150);

  write_file(settings, R"({"freerun": "openfoam_settings", "pimple_relaxation_p": 1.5})");
  const std::string m = settings_error(settings);
  EXPECT_NE(m.find("settings.json"), std::string::npos) << m;
  EXPECT_NE(m.find("pimple_relaxation_p"), std::string::npos) << m;
  EXPECT_NE(m.find("1.5"), std::string::npos) << m;
}

// The steady solver's algorithm and relaxation are settings: SIMPLEC with the momentum and
// turbulence factors 0.9 / 0.7 by default; SIMPLE with relaxed pressure when asked (the appended
// SUBOFF's snappy mesh diverges in SIMPLEC at 0.9 / 0.7). SIMPLE without a pressure factor is bad
// input naming the file and key.
TEST(OpenFoamCampaign, SteadySimpleAlgorithmAndRelaxationFromTheSettings) {
  ScopedEnv no_foam("WM_PROJECT_DIR", "/nonexistent-openfoam");
  const fs::path dir = scratch();
  auto o = options(programme(dir, tow), dir / "out");
  o.write_only = true;
  std::ostringstream log;
  const auto d = run_captive_campaign(o, log);
  ASSERT_EQ(d.cases.size(), 1u);
  const std::string fv0 = read_all(fs::path(d.cases[0]) / "system" / "fvSolution");
  EXPECT_NE(fv0.find("consistent      yes;"), std::string::npos) << fv0;
  EXPECT_NE(fv0.find("U    0.9;"), std::string::npos) << fv0;
  EXPECT_NE(fv0.find("\"(k|omega)\"     0.7;"), std::string::npos) << fv0;
  EXPECT_EQ(fv0.find("fields"), std::string::npos) << fv0;

  const fs::path settings = dir / "settings.json";
  write_file(settings, R"({"freerun": "openfoam_settings", "simple_consistent": false, "simple_relaxation_U": 0.7,
                           "simple_relaxation_p": 0.3, "simple_relaxation_turbulence": 0.5})");
  o.out = (dir / "out-simple").string();
  const auto s = run_captive_campaign(o, log, read_foam_numerics(settings.string()));
  ASSERT_EQ(s.cases.size(), 1u);
  const std::string fv = read_all(fs::path(s.cases[0]) / "system" / "fvSolution");
  EXPECT_NE(fv.find("consistent      no;"), std::string::npos) << fv;
  EXPECT_NE(fv.find("fields\n    {\n        p               0.3;"), std::string::npos) << fv;
  EXPECT_NE(fv.find("U    0.7;"), std::string::npos) << fv;
  EXPECT_NE(fv.find("\"(k|omega)\"     0.5;"), std::string::npos) << fv;

  write_file(settings, R"({"freerun": "openfoam_settings", "simple_consistent": false})");
  const std::string m = settings_error(settings);
  EXPECT_NE(m.find("settings.json"), std::string::npos) << m;
  EXPECT_NE(m.find("simple_relaxation_p"), std::string::npos) << m;
}

TEST(OpenFoamCampaign, MissingOpenFoamIsReportedBeforeAnythingIsWritten) {
  ScopedEnv no_foam("WM_PROJECT_DIR", "/nonexistent-openfoam");
  const fs::path dir = scratch();
  const auto o = options(programme(dir, tow), dir / "out");
  std::ostringstream log;
  try {
    run_captive_campaign(o, log);
    FAIL() << "no error";
  } catch (const FoamError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-openfoam/etc/controlDict"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("openfoam"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(OpenFoamCampaign, ATestTheBackendCannotRunIsBadInputNamingTheRun) {
  const fs::path dir = scratch();
  auto o = options(programme(dir, R"([{"type": "plane_sweep", "name": "rudder", "speed_mps": 1.0, "rudder_deg": 10,
                                        "duration_s": 1.0}])"),
                   dir / "out");
  o.write_only = true;
  std::ostringstream log;
  try {
    run_captive_campaign(o, log);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rudder"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stern-plane deflections need the appended geometry"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A starboard turn at r' = 0.3 (r = 0.2 rad/s for L = 1.5 m, U = 1 m/s) with 6 deg drift:
// the reference point moves at (U cos b, -U sin b, 0) in body axes, so the centre of the
// turn lies 5 m from it, at right angles to starboard of that velocity: body (5 sin b,
// 5 cos b, 0), mesh (0.75 - 5 sin b, 5 cos b, 0) with the reference point at mesh x = 0.75.
// Mesh z is up, so the turn to starboard is about -z at r / (2 pi) x 60 rpm.
TEST(OpenFoamCampaign, RotatingArmCaseTurnsAboutTheCentreOfTheTurn) {
  const fs::path dir = scratch();
  auto o = options(programme(dir, R"([{"type": "rotating_arm", "name": "arm", "speed_mps": 1.0, "r_prime": 0.3,
                                        "drift_deg": 6, "duration_s": 1.0}])"),
                   dir / "out");
  o.write_only = true;
  std::ostringstream log;
  const auto s = run_captive_campaign(o, log);
  ASSERT_EQ(s.cases.size(), 1u) << log.str();
  const fs::path c = s.cases[0];
  const std::string srf = read_all(c / "constant" / "SRFProperties");
  auto triple = [&](const std::string& key) {
    std::smatch m;
    EXPECT_TRUE(std::regex_search(srf, m, std::regex(key + " +\\(([^ ]+) ([^ ]+) ([^ )]+)\\);"))) << srf;
    return m.size() == 4 ? Vec3(std::stod(m[1]), std::stod(m[2]), std::stod(m[3])) : Vec3::Zero();
  };
  const double b = 6 * M_PI / 180;
  EXPECT_LT((triple("origin") - Vec3(0.75 - 5 * std::sin(b), 5 * std::cos(b), 0)).norm(), 1e-8) << srf;
  EXPECT_LT((triple("axis") - Vec3(0, 0, -1)).norm(), 1e-12) << srf;
  std::smatch rpm;
  ASSERT_TRUE(std::regex_search(srf, rpm, std::regex("rpm +([0-9.e+-]+);"))) << srf;
  EXPECT_NEAR(std::stod(rpm[1]), 0.2 / (2 * M_PI) * 60, 1e-8);
  EXPECT_NE(read_all(c / "system" / "controlDict").find("application     SRFSimpleFoam;"), std::string::npos);
  const std::string U = read_all(c / "initial" / "Urel");
  EXPECT_NE(U.find("SRFFreestreamVelocity"), std::string::npos) << U;
  EXPECT_FALSE(fs::exists(c / "initial" / "U"));
}

TEST(OpenFoamCampaign, AVehicleThatIsNotTheProgrammesIsBadInput) {
  const fs::path dir = scratch();
  auto o = options(programme(dir, tow), dir / "out");
  o.vehicle = source("cases/suboff/vehicle.json");
  o.write_only = true;
  std::ostringstream log;
  EXPECT_THROW(run_captive_campaign(o, log), InputError);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(OpenFoamCollect, AGoodRunGivesARecordInBodyAxes) {
  const Written w = write_tow();
  fake_run(w.case_dir, 0, 300, 0.03, "End\n", true);
  const auto s = collect(w);
  ASSERT_EQ(s.records.size(), 1u) << (s.failed.empty() ? "" : s.failed[0]);
  const auto r = identification::read_record(s.records[0]);
  // wedge of 5 deg: X = -(mesh x force) * 72; the rest zero by axisymmetry
  EXPECT_NEAR(r.samples.back().tau(0), -0.03 * 72, 1e-9);
  EXPECT_EQ(r.samples.back().tau(1), 0);
  EXPECT_EQ(r.producer["name"], "openfoam");
  EXPECT_EQ(r.producer["version"], "v1912");
  EXPECT_EQ(r.samples.size(), 11u);
}

TEST(OpenFoamCollect, NotRunIsNamed) {
  const Written w = write_tow();
  const auto s = collect(w);
  ASSERT_EQ(s.failed.size(), 1u);
  EXPECT_NE(s.failed[0].find("not run"), std::string::npos) << s.failed[0];
  EXPECT_TRUE(s.records.empty());
}

TEST(OpenFoamCollect, AFailedRunGivesNoRecordAndRemovesAnEarlierOne) {
  const Written w = write_tow();
  fake_run(w.case_dir, 0, 300, 0.03, "End\n", true);
  ASSERT_EQ(collect(w).records.size(), 1u);
  ASSERT_TRUE(fs::exists(w.out / "tow.json"));
  fake_run(w.case_dir, 1, 40, 0.03,
           "--> FOAM FATAL IO ERROR: \nEntry 'divSchemes' not found in dictionary \"system/fvSchemes\"\n");
  const auto s = collect(w);
  ASSERT_EQ(s.failed.size(), 1u);
  EXPECT_NE(s.failed[0].find("exit 1"), std::string::npos) << s.failed[0];
  EXPECT_NE(s.failed[0].find("divSchemes"), std::string::npos) << s.failed[0];
  EXPECT_FALSE(fs::exists(w.out / "tow.json"));
  EXPECT_FALSE(fs::exists(w.out / "tow.csv"));
}

TEST(OpenFoamCollect, ADivergedRunIsNamedWithItsIteration) {
  const Written w = write_tow();
  fake_run(w.case_dir, 0, 300, 1e12);
  const auto s = collect(w);
  ASSERT_EQ(s.failed.size(), 1u);
  EXPECT_NE(s.failed[0].find("diverged"), std::string::npos) << s.failed[0];
  EXPECT_NE(s.failed[0].find("iteration 1"), std::string::npos) << s.failed[0];
  // a floating-point exception (exit 136) is named as such
  fake_run(w.case_dir, 136, 12, 0.03);
  const auto s2 = collect(w);
  ASSERT_EQ(s2.failed.size(), 1u);
  EXPECT_NE(s2.failed[0].find("floating-point exception"), std::string::npos) << s2.failed[0];
}

TEST(OpenFoamCollect, StaleOutputIsRefused) {
  const Written w = write_tow();
  // results of an earlier version of the case
  fake_run(w.case_dir, 0, 300, 0.03);
  write_file(w.case_dir / "freerun-status", "case_id=0123456789abcdef exit=0\n");
  auto s = collect(w);
  ASSERT_EQ(s.failed.size(), 1u);
  EXPECT_NE(s.failed[0].find("stale results"), std::string::npos) << s.failed[0];
  // a postProcessing folder left by a run before this one
  fake_run(w.case_dir, 0, 300, 0.03);
  const fs::path ff = w.case_dir / "postProcessing/forces/0/force.dat";
  fs::last_write_time(ff, fs::last_write_time(w.case_dir / "freerun-started") - std::chrono::hours(1));
  s = collect(w);
  ASSERT_EQ(s.failed.size(), 1u);
  EXPECT_NE(s.failed[0].find("stale postProcessing"), std::string::npos) << s.failed[0];
  // two start folders
  fake_run(w.case_dir, 0, 300, 0.03);
  fs::copy(w.case_dir / "postProcessing/forces/0", w.case_dir / "postProcessing/forces/150");
  s = collect(w);
  ASSERT_EQ(s.failed.size(), 1u);
  EXPECT_NE(s.failed[0].find("stale output"), std::string::npos) << s.failed[0];
}

TEST(OpenFoamCollect, ARunCutShortOrUnsettledGivesNoRecord) {
  const Written w = write_tow();
  fake_run(w.case_dir, 0, 150, 0.03);  // 150 of 2000 iterations, not converged
  auto s = collect(w);
  ASSERT_EQ(s.failed.size(), 1u);
  EXPECT_NE(s.failed[0].find("ended early"), std::string::npos) << s.failed[0];
  fake_run(w.case_dir, 0, 150, 0.03, "End\n", true);  // stopped by residualControl: fine
  EXPECT_EQ(collect(w).records.size(), 1u);
  fake_run(w.case_dir, 0, 2000, 0.03, "End\n", false, 0.01);  // force still wobbling by 1 %
  s = collect(w);
  ASSERT_EQ(s.failed.size(), 1u);
  EXPECT_NE(s.failed[0].find("not converged"), std::string::npos) << s.failed[0];
}

}  // namespace
}  // namespace freerun::cfd::openfoam
