// Actuator-surface control planes: in a uniform stream the force is the lifting-surface
// value (Helmbold slope for the effective aspect ratio), the sign follows freerun's plane
// convention, the section model stalls, and the force applied to the fluid integrates
// exactly to minus the force on the plane.
#include "cfd/models/actuator_surface.hpp"

#include <gtest/gtest.h>

#include "cfd/mesh/mesh_builder.hpp"

using namespace freerun;
using namespace freerun::cfd;

namespace {
constexpr double deg = 3.14159265358979323846 / 180;
LiftingPlane stbd_plane() {
  LiftingPlane p;
  p.name = "stbd";
  p.root = Vec3(0.0, 0.05, 0.0);
  p.span_axis = Vec3::UnitY();  // starboard plane: a positive angle moves the trailing edge down
  p.span = 0.2;
  p.root_chord = 0.2;
  p.tip_chord = 0.15;
  p.thickness = 0.03;
  p.cd0 = 0.01;
  p.alpha_stall = 20 * deg;
  p.alpha_width = 2 * deg;
  p.strips = 4;
  return p;
}
Mesh box() {
  BoxSpec s;
  s.lo = Vec3(-0.3, -0.05, -0.15);
  s.hi = Vec3(0.3, 0.35, 0.15);
  s.nx = 30, s.ny = 20, s.nz = 30;
  Mesh m = make_box_mesh(s);
  m.update_geometry();
  return m;
}
}  // namespace

TEST(ActuatorSurface, UniformStreamGivesTheLiftingSurfaceForceAndConvention) {
  const Mesh m = box();
  ActuatorSurfaces a({stbd_plane()}, 1000.0);
  a.locate(m, BodyPose{});
  const double U = 1.5, delta = 5 * deg;
  a.set_deflections({delta});
  a.update(m, std::vector<Vec3>(m.n_cells, Vec3::Zero()), [&](const Vec3&) { return Vec3(U, 0, 0); });
  const auto& p = a.planes()[0];
  const Vec3 F = a.loads()[0].force;
  // trailing edge down -> flow deflected down -> lift up (-z), bow-up moment for a stern plane
  const double q = 0.5 * 1000 * U * U * p.area();
  const auto c = section_coefficients(p, -delta);
  const double lift = -q * c.cl;  // the stall blend is already 5e-4 at 5 deg
  EXPECT_NEAR(lift, q * p.lift_slope() * delta, 1e-3 * lift);
  EXPECT_LT(F.z(), 0);
  // the lift is normal to the stream; the drag along it
  EXPECT_NEAR(-F.z(), lift, 1e-9 * lift) << "CLa = " << p.lift_slope();
  EXPECT_NEAR(-F.x(), q * c.cd, 1e-9 * lift);
  EXPECT_NEAR(F.y(), 0.0, 1e-9 * lift);
  // Helmbold for A_eff = 2 b^2/S
  const double A = 2 * 0.04 / p.area();
  EXPECT_NEAR(p.lift_slope(), 2 * 3.14159265358979323846 * A / (2 + std::sqrt(A * A + 4)), 1e-15);
  // the fluid gets exactly the opposite force
  EXPECT_LT((a.integrated_fluid_force(m) + F).norm(), 1e-9 * F.norm());
}

TEST(ActuatorSurface, SectionModelStalls) {
  const auto p = stbd_plane();
  const double cl15 = section_coefficients(p, 15 * deg).cl, cl30 = section_coefficients(p, 30 * deg).cl;
  EXPECT_NEAR(cl15, p.lift_slope() * 15 * deg, 0.1 * cl15);
  EXPECT_LT(cl30, p.lift_slope() * 30 * deg * 0.8);  // well below the linear value after stall
  EXPECT_GT(section_coefficients(p, 30 * deg).cd, 0.3);
  EXPECT_NEAR(section_coefficients(p, -12 * deg).cl, -section_coefficients(p, 12 * deg).cl, 1e-15);
}

TEST(ActuatorSurface, DeflectedPlaneOccupiesItsOwnSlab) {
  const Mesh m = box();
  ActuatorSurfaces a({stbd_plane()}, 1000.0);
  a.locate(m, BodyPose{});
  a.set_deflections({25 * deg});
  a.update_uniform(Vec3(-1, 0, 0));
  a.update(m, std::vector<Vec3>(m.n_cells, Vec3(-1, 0, 0)));
  const Vec3 F = a.loads()[0].force;
  EXPECT_LT((a.integrated_fluid_force(m) + F).norm(), 1e-9 * F.norm());
}

// BB2's fixed sail (cases/bb2/vehicle.json) as an actuator surface: at a small drift
// angle beta its side force is the low-aspect-ratio lifting-surface value of the stated
// representation, Y = -q S CLa beta with Helmbold's CLa for A_eff = 2 h / c (the deck a
// reflection plane), acting at the quarter chord and mid-height, so that
// N = x_qc Y and K = -z_mid Y about the body origin; deflection stays 0, and the fluid
// receives exactly -F.
#include "cfd/drivers/free_running_flow.hpp"
#include "freerun/vehicle.hpp"

