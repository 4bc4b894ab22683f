// Propeller blades from a radial table (cfd/mesh/propeller_geometry.hpp): the section forms
// against their source tables, every solid closed and outward, the blade volume against the
// quadrature of its sections, the sections measured back from the triangulated surface
// against the table within 0.1 % of D, the area ratios, and bad blade tables.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include "cfd/mesh/propeller_geometry.hpp"
#include "freerun/json_input.hpp"
#include "freerun/propulsion.hpp"

namespace fs = std::filesystem;
using namespace freerun;
using namespace freerun::cfd;

namespace {

std::string src(const std::string& p) { return std::string(FREERUN_SOURCE_DIR) + "/" + p; }

double integrate(double (*f)(double), int n = 20000) {  // Simpson on [0, 1] in sqrt(x)
  double s = 0;
  for (int i = 0; i <= n; ++i) {
    const double z = double(i) / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    s += w * f(z * z) * 2 * z;
  }
  return s / n / 3;
}

void print_sections(const std::string& title, const std::vector<SectionCheckRow>& rows) {
  std::printf("%s: sections measured back from blade_1, errors in %% of D\n", title.c_str());
  std::printf("   r/R    chord   c dphi    pitch   thickn   camber     skew     rake\n");
  for (const auto& r : rows)
    std::printf("  %5.3f %8.5f %8.5f %8.5f %8.5f %8.5f %8.5f %8.5f\n", r.r_over_R, r.chord_error,
                r.pitch_angle_error, r.pitch_error, r.thickness_error, r.camber_error, r.skew_error,
                r.rake_error);
}

/// Closed, outward, and the volume against the integral over r of the section areas
/// c^2 (t/c) K, K the thickness form's area per t0 c.
void expect_closed_with_section_volume(const PropellerDefinition& p, const std::vector<SurfaceSolid>& solids,
                                       double K) {
  ASSERT_EQ(static_cast<int>(solids.size()), p.blades + 1);
  for (const auto& s : solids) {
    const auto e = check_edges(s);
    EXPECT_EQ(e.open_or_nonmanifold, 0) << s.name;
    EXPECT_EQ(e.misoriented, 0) << s.name;
    EXPECT_GT(enclosed_volume(s), 0) << s.name;
  }
  EXPECT_EQ(solids.back().name, "hub");
  const BladeDistribution dist(p);
  const double R = p.radius(), D = p.diameter;
  const double r_in = 0.8 * std::min(p.hub.diameter_ratio, p.stations.front().r_over_R);
  double V = 0;
  const int n = 4000;
  for (int i = 0; i <= n; ++i) {  // in sqrt(1 - r/R) for the tip
    const double s_in = std::sqrt(1 - r_in), s = s_in * i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    const auto st = dist.at(1 - s * s);
    const double c = st.chord_over_D * D;
    V += w * c * c * st.section.thickness * K * 2 * R * s;
  }
  V *= std::sqrt(1 - r_in) / n / 3;
  const double Vs = enclosed_volume(solids.front());
  std::printf("%s: blade volume %.6e m^3 from the surface, %.6e from the sections (%+.3f %%)\n", p.name.c_str(), Vs,
              V, 100 * (Vs / V - 1));
  EXPECT_NEAR(Vs / V, 1.0, 0.005);
  const double hub = pi * std::pow(p.hub_radius(), 2) *
                     (p.hub.upstream_length_over_D + p.hub.downstream_length_over_D - 2 * p.hub.cap_length_over_D / 3) * D;
  EXPECT_NEAR(enclosed_volume(solids.back()) / hub, 1.0, 0.005);
}

}  // namespace

