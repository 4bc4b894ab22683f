// Hull forms against published geometry: SUBOFF volume, LCB and wetted area
// (reference.md 1.1: Roddy 1990 Table 1, quadrature 5.9883 m^2), the Groves et al. 1989
// Table 7 tap radii, the spheroid's closed forms, PCHIP offsets, and the BB2 match.
#include "freerun/hull_geometry.hpp"
#include "freerun/input_error.hpp"
#include "freerun/units.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace freerun;

TEST(HullGeometry, SuboffVolumeLcbAndWettedAreaMatchPublishedValues) {
  SuboffHull h;
  EXPECT_NEAR(h.length(), 4.356, 5e-4);
  const HullProperties p = hull_properties(h);
  EXPECT_NEAR(p.volume_m3, 0.69921, 2e-5);
  EXPECT_NEAR(p.x_centroid_m, 2.0086, 1e-4);
  EXPECT_NEAR(p.wetted_area_m2, 5.9883, 2e-4);
}

TEST(HullGeometry, SuboffRadiiAtGrovesTable7Taps) {
  const double x[] = {11.16667, 11.5, 12.0, 12.91667, 13.25, 13.66667, 13.97917};
  const double r[] = {0.81635, 0.77254, 0.65467, 0.34795, 0.23871, 0.13103, 0.09792};
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(SuboffHull::radius_ft(x[i]), r[i], 6e-6) << x[i];
  // bow step R_MAX * poly^(1/2.1): R at the end of the forebody is R_MAX, and the bow is
  // fuller than the bare polynomial would give
  EXPECT_NEAR(SuboffHull::radius_ft(3.333333), 5.0 / 6.0, 1e-6);
  EXPECT_GT(SuboffHull::radius_ft(0.5), 0.5);
}

TEST(HullGeometry, SpheroidMatchesClosedForms) {
  ProlateSpheroid s(1.5, 0.25);
  const HullProperties p = hull_properties(s);
  const double a = 0.75, b = 0.125;
  EXPECT_NEAR(p.volume_m3, 4.0 / 3.0 * pi * a * b * b, 1e-8);
  const double e = std::sqrt(1 - b * b / (a * a));
  EXPECT_NEAR(p.wetted_area_m2, 2 * pi * b * b * (1 + a / (b * e) * std::asin(e)), 1e-6);
  EXPECT_NEAR(p.x_centroid_m, 0.75, 1e-9);
  // solid ellipsoid: Ixx = 2/5 m b^2, Iyy = 1/5 m (a^2 + b^2)
  EXPECT_NEAR(p.ixx_per_mass, 0.4 * b * b, 1e-8);
  EXPECT_NEAR(p.iyy_per_mass, 0.2 * (a * a + b * b), 1e-7);
}

TEST(HullGeometry, TabulatedOffsetsReproduceTheSuboffFromRoddyStations) {
  // Roddy 1990 Table 2 (reference.md 1.1): station s -> x = 0.70 s ft, B/Bmax
  const double s[] = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 1.0, 2.0, 3.0, 4.0, 7.7143, 10.0,
                      15.1429, 16.0, 17.0, 18.0, 19.0, 20.0, 20.1, 20.2, 20.3, 20.4, 20.4167};
  const double b[] = {0.0, 0.29058, 0.39396, 0.46600, 0.52147, 0.56627, 0.60352, 0.63514, 0.70744,
                      0.84713, 0.94066, 0.99282, 1.0, 1.0, 1.0, 0.97598, 0.81910, 0.55025, 0.26835,
                      0.11724, 0.11243, 0.10074, 0.07920, 0.03178, 0.0};
  std::vector<double> x, r;
  for (int i = 0; i < 25; ++i) {
    x.push_back(0.70 * s[i] * 0.3048);
    r.push_back(b[i] * 0.254);
  }
  x.back() = SuboffHull{}.length();
  TabulatedHull t(x, r);
  for (int i = 0; i < 25; ++i) EXPECT_NEAR(t.radius(x[i]), r[i], 1e-12);
  // between stations: within 2.5 % of R_MAX of the analytic hull (the widest gap, stations
  // 19 to 20 on the tail, is where the cubic departs most)
  SuboffHull h;
  for (double xm = 0.02; xm < 4.3; xm += 0.01) EXPECT_NEAR(t.radius(xm), h.radius(xm), 0.025 * 0.254) << xm;
  EXPECT_NEAR(hull_properties(t).volume_m3, 0.69921, 0.005);
  std::vector<double> bad = {0.0, 0.5, 0.4};
  EXPECT_THROW(TabulatedHull(bad, std::vector<double>{0, 1, 0}), InputError);
}

TEST(HullGeometry, Bb2ParametricFormDisplacesTheModelMassAtTheLcb) {
  Bb2Hull h;
  EXPECT_NEAR(h.length(), 3.826, 1e-12);
  EXPECT_NEAR(h.max_radius(), 0.2615, 1e-12);
  const auto d = h.displacement();
  EXPECT_NEAR(d.total_m3, 0.703976, 2e-6);
  EXPECT_NEAR(d.x_cb_m, 1.76, 1e-4);
  // continuous radius at the joins
  const auto& p = h.parameters();
  const double xt0 = p.length_m - p.tail_radius_m - p.tail_length_m;
  EXPECT_NEAR(h.radius(p.nose_length_m - 1e-9), 0.2615, 1e-6);
  EXPECT_NEAR(h.radius(p.length_m - p.tail_radius_m), p.tail_radius_m, 1e-9);
  EXPECT_NEAR(h.radius(xt0 + 1e-9), 0.2615, 1e-6);
}
