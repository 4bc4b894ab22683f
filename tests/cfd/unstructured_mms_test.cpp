// Order of accuracy on unstructured cells (issue 23): steady convection-diffusion with a
// manufactured solution (test_util.hpp's box_mms_error; phi = sin(pi x) sin(pi y) sin(pi z) + x y z,
// u = (1, 0.5, 0.25), Gamma = 0.1, phi fixed on the boundary, linear-upwind convection,
// least-squares gradients, over-relaxed non-orthogonal correction) on
//  - tetrahedra, prisms and hexahedra with pyramids read from gmsh files,
//  - randomly perturbed hexahedra (every interior point moved by up to 0.2 cell sizes per
//    coordinate, no smoothness between levels),
//  - split-hex polyhedra as snappyHexMesh's refinement makes them (unstructured_meshes.hpp),
// at 4 / 8 / 16 bricks a side (UNSTRUCTURED_MMS_LEVELS=4 runs 4 / 8 / 16 / 32), without and
// with the face corrections (fv_operators.hpp: skewness correction, boundary non-orthogonal
// correction). Without them tetrahedra and prisms converge at first order; with them every
// cell type at second order (observed order >= 1.8 between the two finest levels, asserted;
// the uncorrected orders are asserted in a band about their measured values). Tables and
// the four-level study: docs/validation/unstructured-mms.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

#include "cfd/mesh/mesh_io.hpp"
#include "cfd/models/sst_model.hpp"
#include "cfd/numerics/incompressible_flow.hpp"
#include "test_util.hpp"
#include "unstructured_meshes.hpp"

using namespace freerun::cfd;
namespace fs = std::filesystem;

