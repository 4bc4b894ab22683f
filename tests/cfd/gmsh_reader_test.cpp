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
//    (no skewness correction; pure diffusion gives 0.9). The test asserts both, so that
//    a skewness correction, when it comes, has to change it.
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

using namespace freerun;
using namespace freerun::cfd;
namespace fs = std::filesystem;

namespace {
enum class Cells { hex, prism, tet, hex_pyramid };
const std::array<const char*, 6> side_names = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};

// A box lo..hi of n x n x n bricks as a gmsh 4.1 ASCII file. Surface elements are the cell
// faces on the box's sides (the element's nodes on that side), in physical groups named
// by side_names.
std::string gmsh_box(int n, Cells kind, const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> nodes;
  std::map<std::array<int, 3>, long> grid;  // (i, j, k) -> node tag
  auto node = [&](const Vec3& p) {
    nodes.push_back(p);
    return static_cast<long>(nodes.size());
  };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        grid[{i, j, k}] = node(lo + Vec3(i, j, k).cwiseProduct(hi - lo) / n);
  std::map<int, std::vector<std::vector<long>>> vol;  // gmsh type -> elements
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        // brick corners in gmsh's hexahedron order: 0-3 at z-, counter-clockwise from +z
        const std::array<long, 8> h = {grid[{i, j, k}],         grid[{i + 1, j, k}],     grid[{i + 1, j + 1, k}],
                                       grid[{i, j + 1, k}],     grid[{i, j, k + 1}],     grid[{i + 1, j, k + 1}],
                                       grid[{i + 1, j + 1, k + 1}], grid[{i, j + 1, k + 1}]};
        const bool pyramids = kind == Cells::hex_pyramid && (i + j + k) % 2 == 1;
        if (kind == Cells::hex || (kind == Cells::hex_pyramid && !pyramids)) {
          vol[5].push_back({h.begin(), h.end()});
        } else if (kind == Cells::prism) {  // split by the vertical plane through edge 0-4 and 2-6
          vol[6].push_back({h[0], h[1], h[2], h[4], h[5], h[6]});
          vol[6].push_back({h[0], h[2], h[3], h[4], h[6], h[7]});
        } else if (kind == Cells::tet) {  // Kuhn: the six paths from corner 0 to corner 6
          const int paths[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
          for (const auto& t : paths) {
            std::vector<long> e = {h[t[0]], h[t[1]], h[t[2]], h[t[3]]};
            // gmsh's positive orientation: (1 - 0) x (2 - 0) . (3 - 0) > 0
            const Vec3 a = nodes[e[1] - 1] - nodes[e[0] - 1], b = nodes[e[2] - 1] - nodes[e[0] - 1],
                       c = nodes[e[3] - 1] - nodes[e[0] - 1];
            if (a.cross(b).dot(c) < 0) std::swap(e[1], e[2]);
            vol[4].push_back(e);
          }
        } else {  // six pyramids on the brick's faces, apex at its centre
          const long apex = node(lo + (Vec3(i, j, k) + Vec3::Constant(0.5)).cwiseProduct(hi - lo) / n);
          const int bases[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};
          for (const auto& q : bases) {
            std::vector<long> e = {h[q[0]], h[q[1]], h[q[2]], h[q[3]], apex};
            // gmsh's orientation: the apex on the side of (1 - 0) x (3 - 0)
            const Vec3 b0 = nodes[e[0] - 1];
            if ((nodes[e[1] - 1] - b0).cross(nodes[e[3] - 1] - b0).dot(nodes[apex - 1] - b0) < 0) std::swap(e[1], e[3]);
            vol[7].push_back(e);
          }
        }
      }
  // boundary faces: the element's nodes on each side
  std::map<int, std::map<int, std::vector<std::vector<long>>>> surf;  // side -> type -> elements
  for (const auto& [type, els] : vol)
    for (const auto& e : els)
      for (int side = 0; side < 6; ++side) {
        const int ax = side / 2;
        const double v = side % 2 ? hi[ax] : lo[ax];
        std::vector<long> on;
        for (long t : e)
          if (std::abs(nodes[t - 1][ax] - v) < 1e-12) on.push_back(t);
        if (on.size() < 3) continue;
        if (on.size() == 4) {  // order the quad around its centre
          Vec3 c = Vec3::Zero();
          for (long t : on) c += nodes[t - 1] / 4;
          const int u = (ax + 1) % 3, w = (ax + 2) % 3;
          std::sort(on.begin(), on.end(), [&](long a, long b) {
            return std::atan2(nodes[a - 1][w] - c[w], nodes[a - 1][u] - c[u]) <
                   std::atan2(nodes[b - 1][w] - c[w], nodes[b - 1][u] - c[u]);
          });
        }
        surf[side][on.size() == 3 ? 2 : 3].push_back(on);
      }
  std::ostringstream o;
  o.precision(17);
  o << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n7\n";
  for (int s = 0; s < 6; ++s) o << "2 " << s + 1 << " \"" << side_names[s] << "\"\n";
  o << "3 7 \"fluid\"\n$EndPhysicalNames\n$Entities\n0 0 6 1\n";
  for (int s = 0; s < 6; ++s) o << s + 1 << " 0 0 0 1 1 1 1 " << s + 1 << " 0\n";
  o << "1 0 0 0 1 1 1 1 7 6 1 2 3 4 5 6\n$EndEntities\n";
  o << "$Nodes\n1 " << nodes.size() << " 1 " << nodes.size() << "\n3 1 0 " << nodes.size() << "\n";
  for (std::size_t i = 0; i < nodes.size(); ++i) o << i + 1 << "\n";
  for (const auto& p : nodes) o << p.x() << ' ' << p.y() << ' ' << p.z() << "\n";
  o << "$EndNodes\n";
  long nel = 0, blocks = 0;
  for (const auto& [s, by] : surf)
    for (const auto& [t, els] : by) nel += els.size(), ++blocks;
  for (const auto& [t, els] : vol) nel += els.size(), ++blocks;
  o << "$Elements\n" << blocks << ' ' << nel << " 1 " << nel << "\n";
  long tag = 0;
  for (const auto& [s, by] : surf)
    for (const auto& [t, els] : by) {
      o << "2 " << s + 1 << ' ' << t << ' ' << els.size() << "\n";
      for (const auto& e : els) {
        o << ++tag;
        for (long x : e) o << ' ' << x;
        o << "\n";
      }
    }
  for (const auto& [t, els] : vol) {
    o << "3 1 " << t << ' ' << els.size() << "\n";
    for (const auto& e : els) {
      o << ++tag;
      for (long x : e) o << ' ' << x;
      o << "\n";
    }
  }
  o << "$EndElements\n";
  return o.str();
}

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

