// Order of accuracy on unstructured cells (issue 23): steady convection-diffusion with a
// manufactured solution (test_util.hpp's driver; phi = sin(pi x) sin(pi y) sin(pi z) + x y z,
// u = (1, 0.5, 0.25), Gamma = 0.1, phi fixed on the boundary, linear-upwind convection,
// least-squares gradients, over-relaxed non-orthogonal correction) on
//  - tetrahedra, prisms and hexahedra with pyramids read from gmsh files,
//  - randomly perturbed hexahedra (every interior point moved by up to 0.2 cell sizes per
//    coordinate, no smoothness between levels),
//  - split-hex polyhedra as snappyHexMesh's refinement makes them (unstructured_meshes.hpp),
// at 4 / 8 / 16 bricks a side (UNSTRUCTURED_MMS_LEVELS=4 runs 4 / 8 / 16 / 32), without and
// with the face corrections (fv_operators.hpp: skewness correction, boundary non-orthogonal
// correction). Without them tetrahedra and prisms converge at first order; with them every
// cell type at second order (observed order >= 1.8 between the two finest levels, asserted).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

#include "cfd/mesh/mesh_io.hpp"
#include "test_util.hpp"
#include "unstructured_meshes.hpp"

using namespace freerun::cfd;
namespace fs = std::filesystem;

namespace {
constexpr double pi = 3.14159265358979323846;

double mms_error(const Mesh& m, FaceCorrections fc, GradScheme grad = GradScheme::least_squares,
                 ConvectionScheme conv = ConvectionScheme::linear_upwind) {
  const Vec3 u(1.0, 0.5, 0.25);
  const double G = 0.1;
  auto exact = [](const Vec3& x) {
    return std::sin(pi * x.x()) * std::sin(pi * x.y()) * std::sin(pi * x.z()) + x.x() * x.y() * x.z();
  };
  auto source = [&](const Vec3& x) {
    const double sx = std::sin(pi * x.x()), sy = std::sin(pi * x.y()), sz = std::sin(pi * x.z());
    const double cx = std::cos(pi * x.x()), cy = std::cos(pi * x.y()), cz = std::cos(pi * x.z());
    const Vec3 g(pi * cx * sy * sz + x.y() * x.z(), pi * sx * cy * sz + x.x() * x.z(), pi * sx * sy * cz + x.x() * x.y());
    return u.dot(g) + G * 3 * pi * pi * sx * sy * sz;
  };
  return test::scalar_mms_error(m, u, G, exact, source, conv, 200, 1e-11, 1000, fc, grad);
}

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
    s.errors.push_back(mms_error(m, fc, grad, conv));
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
  check("hexahedra with pyramids", [](int n) { return gmsh_mesh(n, test::Cells::hex_pyramid); }, 1.0, 2.5);
}

TEST(UnstructuredMms, PerturbedHexahedraConvergeAtSecondOrder) {
  check("perturbed hexahedra (0.2 h)", [](int n) { return test::perturbed_box(n, 0.2); }, 0.5, 2.5);
}

TEST(UnstructuredMms, SplitHexPolyhedraConvergeAtSecondOrder) {
  check("split hexahedra (2 x 2 x 2)", [](int n) { return test::split_hex_box(n); }, 0.5, 2.5);
  check("split hexahedra (1 x 2 x 1)", [](int n) { return test::split_hex_box(n, {1, 2, 1}); }, 0.5, 2.5);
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
