// Turbulent flat plate of the NASA Turbulence Modeling Resource (2DZP, zero pressure
// gradient; turbmodels.larc.nasa.gov/flatplate.html) with k-omega SST, low-Re wall
// treatment (y+ < 1). Re = 5e6 per unit length, plate 0 <= x <= 2, inflow at x = -1/3.
// Freestream k = 9e-9 a^2, omega = 1e-6 a^2/nu with a = U/0.2 (M = 0.2 of the resource),
// i.e. nu_t/nu = 0.009.
//
// Reference: the resource's SST verification results give c_f = 0.00271 at x = 0.97
// (Re_x = 4.85e6) on the finest grids (CFL3D/FUN3D). That value is quoted from memory of
// the resource's 2DZP verification page and could not be re-read here [UNVERIFIED]; the
// Schultz-Grunow correlation c_f = 0.37 (log10 Re_x)^-2.584 gives 0.00273 at the same
// Re_x and agrees to within 1 %.
//
// Mesh: 52 x 160 cells, the wall cell at y+ about 0.19 (h1 = 2e-6). With the cell-centred
// omega wall treatment (omega fixed in the wall cell, as OpenFOAM's omegaWallFunction)
// c_f depends on the wall cell's y+: on 40 x 160 cells it is -1.5, -3.0, -4.7 and -6.8 %
// from the reference at y+_P 0.19, 0.375, 0.75 and 1.5 (cfd/README.md, the friction
// session); the 40 x 40 mesh at y+_P 0.375 that this test used before gave -4.9 %. At
// y+_P 0.19 the 3 % holds: -1.5 %, 28 s of CPU. PLATE_NX, PLATE_NY, PLATE_H1 change
// the mesh for studies.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfd/mesh/mesh_builder.hpp"
#include "cfd/mesh/revolution_mesher.hpp"
#include "cfd/models/sst_model.hpp"
#include "test_util.hpp"

using namespace freerun::cfd;

namespace {
Mesh flat_plate_mesh(int nup, int npl, int ny, double h1) {
  MeshBuilder b;
  const int p_in = b.add_patch("inlet", PatchKind::patch);
  const int p_out = b.add_patch("outlet", PatchKind::patch);
  const int p_sym = b.add_patch("symmetry", PatchKind::symmetry);
  const int p_wall = b.add_patch("plate", PatchKind::wall);
  const int p_top = b.add_patch("top", PatchKind::patch);
  const int p_back = b.add_patch("back", PatchKind::symmetry);
  const int p_front = b.add_patch("front", PatchKind::symmetry);
  std::vector<double> xs;
  const auto up = vinokur_distribution(nup, 0, 0.002 / (1.0 / 3.0));
  for (int i = 0; i < nup; ++i) xs.push_back(-1.0 / 3.0 + up[i] / 3.0);
  const auto pl = vinokur_distribution(npl, 0.002 / 2.0, 0.1 / 2.0);
  for (int i = 0; i <= npl; ++i) xs.push_back(2.0 * pl[i]);
  const auto ys = vinokur_distribution(ny, h1, 0);
  const int nx = static_cast<int>(xs.size()) - 1;
  auto id = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) b.add_point(Vec3(xs[i], ys[j], 0.01 * k));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int v[8] = {id(i, j, 0), id(i + 1, j, 0), id(i + 1, j + 1, 0), id(i, j + 1, 0),
                        id(i, j, 1), id(i + 1, j, 1), id(i + 1, j + 1, 1), id(i, j + 1, 1)};
      const int tags[6] = {i == 0 ? p_in : -1, i == nx - 1 ? p_out : -1, j == 0 ? (i < nup ? p_sym : p_wall) : -1,
                           j == ny - 1 ? p_top : -1, p_back, p_front};
      b.add_hex(v, tags);
    }
  return b.build("flat plate");
}
}  // namespace

