// The actuator disk's discrete volume integrals give exactly T and Q on any mesh, and
// its amplitudes converge to the analytic Hough-Ordway normalisation of physics.md
// section 5 as the mesh is refined (the printed formula is checked, not trusted).
#include "cfd/models/actuator_disk.hpp"

#include <gtest/gtest.h>

#include "cfd/mesh/mesh_builder.hpp"

using namespace freerun;
using namespace freerun::cfd;

namespace {
Mesh box(int n, double warp) {
  BoxSpec s;
  s.lo = Vec3(-0.1, -0.15, -0.15);
  s.hi = Vec3(0.1, 0.15, 0.15);
  s.nx = n / 3 + 2;
  s.ny = s.nz = n;
  auto w = [warp](const Vec3& p) {
    return Vec3(p.x() + warp * 0.01 * std::sin(20 * p.y()), p.y() + warp * 0.01 * std::sin(17 * p.z() + 3 * p.x()),
                p.z() + warp * 0.01 * std::cos(13 * p.y()));
  };
  Mesh m = warp > 0 ? make_box_mesh(s, w) : make_box_mesh(s);
  m.update_geometry();
  return m;
}
ActuatorDiskGeometry seed_disk() {
  ActuatorDiskGeometry g;
  g.centre = Vec3(0.003, 0.001, -0.002);
  g.axis = Vec3(1, 0.05, 0).normalized();
  g.hub_radius = 0.02;   // seed Figure 3-8
  g.tip_radius = 0.125;
  g.thickness = 0.06;
  return g;
}
}  // namespace

TEST(ActuatorDisk, VolumeIntegralsEqualThrustAndTorqueOnAnyMesh) {
  for (int n : {12, 23, 40})
    for (double warp : {0.0, 1.0}) {
      const Mesh m = box(n, warp);
      ActuatorDisk d(m, seed_disk(), 998.0);
      d.set_load(37.5, 1.9);
      EXPECT_NEAR(d.integrated_thrust(m) / 37.5, 1.0, 1e-10) << n << " " << warp;
      EXPECT_NEAR(d.integrated_torque(m) / 1.9, 1.0, 1e-10) << n << " " << warp;
    }
}

TEST(ActuatorDisk, AmplitudesConvergeToTheAnalyticNormalisation) {
  // disk faces aligned with cell faces, so that only the radial integration is discrete
  auto g = seed_disk();
  g.centre = Vec3::Zero();
  g.axis = Vec3::UnitX();
  const double T = 20.0, Q = 1.0, RH = g.hub_radius, RP = g.tip_radius, dx = g.thickness;
  const double pi = 3.14159265358979323846;
  const double Ax = 105 * T / (8 * pi * dx * (3 * RH + 4 * RP) * (RP - RH));
  const double At = 105 * Q / (8 * pi * dx * RP * (3 * RH + 4 * RP) * (RP - RH));
  // the cell-centre sum over the circular disk converges irregularly (cells enter and
  // leave at the hub and tip circles), so the check is a bound per level
  double last = 1;
  for (int n : {20, 40, 80}) {
    BoxSpec bs;
    bs.lo = Vec3(-0.09, -0.15, -0.15);
    bs.hi = Vec3(0.09, 0.15, 0.15);
    bs.nx = 9;  // faces at +-0.03 = +-dx/2
    bs.ny = bs.nz = n;
    Mesh m = make_box_mesh(bs);
    m.update_geometry();
    ActuatorDisk d(m, g, 1000.0);
    d.set_load(T, Q);
    const double ex = std::abs(d.Ax() / Ax - 1), et = std::abs(d.Atheta() / At - 1);
    EXPECT_LT(ex, 5e-3) << n;
    EXPECT_LT(et, 5e-3) << n;
    last = std::max(ex, et);
  }
  EXPECT_LT(last, 1e-3);
}

TEST(ActuatorDisk, InflowIsTheMeanAxialVelocityRelativeToTheDisk) {
  const Mesh m = box(24, 0.0);
  auto g = seed_disk();
  g.axis = Vec3::UnitX();
  g.inflow_offset = 0.03;
  ActuatorDisk d(m, g, 1000.0);
  std::vector<Vec3> U(m.n_cells, Vec3(-1.3, 0.2, 0.0));  // fluid passing aft at 1.3 m/s
  EXPECT_NEAR(d.inflow_speed(m, U), 1.3, 1e-12);
  // a disk moving forward at 1 m/s through still water sees 1 m/s of inflow
  std::vector<Vec3> still(m.n_cells, Vec3::Zero());
  EXPECT_NEAR(d.inflow_speed(m, still, [](const Vec3&) { return Vec3(1.0, 0, 0); }), 1.0, 1e-12);
  WageningenBCurves b(5, 1.2, 0.75);
  const double J = d.set_load_from_curves(b, 0.25, 4.5, 1.0);
  EXPECT_NEAR(J, 1.0 / (4.5 * 0.25), 1e-15);
  EXPECT_NEAR(d.thrust(), 1000 * 4.5 * 4.5 * std::pow(0.25, 4) * b.KT(J), 1e-12);
}

TEST(ActuatorDisk, RadialDistributionVanishesAtHubAndTip) {
  EXPECT_EQ(hough_ordway_axial(0.0), 0.0);
  EXPECT_EQ(hough_ordway_axial(1.0), 0.0);
  EXPECT_NEAR(hough_ordway_axial(2.0 / 3.0), 2.0 / 3.0 * std::sqrt(1.0 / 3.0), 1e-15);  // the maximum
  EXPECT_GT(hough_ordway_tangential(0.5, 0.16), hough_ordway_axial(0.5));
}
