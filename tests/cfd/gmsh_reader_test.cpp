// The gmsh .msh 4.1 ASCII reader (cfd/mesh/mesh_io.hpp) on meshes written here in gmsh's own
// layout ($MeshFormat, $PhysicalNames, $Entities, $Nodes, $Elements with entity blocks):
// a box cut into hexahedra, prisms (two per brick), tetrahedra (the Kuhn split, six per
// brick, conforming) and a mix of hexahedra with bricks of six pyramids about a centre node.
//  - Every mesh is valid (check_mesh: closed, outward faces, owner < neighbour), its
//    volume is the box's and every named patch has the area of its side of the box.
//  - A polyMesh written from it and read back is identical.
//  - A manufactured convection-diffusion solution converges at the designed second order
//    on the hexahedra read from gmsh (observed 1.95) and at first order only on the
//    tetrahedra (observed 1.0): on skewed cells the discretisation loses its second order
//    without the face corrections, which are off by default (pure diffusion gives 0.9).
//    With them (schemes/skew_correction, schemes/boundary_nonorthogonal_correction) the
//    tetrahedra converge at second order: tests/cfd/unstructured_mms_test.cpp.
//  - A case with "kind": "gmsh" takes the patch kinds from its boundary conditions
//    (a .msh file has none), and a no_slip_wall on a patch that is not a wall is an error.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

#include "cfd/drivers/cfd_case.hpp"
#include "cfd/numerics/fv_operators.hpp"
#include "cfd/mesh/mesh_io.hpp"
#include "test_util.hpp"
#include "unstructured_meshes.hpp"

using namespace freerun;
using namespace freerun::cfd;
namespace fs = std::filesystem;

namespace {
using test::Cells;
using test::gmsh_box;
using test::side_names;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("freerun-gmsh-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

double patch_area(const Mesh& m, const std::string& name) {
  const Patch& p = m.patches[m.find_patch(name)];
  double a = 0;
  for (int f = p.start; f < p.start + p.size; ++f) a += m.magSf[f];
  return a;
}
}  // namespace

TEST(Gmsh, EveryCellTypeReadsAsAValidMeshWithTheBoxVolumeAndSides) {
  const Vec3 lo(0.1, -0.2, 0.0), hi(1.1, 0.3, 0.25);
  const struct {
    Cells kind;
    const char* name;
    int cells_per_brick_x2;  // cells per brick, times 2 (the mix has 1 and 6)
  } cases[] = {{Cells::hex, "hex", 2}, {Cells::prism, "prism", 4}, {Cells::tet, "tet", 12}, {Cells::hex_pyramid, "hex_pyramid", 7}};
  for (const auto& c : cases) {
    const int n = 4;
    const fs::path file = write(std::string(c.name) + ".msh", gmsh_box(n, c.kind, lo, hi));
    Mesh m = read_gmsh(file.string());  // validates
    EXPECT_EQ(m.n_cells, c.cells_per_brick_x2 * n * n * n / 2) << c.name;
    EXPECT_NEAR(m.total_volume(), 1.0 * 0.5 * 0.25, 1e-12) << c.name;
    const double area[6] = {0.125, 0.125, 0.25, 0.25, 0.5, 0.5};
    for (int s = 0; s < 6; ++s) {
      ASSERT_GE(m.find_patch(side_names[s]), 0) << c.name << " " << side_names[s];
      EXPECT_NEAR(patch_area(m, side_names[s]), area[s], 1e-12) << c.name << " " << side_names[s];
    }
    EXPECT_EQ(m.patches.size(), 6u) << c.name;  // one patch per physical group, not per element
    // round trip through a polyMesh
    const fs::path pm = file.parent_path() / (std::string(c.name) + "-polyMesh");
    write_polymesh(m, pm.string());
    const Mesh r = read_polymesh(pm.string());
    EXPECT_EQ(r.face_points, m.face_points) << c.name;
    EXPECT_EQ(r.owner, m.owner) << c.name;
    EXPECT_EQ(r.neighbour, m.neighbour) << c.name;
  }
}

TEST(Gmsh, ManufacturedSolutionOrderOnHexahedraAndTetrahedra) {
  // n = 4, 8, 16 bricks a side; the order between the two finer levels
  auto orders = [](Cells kind, const char* name) {
    double e[3];
    for (int k = 0; k < 3; ++k) {
      const int n = 4 << k;
      const fs::path file = write("mms-" + std::string(name) + std::to_string(n) + ".msh", gmsh_box(n, kind, Vec3::Zero(), Vec3::Ones()));
      e[k] = test::box_mms_error(read_gmsh(file.string()));
    }
    const double p1 = std::log(e[0] / e[1]) / std::log(2.0), p2 = std::log(e[1] / e[2]) / std::log(2.0);
    std::printf("%s, 4 / 8 / 16 bricks a side: RMS error %.3e / %.3e / %.3e, observed order %.2f then %.2f\n", name, e[0], e[1],
                e[2], p1, p2);
    return p2;
  };
  EXPECT_GT(orders(Cells::hex, "hexahedra"), 1.8);
  orders(Cells::hex_pyramid, "hexahedra with pyramids");  // printed for cfd/README.md
  orders(Cells::prism, "prisms");
  // first order only without the face corrections (off here, as by default): the boundary
  // faces' diffusive flux misses the part of the gradient along the face, where the cell
  // centre is off the face normal (unstructured_mms_test.cpp, docs/validation/unstructured-mms.md)
  const double tet = orders(Cells::tet, "tetrahedra");
  EXPECT_GT(tet, 0.85);
  EXPECT_LT(tet, 1.5);
}

TEST(Gmsh, CasePatchKindsComeFromTheBoundaryConditions) {
  const fs::path msh = write("case.msh", gmsh_box(3, Cells::hex, Vec3::Zero(), Vec3::Ones()));
  nlohmann::json j = nlohmann::json::parse(std::ifstream(std::string(FREERUN_SOURCE_DIR) + "/results/suboff-resistance/cases/wallres-medium-5.92kn.json"));
  j["mesh"] = {{"kind", "gmsh"}, {"path", msh.string()}};
  j["boundaries"] = {{"xmin", {{"type", "velocity_inlet"}}}, {"xmax", {{"type", "pressure_outlet"}}},
                     {"ymin", {{"type", "no_slip_wall"}}},   {"ymax", {{"type", "slip"}}},
                     {"zmin", {{"type", "symmetry"}}},       {"zmax", {{"type", "symmetry"}}}};
  j["forces"]["patches"] = {"ymin"};
  const fs::path file = write("case.json", j.dump(2));
  const CfdCase c = read_cfd_case(file.string());
  const Mesh m = load_case_mesh(c);
  EXPECT_EQ(m.patches[m.find_patch("ymin")].kind, PatchKind::wall);
  EXPECT_EQ(m.patches[m.find_patch("ymax")].kind, PatchKind::symmetry);
  EXPECT_EQ(m.patches[m.find_patch("xmin")].kind, PatchKind::patch);
  EXPECT_NO_THROW(check_case_against_mesh(c, m));
  // a polyMesh keeps its own kinds: a wall condition on a plain patch is an error
  Mesh plain = m;
  plain.patches[plain.find_patch("ymin")].kind = PatchKind::patch;
  try {
    check_case_against_mesh(c, plain);
    ADD_FAILURE() << "no error for no_slip_wall on a plain patch";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/boundaries/ymin/type"), std::string::npos) << e.what();
  }
}