TEST(PropellerSections, MeanLineAndThicknessReproduceTheirTables) {
  // a = 0.8 mean line: Abbott & von Doenhoff's closed form against their table
  const double fmax = a08_max_camber_cli1();
  EXPECT_NEAR(fmax, 0.0679, 0.00005);
  double worst = 0;
  for (const auto& [x, f] : a08_table()) worst = std::max(worst, std::abs(a08_camber_cli1(x) / fmax - f));
  std::printf("a = 0.8 mean line: max camber %.5f (C_Li = 1), largest |closed form - table| %.5f f0\n", fmax, worst);
  EXPECT_LT(worst, 0.002);
  // the closed form's slope is its derivative
  for (double x : {0.05, 0.3, 0.79, 0.81, 0.95}) {
    const double h = 1e-6;
    EXPECT_NEAR(a08_slope_cli1(x), (a08_camber_cli1(x + h) - a08_camber_cli1(x - h)) / (2 * h), 1e-6) << x;
  }
  // NACA 66 (DTRC modified): the interpolant through the table; its area 0.7207 t0 c
  for (const auto& [x, t] : naca66_dtrc_table()) EXPECT_NEAR(naca66_dtrc_thickness(x), t, 1e-12) << x;
  const double area = integrate(naca66_dtrc_thickness);
  std::printf("NACA 66 (DTRC mod.): section area %.5f t0 c (sections.md: 0.7207)\n", area);
  EXPECT_NEAR(area, 0.7207, 0.0015);
  // the Wageningen B form: flat face, parabolic back, maximum t at b
  SectionShape b{SectionForm::wageningen_b, 0.04, 0, 0.35};
  EXPECT_DOUBLE_EQ(b.upper(0.35).y, 0.04);
  EXPECT_DOUBLE_EQ(b.lower(0.6).y, 0.0);
  EXPECT_DOUBLE_EQ(b.upper(0).y, 0.0);
  EXPECT_DOUBLE_EQ(b.upper(1).y, 0.0);
  EXPECT_NEAR(b.upper(0.35 + 0.65 / 2).y, 0.04 * 0.75, 1e-15);
}

TEST(PropellerGeometry, P4119SectionsMeasuredBackWithinATenthOfAPercentOfD) {
  const auto p = read_propeller_definition(src("cases/propellers/p4119.json"));
  const auto solids = make_propeller_surface(p, PropellerResolution{});
  expect_closed_with_section_volume(p, solids, integrate(naca66_dtrc_thickness));
  const auto rows = check_sections(p, solids);
  print_sections("P4119 (40 x 30)", rows);
  ASSERT_EQ(rows.size(), p.stations.size() - 1);  // every station but the zero-chord tip
  double worst = 0;
  for (const auto& r : rows) {
    worst = std::max(worst, r.max_error());
    EXPECT_LT(std::abs(r.chord_error), 0.1) << r.r_over_R;
    EXPECT_LT(std::abs(r.pitch_angle_error), 0.1) << r.r_over_R;
    EXPECT_LT(std::abs(r.thickness_error), 0.1) << r.r_over_R;
    EXPECT_LT(std::abs(r.camber_error), 0.1) << r.r_over_R;
    EXPECT_LT(std::abs(r.skew_error), 0.1) << r.r_over_R;
    EXPECT_LT(std::abs(r.rake_error), 0.1) << r.r_over_R;
  }
  std::printf("P4119: largest section error %.4f %% of D\n", worst);
  // the tip closes at r = R
  double rmax = 0;
  for (const auto& v : solids.front().vertices) rmax = std::max(rmax, std::hypot(v.y(), v.z()));
  EXPECT_NEAR(rmax / p.radius(), 1.0, 1e-9);
  // the blades are copies turned by 360/Z deg about the axis
  const auto& b1 = solids[0].vertices;
  const auto& b2 = solids[1].vertices;
  const double a = -2 * pi / 3;  // right-handed: blade 2 lies 120 deg from +z toward +y
  for (std::size_t i = 0; i < b1.size(); i += 97) {
    const Vec3 q(b1[i].x(), std::cos(a) * b1[i].y() - std::sin(a) * b1[i].z(),
                 std::sin(a) * b1[i].y() + std::cos(a) * b1[i].z());
    EXPECT_LT((q - b2[i]).norm(), 1e-12) << i;
  }
  const auto surf = area_ratios_from_surface(solids.front(), p);
  const auto table = area_ratios_from_table(p);
  std::printf("P4119: A_E/A_0 %.4f from the surface, %.4f from the table's c/D; A_P/A_0 %.4f from the surface, "
              "%.4f from the table's c cos(phi)\n",
              surf.expanded, table.expanded, surf.projected, table.projected);
  EXPECT_NEAR(surf.expanded / table.expanded, 1.0, 0.002);
  EXPECT_NEAR(surf.projected / table.projected, 1.0, 0.03);
}

