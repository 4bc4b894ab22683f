// The trip wire's momentum sink (cfd/models/trip_wire.hpp):
//  - gives the wire its frontal area d W exactly on a wall-graded box, on a wall sloping to
//    the stream too, whether the wire's plane cuts a column of cells or runs along a mesh
//    face (one column, not two);
//  - in a uniform stream, its force is the bluff-body drag rho C_d U^2 d W / 2 along the
//    stream, equal to minus what the implicit sink does to the fluid, and it stays so when
//    the wire's own cells are slowed (the drag refers to the approach velocity, taken one
//    cell upstream);
//  - bad geometry is an InputError naming the key, and the case key `trip_wire` is read
//    strictly and checked against the mesh.
#include "cfd/models/trip_wire.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cfd/drivers/cfd_case.hpp"
#include "case_error.hpp"
#include "cfd/mesh/mesh_builder.hpp"

using namespace freerun;
using namespace freerun::cfd;

namespace {
// 0.4 m along the stream (x), 0.02 m from the wall at y = 0, 0.1 m wide (z); cells graded
// towards the wall so that the wire (0.6 mm) spans several with a partial one on top
Mesh plate(int nx, double slope_deg = 0) {
  BoxSpec s;
  s.lo = Vec3(0, 0, 0);
  s.hi = Vec3(0.4, 0.02, 0.1);
  s.nx = nx, s.ny = 40, s.nz = 3;
  s.names = {"inlet", "outlet", "wall", "top", "side", "side"};
  s.kinds = {PatchKind::patch, PatchKind::patch, PatchKind::wall, PatchKind::patch, PatchKind::symmetry, PatchKind::symmetry};
  const double a = slope_deg * 3.14159265358979323846 / 180;
  auto rotate = [a](const Vec3& p) { return Vec3(p.x() * std::cos(a) - p.y() * std::sin(a), p.x() * std::sin(a) + p.y() * std::cos(a), p.z()); };
  Mesh m = make_box_mesh(s, rotate, [](int dir, double u) { return dir == 1 ? u * u * u : u; });
  m.update_geometry();
  return m;
}
TripWireGeometry wire(const Mesh& m, double x) {
  TripWireGeometry g;
  g.patch = m.find_patch("wall");
  g.point = Vec3(x, 0.01, 0.05);
  g.normal = Vec3::UnitX();
  g.diameter = 6.35e-4;
  g.drag_coefficient = 1.1;
  return g;
}
}  // namespace

TEST(TripWire, FrontalAreaIsDiameterTimesLength) {
  const Mesh m = plate(20);
  for (double x : {0.0517, 0.1, 0.2, 0.3333}) {  // 0.1, 0.2: on cell faces
    const TripWire t(m, wire(m, x), "case.json");
    EXPECT_NEAR(t.frontal_area() / (6.35e-4 * 0.1), 1.0, 1e-12) << x;
    // one column of cells (3 across the width) up to the wire's height, not two
    EXPECT_EQ(t.cells() % 3, 0u) << x;
    EXPECT_LT(t.cells(), 3u * 40) << x;
  }
  const TripWire a(m, wire(m, 0.1), "case.json"), b(m, wire(m, 0.11), "case.json");
  EXPECT_EQ(a.cells(), b.cells());
  // walls sloping to the stream, as a bow is near the wire: the frontal area is still d W
  // (the cells' extent along the stream would give it 1 / cos larger), also where the
  // plane, leaning across the wall-normal columns, cuts two of them within d of the wall
  // (its foot 0.1 mm from a column boundary)
  for (double slope : {20.0, 45.0, 60.0})
    for (double x : {0.1517, 0.1001}) {
      const Mesh sloped = plate(20, slope);
      const double c = std::cos(slope * 3.14159265358979323846 / 180);
      const TripWire t(sloped, wire(sloped, x * c), "case.json");
      EXPECT_NEAR(t.frontal_area() / (6.35e-4 * 0.1), 1.0, 1e-9) << slope << " deg, foot at " << x;
    }
}

