// Turbulent flat plate of the NASA Turbulence Modeling Resource (2DZP, zero pressure
// gradient; turbmodels.larc.nasa.gov/flatplate.html), k-omega SST on the resource's own
// PLOT3D grids (tests/cfd/data/tmr-flatplate/, read by cfd/mesh/plot3d_io.hpp). Re = 5e6 per
// unit length, plate 0 <= x <= 2, symmetry ahead of it from x = -0.333; freestream
// k = 1.125 U^2 / Re_L, omega = 125 U / L (nu_t / nu = 0.009), as the resource's SST runs.
//
// Reference: c_f at x = 0.97008 on each grid of the family from the resource's
// cf_convergence_sstv.dat (CFL3D, FUN3D) and cf_incomp_results_sstv.dat (FUN3D
// incompressible, SC/Tetra, GHOST), /work/shared/data/tmr-flatplate/ (mirror TMBWG/turbmodels
// at c3966dd). 69 x 49: CFL3D 0.00262625, FUN3D 0.00260951, FUN3D incompressible 0.00265305,
// SC/Tetra 0.00267663, GHOST 0.00261878. u+ against Spalding's law of the wall with
// kappa = 0.41, B = 5.0 (the resource's u+y+theory.dat, "spal2"). The nested family
// 35 x 25 to 137 x 97 with the order and extrapolated value: results/tmr-flatplate/run.sh
// and docs/validation/flat-plate.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include "cfd/mesh/plot3d_io.hpp"
#include "cfd/models/ssg_lrr_model.hpp"
#include "cfd/models/sst_model.hpp"
#include "test_util.hpp"

using namespace freerun::cfd;

