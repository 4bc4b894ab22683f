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