namespace {

Mesh gmsh_mesh(int n, test::Cells kind) {
  const fs::path dir = fs::temp_directory_path() / ("freerun-unstructured-mms-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / ("box" + std::to_string(static_cast<int>(kind)) + "-" + std::to_string(n) + ".msh");
  std::ofstream(file) << test::gmsh_box(n, kind, Vec3::Zero(), Vec3::Ones());
  Mesh m = read_gmsh(file.string());
  fs::remove(file);
  return m;
}

int levels() { return std::getenv("UNSTRUCTURED_MMS_LEVELS") ? std::atoi(std::getenv("UNSTRUCTURED_MMS_LEVELS")) : 3; }

struct Study {
  std::vector<double> errors, orders;
};

Study study(const std::function<Mesh(int)>& make, FaceCorrections fc, GradScheme grad = GradScheme::least_squares,
            ConvectionScheme conv = ConvectionScheme::linear_upwind) {
  Study s;
  for (int k = 0; k < levels(); ++k) {
    const Mesh m = make(4 << k);
    s.errors.push_back(test::box_mms_error(m, fc, grad, conv));
    if (k > 0) s.orders.push_back(std::log2(s.errors[k - 1] / s.errors[k]));
  }
  return s;
}

std::string text(const Study& s) {
  std::string t = "errors";
  char b[64];
  for (double e : s.errors) std::snprintf(b, sizeof b, " %.3e", e), t += b;
  t += ", orders";
  for (double o : s.orders) std::snprintf(b, sizeof b, " %.2f", o), t += b;
  return t;
}

const FaceCorrections none{}, all{true, true};

// ---- Navier-Stokes (test_util.hpp's manufactured flow, as in mms_test.cpp) on one layer of
// cells with symmetry planes front and back, one non-orthogonal corrector
test::NsErrors ns_errors(const Mesh& m, FaceCorrections fc) { return test::ns_mms_errors(m, fc, 1); }

// one layer of triangular prisms (the unit square's bricks cut by a diagonal), symmetry front and back
Mesh triangle_layer(int n) {
  const fs::path dir = fs::temp_directory_path() / ("freerun-unstructured-mms-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / ("triangles-" + std::to_string(n) + ".msh");
  std::ofstream(file) << test::gmsh_box(n, test::Cells::prism, Vec3::Zero(), Vec3(1, 1, 1.0 / n), 1);
  Mesh m = read_gmsh(file.string());
  fs::remove(file);
  for (auto& p : m.patches)
    if (p.name == "zmin" || p.name == "zmax") p.kind = PatchKind::symmetry;
  return m;
}

// one layer of bricks (n x n x 1) cut into six tetrahedra each, symmetry front and back
// (or, `symmetry` false, the velocity fixed to the manufactured one there as on the sides)
Mesh tetrahedron_slab(int n, bool symmetry = true) {
  const fs::path dir = fs::temp_directory_path() / ("freerun-unstructured-mms-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / ("tet-slab-" + std::to_string(n) + ".msh");
  std::ofstream(file) << test::gmsh_box(n, test::Cells::tet, Vec3::Zero(), Vec3(1, 1, 1.0 / n), 1);
  Mesh m = read_gmsh(file.string());
  fs::remove(file);
  for (auto& p : m.patches)
    if ((p.name == "zmin" || p.name == "zmax") && symmetry) p.kind = PatchKind::symmetry;
  return m;
}

// the split-hex cube (n^3, the central box split 2 x 2 x 2), symmetry front and back
Mesh split_hex_slab(int n) {
  Mesh m = test::split_hex_box(n);
  for (auto& p : m.patches)
    if (p.name == "zmin" || p.name == "zmax") p.kind = PatchKind::symmetry;
  return m;
}

// one layer of quadrilaterals with every interior point moved by up to `amplitude` cells in x and y
Mesh perturbed_quad_layer(int n, double amplitude) {
  BoxSpec s;
  s.nx = s.ny = n;
  s.hi = Vec3(1, 1, 1.0 / n);
  s.kinds = {PatchKind::patch, PatchKind::patch, PatchKind::patch, PatchKind::patch, PatchKind::symmetry, PatchKind::symmetry};
  return make_box_mesh(s, [=](const Vec3& p) {
    const int i = static_cast<int>(std::lround(p.x() * n)), j = static_cast<int>(std::lround(p.y() * n));
    Vec3 q = p;
    if (i > 0 && i < n && j > 0 && j < n)
      q += amplitude / n * Vec3(test::hash_unit(i, j, 0, 0), test::hash_unit(i, j, 0, 1), 0.0);
    return q;
  });
}

void check(const char* name, const std::function<Mesh(int)>& make, double min_uncorrected, double max_uncorrected) {
  const Study before = study(make, none), after = study(make, all);
  std::printf("%-34s uncorrected: %s\n%-34s corrected:   %s\n", name, text(before).c_str(), "", text(after).c_str());
  EXPECT_GE(after.orders.back(), 1.8) << name;
  // the record of what the corrections change
  EXPECT_GE(before.orders.back(), min_uncorrected) << name;
  EXPECT_LE(before.orders.back(), max_uncorrected) << name;
}
}  // namespace

TEST(UnstructuredMms, TetrahedraFromGmshConvergeAtSecondOrder) {
  check("tetrahedra", [](int n) { return gmsh_mesh(n, test::Cells::tet); }, 0.8, 1.5);
}

TEST(UnstructuredMms, PrismsAndPyramidsFromGmshConvergeAtSecondOrder) {
  check("prisms", [](int n) { return gmsh_mesh(n, test::Cells::prism); }, 0.8, 1.6);
  check("hexahedra with pyramids", [](int n) { return gmsh_mesh(n, test::Cells::hex_pyramid); }, 1.6, 2.0);
}

TEST(UnstructuredMms, PerturbedHexahedraConvergeAtSecondOrder) {
  check("perturbed hexahedra (0.2 h)", [](int n) { return test::perturbed_box(n, 0.2); }, 1.4, 1.8);
}

TEST(UnstructuredMms, SplitHexPolyhedraConvergeAtSecondOrder) {
  check("split hexahedra (2 x 2 x 2)", [](int n) { return test::split_hex_box(n); }, 2.0, 2.4);
  check("split hexahedra (1 x 2 x 1)", [](int n) { return test::split_hex_box(n, {1, 2, 1}); }, 2.1, 2.5);
}

// Not in CI (run with --gtest_also_run_disabled_tests): each correction alone, and the
// Gauss gradient and linear convection with the corrections, on every mesh type.
TEST(UnstructuredMms, DISABLED_EachCorrectionAlone) {
  const std::pair<const char*, std::function<Mesh(int)>> meshes[] = {
      {"tetrahedra", [](int n) { return gmsh_mesh(n, test::Cells::tet); }},
      {"prisms", [](int n) { return gmsh_mesh(n, test::Cells::prism); }},
      {"hexahedra with pyramids", [](int n) { return gmsh_mesh(n, test::Cells::hex_pyramid); }},
      {"perturbed hexahedra (0.2 h)", [](int n) { return test::perturbed_box(n, 0.2); }},
      {"split hexahedra (2 x 2 x 2)", [](int n) { return test::split_hex_box(n); }},
  };
  for (const auto& [name, make] : meshes) {
    std::printf("%s\n  skew only:      %s\n", name, text(study(make, {true, false})).c_str());
    std::printf("  boundary only:  %s\n", text(study(make, {false, true})).c_str());
    std::printf("  both, Gauss:    %s\n", text(study(make, all, GradScheme::gauss_linear)).c_str());
    std::printf("  both, linear:   %s\n", text(study(make, all, GradScheme::least_squares, ConvectionScheme::linear)).c_str());
    std::printf("  none, linear:   %s\n", text(study(make, none, GradScheme::least_squares, ConvectionScheme::linear)).c_str());
  }
}

// Not in CI (about a minute per mesh type): the Navier-Stokes MMS on triangles and on
// perturbed quadrilaterals, 16 / 32 (NS_MMS_N sets the first), without and with the corrections.
TEST(UnstructuredMms, DISABLED_NavierStokes) {
  const int n0 = std::getenv("NS_MMS_N") ? std::atoi(std::getenv("NS_MMS_N")) : 16;
  const std::pair<const char*, std::function<Mesh(int)>> meshes[] = {
      {"triangles", triangle_layer}, {"perturbed quadrilaterals (0.2 h)", [](int n) { return perturbed_quad_layer(n, 0.2); }}};
  for (const auto& [name, make] : meshes)
    for (const auto& [label, fc] : {std::pair{"uncorrected", none}, std::pair{"corrected", all}}) {
      const test::NsErrors a = ns_errors(make(n0), fc), b = ns_errors(make(2 * n0), fc);
      std::printf("Navier-Stokes %s %d/%d %s: U errors %.3e %.3e (order %.2f), p errors %.3e %.3e (order %.2f)\n", name, n0,
                  2 * n0, label, a.u, b.u, std::log2(a.u / b.u), a.p, b.p, std::log2(a.p / b.p));
    }
}

// The gradients of a linear field: least squares exact on every mesh; the Gauss gradient
// exact with the skewness correction's passes wherever the faces are planar (not on the
// perturbed hexahedra, whose faces are warped), and not without them.
TEST(UnstructuredMms, GradientsOfALinearFieldAreExactWithTheSkewnessCorrection) {
  const struct {
    const char* name;
    std::function<Mesh(int)> make;
    bool planar;
  } meshes[] = {
      {"tetrahedra", [](int n) { return gmsh_mesh(n, test::Cells::tet); }, true},
      {"prisms", [](int n) { return gmsh_mesh(n, test::Cells::prism); }, true},
      {"hexahedra with pyramids", [](int n) { return gmsh_mesh(n, test::Cells::hex_pyramid); }, true},
      {"perturbed hexahedra (0.2 h)", [](int n) { return test::perturbed_box(n, 0.2); }, false},
      {"split hexahedra (2 x 2 x 2)", [](int n) { return test::split_hex_box(n); }, true},
  };
  const Vec3 a(1.0, -2.0, 0.5);
  for (const auto& [name, make, planar] : meshes) {
    const Mesh m = make(4);
    double err[2][2];  // [skew][gauss, least squares]
    for (bool skew : {false, true}) {
      FvMesh fm(m, {skew, false});
      ScalarField phi("phi", m, 0.0);
      for (int c = 0; c < m.n_cells; ++c) phi.c[c] = a.dot(m.C[c]);
      for (int f = m.n_internal_faces(); f < m.n_faces(); ++f) phi.b[f - m.n_internal_faces()] = a.dot(m.Cf[f]);
      double eg = 0, el = 0;
      const auto g = fvc::grad(fm, phi, GradientSettings{GradScheme::gauss_linear, false});
      const auto l = fvc::grad(fm, phi, GradientSettings{GradScheme::least_squares, false});
      for (int c = 0; c < m.n_cells; ++c) eg = std::max(eg, (g[c] - a).norm()), el = std::max(el, (l[c] - a).norm());
      err[skew][0] = eg, err[skew][1] = el;
    }
    std::printf("%-30s max |grad - a| / |a|: Gauss %.2e, with the skewness correction %.2e; least squares %.2e\n", name,
                err[0][0] / a.norm(), err[1][0] / a.norm(), err[1][1] / a.norm());
    EXPECT_LT(err[0][1], 1e-12) << name;
    EXPECT_LT(err[1][1], 1e-12) << name;
    if (planar) {
      EXPECT_LT(err[1][0], 1e-10) << name;
    }
  }
}

// Not in CI: the wall distance and laminar Poiseuille flow on prism layers. Walls at z = 0
// and z = 1 carry the triangular faces of the gmsh prisms (the triangles extruded along the
// wall normal, as a boundary layer of prisms is), the channel 4 long, parabolic inlet,
// Re_h = 10; the same on hexahedra. Prints the wall distance's largest error and the RMS
// error of u in 1.5 <= x <= 2.5 at 4 / 8 / 16 bricks a side.
TEST(UnstructuredMms, DISABLED_PoiseuilleOnPrismLayers) {
  for (const auto kind : {test::Cells::hex, test::Cells::prism})
    for (const FaceCorrections fc : {none, all}) {
      std::string line;
      for (int n : {4, 8, 16}) {
        const fs::path dir = fs::temp_directory_path() / ("freerun-unstructured-mms-" + std::to_string(::getpid()));
        fs::create_directories(dir);
        const fs::path file = dir / "channel.msh";
        std::ofstream(file) << test::gmsh_box(n, kind, Vec3::Zero(), Vec3(4, 1, 1));
        Mesh m = read_gmsh(file.string());
        for (auto& p : m.patches) {
          if (p.name == "zmin" || p.name == "zmax") p.kind = PatchKind::wall;
          if (p.name == "ymin" || p.name == "ymax") p.kind = PatchKind::symmetry;
        }
        const auto y = wall_distance(m);
        double ey = 0;
        for (int c = 0; c < m.n_cells; ++c) ey = std::max(ey, std::abs(y[c] - std::min(m.C[c].z(), 1 - m.C[c].z())));
        FvMesh fm(m, fc);
        FlowState st;
        st.U = VectorField("U", m, Vec3(1, 0, 0));
        st.p = ScalarField("p", m, 0.0);
        for (std::size_t p = 0; p < m.patches.size(); ++p) {
          const bool out = m.patches[p].name == "xmax", sym = m.patches[p].kind == PatchKind::symmetry;
          st.U.patch_bc[p] = out ? BcKind::zero_gradient : sym ? BcKind::symmetry : BcKind::fixed_value;
          st.p.patch_bc[p] = out ? BcKind::fixed_value : sym ? BcKind::symmetry : BcKind::zero_gradient;
        }
        const int ni = m.n_internal_faces();
        for (int f = ni; f < m.n_faces(); ++f) {
          const double z = m.Cf[f].z();
          st.U.fixed[f - ni] = m.patches[fm.face_patch()[f - ni]].name == "xmin" ? Vec3(6 * z * (1 - z), 0, 0) : Vec3::Zero();
        }
        FlowSettings fs;
        fs.grad_U = fs.grad_p = GradientSettings{GradScheme::least_squares, false};
        fs.div_U = ConvectionScheme::linear_upwind;
        fs.alpha_U = 0.7, fs.alpha_p = 0.3, fs.nonorthogonal_correctors = 1;
        fs.U_solver = test::solver("pbicgstab", 1e-12, 0.01, 100);
        fs.p_solver = test::solver("pcg", 1e-12, 0.01, 500);
        LaminarModel lam(m, 0.1);
        IncompressibleFlow flow(fm, fs, lam);
        flow.initialise(st);
        for (int it = 0; it < 3000; ++it) {
          const auto r = flow.simple_iteration(st);
          if (std::max(r.U.maxCoeff(), r.p) < 1e-8) break;
        }
        double e2 = 0, v = 0;
        for (int c = 0; c < m.n_cells; ++c) {
          if (m.C[c].x() < 1.5 - 1e-9 || m.C[c].x() > 2.5 + 1e-9) continue;
          const double z = m.C[c].z(), e = st.U.c[c].x() - 6 * z * (1 - z);
          e2 += e * e * m.V[c], v += m.V[c];
        }
        char b[96];
        std::snprintf(b, sizeof b, " %d: y error %.1e, u error %.3e;", n, ey, std::sqrt(e2 / v));
        line += b;
      }
      std::printf("Poiseuille, %s, corrections %s:%s\n", kind == test::Cells::hex ? "hexahedra" : "prisms",
                  fc.skew ? "on" : "off", line.c_str());
    }
}

// ---- Diagnostics of the Navier-Stokes MMS's parts on triangles (not in CI)
namespace {
constexpr double kPi = 3.14159265358979323846;
Vec3 ns_u(const Vec3& x) { return Vec3(std::sin(kPi * x.x()) * std::cos(kPi * x.y()), -std::cos(kPi * x.x()) * std::sin(kPi * x.y()), 0.0); }
double ns_p(const Vec3& x) { return 0.25 * (std::cos(2 * kPi * x.x()) + std::cos(2 * kPi * x.y())); }
Vec3 ns_gradp(const Vec3& x) { return Vec3(-0.5 * kPi * std::sin(2 * kPi * x.x()), -0.5 * kPi * std::sin(2 * kPi * x.y()), 0.0); }

// The pressure equation alone: rAU = 1, HbyA = U_ex + grad p_ex at the cell centres, its
// linear face interpolation dotted with S, U_ex . S on the boundary; p zero gradient.
void pressure_alone(const Mesh& m, FaceCorrections fc, double* ep, double* eu, double* ephi) {
  FvMesh fm(m, fc);
  const int ni = m.n_internal_faces();
  ScalarField p("p", m, 0.0);
  for (std::size_t k = 0; k < m.patches.size(); ++k)
    p.patch_bc[k] = m.patches[k].kind == PatchKind::symmetry ? BcKind::symmetry : BcKind::zero_gradient;
  std::vector<Vec3> HbyA(m.n_cells);
  for (int c = 0; c < m.n_cells; ++c) HbyA[c] = ns_u(m.C[c]) + ns_gradp(m.C[c]);
  std::vector<double> phiH(m.n_faces()), one(m.n_faces(), 1.0);
  for (int f = 0; f < ni; ++f) {
    const double w = m.weight[f];
    Vec3 h = w * HbyA[m.owner[f]] + (1 - w) * HbyA[m.neighbour[f]];
    if (std::getenv("HBYA_AT_FACE")) h = ns_u(m.Cf[f]) + ns_gradp(m.Cf[f]);
    phiH[f] = h.dot(m.Sf[f]);
  }
  for (int f = ni; f < m.n_faces(); ++f) phiH[f] = ns_u(m.Cf[f]).dot(m.Sf[f]);
  auto lin = make_linear_solver(test::solver("pcg", 1e-14, 0, 2000));
  std::vector<double> flux;
  const auto divH = fvc::div(m, phiH);
  const GradientSettings gs{std::getenv("PGAUSS") ? GradScheme::gauss_linear : GradScheme::least_squares, false};
  for (int it = 0; it < 60; ++it) {
    update_boundary(m, fm.face_patch(), p, phiH);
    const auto g = fvc::grad(fm, p, gs);
    FvMatrix<double> eq = fvm::laplacian(fm, one, p, g, true);
    for (int c = 0; c < m.n_cells; ++c) eq.source[c] += divH[c];
    eq.diag[0] += eq.diag[0];
    FvMatrix<double> neg = -eq;
    neg.solve(fm, p.c, *lin);
    update_boundary(m, fm.face_patch(), p, phiH);
    flux = laplacian_flux(fm, one, p, g, true);
  }
  update_boundary(m, fm.face_patch(), p, phiH);
  const auto g = fvc::grad(fm, p, gs);
  double pm = 0, pem = 0, vol = 0;
  for (int c = 0; c < m.n_cells; ++c) pm += p.c[c] * m.V[c], pem += ns_p(m.C[c]) * m.V[c], vol += m.V[c];
  double e2p = 0, e2u = 0, e2f = 0, af = 0;
  for (int c = 0; c < m.n_cells; ++c) {
    const double e = p.c[c] - pm / vol - ns_p(m.C[c]) + pem / vol;
    e2p += e * e * m.V[c];
    e2u += (HbyA[c] - g[c] - ns_u(m.C[c])).squaredNorm() * m.V[c];
  }
  for (int f = 0; f < ni; ++f) {
    const double e = (phiH[f] - flux[f] - ns_u(m.Cf[f]).dot(m.Sf[f])) / m.magSf[f];
    e2f += e * e * m.magSf[f], af += m.magSf[f];
  }
  *ep = std::sqrt(e2p / vol), *eu = std::sqrt(e2u / vol), *ephi = std::sqrt(e2f / af);
}

// The momentum equation alone: the exact face fluxes and the exact pressure gradient.
double momentum_alone(const Mesh& m, FaceCorrections fc) {
  FvMesh fm(m, fc);
  const int ni = m.n_internal_faces();
  VectorField U("U", m, Vec3::Zero());
  for (std::size_t k = 0; k < m.patches.size(); ++k)
    U.patch_bc[k] = m.patches[k].kind == PatchKind::symmetry ? BcKind::symmetry : BcKind::fixed_value;
  for (int f = ni; f < m.n_faces(); ++f) U.fixed[f - ni] = ns_u(m.Cf[f]);
  std::vector<double> phi(m.n_faces()), nu(m.n_faces(), 0.05);
  for (int f = 0; f < m.n_faces(); ++f) phi[f] = ns_u(m.Cf[f]).dot(m.Sf[f]);
  test::NsMmsForcing forcing;
  forcing.nu = 0.05;
  std::vector<Vec3> su(m.n_cells, Vec3::Zero());
  std::vector<double> sp(m.n_cells, 0.0);
  FlowState st;
  forcing.add(m, st, su, sp);
  auto lin = make_linear_solver(test::solver("pbicgstab", 1e-14, 0, 1000));
  const GradientSettings gs{GradScheme::least_squares, false};
  for (int it = 0; it < 100; ++it) {
    update_boundary(m, fm.face_patch(), U, phi);
    const auto g = fvc::grad(fm, U, gs);
    FvMatrix<Vec3> eq = fvm::div(fm, phi, U, ConvectionScheme::linear_upwind, g) - fvm::laplacian(fm, nu, U, g, true);
    for (int c = 0; c < m.n_cells; ++c) eq.source[c] += (su[c] - ns_gradp(m.C[c])) * m.V[c];
    if (eq.solve(fm, U.c, *lin).initial_residual < 1e-12) break;
  }
  double e2 = 0, vol = 0;
  for (int c = 0; c < m.n_cells; ++c) e2 += (U.c[c] - ns_u(m.C[c])).squaredNorm() * m.V[c], vol += m.V[c];
  return std::sqrt(e2 / vol);
}
}  // namespace

TEST(UnstructuredMms, DISABLED_NavierStokesParts) {
  for (const auto& [label, fc] : {std::pair{"uncorrected", none}, std::pair{"corrected", all}}) {
    for (int n : {8, 16, 32}) {
      const Mesh m = triangle_layer(n);
      double ep, eu, ef;
      pressure_alone(m, fc, &ep, &eu, &ef);
      std::printf("triangles %s n %d: pressure alone p %.3e U %.3e flux %.3e; momentum alone U %.3e\n", label, n, ep, eu, ef,
                  momentum_alone(m, fc));
    }
  }
}

namespace {
// The coupled solve of test::ns_mms_errors, its errors split into the cells within two
// cell sizes of the boundary and the rest.
void ns_split(const Mesh& m, FaceCorrections fc, int n) {
  FvMesh fm(m, fc);
  FlowState s;
  s.U = VectorField("U", m, Vec3::Zero());
  s.p = ScalarField("p", m, 0.0);
  const int ni = m.n_internal_faces();
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    const bool sym = m.patches[p].kind == PatchKind::symmetry;
    s.U.patch_bc[p] = sym ? BcKind::symmetry : BcKind::fixed_value;
    s.p.patch_bc[p] = sym ? BcKind::symmetry : BcKind::zero_gradient;
  }
  for (int f = ni; f < m.n_faces(); ++f) s.U.fixed[f - ni] = ns_u(m.Cf[f]);
  FlowSettings fs;
  const bool gauss = std::getenv("PGAUSS") != nullptr;
  fs.grad_U = GradientSettings{GradScheme::least_squares, false};
  fs.grad_p = GradientSettings{gauss ? GradScheme::gauss_linear : GradScheme::least_squares, false};
  fs.div_U = ConvectionScheme::linear_upwind;
  fs.alpha_U = 0.7, fs.alpha_p = 0.3, fs.nonorthogonal_correctors = 1;
  fs.include_transpose_stress = !std::getenv("NO_TRANSPOSE");
  fs.U_solver = test::solver("pbicgstab", 1e-14, 0.01, 200);
  fs.p_solver = test::solver("pcg", 1e-14, 0.01, 500);
  LaminarModel lam(m, 0.05);
  IncompressibleFlow flow(fm, fs, lam);
  test::NsMmsForcing forcing;
  forcing.nu = 0.05;
  flow.add_source(&forcing);
  if (std::getenv("START_EXACT")) {
    for (int c = 0; c < m.n_cells; ++c) s.U.c[c] = ns_u(m.C[c]), s.p.c[c] = ns_p(m.C[c]);
    s.phi.assign(m.n_faces(), 0.0);
    for (int f = 0; f < m.n_faces(); ++f) s.phi[f] = ns_u(m.Cf[f]).dot(m.Sf[f]);
  }
  flow.initialise(s);
  int it = 0;
  for (; it < 3000; ++it) {
    const auto r = flow.simple_iteration(s);
    if (std::max(r.U.maxCoeff(), r.p) < 1e-8) break;
  }
  double pm = 0, pem = 0, vol = 0;
  for (int c = 0; c < m.n_cells; ++c) pm += s.p.c[c] * m.V[c], pem += ns_p(m.C[c]) * m.V[c], vol += m.V[c];
  double eu[2] = {0, 0}, ep[2] = {0, 0}, v[2] = {0, 0}, umax = 0, pmax = 0;
  Vec3 xu, xp;
  for (int c = 0; c < m.n_cells; ++c) {
    const Vec3 x = m.C[c];
    const int band = std::min({x.x(), x.y(), 1 - x.x(), 1 - x.y()}) < 2.0 / n ? 1 : 0;
    const double e = (s.U.c[c] - ns_u(x)).norm(), q = std::abs(s.p.c[c] - pm / vol - ns_p(x) + pem / vol);
    eu[band] += e * e * m.V[c], ep[band] += q * q * m.V[c], v[band] += m.V[c];
    if (e > umax) umax = e, xu = x;
    if (q > pmax) pmax = q, xp = x;
  }
  double jump = 0, nj = 0;
  for (int f = 0; f < ni; ++f) {
    if (std::abs(m.Sf[f].z()) > 0.5 * m.magSf[f]) continue;
    const int P = m.owner[f], N = m.neighbour[f];
    const double eP = s.p.c[P] - ns_p(m.C[P]), eN = s.p.c[N] - ns_p(m.C[N]);
    jump += (eP - eN) * (eP - eN), nj += 1;
  }
  std::printf("   p error jump across faces (rms) %.3e\n", std::sqrt(jump / nj));
  std::printf("n %d (%d it): U rms interior %.3e band %.3e max %.3e at (%.3f %.3f); p rms interior %.3e band %.3e max %.3e at (%.3f %.3f)\n",
              n, it, std::sqrt(eu[0] / v[0]), std::sqrt(eu[1] / v[1]), umax, xu.x(), xu.y(), std::sqrt(ep[0] / v[0]),
              std::sqrt(ep[1] / v[1]), pmax, xp.x(), xp.y());
}
}  // namespace

TEST(UnstructuredMms, DISABLED_NavierStokesWhere) {
  const std::string mesh = std::getenv("NS_MESH") ? std::getenv("NS_MESH") : "triangles";
  for (int n : {8, 16, 32}) {
    const Mesh m = mesh == "triangles" ? triangle_layer(n) : mesh == "quads" ? perturbed_quad_layer(n, 0.2) : test::square_mesh(n, n, 0.0);
    ns_split(m, all, n);
  }
}

namespace {
struct NsStudy {
  std::vector<double> u, p;
};
NsStudy ns_study(const std::function<Mesh(int)>& make, const std::vector<int>& ns, FaceCorrections fc, GradScheme grad_p) {
  NsStudy s;
  for (int n : ns) {
    const test::NsErrors e = test::ns_mms_errors(make(n), fc, 1, grad_p);
    s.u.push_back(e.u), s.p.push_back(e.p);
  }
  return s;
}
std::string ns_text(const NsStudy& s) {
  std::string t = "U";
  char b[64];
  for (double e : s.u) std::snprintf(b, sizeof b, " %.3e", e), t += b;
  t += " (orders";
  for (std::size_t k = 1; k < s.u.size(); ++k) std::snprintf(b, sizeof b, " %.2f", std::log2(s.u[k - 1] / s.u[k])), t += b;
  t += "), p";
  for (double e : s.p) std::snprintf(b, sizeof b, " %.3e", e), t += b;
  t += " (orders";
  for (std::size_t k = 1; k < s.p.size(); ++k) std::snprintf(b, sizeof b, " %.2f", std::log2(s.p[k - 1] / s.p[k])), t += b;
  return t + ")";
}
}  // namespace

// Not in CI: the level study of the Navier-Stokes MMS on the unstructured cells, least
// squares and Gauss pressure gradients, with the face corrections.
TEST(UnstructuredMms, DISABLED_NavierStokesLevels) {
  const struct {
    const char* name;
    std::function<Mesh(int)> make;
    std::vector<int> ns;
  } meshes[] = {{"triangular prisms", triangle_layer, {8, 16, 32}},
                {"tetrahedra", [](int n) { return tetrahedron_slab(n); }, {8, 16, 32}},
                {"tetrahedra, U fixed front and back", [](int n) { return tetrahedron_slab(n, false); }, {8, 16, 32}},
                {"split hexahedra", split_hex_slab, {4, 8, 16}},
                {"perturbed quadrilaterals (0.2 h)", [](int n) { return perturbed_quad_layer(n, 0.2); }, {8, 16, 32}}};
  const char* only = std::getenv("NS_ONLY");
  for (const auto& [name, make, ns] : meshes) {
    if (only && std::string(name).find(only) == std::string::npos) continue;
    for (const auto g : {GradScheme::gauss_linear, GradScheme::least_squares}) {
      if (g == GradScheme::least_squares && std::getenv("NS_GAUSS_ONLY")) continue;
      std::printf("%-34s %-14s %s\n", name, g == GradScheme::gauss_linear ? "Gauss p" : "least-squares p",
                  ns_text(ns_study(make, ns, all, g)).c_str());
      std::fflush(stdout);
    }
  }
}

// A zero normal gradient on a boundary face where the cell centre is off the face normal:
// with the boundary non-orthogonal correction the least-squares gradient (and the Gauss
// gradient's passes) take the face value extrapolated along the face, exact for a linear
// field whose gradient lies along the face; phi_P as the face value is not.
TEST(UnstructuredMms, ZeroGradientBoundariesKeepTheGradientOfALinearFieldExact) {
  const Vec3 a(1.0, -2.0, 0.0);  // tangent to zmin and zmax
  const Mesh m = gmsh_mesh(4, test::Cells::tet);
  double err[2][2];  // [corrected][least squares, Gauss]
  for (bool corrected : {false, true}) {
    FvMesh fm(m, {corrected, corrected});
    ScalarField phi("phi", m, 0.0);
    const int ni = m.n_internal_faces();
    for (std::size_t p = 0; p < m.patches.size(); ++p)
      phi.patch_bc[p] = m.patches[p].name == "zmin" || m.patches[p].name == "zmax" ? BcKind::zero_gradient : BcKind::fixed_value;
    for (int c = 0; c < m.n_cells; ++c) phi.c[c] = a.dot(m.C[c]);
    for (int f = ni; f < m.n_faces(); ++f) phi.fixed[f - ni] = a.dot(m.Cf[f]);
    update_boundary(m, fm.face_patch(), phi, {});
    int k = 0;
    for (const auto scheme : {GradScheme::least_squares, GradScheme::gauss_linear}) {
      const auto g = fvc::grad(fm, phi, GradientSettings{scheme, false});
      double e = 0;
      for (int c = 0; c < m.n_cells; ++c) e = std::max(e, (g[c] - a).norm() / a.norm());
      err[corrected][k++] = e;
    }
  }
  std::printf("linear field, zero gradient on zmin/zmax (tetrahedra): max |grad - a| / |a| least squares %.2e -> %.2e, "
              "Gauss %.2e -> %.2e\n", err[0][0], err[1][0], err[0][1], err[1][1]);
  EXPECT_GT(err[0][0], 1e-3);
  EXPECT_LT(err[1][0], 1e-12);
  EXPECT_LT(err[1][1], 1e-10);
}

// The Navier-Stokes MMS on triangular prisms and tetrahedra (one layer of cells), 8 / 16,
// with the face corrections and the Gauss pressure gradient: second order in U on the
// triangular prisms (symmetry front and back) and on the tetrahedra with U fixed front and
// back; the pressure's orders, which miss, are asserted in a band about their measured
// values, so that a change shows (docs/validation/unstructured-mms.md). The tetrahedra with
// symmetry planes (U 1.29, p 0.97 at 8 / 16; every cell of the slab touches a symmetry
// plane, whose gradient passes make it slow) are in the level study DISABLED_NavierStokesLevels.
TEST(UnstructuredMms, NavierStokesOnTrianglesAndTetrahedraWithTheGaussPressureGradient) {
  const struct {
    const char* name;
    std::function<Mesh(int)> make;
    double min_u, max_u, min_p, max_p;
  } cases[] = {{"triangular prisms", triangle_layer, 1.8, 2.4, 1.1, 1.6},
               {"tetrahedra, U fixed front and back", [](int n) { return tetrahedron_slab(n, false); }, 1.8, 2.4, 0.7, 1.2}};
  for (const auto& c : cases) {
    const NsStudy s = ns_study(c.make, {8, 16}, all, GradScheme::gauss_linear);
    std::printf("Navier-Stokes %s, Gauss p: %s\n", c.name, ns_text(s).c_str());
    const double ou = std::log2(s.u[0] / s.u[1]), op = std::log2(s.p[0] / s.p[1]);
    EXPECT_GE(ou, c.min_u) << c.name;
    EXPECT_LE(ou, c.max_u) << c.name;
    EXPECT_GE(op, c.min_p) << c.name;
    EXPECT_LE(op, c.max_p) << c.name;
  }
}

// The Gauss gradient with the face corrections is the fixed point of its passes: the Gauss
// sum of the face values corrected with the returned gradient itself (phi_f' + grad_f' .
// (x_f - x_f') on internal faces, phi_P + grad_P . d_t on zero-gradient boundary faces) gives
// the returned gradient back, to 1e-10 of its largest value, for a field that is not linear
// (so that the corrections do not vanish) on tetrahedra and split hexahedra with zero
// gradient on two sides. The passes take each cell's own terms implicitly (with them
// explicit, the layer cells of a snappyHexMesh mesh hold the change at 1e-5 after 30 passes).
TEST(UnstructuredMms, GaussGradientWithTheCorrectionsIsTheFixedPointOfItsPasses) {
  const struct {
    const char* name;
    std::function<Mesh()> make;
  } meshes[] = {
      {"tetrahedra", [] { return gmsh_mesh(4, test::Cells::tet); }},
      {"split hexahedra (2 x 2 x 2)", [] { return test::split_hex_box(4); }},
  };
  for (const auto& [name, make] : meshes) {
    const Mesh m = make();
    const int ni = m.n_internal_faces();
    FvMesh fm(m, {true, true});
    ScalarField phi("phi", m, 0.0);
    for (std::size_t p = 0; p < m.patches.size(); ++p)
      phi.patch_bc[p] = p < 2 ? BcKind::zero_gradient : BcKind::fixed_value;
    const auto field = [](const Vec3& x) { return std::sin(3 * x.x()) * std::cos(2 * x.y()) + x.z() * x.z(); };
    for (int c = 0; c < m.n_cells; ++c) phi.c[c] = field(m.C[c]);
    for (int f = ni; f < m.n_faces(); ++f) phi.fixed[f - ni] = field(m.Cf[f]);
    update_boundary(m, fm.face_patch(), phi, {});
    const auto g = fvc::grad(fm, phi, GradientSettings{GradScheme::gauss_linear, false});
    std::vector<Vec3> again(m.n_cells, Vec3::Zero());
    for (int f = 0; f < m.n_faces(); ++f) {
      const int P = m.owner[f];
      double v;
      if (f < ni) {
        const int N = m.neighbour[f];
        const double w = m.weight[f];
        v = w * phi.c[P] + (1 - w) * phi.c[N] + (w * g[P] + (1 - w) * g[N]).dot(fm.skew_vector()[f]);
        again[N] -= v * m.Sf[f];
      } else {
        const int k = f - ni;
        v = phi.b[k];
        if (phi.patch_bc[fm.face_patch()[k]] == BcKind::zero_gradient) {
          const Vec3 n = m.Sf[f] / m.magSf[f], d = m.Cf[f] - m.C[P];
          v += g[P].dot(d - n * n.dot(d));
        }
      }
      again[P] += v * m.Sf[f];
    }
    double err = 0, size = 0;
    for (int c = 0; c < m.n_cells; ++c) {
      err = std::max(err, (again[c] / m.V[c] - g[c]).norm());
      size = std::max(size, g[c].norm());
    }
    std::printf("%-30s Gauss gradient with the corrections: |G(grad) - grad| / max |grad| = %.2e\n", name, err / size);
    EXPECT_LT(err, 1e-10 * size) << name;
  }
}

// fvc::CachedGradient answers a call on an unchanged field from its store, the same numbers
// as fvc::grad, and computes again when a cell value, a boundary value or the settings change.
TEST(UnstructuredMms, CachedGradientIsTheGradientOfTheFieldItIsGiven) {
  const Mesh m = test::split_hex_box(4);
  FvMesh fm(m, {true, true});
  VectorField u("U", m, Vec3::Zero());
  for (int c = 0; c < m.n_cells; ++c) u.c[c] = Vec3(std::sin(m.C[c].x()), m.C[c].y() * m.C[c].z(), 1.0);
  update_boundary(m, fm.face_patch(), u, {});
  const GradientSettings gauss{GradScheme::gauss_linear, true}, lsq{GradScheme::least_squares, false};
  fvc::CachedGradient<Vec3> cached;
  const auto same = [&](const GradientSettings& s) {
    const auto a = cached(fm, u, s), b = fvc::grad(fm, u, s);
    for (int c = 0; c < m.n_cells; ++c)
      if (a[c] != b[c]) return false;
    return true;
  };
  EXPECT_TRUE(same(gauss));
  EXPECT_TRUE(same(gauss));
  EXPECT_EQ(cached.misses(), 1);
  EXPECT_EQ(cached.hits(), 1);
  EXPECT_TRUE(same(lsq));  // other settings
  EXPECT_EQ(cached.misses(), 2);
  u.c[7].x() += 0.5;  // a cell value
  EXPECT_TRUE(same(lsq));
  u.b[3].y() -= 0.25;  // a boundary value
  EXPECT_TRUE(same(lsq));
  EXPECT_EQ(cached.misses(), 4);
  EXPECT_EQ(cached.hits(), 1);
}