namespace {

const std::string grid_dir = std::string(FREERUN_SOURCE_DIR) + "/tests/cfd/data/tmr-flatplate/";

struct PlateSolution {
  std::vector<std::pair<double, double>> cf;  ///< (x, c_f) per plate face, sorted by x
  std::vector<std::pair<double, double>> uplus_yplus;  ///< (y+, u+) above the face nearest x = 0.97
  double u_tau = 0;
  int iterations = 0;
  double omega_residual = 0;  ///< initial residual of the last omega solve
  double omega_min = 0;
  double cf_at(double x0) const {
    for (std::size_t i = 1; i < cf.size(); ++i)
      if (cf[i].first >= x0) {
        const double t = (x0 - cf[i - 1].first) / (cf[i].first - cf[i - 1].first);
        return cf[i - 1].second + t * (cf[i].second - cf[i - 1].second);
      }
    return 0.0;
  }
};

/// rsm: the SSG/LRR-omega Reynolds-stress model (its standard wall values; `wall` unused)
PlateSolution solve_plate(const Mesh& m, SstWallTreatment wall, bool rsm = false) {
  const double U = 1.0, nu = 2e-7;
  FvMesh fm(m);
  FlowState st;
  st.U = VectorField("U", m, Vec3(U, 0, 0));
  st.p = ScalarField("p", m, 0.0);
  const double kinf = 1.125 * U * U * nu, winf = 125 * U;
  ScalarField k("k", m, kinf), w("omega", m, winf);
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    const auto& nm = m.patches[p].name;
    if (nm == "inflow") {
      st.U.patch_bc[p] = k.patch_bc[p] = w.patch_bc[p] = BcKind::fixed_value;
      st.p.patch_bc[p] = BcKind::zero_gradient;
    } else if (nm == "outflow" || nm == "top") {
      st.U.patch_bc[p] = k.patch_bc[p] = w.patch_bc[p] = BcKind::inlet_outlet;
      st.p.patch_bc[p] = BcKind::fixed_value;
    } else if (nm == "plate") {
      st.U.patch_bc[p] = BcKind::fixed_value;
      st.p.patch_bc[p] = k.patch_bc[p] = w.patch_bc[p] = BcKind::zero_gradient;
    } else {
      st.U.patch_bc[p] = st.p.patch_bc[p] = k.patch_bc[p] = w.patch_bc[p] = BcKind::symmetry;
    }
  }
  const int ni = m.n_internal_faces();
  for (int f = ni; f < m.n_faces(); ++f) {
    st.U.fixed[f - ni] = m.patches[fm.face_patch()[f - ni]].name == "plate" ? Vec3::Zero() : Vec3(U, 0, 0);
    k.fixed[f - ni] = kinf;
    w.fixed[f - ni] = winf;
  }
  FlowSettings fs;
  fs.grad_U = fs.grad_p = GradientSettings{GradScheme::least_squares, false};
  fs.div_U = ConvectionScheme::linear_upwind;
  fs.alpha_U = 0.7;
  fs.alpha_p = 0.3;
  fs.U_solver = test::solver("pbicgstab", 1e-14, 0.01, 100);
  fs.p_solver = test::solver("pcg", 1e-14, 0.01, 1000);
  SstSettings ss;
  ss.nu = nu;
  ss.wall = wall;
  ss.div_scheme = ConvectionScheme::upwind;  // the resource's first-order turbulence convection
  ss.grad = GradientSettings{GradScheme::least_squares, false};
  ss.alpha = 0.5;
  ss.solver = test::solver("pbicgstab", 1e-30, 0.01, 100);
  std::unique_ptr<TurbulenceModel> model;
  if (rsm) {
    SsgLrrSettings rs;
    rs.nu = nu;
    rs.div_scheme = ss.div_scheme;
    rs.grad = ss.grad;
    rs.alpha = ss.alpha;
    rs.solver = ss.solver;
    model = std::make_unique<SsgLrrModel>(fm, rs, k, w);
  } else {
    model = std::make_unique<SstModel>(fm, ss, k, w);
  }
  TurbulenceModel& sst = *model;
  IncompressibleFlow flow(fm, fs, sst);
  flow.initialise(st);
  const int pi = m.find_patch("plate");
  PlateSolution sol;
  auto update_cf = [&] {
    sol.cf.clear();
    const auto nueff = sst.nu_eff_faces();
    for (int f = m.patches[pi].start; f < m.patches[pi].start + m.patches[pi].size; ++f)
      sol.cf.push_back({m.Cf[f].x(), nueff[f] * st.U.c[m.owner[f]].x() / fm.boundary_distance()[f - ni] / (0.5 * U * U)});
    std::sort(sol.cf.begin(), sol.cf.end());
  };
  // converged when c_f at x = 0.97 and at x = 1.9 change by less than 2e-6 of their value over
  // 100 iterations (the boundary layer settles from the leading edge downstream)
  double prev = 0, prev_end = 0;
  for (int it = 0; it < 20000; ++it) {
    flow.simple_iteration(st);
    sol.iterations = it + 1;
    if (it % 100 == 99) {
      update_cf();
      const double cf = sol.cf_at(0.97), cf_end = sol.cf_at(1.9);
      if (it > 500 && std::abs(cf - prev) < 2e-6 * cf && std::abs(cf_end - prev_end) < 2e-6 * cf_end) break;
      prev = cf, prev_end = cf_end;
    }
  }
  update_cf();
  for (const auto& [name, r] : sst.residuals())
    if (name == "omega") sol.omega_residual = r;
  {
    const ScalarField& omega = rsm ? static_cast<SsgLrrModel&>(sst).omega() : static_cast<SstModel&>(sst).omega();
    sol.omega_min = *std::min_element(omega.c.begin(), omega.c.end());
  }
  int best = -1;
  for (int f = m.patches[pi].start; f < m.patches[pi].start + m.patches[pi].size; ++f)
    if (best < 0 || std::abs(m.Cf[f].x() - 0.97) < std::abs(m.Cf[best].x() - 0.97)) best = f;
  const auto nueff = sst.nu_eff_faces();
  sol.u_tau = std::sqrt(nueff[best] * st.U.c[m.owner[best]].x() / fm.boundary_distance()[best - ni]);
  for (int c = 0; c < m.n_cells; ++c)
    if (std::abs(m.C[c].x() - m.C[m.owner[best]].x()) < 1e-9)
      sol.uplus_yplus.push_back({m.C[c].y() * sol.u_tau / nu, st.U.c[c].x() / sol.u_tau});
  std::sort(sol.uplus_yplus.begin(), sol.uplus_yplus.end());
  return sol;
}

