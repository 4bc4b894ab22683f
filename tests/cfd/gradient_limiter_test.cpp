// The scope of the gradient limiter (schemes/gradient_limiter_scope, fv_operators.hpp).
//
// The cell limiter bounds a cell's gradient by the values extrapolated to its face centres.
// In a wall-adjacent cell the wall-normal velocity gradient is large (1,400 1/s here); where
// a face centre lies off the cell's wall-parallel plane (a wall that slopes across radial
// grid lines, as on the flanks of the meshed BB2 casing, or the fanning lines of the
// O-grid's forebody) the extrapolation is the difference of two large terms, the limiter
// clips the gradient, and with it the turbulence model's strain and production: the
// boundary layer relaminarises. Scope "convection" keeps the limited gradient for the
// convection reconstruction only, so the production sees the true strain.
//
// The check: the BB2 coarse tow at 1.19 m/s on the mesh with the casing
// (cases/bb2/cfd-captive-case-casing.json, 15,456 cells). On the casing deck the boundary
// layer has developed as on the hull (the deck is 0.055 m above the hull top, with a
// gentle 0.6 m fore taper), so at mid-length the deck's skin friction must be close to the
// hull's on the bottom line at the same x: within 5 % with scope "convection" (measured
// 1.02). With the limiter everywhere (scope "all") it is 0.36 to 0.50 (measured), which the
// test also asserts (below 0.7), as the record of the defect the scope removes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cfd/drivers/cfd_run.hpp"

using namespace freerun::cfd;
namespace fs = std::filesystem;

namespace {
// deck (|y| < 0.06 m, top) over bottom-line (z < 0, |y| < 0.06 m) mean skin friction
// over 1.2 < x < 2.0 m (the casing's full-height part) from the run's wall.csv
double deck_over_bottom_friction(const fs::path& wall_csv) {
  std::ifstream in(wall_csv);
  std::string line;
  std::getline(in, line);  // patch,face,x_m,y_m,z_m,yP_m,tau_w_m2ps2,cf,yplus,yplus_k,cp
  double deck = 0, bottom = 0;
  int nd = 0, nb = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string patch, tok;
    std::getline(ss, patch, ',');
    std::vector<double> v;
    while (std::getline(ss, tok, ',')) v.push_back(std::stod(tok));
    const double x = v[1], y = v[2], z = v[3], cf = v[6];
    if (x < 1.2 || x > 2.0 || std::abs(y) > 0.06) continue;
    if (z > 0 && patch == "casing") deck += cf, ++nd;
    if (z < 0 && patch == "hull") bottom += cf, ++nb;
  }
  EXPECT_GT(nd, 0);
  EXPECT_GT(nb, 0);
  return (deck / std::max(nd, 1)) / (bottom / std::max(nb, 1));
}

double run_tow(const std::string& scope, const fs::path& dir) {
  const std::string bb2 = std::string(FREERUN_SOURCE_DIR) + "/cases/bb2/";
  nlohmann::json c = nlohmann::json::parse(std::ifstream(bb2 + "cfd-captive-case-casing.json"));
  c["mesh"]["path"] = bb2 + "cfd-mesh-casing.json";
  c["schemes"]["gradient_limiter_scope"] = scope;
  c["output"] = {{"directory", (dir / scope).string()}, {"checkpoint_interval", 0}, {"progress_interval", 0}, {"vtk", false}};
  const fs::path file = dir / ("case-" + scope + ".json");
  std::ofstream(file) << c.dump(2);
  RunOptions o;
  o.quiet = true;
  const RunSummary s = run_case(read_cfd_case(file.string()), o);
  EXPECT_EQ(s.status, RunStatus::converged) << scope << ": " << s.message;
  return deck_over_bottom_friction(dir / scope / "wall.csv");
}
}  // namespace

TEST(GradientLimiterScope, CasingDeckFrictionIsTheHullsWhenTheLimiterServesConvectionOnly) {
  const fs::path dir = fs::temp_directory_path() / "freerun-limiter-scope-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const double conv = run_tow("convection", dir);
  const double all = run_tow("all", dir);
  std::printf("casing deck / hull bottom skin friction, 1.2 < x < 2.0 m: scope convection %.3f, scope all %.3f\n", conv, all);
  EXPECT_NEAR(conv, 1.0, 0.05);
  EXPECT_LT(all, 0.7);
}
