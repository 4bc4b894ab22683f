// The CI test of issue 8: a coarse straight tow of the 6:1 spheroid through the OpenFOAM
// engine, serially and on 2 ranks (decomposePar + mpirun), parsed into captive records.
// Skipped when OpenFOAM is not installed (setup.sh installs it).
#include <cmath>
#include <sstream>

#include "cfd/drivers/captive_runner.hpp"
#include "cfd/openfoam/foam_environment.hpp"
#include "cfd/openfoam/openfoam_captive.hpp"
#include "freerun/vehicle.hpp"
#include "test_support.hpp"

namespace freerun::cfd::openfoam {
namespace {

using namespace testing;

TEST(OpenFoamRun, SpheroidTowSerialAndTwoRanksGiveTheSameRecord) {
  std::string why;
  if (!find_openfoam(&why)) GTEST_SKIP() << "OpenFOAM is not installed (" << why << "): bash setup.sh deps";
  if (find_openfoam()->mpirun.empty()) GTEST_SKIP() << "mpirun is not installed (openmpi-bin)";
  const fs::path dir = scratch();
  const std::string prog = data("spheroid-tow.json");
  FoamNumerics n;
  n.steady_iterations = 200;  // the drag settles to 1e-4 within ~150 iterations on this mesh
  n.force_window = 50;
  double X[2] = {0, 0};
  for (int np : {1, 2}) {
    auto o = options(prog, dir / ("np" + std::to_string(np)));
    o.np = np;
    std::ostringstream log;
    const auto s = run_captive_campaign(o, log, n);
    ASSERT_EQ(s.records.size(), 1u) << log.str();
    const auto r = identification::read_record(s.records[0]);  // as freerun identify reads it
    Diagnostics d;
    identification::check_record_against_vehicle(r, load_vehicle(o.vehicle), d);
    EXPECT_TRUE(d.empty()) << d.items()[0].message();
    EXPECT_EQ(r.producer["name"], "openfoam");
    EXPECT_EQ(r.producer["np"], np);
    X[np - 1] = r.samples.back().tau(0);
  }
  // serial and parallel: the same solution to the solver tolerances
  EXPECT_NEAR(X[1] / X[0], 1.0, 1e-3) << "serial " << X[0] << " N, 2 ranks " << X[1] << " N";
  // plausibility against ITTC-57 friction with Hoerner's form factor for a body of
  // revolution, k = 1.5 (D/L)^1.5 + 7 (D/L)^3: at Re_L = 1.5e6 this is 2.26 N. The coarse
  // wedge (2,156 cells) is expected within 15 %, not closer.
  const double L = 1.5, D = 0.25, U = 1.0, nu = 1e-6, rho = 1000;
  const double a = L / 2, b = D / 2, e = std::sqrt(1 - b * b / (a * a));
  const double S = 2 * M_PI * b * b * (1 + a / (b * e) * std::asin(e));
  const double cf = 0.075 / std::pow(std::log10(U * L / nu) - 2, 2);
  const double k = 1.5 * std::pow(D / L, 1.5) + 7 * std::pow(D / L, 3);
  const double R = 0.5 * rho * U * U * S * cf * (1 + k);
  EXPECT_NEAR(-X[0] / R, 1.0, 0.15) << "drag " << -X[0] << " N, ITTC-57 x (1 + k) " << R << " N";
}

/// The captive record of `run` in a campaign's records, body-axis force and moment at the end.
Eigen::Matrix<double, 6, 1> last_tau(const std::vector<std::string>& records, const std::string& run) {
  for (const auto& f : records) {
    const auto r = identification::read_record(f);
    if (r.run.name == run) return r.samples.back().tau;
  }
  ADD_FAILURE() << "no record of " << run;
  return Eigen::Matrix<double, 6, 1>::Zero();
}

// The rotating arm as SRFSimpleFoam in the frame turning with the arm: turns to starboard
// and port at r' = +-0.3 (arm radius 5 m) of the laminar spheroid (Re_L = 300, 1,792 cells).
// The arm's centre, axis and sense are right when the two turns mirror each other and the
// forces agree with the native engine's moving frame on the same mesh. On this mesh the
// engines differ by 0.9 % in X, 8.4 % in N and 23 % in Y, and by 0.5, 5.3 and 16 % on the
// next finer level (results/openfoam-crosscheck/README.md): the bounds below are these
// differences with a margin, not a claim of agreement.
TEST(OpenFoamRun, RotatingArmTurnsMirrorAndAgreeWithTheNativeEngine) {
  std::string why;
  if (!find_openfoam(&why)) GTEST_SKIP() << "OpenFOAM is not installed (" << why << "): bash setup.sh deps";
  const fs::path dir = scratch();
  auto o = options(data("laminar-arm/programme.json"), dir / "openfoam");
  o.mesh = data("laminar-arm/mesh.json");
  o.level = "medium";
  FoamNumerics n = read_foam_numerics(data("laminar-arm/openfoam-settings.json"));
  n.steady_iterations = 300;  // the force settles to 1e-5 within 200 iterations
  n.force_window = 50;
  std::ostringstream log;
  const auto s = run_captive_campaign(o, log, n);
  ASSERT_EQ(s.records.size(), 2u) << log.str();
  const auto stbd = last_tau(s.records, "arm_r0.3"), port = last_tau(s.records, "arm_r-0.3");
  const double X = stbd(0);
  EXPECT_LT(X, 0);
  EXPECT_NEAR(port(0) / X, 1.0, 1e-4);       // X even in r
  EXPECT_NEAR(port(1) / stbd(1), -1.0, 1e-4);  // Y and N odd in r
  EXPECT_NEAR(port(5) / stbd(5), -1.0, 1e-4);

  auto on = o;
  on.engine = CaptiveEngine::native;
  on.settings = data("laminar-arm/native-settings.json");
  on.out = (dir / "native").string();
  const auto ns = run_native_captive(on);
  std::vector<std::string> native;
  for (const auto& r : ns.runs) native.push_back(r.record);
  const auto nat = last_tau(native, "arm_r0.3");
  EXPECT_NEAR(nat(0) / stbd(0), 1.0, 0.02) << "X: native " << nat(0) << " N, OpenFOAM " << stbd(0) << " N";
  EXPECT_NEAR(nat(1) / stbd(1), 1.0, 0.30) << "Y: native " << nat(1) << " N, OpenFOAM " << stbd(1) << " N";
  EXPECT_NEAR(nat(5) / stbd(5), 1.0, 0.12) << "N: native " << nat(5) << " N m, OpenFOAM " << stbd(5) << " N m";
}

// A PMM run started from its steady precursor (simpleFoam of the straight tow in
// precursor/, mapFields onto the start): the laminar spheroid in pure yaw, its drag in the
// first recorded sample (t = 0.1 s, two time steps) is the towed drag, to within the small
// yaw the motion has reached; started impulsively from the uniform inflow it is not.
TEST(OpenFoamRun, PmmFromASteadyPrecursorStartsAtTheTowedFlow) {
  std::string why;
  if (!find_openfoam(&why)) GTEST_SKIP() << "OpenFOAM is not installed (" << why << "): bash setup.sh deps";
  const fs::path dir = scratch();
  auto o = options(programme(dir, R"([
      {"type": "straight_tow", "name": "tow", "speed_mps": 1.0, "duration_s": 1.0},
      {"type": "pmm_pure_yaw", "name": "yaw", "speed_mps": 1.0, "amplitude_deg": 2, "frequency_Hz": 0.5,
       "cycles": 1, "settle_s": 0.0}])"),
                   dir / "precursor");
  o.mesh = data("laminar-arm/mesh.json");
  o.level = "medium";
  FoamNumerics n = read_foam_numerics(data("laminar-arm/openfoam-settings.json"));
  n.steady_iterations = 300;
  n.force_window = 50;
  n.steady_start_iterations = 300;
  std::ostringstream log;
  const auto s = run_captive_campaign(o, log, n);
  ASSERT_EQ(s.records.size(), 2u) << log.str();
  const double X_tow = last_tau(s.records, "tow")(0);
  const auto first_X = [](const std::vector<std::string>& records) {
    for (const auto& f : records) {
      const auto r = identification::read_record(f);
      if (r.run.name.rfind("yaw", 0) == 0) return r.samples.at(1).tau(0);
    }
    ADD_FAILURE() << "no yaw record";
    return 0.0;
  };
  const double X_pre = first_X(s.records);
  EXPECT_NEAR(X_pre / X_tow, 1.0, 0.02) << "precursor start " << X_pre << " N, tow " << X_tow << " N";
  EXPECT_TRUE(fs::exists(dir / "precursor" / "cases" / "yaw_a2deg_f0.5Hz" / "precursor" / "system" / "controlDict"));

  auto oi = o;
  oi.out = (dir / "impulsive").string();
  n.steady_start_iterations = 0;
  const auto si = run_captive_campaign(oi, log, n);
  ASSERT_EQ(si.records.size(), 2u) << log.str();
  const double X_imp = first_X(si.records);
  std::cout << "first sample of the yaw: from the precursor " << X_pre << " N, impulsive " << X_imp << " N; tow "
            << X_tow << " N\n";
  EXPECT_GT(std::abs(X_imp / X_tow - 1.0), 0.05) << "impulsive start " << X_imp << " N, tow " << X_tow << " N";
}

}  // namespace
}  // namespace freerun::cfd::openfoam