/// y+ of Spalding's (1961) law of the wall for a given u+: y+ = u+ + e^-kB (e^ku+ - 1 - ku+ - (ku+)^2/2 - (ku+)^3/6)
double spalding_yplus(double up, double kappa, double B) {
  const double ku = kappa * up;
  return up + std::exp(-kappa * B) * (std::exp(ku) - 1 - ku - ku * ku / 2 - ku * ku * ku / 6);
}
double spalding_uplus(double yp, double kappa = 0.41, double B = 5.0) {
  double lo = 0, hi = 100;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (spalding_yplus(mid, kappa, B) < yp ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// A grid of the resource's y+ study (flatplate_val_ypluseffect.html): y_j = dy1 (r^j - 1) / (r - 1),
/// j = 0..96, here dy1 = 2e-6, r = 1.12157 (y+ 0.37), and x from -0.24 to 2 at dx = 0.08 (the
/// resource's 0.01 thinned eightfold to keep the test short; the wall-normal distribution is theirs).
Plot3dGrid yplus_study_grid(double dy1, double r, double dx) {
  Plot3dGrid g;
  g.two_d = true;
  g.ni = static_cast<int>(std::lround(2.24 / dx)) + 1;
  g.nj = 97;
  for (int j = 0; j < g.nj; ++j)
    for (int i = 0; i < g.ni; ++i) g.xyz.push_back(Vec3(-0.24 + dx * i, dy1 * (std::pow(r, j) - 1) / (r - 1), 0));
  return g;
}

const PlateSolution& plate_35x25(SstWallTreatment wall) {
  static std::map<SstWallTreatment, PlateSolution> s;
  if (!s.count(wall)) {
    const std::string f = grid_dir + "flatplate_clust2_4levelsdown_35x25.p2dfmt";
    s[wall] = solve_plate(tmr_flat_plate_mesh(read_plot3d(f, 2), f), wall);
  }
  return s[wall];
}

const PlateSolution& plate_69x49_standard() {
  static const PlateSolution s = [] {
    const std::string f = grid_dir + "flatplate_clust2_3levelsdown_69x49.p2dfmt";
    return solve_plate(tmr_flat_plate_mesh(read_plot3d(f, 2), f), SstWallTreatment::standard);
  }();
  return s;
}

}  // namespace

// The SSG/LRR-omega Reynolds-stress model on the resource's coarsest grid, 35 x 25: the resource's
// two codes for this model give c_f(0.97) = 0.0026255 (CFL3D) and 0.0025547 (TAU) there
// (cf_convergence_ssglrrrsm.dat); the finer grids are in results/tmr-flatplate and
// docs/validation/ssg-lrr-omega.md.
TEST(FlatPlate, SsgLrrOmegaSkinFrictionOnTheTmr35x25GridWithinTheResourcesCodesOnThatGrid) {
  const std::string f = grid_dir + "flatplate_clust2_4levelsdown_35x25.p2dfmt";
  const auto s = solve_plate(tmr_flat_plate_mesh(read_plot3d(f, 2), f), SstWallTreatment::standard, true);
  const double cf = s.cf_at(0.97008);
  std::printf("TMR 35x25, SSG/LRR-omega: %d iterations, c_f(0.97) = %.7f (CFL3D 0.0026255 %+.2f %%, TAU 0.0025547 %+.2f %%)\n",
              s.iterations, cf, 100 * (cf / 0.0026255 - 1), 100 * (cf / 0.0025547 - 1));
  EXPECT_GE(cf, 0.0025547);
  EXPECT_LE(cf, 0.0026255);
}

TEST(FlatPlate, SstStandardWallSkinFrictionOnTheTmr69x49GridWithinTheCodesOnThatGrid) {
  const auto& s = plate_69x49_standard();
  const double cf = s.cf_at(0.97008);
  // the five codes on 69 x 49: 0.00260951 (FUN3D) to 0.00267663 (SC/Tetra); the
  // incompressible FUN3D, the closest in formulation, 0.00265305
  std::printf("TMR 69x49, SST standard wall: %d iterations, c_f(0.97) = %.6f (codes 0.002610 to 0.002677, FUN3D "
              "incompressible 0.002653: %+.2f %%)\n",
              s.iterations, cf, 100 * (cf / 0.00265305 - 1));
  EXPECT_GE(cf, 0.00260951);
  EXPECT_LE(cf, 0.00267663);
}

/// The resource's SST u+ (y+) at x = 0.97008 (CFL3D, flatplate_u+y+_sstv.dat, first zone),
/// linear in log10 y+.
double tmr_sst_uplus(double yp) {
  static const std::vector<std::pair<double, double>> z = [] {
    std::ifstream in(grid_dir + "flatplate_u+y+_sstv.dat");
    std::vector<std::pair<double, double>> v;
    std::string line;
    int zones = 0;
    while (std::getline(in, line)) {
      if (line.rfind("zone", 0) == 0) ++zones;
      double a, b;
      if (zones == 1 && std::sscanf(line.c_str(), "%lf %lf", &a, &b) == 2) v.push_back({a, b});
    }
    return v;
  }();
  const double ly = std::log10(yp);
  for (std::size_t i = 1; i < z.size(); ++i)
    if (z[i].first >= ly) {
      const double t = (ly - z[i - 1].first) / (z[i].first - z[i - 1].first);
      return z[i - 1].second + t * (z[i].second - z[i - 1].second);
    }
  return 0.0;
}

// u+ through the sublayer, buffer and log layer above the face nearest x = 0.97 on the resource's
// 69 x 49 grid (wall cell centres below y+ 0.4, 10 cells between y+ 30 and 300), with the default
// wall treatment, automatic. Issue 24 asks for u+ within 2 % of Spalding's law (kappa 0.41, B 5.0)
// in the log layer; measured -0.8 to +1.6 % over 30 < y+ < 300 (the resource's SST itself lies
// -0.4 to +1.8 % from Spalding there) and -0.5 to -0.1 % from the resource's SST profile. On the
// 137 x 97 grid (results/tmr-flatplate, docs/validation/flat-plate.md) the same: +1.65 % and
// 0.28 %. The standard treatment on 69 x 49 is 3 to 4.5 % above Spalding (its c_f 1 % low).
TEST(FlatPlate, LawOfTheWallAtTheSkinFrictionStationAgainstSpaldingAndTheResourcesSst) {
  const std::string f = grid_dir + "flatplate_clust2_3levelsdown_69x49.p2dfmt";
  const auto s = solve_plate(tmr_flat_plate_mesh(read_plot3d(f, 2), f), SstWallTreatment::automatic);
  std::printf("TMR 69x49, SST automatic wall: %d iterations, c_f(0.97) = %.6f\n", s.iterations, s.cf_at(0.97008));
  double worst_s = 0, worst_t = 0;
  int n = 0, sublayer = 0;
  for (const auto& [yp, up] : s.uplus_yplus) {
    const double ref = spalding_uplus(yp), tmr = tmr_sst_uplus(yp);
    if (yp < 5 || (yp > 30 && yp < 300))
      std::printf("  y+ %9.3f u+ %7.3f Spalding %7.3f %+6.2f %%  TMR SST %7.3f %+6.2f %%\n", yp, up, ref, 100 * (up / ref - 1),
                  tmr, 100 * (up / tmr - 1));
    if (yp > 30 && yp < 300) {  // the log layer at Re_x 4.85e6 (delta+ about 3000)
      ++n;
      worst_s = std::max(worst_s, std::abs(up / ref - 1));
      worst_t = std::max(worst_t, std::abs(up / tmr - 1));
    }
    if (yp < 1) {  // the sublayer, u+ = y+
      ++sublayer;
      EXPECT_NEAR(up, yp, 0.01 * yp);
    }
  }
  std::printf("log layer 30 < y+ < 300: %d cells, largest deviation: from Spalding %.2f %%, from the resource's SST %.2f %%\n",
              n, 100 * worst_s, 100 * worst_t);
  EXPECT_GE(sublayer, 1);
  EXPECT_GE(n, 8);
  EXPECT_LT(worst_s, 0.02);
  EXPECT_LT(worst_t, 0.01);
}

// The sublayer correction of `automatic` (sst_model.cpp) takes omega_vis = 6 nu / (beta1 d^2) at the
// distance d to the wall surface. Ahead of the plate the distance to the wall's plane (wall_distance)
// is the height above the symmetry line: with it the correction put a wall there, drove omega below
// zero in the cells above the symmetry line (clipped at 1e-10) and stalled the omega residual at 0.33
// on this grid. The surface distance there is the distance to the leading edge.
TEST(FlatPlate, WallSurfaceDistanceIsTheDistanceToThePlateNotToItsPlane) {
  const Mesh m = tmr_flat_plate_mesh(yplus_study_grid(2e-6, 1.12157, 0.08), "y+ study grid");
  const auto d = wall_surface_distance(m);
  const auto y = wall_distance(m);
  for (int c = 0; c < m.n_cells; ++c) {
    const double x0 = std::max(0.0, std::min(2.0, m.C[c].x()));  // nearest point of the plate 0 <= x <= 2, y = 0
    EXPECT_NEAR(d[c], std::hypot(m.C[c].x() - x0, m.C[c].y()), 1e-12 * (1 + d[c]));
    if (m.C[c].x() > 0) EXPECT_NEAR(d[c], y[c], 1e-12 * (1 + d[c]));
  }
}

// automatic (sublayer_corrected below y+ 11.53) on the resource's 35 x 25 grid, first-cell y+ 1.64:
// converges (it did not with the distance to the wall's plane: residual 0.33, omega clipped ahead
// of the plate), and with omega_vis solving the discrete sublayer balance the coarsest grid's c_f
// is the fine grids': within 0.5 % of the resource's finest (545 x 385) FUN3D incompressible value,
// 0.00271736 (the incompressible codes there 0.0027109 to 0.0027212). Measured 0.0027176 (+0.01 %);
// the five codes on this grid give 0.0025039 to 0.0026470, freerun's standard treatment 0.0025450.
TEST(FlatPlate, SstAutomaticWallOnTheTmr35x25GridGivesTheFinestGridsSkinFriction) {
  const auto& s = plate_35x25(SstWallTreatment::automatic);
  const double cf = s.cf_at(0.97008);
  std::printf("TMR 35x25, SST automatic wall: %d iterations, omega residual %.3g, min omega %.3g, c_f(0.97) = %.7f "
              "(FUN3D incompressible on 545 x 385 0.00271736: %+.2f %%)\n",
              s.iterations, s.omega_residual, s.omega_min, cf, 100 * (cf / 0.00271736 - 1));
  EXPECT_LT(s.omega_residual, 1e-6);
  EXPECT_GT(s.omega_min, 1.0);  // the freestream's 125 decays; never the clip value 1e-10
  EXPECT_NEAR(cf / 0.00271736, 1.0, 0.005);
}
