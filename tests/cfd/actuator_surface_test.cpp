// Actuator-surface control planes: in a uniform stream the force is the lifting-surface
// value (Helmbold slope for the effective aspect ratio), the sign follows freerun's plane
// convention, the section model stalls, and the force applied to the fluid integrates
// exactly to minus the force on the plane.
#include "cfd/models/actuator_surface.hpp"

#include <gtest/gtest.h>

#include "cfd/mesh/mesh_builder.hpp"
#include "freerun/json_input.hpp"

#include <nlohmann/json.hpp>

using namespace freerun;
using namespace freerun::cfd;

namespace {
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

// Slender-body K_W(B) (NACA Report 1307's closed form) against its definition: the lift on
// the two fins of a circle-and-fins cross-section in a uniform cross-flow, from the
// potential jump 2 sqrt(a^2 - zeta^2) across the slit of semispan a = s + r^2/s that the
// Joukowski map zeta = sigma + r^2/sigma makes of it, over the lift pi (s - r)^2 of the
// exposed fins joined (integrated here by the midpoint rule, independent of the formula).
TEST(ActuatorSurface, SlenderBodyInterferenceFactorIsTheFinsShareOfTheCrossFlowLift) {
  const double pi = 3.14159265358979323846;
  for (double r : {0.1, 0.3, 0.5, 0.7}) {
    const double s = 1, a = s + r * r / s;
    const int n = 200000;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double y = r + (s - r) * (i + 0.5) / n, z = y + r * r / y;
      sum += std::sqrt(std::max(0.0, a * a - z * z)) * (s - r) / n;
    }
    const double k_num = 4 * sum / (pi * (s - r) * (s - r));
    EXPECT_NEAR(slender_body_kwb(r), k_num, 1e-7) << "r/s = " << r;
    EXPECT_NEAR(slender_body_kwb(r) + slender_body_kbw(r), (1 + r) * (1 + r), 1e-12);
  }
  EXPECT_DOUBLE_EQ(slender_body_kwb(0.0), 1.0);
  EXPECT_NEAR(slender_body_kwb(0.999), 2.0, 2e-3);
  EXPECT_THROW(slender_body_kwb(1.0), std::invalid_argument);
}

namespace {
const char* planform_plane = R"({"name": "fin", "root_m": [0.0, 0.05, 0.0], "spanwise_direction": [0, 1, 0],
  "span_m": 0.2, "planform": {"s_m": [0.0, 0.1, 0.2], "leading_edge_x_m": [0.05, 0.03, 0.0],
  "trailing_edge_x_m": [-0.15, -0.14, -0.15], "thickness_m": [0.04, 0.03, 0.03]},
  "aspect_ratio_factor": 2.0, "cd0": 0.01, "oswald": 0.9, "alpha_stall_deg": 20, "alpha_width_deg": 2, "strips": 4,
  "inflow_sampling": "slender_body"})";
std::string all(const Diagnostics& d) {
  std::string out;
  for (const auto& x : d.items()) out += x.path + ": " + x.expected + " / " + x.found + "\n";
  return out;
}
LiftingPlane read_plane(const std::string& text, Diagnostics& d) {
  const auto j = nlohmann::json::parse(text);
  JsonObjectReader r(j, "plane.json", "/planes/0", d);
  LiftingPlane p = read_lifting_plane(r);
  r.finish();
  return p;
}
}  // namespace

// A tabulated planform gives every strip its local chord, leading edge and slab; slender_body
// takes the body incidence times K_W(B) of the r/s found on the walls, the speed where the
// plane stands.
TEST(ActuatorSurface, PlanformStripsAndSlenderBodyIncidence) {
  Diagnostics d;
  const LiftingPlane p = read_plane(planform_plane, d);
  ASSERT_TRUE(d.empty());
  EXPECT_NEAR(p.area(), 0.1 * 0.5 * (0.2 + 0.17) + 0.1 * 0.5 * (0.17 + 0.15), 1e-15);
  BoxSpec s;
  s.lo = Vec3(-0.3, 0.02, -0.15);  // the ymin face is the wall: 0.03 m below the root
  s.hi = Vec3(0.3, 0.35, 0.15);
  s.nx = 30, s.ny = 22, s.nz = 30;
  s.kinds[2] = PatchKind::wall;
  Mesh m = make_box_mesh(s);
  m.update_geometry();
  ActuatorSurfaces a({p}, 1000.0);
  a.locate(m, BodyPose{});
  const auto& ss = a.strip_samples();
  ASSERT_EQ(ss.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const double sk = (k + 0.5) * 0.05;
    const double le = sk <= 0.1 ? 0.05 - 0.2 * sk : 0.03 - 0.3 * (sk - 0.1);
    const double te = sk <= 0.1 ? -0.15 + 0.1 * sk : -0.14 - 0.1 * (sk - 0.1);
    EXPECT_NEAR(ss[k].chord, le - te, 1e-12);
    EXPECT_NEAR(ss[k].leading_edge_x, le, 1e-12);
    EXPECT_NEAR(ss[k].thickness, sk <= 0.1 ? 0.04 - 0.1 * sk : 0.03, 1e-12);
    EXPECT_GT(ss[k].cells, 0);
    EXPECT_NEAR(ss[k].sample_mesh.x(), le - 0.5 * (le - te), 1e-12);  // mid-chord, where the plane stands
  }
  ASSERT_EQ(a.interference().size(), 1u);
  EXPECT_NEAR(a.interference()[0].body_radius, 0.02, 1e-12);
  EXPECT_NEAR(a.interference()[0].tau, 0.02 / 0.25, 1e-12);
  // body moving ahead and down: incidence atan(W/U) at the plane, times K_W(B), less delta
  const double U = 1.5, W = 0.1, delta = 4 * deg;
  a.set_deflections({delta});
  a.update(m, std::vector<Vec3>(m.n_cells, Vec3::Zero()), [&](const Vec3&) { return Vec3(U, 0, W); });
  const double kwb = slender_body_kwb(0.08);
  EXPECT_NEAR(a.loads()[0].mean_alpha, kwb * std::atan2(-W, U) - delta, 1e-12);
  for (const auto& x : a.strip_samples()) EXPECT_NEAR(x.speed_ratio, 1.0, 1e-12);  // fluid at rest: the body's own speed
  EXPECT_LT((a.integrated_fluid_force(m) + a.loads()[0].force).norm(), 1e-9 * a.loads()[0].force.norm());
}

TEST(ActuatorSurface, PlanformSlabThickerThanAFifthOfTheChordIsRefused) {
  std::string text = planform_plane;
  text.replace(text.find("[0.04, 0.03, 0.03]"), 18, "[0.04, 0.03, 0.031]");
  Diagnostics d;
  read_plane(text, d);
  ASSERT_FALSE(d.empty());
  EXPECT_NE(all(d).find("/planes/0/planform/thickness_m"), std::string::npos) << all(d);
  EXPECT_NE(all(d).find("fifth of the local chord"), std::string::npos) << all(d);
  Diagnostics d2;
  std::string both = planform_plane;
  both.replace(both.find("\"aspect_ratio_factor\""), 0, "\"root_chord_m\": 0.2, ");
  read_plane(both, d2);
  EXPECT_NE(all(d2).find("root_chord_m"), std::string::npos) << all(d2);
}