TEST(ActuatorSurface, Bb2SailAtSmallDriftGivesTheLowAspectRatioLiftingSurfaceSideForce) {
  constexpr double kSailDeg = 3.14159265358979323846 / 180;
  const Vehicle v = load_vehicle(std::string(FREERUN_SOURCE_DIR) + "/cases/bb2/vehicle.json");
  ASSERT_TRUE(v.sail.has_value());
  const Sail& S = *v.sail;
  PlaneSurfaceModel model;
  model.hinge_fraction = 0.25;
  model.aspect_ratio_factor = 2.0;
  model.cd0 = 0.008;
  model.oswald = 0.9;
  model.alpha_stall = 40 * kSailDeg;  // stall blend e^-38 at 2 deg: the linear range
  model.alpha_width = 1 * kSailDeg;
  model.carry_sail = true;
  model.sail_thickness = 0.05;
  model.sail_strips = 4;
  const LiftingPlane p = sail_lifting_plane(S, model);
  // a box round the sail and the sampling points one chord ahead, body axes
  BoxSpec bs;
  bs.lo = Vec3(S.leading_edge_root.x() - S.chord - 0.2, -0.2, S.leading_edge_root.z() - S.height - 0.05);
  bs.hi = Vec3(S.leading_edge_root.x() + S.chord + 0.2, 0.2, S.leading_edge_root.z() + 0.05);
  bs.nx = 40, bs.ny = 16, bs.nz = 16;
  Mesh m = make_box_mesh(bs);
  m.update_geometry();
  ActuatorSurfaces a({p}, v.density);
  a.locate(m, BodyPose{});
  a.set_deflections({0.0});
  const double U = 1.19, beta = 2 * kSailDeg;
  const Vec3 v_body(U * std::cos(beta), U * std::sin(beta), 0);  // drifting to starboard
  a.update(m, std::vector<Vec3>(m.n_cells, Vec3::Zero()), [&](const Vec3&) { return v_body; });
  const Vec3 F = a.loads()[0].force, M = a.loads()[0].moment;

  const double A = 2 * S.height / S.chord;                             // 1.017
  const double CLa = 2 * 3.14159265358979323846 * A / (2 + std::sqrt(A * A + 4));  // Helmbold, 1.506 /rad
  const double area = S.height * S.chord, q = 0.5 * v.density * U * U;
  const double CL = -CLa * beta, CD = model.cd0 + CL * CL / (3.14159265358979323846 * model.oswald * A);
  std::printf("BB2 sail at 2 deg drift: Y %.4f N (lifting surface %.4f N), N %.4f N m, K %.4f N m, CLa %.4f /rad\n", F.y(),
              -q * area * CLa * beta, M.z(), M.x(), CLa);
  // lift normal to the stream, drag along it: Y = q S (CL cos b - CD sin b)
  EXPECT_NEAR(F.y(), q * area * (CL * std::cos(beta) - CD * std::sin(beta)), 1e-9 * std::abs(F.y()));
  EXPECT_NEAR(F.y(), -q * area * CLa * beta, 0.01 * q * area * CLa * beta);
  EXPECT_NEAR(F.z(), 0.0, 1e-12);
  EXPECT_LT(F.x(), 0.0);  // drag
  const double x_qc = S.leading_edge_root.x() - 0.25 * S.chord, z_mid = S.leading_edge_root.z() - 0.5 * S.height;
  EXPECT_NEAR(M.z(), x_qc * F.y() - 0.0 * F.x(), 1e-9 * std::abs(M.z()));
  EXPECT_NEAR(M.x(), -z_mid * F.y(), 1e-9 * std::abs(M.x()));
  EXPECT_LT(M.x(), 0.0);  // a side force to port above the CG rolls the top to port
  EXPECT_LT((a.integrated_fluid_force(m) + F).norm(), 1e-9 * F.norm());
  EXPECT_NEAR(a.loads()[0].mean_alpha, -beta, 1e-12);
}

// On a turning body the plane's own velocity is the frame's at the plane (its quarter
// chord), not at the point one chord ahead where the fluid velocity is sampled: a sail
// forward of the origin on a body yawing at r through still water sees the local incidence
// atan(r x_qc / u), whatever its sampling distance.
TEST(ActuatorSurface, RotationEntersWithThePlanesOwnLeverArm) {
  constexpr double kDeg = 3.14159265358979323846 / 180;
  LiftingPlane p;
  p.name = "fin";
  p.root = Vec3(0.6, 0.0, -0.3);  // hinge root, a quarter chord behind the leading edge
  p.span_axis = -Vec3::UnitZ();
  p.span = 0.3;
  p.root_chord = p.tip_chord = 0.6;
  p.thickness = 0.05;
  p.cd0 = 0.0;
  p.alpha_stall = 40 * kDeg;
  p.alpha_width = 1 * kDeg;
  p.strips = 2;
  BoxSpec bs;
  bs.lo = Vec3(-0.2, -0.2, -0.7);
  bs.hi = Vec3(1.6, 0.2, -0.2);
  bs.nx = 36, bs.ny = 16, bs.nz = 20;
  Mesh m = make_box_mesh(bs);
  m.update_geometry();
  ActuatorSurfaces a({p}, 1000.0);
  a.locate(m, BodyPose{});
  a.set_deflections({0.0});
  const double u = 1.2, r = 0.1;  // yaw rate, rad/s; origin at (0, 0, 0)
  auto frame = [&](const Vec3& x) -> Vec3 { return Vec3(u, 0, 0) + Vec3(0, 0, r).cross(x); };
  a.update(m, std::vector<Vec3>(m.n_cells, Vec3::Zero()), frame);
  const double x_qc = p.root.x();  // hinge at the quarter chord (hinge_fraction 0.25)
  // the fin moves to starboard at r x_qc: the water comes from starboard, alpha < 0 (n = +y)
  EXPECT_NEAR(a.loads()[0].mean_alpha, -std::atan2(r * x_qc, u + r * 0.0), 2e-3) << "sampled one chord ahead it would be "
                                                                                      << -std::atan2(r * (x_qc + 0.75), u);
}