TEST(TripWire, UniformStreamDragIsTheBluffBodyDragAndOpposesTheSink) {
  const Mesh m = plate(20);
  const TripWire t(m, wire(m, 0.1517), "case.json");
  FlowState s;
  const Vec3 U(2.5, 0.0, 0.3);
  s.U = VectorField("U", m, U);
  ForceReference ref;
  ref.rho = 998;
  ref.point = Vec3(0.2, 0, 0);
  const auto [F, M] = t.force_on_wire(m, s, ref);
  const double D = 0.5 * 998 * 1.1 * U.squaredNorm() * 6.35e-4 * 0.1;
  EXPECT_NEAR(F.norm() / D, 1.0, 1e-12);
  EXPECT_NEAR(F.normalized().dot(U.normalized()), 1.0, 1e-12);
  // what the sink does to the fluid, rho sp U V summed, is the opposite
  std::vector<Vec3> su(m.n_cells, Vec3::Zero());
  std::vector<double> sp(m.n_cells, 0.0);
  t.add(m, s, su, sp);
  Vec3 on_fluid = Vec3::Zero();
  for (int c = 0; c < m.n_cells; ++c) {
    on_fluid += 998 * sp[c] * U * m.V[c];
    EXPECT_EQ(su[c].norm(), 0.0);
  }
  EXPECT_NEAR((on_fluid + F).norm() / D, 0.0, 1e-12);
  // the drag refers to the approach stream: the wire's cells slowed to half the speed (as
  // the sink slows them) do not change it
  FlowState slowed = s;
  {
    std::vector<Vec3> su1(m.n_cells, Vec3::Zero());
    std::vector<double> sp1(m.n_cells, 0.0);
    t.add(m, s, su1, sp1);
    for (int c = 0; c < m.n_cells; ++c)
      if (sp1[c] != 0) slowed.U.c[c] = 0.5 * U;
    const Vec3 Fs = t.force_on_wire(m, slowed, ref).first;
    EXPECT_NEAR((Fs - F).norm() / D, 0.0, 1e-12);
    std::fill(sp1.begin(), sp1.end(), 0.0);
    t.add(m, slowed, su1, sp1);
    Vec3 on_slowed = Vec3::Zero();
    for (int c = 0; c < m.n_cells; ++c) on_slowed += 998 * sp1[c] * slowed.U.c[c] * m.V[c];
    EXPECT_NEAR((on_slowed + F).norm() / D, 0.0, 1e-12);
  }
  // a wedge's full revolution (the axis along x) and the body axes apply to the reported force
  ref.wedge = WedgeSector{Vec3::Zero(), Vec3::UnitX(), 72};
  ref.R_BM = Eigen::Vector3d(-1, 1, -1).asDiagonal();
  EXPECT_NEAR(t.force_on_wire(m, s, ref).first.x() / (-72 * F.x()), 1.0, 1e-12);
}

TEST(TripWire, BadGeometryIsAnInputErrorNamingTheKey) {
  const Mesh m = plate(10);
  auto g = wire(m, 0.1);
  g.diameter = 0;
  try {
    TripWire t(m, g, "case.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/trip_wire/diameter_m"), std::string::npos) << e.what();
  }
  g = wire(m, 0.5);  // beyond the plate's end
  try {
    TripWire t(m, g, "case.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/trip_wire/position_m"), std::string::npos) << e.what();
  }
  g = wire(m, 0.1);
  g.patch = m.find_patch("top");
  try {
    TripWire t(m, g, "case.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/trip_wire/patch"), std::string::npos) << e.what();
  }
  g = wire(m, 0.1);
  g.drag_coefficient = -1;
  try {
    TripWire t(m, g, "case.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/trip_wire/drag_coefficient"), std::string::npos) << e.what();
  }
  // a wire in the first column of cells has no approach velocity
  g = wire(m, 0.01);
  try {
    TripWire t(m, g, "case.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("upstream"), std::string::npos) << e.what();
  }
}

TEST(TripWire, CaseFileKeyIsReadAndChecked) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("freerun-trip-wire-case-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // the committed SUBOFF trip case, with its mesh path made absolute
  const std::string src = std::string(FREERUN_SOURCE_DIR) + "/results/suboff-resistance/cases/trip-medium-5.92kn-cd1.2.json";
  nlohmann::json j = nlohmann::json::parse(std::ifstream(src));
  j["mesh"]["path"] = std::string(FREERUN_SOURCE_DIR) + "/cases/suboff/cfd-mesh-wall-top-speed.json";
  const fs::path file = dir / "case.json";
  std::ofstream(file) << j.dump(2);
  const CfdCase c = read_cfd_case(file.string());
  ASSERT_TRUE(c.trip_wire.has_value());
  EXPECT_EQ(c.trip_wire->patch, "hull");
  EXPECT_DOUBLE_EQ(c.trip_wire->position.x(), 0.2159);
  EXPECT_DOUBLE_EQ(c.trip_wire->diameter, 0.000635);
  EXPECT_DOUBLE_EQ(c.trip_wire->drag_coefficient, 1.2);
  // an unknown key, a missing one
  auto expect_error = [&](const nlohmann::json& bad, const std::string& key) { test::expect_case_error(file, bad, key); };
  nlohmann::json bad = j;
  bad["trip_wire"]["colour"] = "red";
  expect_error(bad, "/trip_wire/colour");
  bad = j;
  bad["trip_wire"].erase("drag_coefficient");
  expect_error(bad, "/trip_wire/drag_coefficient");
  // a patch that is not a wall of the mesh
  Mesh m = plate(4);
  CfdCase pc = c;
  pc.boundaries = {{"inlet", PhysicalBc::velocity_inlet}, {"outlet", PhysicalBc::pressure_outlet}, {"wall", PhysicalBc::no_slip_wall},
                   {"top", PhysicalBc::slip}, {"side", PhysicalBc::symmetry}};
  pc.force_patches = {"wall"};
  pc.trip_wire->patch = "top";
  try {
    check_case_against_mesh(pc, m);
    ADD_FAILURE() << "no error for a trip wire on a non-wall patch";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/trip_wire/patch"), std::string::npos) << e.what();
  }
}
