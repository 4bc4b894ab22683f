// Where an actuator surface samples its inflow, on BB2's X-stern planes and the coarse mesh
// with the casing that the standard captive level and the free runs use
// (cases/bb2/cfd-captive-casing.json, cfd-mesh-casing.json).
//
// The planes' roots sit 0.15 m off the axis, on the tail cone, which is 0.221 m in radius
// one chord ahead. With "ahead" sampling (the point one chord ahead along the body x axis)
// the inner strips sample at or inside the hull wall; with "wall_following" each strip
// samples one chord ahead at its own distance from the wall. In an analytic boundary layer
// u = U f(y), f = min(1, (y / delta)^(1/7)), the planes' force relative to that in the
// undisturbed stream is then the strips' mean f(y_k)^2, and with "ahead" about half of it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfd/models/actuator_surface.hpp"
#include "cfd/mesh/revolution_mesher.hpp"
#include "cfd/models/sst_model.hpp"
#include "freerun/json_input.hpp"

using namespace freerun;
using namespace freerun::cfd;

namespace {
const std::string source = FREERUN_SOURCE_DIR;

std::vector<LiftingPlane> bb2_stern_planes(InflowSampling s) {
  const std::string file = source + "/cases/bb2/cfd-captive-casing.json";
  const auto j = load_json_file(file);
  Diagnostics d;
  std::vector<LiftingPlane> out;
  for (const auto& pj : j.at("planes")) {
    JsonObjectReader r(pj, file, "/planes", d);
    LiftingPlane p = read_lifting_plane(r);
    if (p.name.rfind("up_", 0) == 0 || p.name.rfind("down_", 0) == 0) {
      p.sampling = s;
      out.push_back(p);
    }
  }
  d.throw_if_any();
  return out;
}

struct Bb2Setup {
  Mesh mesh;
  BodyPose pose;  // x_mesh = R x_body + origin: mesh x from the nose aft, body origin 1.76 m aft of it
};

Bb2Setup bb2_at(MeshLevel level) {
  Bb2Setup st;
  st.mesh = make_revolution_mesh(at_level(read_revolution_mesh_spec(source + "/cases/bb2/cfd-mesh-casing.json"), level));
  st.pose.R = Eigen::Vector3d(-1, 1, -1).asDiagonal();
  st.pose.origin = Vec3(1.76, 0, 0);
  return st;
}

const Bb2Setup& bb2_coarse() {
  static const Bb2Setup s = bb2_at(MeshLevel::coarse);
  return s;
}

constexpr double kDelta = 0.06;  // boundary-layer thickness, m (0.37 x Re_x^-0.2 at the planes)
double profile(double y) { return y <= 0 ? 0.0 : std::min(1.0, std::pow(y / kDelta, 1.0 / 7.0)); }

// the planes' force in the analytic boundary layer over that in the undisturbed stream,
// rudder 10 deg on every plane (the X-stern's rudder mixing)
double force_ratio(InflowSampling s, double* expected) {
  const Bb2Setup& S = bb2_coarse();
  const auto planes = bb2_stern_planes(s);
  ActuatorSurfaces a(planes, 1000.0);
  a.locate(S.mesh, S.pose);
  const double d10 = 10 * 3.14159265358979323846 / 180;
  a.set_deflections({d10, d10, -d10, -d10});  // up_port, up_stbd, down_stbd, down_port
  const double U = 1.19;
  const Vec3 body_velocity_mesh(-U, 0, 0);  // the body moves nose first, mesh x points aft
  const std::vector<double> y = wall_distance(S.mesh);
  std::vector<Vec3> u(S.mesh.n_cells);
  for (int c = 0; c < S.mesh.n_cells; ++c) u[c] = body_velocity_mesh * (1 - profile(y[c]));  // dragged by the wall
  a.update(S.mesh, u, [&](const Vec3&) { return body_velocity_mesh; });
  double f_bl = 0;
  for (const auto& l : a.loads()) f_bl += l.force.norm();
  a.update_uniform(Vec3(U, 0, 0));
  double f_free = 0;
  for (const auto& l : a.loads()) f_free += l.force.norm();
  double e = 0;
  for (const auto& ss : a.strip_samples()) e += std::pow(profile(ss.centre_wall_distance), 2);
  *expected = e / a.strip_samples().size();
  return f_bl / f_free;
}

// The sampling points of both modes on one mesh; returns the number of strips whose
// wall-following point had to move outward (those whose "ahead" point is at or in the wall).
void check_sampling(const Bb2Setup& S, const char* level) {
  const auto ahead_planes = bb2_stern_planes(InflowSampling::ahead);
  const auto wall_planes = bb2_stern_planes(InflowSampling::wall_following);
  ASSERT_EQ(ahead_planes.size(), 4u);
  ActuatorSurfaces ahead(ahead_planes, 1000.0), wall(wall_planes, 1000.0);
  ahead.locate(S.mesh, S.pose);
  wall.locate(S.mesh, S.pose);
  const auto& sa = ahead.strip_samples();
  const auto& sw = wall.strip_samples();
  ASSERT_EQ(sa.size(), 16u);
  ASSERT_EQ(sw.size(), 16u);
  std::vector<int> at_wall(4, 0), moved_out(4, 0);
  for (std::size_t k = 0; k < sw.size(); ++k) {
    const LiftingPlane& p = wall_planes[sw[k].plane];
    const double eta = (k % p.strips + 0.5) / p.strips;
    const double chord = p.root_chord + eta * (p.tip_chord - p.root_chord);
    const double x_centre = S.pose.R.col(0).dot(sw[k].centre_mesh - S.pose.origin);
    const double x_sample = S.pose.R.col(0).dot(sw[k].sample_mesh - S.pose.origin);
    // one chord ahead of the leading edge (the hinge is a quarter chord behind it)
    EXPECT_NEAR(x_sample - x_centre, (1 + p.hinge_fraction) * chord, 1e-12) << level << " strip " << k;
    EXPECT_GT(sw[k].centre_wall_distance, 0.0) << level << " strip " << k << " centre inside the hull";
    EXPECT_NEAR(sw[k].centre_wall_distance, sa[k].centre_wall_distance, 1e-15);
    // wall_following: the "ahead" point moved along the span axis only, to the strip's distance
    EXPECT_NEAR(sw[k].sample_wall_distance, sw[k].centre_wall_distance, 1e-6) << level << " strip " << k;
    const Vec3 shift = S.pose.R.transpose() * (sw[k].sample_mesh - sa[k].sample_mesh);
    EXPECT_LT(shift.cross(p.span_axis).norm(), 1e-12) << level << " strip " << k;
    if (sa[k].sample_wall_distance < 0.25 * sa[k].centre_wall_distance) {
      ++at_wall[sw[k].plane];
      if (shift.dot(p.span_axis) > 0.01) ++moved_out[sw[k].plane];
    }
    if (k < 4)
      std::printf("%-6s strip %zu: centre %.4f m from the wall; ahead samples at %.4f m, wall_following at %.4f m\n", level,
                  k, sw[k].centre_wall_distance, sa[k].sample_wall_distance, sw[k].sample_wall_distance);
  }
  for (int ip = 0; ip < 4; ++ip) {
    EXPECT_GE(at_wall[ip], 1) << level << " plane " << ip << ": the record of the defect, a strip sampling at the wall";
    EXPECT_EQ(moved_out[ip], at_wall[ip]) << level << " plane " << ip << ": those strips' samples move outward";
  }
}
}  // namespace