// steady convection-diffusion with phi = sin(pi x) sin(pi y) sin(pi z) + x y z, u = (1, 0.5,
// 0.25), Gamma 0.1, phi fixed on the boundary: the volume-weighted RMS error
double mms_error(const Mesh& m) {
  constexpr double pi = 3.14159265358979323846;
  const Vec3 u(1.0, 0.5, 0.25);
  const double G = 0.1;
  auto exact = [&](const Vec3& x) {
    return std::sin(pi * x.x()) * std::sin(pi * x.y()) * std::sin(pi * x.z()) + x.x() * x.y() * x.z();
  };
  auto source = [&](const Vec3& x) {
    const double sx = std::sin(pi * x.x()), sy = std::sin(pi * x.y()), sz = std::sin(pi * x.z());
    const double cx = std::cos(pi * x.x()), cy = std::cos(pi * x.y()), cz = std::cos(pi * x.z());
    const Vec3 g(pi * cx * sy * sz + x.y() * x.z(), pi * sx * cy * sz + x.x() * x.z(), pi * sx * sy * cz + x.x() * x.y());
    return u.dot(g) + G * 3 * pi * pi * sx * sy * sz;
  };
  return test::scalar_mms_error(m, u, G, exact, source, ConvectionScheme::linear_upwind, 200, 1e-11, 1000);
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
      e[k] = mms_error(read_gmsh(file.string()));
    }
    const double p1 = std::log(e[0] / e[1]) / std::log(2.0), p2 = std::log(e[1] / e[2]) / std::log(2.0);
    std::printf("%s, 4 / 8 / 16 bricks a side: RMS error %.3e / %.3e / %.3e, observed order %.2f then %.2f\n", name, e[0], e[1],
                e[2], p1, p2);
    return p2;
  };
  EXPECT_GT(orders(Cells::hex, "hexahedra"), 1.8);
  orders(Cells::hex_pyramid, "hexahedra with pyramids");  // printed for cfd/README.md
  orders(Cells::prism, "prisms");
  // first order only: the face gradient is taken where the line between the cell centres
  // crosses the face, not at the face centre, and there is no skewness correction
  // (cfd/README.md, "Meshes from gmsh")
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
