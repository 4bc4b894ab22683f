// The CI test of issue 8: a coarse straight tow of the 6:1 spheroid through the OpenFOAM
// engine, serially and on 2 ranks (decomposePar + mpirun), parsed into captive records.
// Skipped when OpenFOAM is not installed (setup.sh installs it).
#include <cmath>
#include <sstream>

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

}  // namespace
}  // namespace freerun::cfd::openfoam