TEST(InflowSampling, WallFollowingSamplesOneChordAheadAtTheStripsOwnWallDistance) {
  check_sampling(bb2_coarse(), "coarse");
  check_sampling(bb2_at(MeshLevel::medium), "medium");
  check_sampling(bb2_at(MeshLevel::fine), "fine");
}

TEST(InflowSampling, PlanesInAnAnalyticBoundaryLayerSeeTheirOwnHeightsVelocity) {
  double expected = 0;
  const double r_wall = force_ratio(InflowSampling::wall_following, &expected);
  double expected_ahead = 0;
  const double r_ahead = force_ratio(InflowSampling::ahead, &expected_ahead);
  std::printf("force in the boundary layer / free stream: wall_following %.4f (mean f^2 at the strips %.4f), ahead %.4f\n",
              r_wall, expected, r_ahead);
  EXPECT_NEAR(r_wall, expected, 0.03 * expected);
  EXPECT_LT(r_ahead, 0.75 * expected) << "the record of the defect";
}

// A fault found only when the planes meet the mesh (here a slab so thin that a strip holds
// no cell centre) names the settings file and the key of the plane that was read from it.
TEST(InflowSampling, AStripWithoutCellsNamesTheSettingsFileAndKey) {
  const std::string file = source + "/cases/bb2/cfd-captive-casing.json";
  const auto j = load_json_file(file);
  Diagnostics d;
  auto readers = JsonObjectReader(j, file, "", d).object_array("planes");
  ASSERT_FALSE(readers.empty());
  LiftingPlane p = read_lifting_plane(readers[0]);
  d.throw_if_any();
  EXPECT_EQ(p.settings_file, file);
  EXPECT_EQ(p.settings_path, "/planes/0");
  p.thickness = 1e-4;
  ActuatorSurfaces a({p}, 1000.0);
  try {
    a.locate(bb2_coarse().mesh, bb2_coarse().pose);
    FAIL() << "a 0.1 mm slab on the coarse mesh should leave a strip without a cell";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file + ": /planes/0/thickness_m"), std::string::npos) << m;
    EXPECT_NE(m.find("actuator surface " + p.name), std::string::npos) << m;
    EXPECT_NE(m.find("no cell centre"), std::string::npos) << m;
  }
}