TEST(PropellerGeometry, B575FromTheSeriesTablesAndMeasuredBack) {
  const auto p = read_propeller_definition(src("cases/propellers/b5-75.json"));
  // the case file against wageningen_b.md section 3 (Z >= 4 columns): c/D = K A_E/A_0 / Z,
  // t/D = A_r - B_r Z, b/c, skew from a/c
  struct Row {
    double r, K, A, B, b, a;
  };
  const Row series[] = {{0.2, 1.662, 0.0526, 0.0040, 0.350, 0.617}, {0.3, 1.882, 0.0464, 0.0035, 0.350, 0.613},
                        {0.4, 2.050, 0.0402, 0.0030, 0.351, 0.601}, {0.5, 2.152, 0.0340, 0.0025, 0.355, 0.586},
                        {0.6, 2.187, 0.0278, 0.0020, 0.389, 0.561}, {0.7, 2.144, 0.0216, 0.0015, 0.443, 0.524},
                        {0.8, 1.970, 0.0154, 0.0010, 0.479, 0.463}, {0.9, 1.582, 0.0092, 0.0005, 0.500, 0.351}};
  ASSERT_EQ(p.stations.size(), 9u);
  EXPECT_EQ(p.blades, 5);
  for (std::size_t i = 0; i < 8; ++i) {
    const auto& s = p.stations[i];
    const auto& q = series[i];
    EXPECT_DOUBLE_EQ(s.r_over_R, q.r);
    EXPECT_NEAR(s.chord_over_D, q.K * 0.75 / 5, 1e-9);
    EXPECT_NEAR(s.section.thickness * s.chord_over_D, q.A - 5 * q.B, 5e-7);  // t/c written to 6 digits
    EXPECT_DOUBLE_EQ(s.section.thickness_position, q.b);
    EXPECT_DOUBLE_EQ(s.pitch_over_D, 1.2);
    const double phi = std::atan(1.2 / (pi * q.r));
    EXPECT_NEAR(s.skew, 2 * (0.5 - q.a) * s.chord_over_D * std::cos(phi) / q.r, 1e-6);
  }
  const auto solids = make_propeller_surface(p, PropellerResolution{});
  expect_closed_with_section_volume(p, solids, 2.0 / 3.0);  // parabolic back on a flat face
  const auto rows = check_sections(p, solids);
  print_sections("B5-75 (40 x 30)", rows);
  ASSERT_EQ(rows.size(), 8u);
  for (const auto& r : rows) {
    EXPECT_LT(r.max_error(), 0.1) << r.r_over_R;
    EXPECT_LT(std::abs(r.skew_error), 0.1) << r.r_over_R;
    EXPECT_LT(std::abs(r.rake_error), 0.1) << r.r_over_R;
    // the maximum thickness at b/c, to the chordwise spacing there (pi/(2 N) of the half chord)
    EXPECT_NEAR(r.measured.thickness_position, r.table.section.thickness_position, 0.5 * pi / 40) << r.r_over_R;
  }
  const auto surf = area_ratios_from_surface(solids.front(), p);
  const auto table = area_ratios_from_table(p);
  std::printf("B5-75: A_E/A_0 %.4f from the surface, %.4f from the table's c/D (series: 0.75); A_P/A_0 %.4f from "
              "the surface, %.4f from the table's c cos(phi)\n",
              surf.expanded, table.expanded, surf.projected, table.projected);
  EXPECT_NEAR(surf.expanded / table.expanded, 1.0, 0.002);
  EXPECT_NEAR(surf.expanded, 0.75, 0.02);  // the series' chord factors K integrate to A_E/A_0
}

TEST(PropellerGeometry, ChordwiseRefinementConvergesTheMeasuredSections) {
  const auto p = read_propeller_definition(src("cases/propellers/p4119.json"));
  double prev = 1e9;
  for (int n : {12, 24, 48}) {
    const auto rows = check_sections(p, make_propeller_surface(p, PropellerResolution{n, 20}));
    double worst = 0;
    for (const auto& r : rows) worst = std::max(worst, std::abs(r.thickness_error));
    std::printf("P4119 chordwise %d: largest thickness error %.5f %% of D\n", n, worst);
    EXPECT_LT(worst, prev);
    prev = worst;
  }
}

