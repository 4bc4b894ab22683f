// The open-water pieces of the CFD case and the passage mesh:
//  - the case keys `cyclic` and `rotating_frame` (cfd/drivers/cfd_case.hpp) are read with
//    their values, and bad values are InputErrors naming the key;
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "cfd/drivers/cfd_case.hpp"
#include "case_error.hpp"
#include "cfd/drivers/cfd_run.hpp"
#include "cfd/drivers/open_water.hpp"
#include "cfd/mesh/propeller_geometry.hpp"

using namespace freerun;
using namespace freerun::cfd;
namespace fs = std::filesystem;

namespace {
constexpr double pi = 3.14159265358979323846;

fs::path temp_dir(const std::string& what) {
  const fs::path d = fs::temp_directory_path() / ("freerun-" + what + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// A passage case on a stand-in .msh path (the reader checks only that it can be read).
nlohmann::json passage_case(const fs::path& dir) {
  std::ofstream(dir / "stand-in.msh") << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  nlohmann::json j = nlohmann::json::parse(std::ifstream(std::string(FREERUN_SOURCE_DIR) + "/results/p4119-open-water/cfd-template.json"));
  j["mesh"] = {{"kind", "gmsh"}, {"path", (dir / "stand-in.msh").string()}};
  j["flow"]["speed_mps"] = 3.0;
  j["boundaries"] = {{"inlet", {{"type", "velocity_inlet"}}}, {"outlet", {{"type", "pressure_outlet"}}},
                     {"outer", {{"type", "slip"}}},           {"blade", {{"type", "no_slip_wall"}}},
                     {"side_a", {{"type", "cyclic"}}},        {"side_b", {{"type", "cyclic"}}}};
  j["cyclic"] = {{"patch_a", "side_a"}, {"patch_b", "side_b"}, {"axis", {2, 0, 0}}, {"axis_point_m", {0, 0, 0}}, {"sectors", 3}};
  j["rotating_frame"] = {{"axis", {-1, 0, 0}}, {"axis_point_m", {0, 0, 0}}, {"rpm", 600}};
  j["forces"] = {{"patches", {"blade"}}, {"reference_point_m", {0, 0, 0}}, {"reference_area_m2", 1},
                 {"reference_length_m", 1}, {"mesh_axes", "body"}};
  j["output"]["directory"] = (dir / "run").string();
  return j;
}
}  // namespace

TEST(OpenWaterCase, CyclicAndRotatingFrameKeysAreReadAndChecked) {
  const fs::path dir = temp_dir("open-water-case-test");
  const fs::path file = dir / "case.json";
  const nlohmann::json j = passage_case(dir);
  std::ofstream(file) << j.dump(2);
  const CfdCase c = read_cfd_case(file.string());
  ASSERT_TRUE(c.cyclic && c.rotating_frame);
  EXPECT_EQ(c.cyclic->patch_a, "side_a");
  EXPECT_EQ(c.cyclic->sectors, 3);
  EXPECT_DOUBLE_EQ(c.cyclic->axis.x(), 1.0);  // normalised
  EXPECT_NEAR(c.rotating_frame->omega().x(), -600 * 2 * pi / 60, 1e-12);

  auto expect_error = [&](const nlohmann::json& bad, const std::string& key) { test::expect_case_error(file, bad, key); };
  nlohmann::json bad = j;
  bad["cyclic"]["sectors"] = 1;
  expect_error(bad, "/cyclic/sectors");
  bad = j;
  bad["cyclic"]["axis"] = {0, 0, 0};
  expect_error(bad, "/cyclic/axis");
  bad = j;
  bad["cyclic"]["patch_b"] = "side_a";
  expect_error(bad, "/cyclic/patch_b");
  bad = j;
  bad["cyclic"]["angle_deg"] = 120;
  expect_error(bad, "/cyclic/angle_deg");
  bad = j;
  bad["boundaries"]["side_b"]["type"] = "slip";
  expect_error(bad, "/boundaries/side_b/type");
  bad = j;
  bad["boundaries"]["outer"]["type"] = "cyclic";
  expect_error(bad, "/boundaries/outer/type");
  bad = j;
  bad.erase("cyclic");
  expect_error(bad, "/boundaries/side_a/type");
  bad = j;
  bad["rotating_frame"]["rpm"] = 0;
  expect_error(bad, "/rotating_frame/rpm");
  bad = j;
  bad["rotating_frame"]["axis"] = {1, 0};
  expect_error(bad, "/rotating_frame/axis");
  bad = j;
  bad["rotating_frame"].erase("axis_point_m");
  expect_error(bad, "/rotating_frame/axis_point");
  bad = j;
  bad["flow"]["initial_field"] = "potential";
  expect_error(bad, "/flow/initial_field");
  fs::remove_all(dir);
}

// tests/cfd/data/open-water/sector.msh: gmsh's periodic constraint (sector.geo) on a 120 deg
// annular sector; the case couples its sides (couple_case_cyclic) and a few SIMPLE
// iterations run in the turning frame.
TEST(OpenWaterCase, GmshPeriodicSidesPairAndTheCaseRuns) {
  const std::string src = std::string(FREERUN_SOURCE_DIR) + "/tests/cfd/data/open-water/sector-case.json";
  const fs::path dir = temp_dir("open-water-sector-test");
  nlohmann::json j = nlohmann::json::parse(std::ifstream(src));
  j["mesh"]["path"] = std::string(FREERUN_SOURCE_DIR) + "/tests/cfd/data/open-water/sector.msh";
  j["output"]["directory"] = (dir / "run").string();
  std::ofstream(dir / "case.json") << j.dump(2);
  const CfdCase c = read_cfd_case((dir / "case.json").string());
  const Mesh m = load_case_mesh(c);
  check_case_against_mesh(c, m);
  int coupled = 0;
  for (int k = 0; k < m.n_faces() - m.n_internal_faces(); ++k) coupled += m.cyclic.coupled(k) ? 1 : 0;
  EXPECT_EQ(coupled, m.patches[m.find_patch("side_a")].size + m.patches[m.find_patch("side_b")].size);
  EXPECT_GT(coupled, 10);
  RunOptions o;
  o.quiet = true;
  const RunSummary s = run_case(c, o);
  EXPECT_NE(s.status, RunStatus::diverged) << s.message;
  EXPECT_EQ(s.iterations, 20);
  fs::remove_all(dir);
}

// P4119's one-blade passage at the coarse level (cfd/mesh/passage_mesh.hpp): gmsh meshes the
// lofted blade cut out of the sector (each ring two splines, the tip and root capped by
// filling surfaces; a single closed spline per ring never finished the surface mesh), the
// mesh passes the solver's quality checks (non-orthogonality at most 85 deg) with every
// patch present, and the periodic sides pair face for face.
TEST(OpenWaterCase, P4119PassageMeshesAndPassesTheQualityChecks) {
  if (std::system("gmsh --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gmsh on PATH";
  const fs::path dir = temp_dir("open-water-passage-test");
  const auto p = read_propeller_definition(std::string(FREERUN_SOURCE_DIR) + "/cases/propellers/p4119.json");
  PassageMeshSpec spec;
  const std::string msh = mesh_passage(p, spec, (dir / "mesh").string());
  std::ifstream gin(dir / "mesh" / "passage.geo");
  const std::string geo((std::istreambuf_iterator<char>(gin)), std::istreambuf_iterator<char>());
  EXPECT_NE(geo.find("Surface Loop(sblade) = {loft[], stip, sroot} Using Sewing;"), std::string::npos);
  nlohmann::json j = passage_case(dir);
  j["mesh"]["path"] = msh;
  j["boundaries"]["hub"] = {{"type", "no_slip_wall"}};
  std::ofstream(dir / "case.json") << j.dump(2);
  const CfdCase c = read_cfd_case((dir / "case.json").string());
  const Mesh m = load_case_mesh(c);
  check_case_against_mesh(c, m);
  for (const char* patch : {"inlet", "outlet", "outer", "hub", "blade", "side_a", "side_b"})
    EXPECT_GT(m.patches[m.find_patch(patch)].size, 10) << patch;
  int coupled = 0;
  for (int k = 0; k < m.n_faces() - m.n_internal_faces(); ++k) coupled += m.cyclic.coupled(k) ? 1 : 0;
  EXPECT_EQ(coupled, m.patches[m.find_patch("side_a")].size + m.patches[m.find_patch("side_b")].size);
  EXPECT_GT(m.n_cells, 5000);
  fs::remove_all(dir);
}