TEST(FlatPlate, SstSkinFrictionAtRex5e6WithinThreePercentOfTheTmrReference) {
  const double U = 1.0, nu = 2e-7;
  const int npl = getenv("PLATE_NX") ? atoi(getenv("PLATE_NX")) : 40, nyy = getenv("PLATE_NY") ? atoi(getenv("PLATE_NY")) : 160;
  const double h1 = getenv("PLATE_H1") ? atof(getenv("PLATE_H1")) : 2e-6;
  Mesh m = flat_plate_mesh(12, npl, nyy, h1);
  FvMesh fm(m);
  FlowState st;
  st.U = VectorField("U", m, Vec3(U, 0, 0));
  st.p = ScalarField("p", m, 0.0);
  const double a = U / 0.2, kinf = 9e-9 * a * a, winf = 1e-6 * a * a / nu;
  ScalarField k("k", m, kinf), w("omega", m, winf);
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    const auto& nm = m.patches[p].name;
    const bool sym = m.patches[p].kind == PatchKind::symmetry;
    if (nm == "inlet") {
      st.U.patch_bc[p] = k.patch_bc[p] = w.patch_bc[p] = BcKind::fixed_value;
      st.p.patch_bc[p] = BcKind::zero_gradient;
    } else if (nm == "outlet" || nm == "top") {
      st.U.patch_bc[p] = k.patch_bc[p] = w.patch_bc[p] = BcKind::inlet_outlet;
      st.p.patch_bc[p] = BcKind::fixed_value;
    } else if (nm == "plate") {
      st.U.patch_bc[p] = BcKind::fixed_value;
      st.p.patch_bc[p] = k.patch_bc[p] = w.patch_bc[p] = BcKind::zero_gradient;
    } else if (sym) {
      st.U.patch_bc[p] = st.p.patch_bc[p] = k.patch_bc[p] = w.patch_bc[p] = BcKind::symmetry;
    }
  }
  const int ni = m.n_internal_faces();
  for (int f = ni; f < m.n_faces(); ++f) {
    const auto& nm = m.patches[fm.face_patch()[f - ni]].name;
    st.U.fixed[f - ni] = nm == "plate" ? Vec3::Zero() : Vec3(U, 0, 0);
    st.p.fixed[f - ni] = 0.0;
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
  ss.div_scheme = getenv("PLATE_LU") ? ConvectionScheme::linear_upwind : ConvectionScheme::upwind;
  ss.grad = GradientSettings{GradScheme::least_squares, false};
  ss.alpha = 0.5;
  ss.solver = test::solver("pbicgstab", 1e-14, 0.01, 100);
  SstModel sst(fm, ss, k, w);
  IncompressibleFlow flow(fm, fs, sst);
  flow.initialise(st);
  auto cf_at = [&](double x0) {
    // wall shear on the plate faces: nu_eff (u_P / y_P); interpolate linearly in x
    std::vector<std::pair<double, double>> cf;
    const auto nueff = sst.nu_eff_faces();
    const int pi = m.find_patch("plate");
    for (int f = m.patches[pi].start; f < m.patches[pi].start + m.patches[pi].size; ++f) {
      const double tau = nueff[f] * st.U.c[m.owner[f]].x() / fm.boundary_distance()[f - ni];
      cf.push_back({m.Cf[f].x(), tau / (0.5 * U * U)});
    }
    std::sort(cf.begin(), cf.end());
    for (std::size_t i = 1; i < cf.size(); ++i)
      if (cf[i].first >= x0) {
        const double t = (x0 - cf[i - 1].first) / (cf[i].first - cf[i - 1].first);
        return cf[i - 1].second + t * (cf[i].second - cf[i - 1].second);
      }
    return 0.0;
  };
  const double cf_tol = getenv("PLATE_TOL") ? atof(getenv("PLATE_TOL")) : 1e-4;
  double cf_prev = 0, cf = 0;
  int it = 0;
  for (; it < (getenv("PLATE_TOL") ? 100000 : 20000); ++it) {
    const auto r = flow.simple_iteration(st);
    if (it % 100 == 0) {
      cf = cf_at(0.97);
      if (getenv("PLATE_DEBUG"))
        std::printf("it %d U %.2e p %.2e k %.2e w %.2e cf(0.97) %.6f\n", it, r.U.x(), r.p, r.turbulence[1].second,
                    r.turbulence[0].second, cf);
      if (it > 500 && std::abs(cf - cf_prev) < cf_tol * cf && std::max(r.U.maxCoeff(), r.p) < 1e-5) break;
      cf_prev = cf;
    }
  }
  if (getenv("PLATE_PROFILE")) {
    // u+ (y+) in the column of cells above the plate face nearest x = 0.97
    const int pi = m.find_patch("plate");
    int best = -1;
    for (int f = m.patches[pi].start; f < m.patches[pi].start + m.patches[pi].size; ++f)
      if (best < 0 || std::abs(m.Cf[f].x() - 0.97) < std::abs(m.Cf[best].x() - 0.97)) best = f;
    const auto nueff = sst.nu_eff_faces();
    const double tau = nueff[best] * st.U.c[m.owner[best]].x() / fm.boundary_distance()[best - ni];
    const double ut = std::sqrt(tau);
    std::printf("x %.4f u_tau %.5f cf %.6f\n", m.Cf[best].x(), ut, tau / 0.5);
    for (double xx : {0.01, 0.03, 0.1, 0.3, 0.5, 0.97, 1.5, 1.9})
      std::printf("cf(%.2f) = %.6f  Schultz-Grunow %.6f\n", xx, cf_at(xx), 0.37 * std::pow(std::log10(xx / nu), -2.584));
    for (int c = 0; c < m.n_cells; ++c)
      if (std::abs(m.C[c].x() - m.Cf[best].x()) < 1e-9 && m.C[c].y() < 0.05)
        std::printf("y+ %9.3f u+ %8.4f nut/nu %9.4f k+ %9.5f w+ %10.4e F1 %.4f\n", m.C[c].y() * ut / nu, st.U.c[c].x() / ut,
                    sst.nut()[c] / nu, sst.k().c[c] / (ut * ut), sst.omega().c[c] * nu / (ut * ut), sst.F1()[c]);
  }
  double ypmax = 0;
  for (double y : sst.wall_yplus()) ypmax = std::max(ypmax, y);
  const double ref = 0.00271;
  std::printf("flat plate SST: %d iterations, c_f(x = 0.97) = %.6f, reference %.5f, error %.2f %%, max wall y+ %.2f\n",
              it, cf, ref, 100 * (cf / ref - 1), ypmax);
  EXPECT_NEAR(cf, ref, 0.03 * ref);  // the target
}