namespace {
/// The P4119 case with one change, written to a temporary file; the InputError's text.
std::string bad_case_message(const std::string& name, const std::function<void(nlohmann::json&)>& change) {
  auto j = load_json_file(src("cases/propellers/p4119.json"));
  change(j);
  const fs::path f = fs::path(testing::TempDir()) / (name + ".json");
  std::ofstream(f) << j.dump(2);
  try {
    read_propeller_definition(f.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PropellerGeometry, BadBladeTablesNameTheFileTheRowAndTheValue) {
  auto m = bad_case_message("order", [](auto& j) { j["blade"][3]["r_over_R"] = 0.28; });
  EXPECT_NE(m.find("order.json"), std::string::npos) << m;
  EXPECT_NE(m.find("/blade/3/r_over_R"), std::string::npos) << m;
  EXPECT_NE(m.find("increasing"), std::string::npos) << m;
  EXPECT_NE(m.find("0.28"), std::string::npos) << m;

  m = bad_case_message("chord", [](auto& j) { j["blade"][2]["chord_over_D"] = -0.1; });
  EXPECT_NE(m.find("chord.json: /blade/2/chord_over_D"), std::string::npos) << m;
  EXPECT_NE(m.find("-0.1"), std::string::npos) << m;

  m = bad_case_message("pitch", [](auto& j) { j["blade"][5]["pitch_over_D"] = 0; });
  EXPECT_NE(m.find("/blade/5/pitch_over_D"), std::string::npos) << m;
  EXPECT_NE(m.find("r/R = 0.6"), std::string::npos) << m;

  m = bad_case_message("zero-chord", [](auto& j) { j["blade"][7]["chord_over_D"] = 0; });
  EXPECT_NE(m.find("/blade/7/chord_over_D"), std::string::npos) << m;

  m = bad_case_message("section", [](auto& j) { j["blade"][4]["section"] = "naca4412"; });
  EXPECT_NE(m.find("/blade/4/section"), std::string::npos) << m;
  EXPECT_NE(m.find("naca4412"), std::string::npos) << m;
  EXPECT_NE(m.find("naca66-dtrc-a0.8"), std::string::npos) << m;

  m = bad_case_message("tip", [](auto& j) { j["blade"].erase(j["blade"].size() - 1); });
  EXPECT_NE(m.find("r/R = 1"), std::string::npos) << m;

  m = bad_case_message("key", [](auto& j) { j["blade"][1]["camber_over_D"] = 0.01; });
  EXPECT_NE(m.find("/blade/1/camber_over_D"), std::string::npos) << m;

  // an advance ratio of the open-water series outside the case's range
  m = bad_case_message("J-high", [](auto& j) { j["open_water"]["J"][4] = 1.3; });
  EXPECT_NE(m.find("J-high.json: /open_water/J"), std::string::npos) << m;
  EXPECT_NE(m.find("entry 4"), std::string::npos) << m;
  EXPECT_NE(m.find("1.3"), std::string::npos) << m;
  m = bad_case_message("J-low", [](auto& j) { j["open_water"]["J"][0] = 0.2; });
  EXPECT_NE(m.find("/open_water/J"), std::string::npos) << m;
  EXPECT_NE(m.find("[0.5, 1.1]"), std::string::npos) << m;
  EXPECT_NE(m.find("0.2"), std::string::npos) << m;

  // a hub too short for the blade root
  auto j = load_json_file(src("cases/propellers/p4119.json"));
  j["hub"]["upstream_length_over_D"] = 0.15;
  j["hub"]["cap_length_over_D"] = 0.05;
  const fs::path f = fs::path(testing::TempDir()) / "short-hub.json";
  std::ofstream(f) << j.dump(2);
  const auto p = read_propeller_definition(f.string());
  try {
    make_propeller_surface(p, PropellerResolution{});
    ADD_FAILURE() << "no error for a hub that does not hold the root";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("short-hub.json: /hub"), std::string::npos) << e.what();
  }
}
