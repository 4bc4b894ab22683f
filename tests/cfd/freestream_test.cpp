// The freestream far field (field.hpp, case type "freestream") on a body of revolution:
// the SUBOFF bare hull at 5.92 kn on the coarse O-grid wedge of cases/suboff/cfd-mesh.json
// (8,814 cells, k-omega SST, y+ 0.4), the resistance case of results/suboff-resistance.
//
// With the outer cylinder as `far_field` (inlet-outlet U switched on the face flux) this
// case settles into a limit cycle: the tangent faces of the cylinder flip between inflow
// and outflow, the pressure residual stalls near 5e-3 and the drag swings by about 0.4 %
// (1500 iterations, measured, cfd/README.md). With `freestream` the switch follows the free
// stream, which is tangent there, so the faces are outflow for good: the run converges.
// Checked: the pressure residual falls below 1e-6 within 800 SIMPLE iterations, the drag
// changes by less than 0.05 % over the last 100 of them, and it is within 6 % of the towing
// tank's 87.4 N (Liu & Huang 1998, reference.md 2.1; the coarse level is 4.2 % low).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cfd/drivers/cfd_run.hpp"

using namespace freerun::cfd;
namespace fs = std::filesystem;

TEST(Freestream, SuboffWedgeConvergesWhereTheFluxSwitchedFarFieldCycles) {
  const fs::path dir = fs::temp_directory_path() / "freerun-freestream-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  nlohmann::json c = {
      {"freerun", "cfd_case"},
      {"mesh", {{"kind", "generate"}, {"path", std::string(FREERUN_SOURCE_DIR) + "/cases/suboff/cfd-mesh.json"}, {"level", "coarse"}}},
      {"fluid", {{"density_kgpm3", 998.0}, {"kinematic_viscosity_m2ps", 1.004e-6}}},
      {"flow", {{"speed_kn", 5.92}, {"direction", {1.0, 0.0, 0.0}}, {"initial_field", "potential"}}},
      {"turbulence", {{"model", "kOmegaSST"}, {"intensity", 0.001}, {"viscosity_ratio", 1.0}}},
      {"boundaries",
       {{"inlet", {{"type", "velocity_inlet"}}},
        {"outlet", {{"type", "pressure_outlet"}}},
        {"farfield", {{"type", "freestream"}}},
        {"hull", {{"type", "no_slip_wall"}}},
        {"wedge_neg", {{"type", "wedge"}}},
        {"wedge_pos", {{"type", "wedge"}}}}},
      {"schemes",
       {{"grad_U", "least_squares"}, {"grad_U_limited", false}, {"grad_p", "least_squares"}, {"grad_p_limited", false},
        {"grad_turbulence", "least_squares"}, {"grad_turbulence_limited", false}, {"div_U", "linear_upwind"},
        {"div_U_bounded", true}, {"div_turbulence", "upwind"}, {"nonorthogonal_correction", true},
        {"nonorthogonal_correctors", 0}, {"ddt", "steady"}}},
      {"solvers",
       {{"U", {{"type", "pbicgstab"}, {"tolerance", 1e-12}, {"rel_tol", 0.01}, {"max_iter", 100}}},
        {"p", {{"type", "pcg"}, {"tolerance", 1e-12}, {"rel_tol", 0.01}, {"max_iter", 1000}}},
        {"turbulence", {{"type", "pbicgstab"}, {"tolerance", 1e-30}, {"rel_tol", 0.01}, {"max_iter", 100}}}}},
      {"simple",
       {{"iterations", 800}, {"relaxation_U", 0.7}, {"relaxation_p", 0.3}, {"relaxation_turbulence", 0.5},
        {"residual_tolerance", 1e-12}, {"force_tolerance", 1e-9}, {"force_window", 100}}},
      {"forces", {{"patches", {"hull"}}, {"reference_point_m", {2.013, 0.0, 0.0}}, {"reference_length_m", 4.356},
                  {"reference_area_m2", 5.9883}, {"mesh_axes", "x_aft"}}},
      {"output", {{"directory", (dir / "run").string()}, {"checkpoint_interval", 0}, {"progress_interval", 0}, {"vtk", false}}}};
  const fs::path file = dir / "case.json";
  std::ofstream(file) << c.dump(2);
  const CfdCase cc = read_cfd_case(file.string());
  RunOptions o;
  o.quiet = true;
  const RunSummary s = run_case(cc, o);
  ASSERT_EQ(s.iterations, 800) << s.message;

  // last rows of the histories
  auto columns = [](const fs::path& csv, const std::string& name) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    int col = -1, k = 0;
    std::size_t a = 0;
    for (;;) {
      const std::size_t b = line.find(',', a);
      if (line.substr(a, b - a) == name) col = k;
      if (b == std::string::npos) break;
      a = b + 1, ++k;
    }
    std::vector<double> v;
    while (std::getline(in, line)) {
      std::size_t p = 0;
      for (int i = 0; i < col; ++i) p = line.find(',', p) + 1;
      v.push_back(std::stod(line.substr(p, line.find(',', p) - p)));
    }
    return v;
  };
  const auto drag = columns(dir / "run" / "forces.csv", "hull_total_X_N");
  const auto pres = columns(dir / "run" / "residuals.csv", "p");
  ASSERT_EQ(drag.size(), 800u);
  ASSERT_EQ(pres.size(), 800u);
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = drag.size() - 100; i < drag.size(); ++i) lo = std::min(lo, -drag[i]), hi = std::max(hi, -drag[i]);
  const double R = -drag.back();
  std::printf("SUBOFF coarse wedge, freestream far field: R = %.4f N (tank 87.4 N, %+.2f %%), "
              "change over the last 100 iterations %.2e, p residual %.2e\n",
              R, 100 * (R / 87.4 - 1), (hi - lo) / R, pres.back());
  EXPECT_LT(pres.back(), 1e-6);
  EXPECT_LT((hi - lo) / R, 5e-4);
  EXPECT_NEAR(R, 87.4, 0.06 * 87.4);
  fs::remove_all(dir);
}
