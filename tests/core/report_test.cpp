// The report: metric differences against reference data, SVG plots with data, and the
// markdown/HTML pair written next to each other.
#include "freerun/report.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "freerun/input_error.hpp"
#include "freerun/svg_plot.hpp"

using namespace freerun;

namespace {
ReportRun synthetic(const std::string& label, double R, double L) {
  ReportRun r;
  r.label = label;
  for (double t = 0; t <= 60; t += 0.5) {
    TrajectorySample s;
    s.t = t;
    const double a = t / R;
    s.p_N = Vec3(R * std::sin(a), -R * (1 - std::cos(a)), 2.5);
    s.euler.psi = -a;
    s.nu(0) = 1.0;
    s.nu(5) = -1.0 / R;
    r.trajectory.samples.push_back(s);
  }
  r.sidecar = {{"producer", "test"}, {"freerun_version", "x"},
               {"vehicle", {{"reference_length_m", L}}},
               {"manoeuvre", {{"name", "turn-port-20"}, {"execute_time_s", 0.0}}}};
  r.metrics = {{"advance_L", R / L}, {"transfer_L", R / L}, {"tactical_diameter_L", 2 * R / L}};
  return r;
}
}  // namespace

TEST(Report, MetricDifferencesAgainstTheReference) {
  Report rep;
  rep.title = "test";
  rep.runs.push_back(synthetic("a", 5.5, 2.0));
  ReferenceData ref;
  ref.name = "EXP";
  ref.metrics["turn-port-20"] = {{"advance_L", 2.5}, {"transfer_L", 2.75}};
  rep.reference = ref;
  const std::string md = report_markdown(rep, "r");
  // 2.75 vs 2.5 is +10.0 %, 2.75 vs 2.75 is +0.0 %
  EXPECT_NE(md.find("| advance_L | 2.500 | 2.750 | +10.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| transfer_L | 2.750 | 2.750 | +0.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("![Track"), std::string::npos);
}

TEST(Report, SvgHasOnePolylinePerSeriesWithAllPoints) {
  Plot p;
  p.title = "t";
  p.series.push_back({"s1", {0, 1, 2}, {0, 1, 4}, {}, {}, false, false});
  p.series.push_back({"s2", {0, 1, 2}, {1, 1, 1}, {}, {}, true, false});
  const std::string svg = render_svg(p);
  std::size_t n = 0;
  for (auto pos = svg.find("<polyline"); pos != std::string::npos; pos = svg.find("<polyline", pos + 1)) ++n;
  EXPECT_EQ(n, 2u);
  const auto first = svg.find("points=\"", svg.find("<polyline")) + 8;
  const auto end = svg.find('"', first);
  const std::string pts = svg.substr(first, end - first);
  EXPECT_EQ(std::count(pts.begin(), pts.end(), ','), 3);
  const auto ticks = nice_ticks(0, 1, 6);
  ASSERT_EQ(ticks.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(ticks[i], 0.2 * i, 1e-15);
}

// A run that diverged is not drawn; the report says so first, also when nothing else is left.
TEST(Report, NotesComeFirstAndAReportWithoutRunsIsStillWritten) {
  Report rep;
  rep.title = "bb2 quick: zigzag-20-20";
  rep.notes.push_back("the fast model of zigzag-20-20 did not complete: runaway at t = 47.9 s");
  const std::string md = report_markdown(rep, "report"), html = report_html(rep);
  EXPECT_LT(md.find("runaway at t = 47.9 s"), md.find("## ITTC metrics"));
  EXPECT_NE(html.find("<strong>Note.</strong> the fast model of zigzag-20-20"), std::string::npos);
  EXPECT_NO_THROW(report_plots(rep));
}

// The reference file's aliases give another manoeuvre name the same data (the CFD's
// fixed-rpm version of a turn); an alias of a manoeuvre the file does not have is bad input.
TEST(Report, ReferenceAliasesNameTheSameTest) {
  const std::string f = testing::TempDir() + "/marin-aliases.json";
  { std::ofstream(f) << R"({"freerun": "reference_metrics", "name": "EXP", "source": "test",
      "manoeuvres": {"turn-port-20": {"advance_L": 2.5}}, "aliases": {"turn-port-20-cfd": "turn-port-20"}})"; }
  const ReferenceData ref = load_reference_data(f);
  ASSERT_EQ(ref.metrics.count("turn-port-20-cfd"), 1u);
  EXPECT_EQ(ref.metrics.at("turn-port-20-cfd")["advance_L"], 2.5);
  { std::ofstream(f) << R"({"freerun": "reference_metrics", "name": "EXP", "source": "test",
      "manoeuvres": {"turn-port-20": {"advance_L": 2.5}}, "aliases": {"turn-port-20-cfd": "turn-port-40"}})"; }
  try {
    load_reference_data(f);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("turn-port-40"), std::string::npos) << e.what();
  }
}
