// The quality limits a mesh must meet before the solver runs on it (mesh_quality.hpp
// QualityLimits, case keys mesh/max_non_orthogonality_deg, mesh/max_skewness,
// mesh/max_boundary_skewness).
//  - A box sheared by x += a y has every internal face non-orthogonal by atan(a) (the cell
//    centres of a parallelepiped lattice lie along the lattice vectors): a = 12 gives
//    85.24 deg, beyond the 85 deg limit, a = 11 gives 84.81 deg, within it. The sheared box
//    is refused by the case check (before any iteration), with the number of cells at
//    fault, the worst value and where it is; raising the limit with the case key lets it
//    through.
//  - The skewness limit: a split-hex mesh refused when the limit is set below its worst
//    face, with checkMesh's normalised skewness as the worst value.
//  - Out-of-range limits are errors of the case file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "cfd/drivers/cfd_case.hpp"
#include "cfd/mesh/mesh_builder.hpp"
#include "cfd/mesh/mesh_io.hpp"
#include "cfd/mesh/mesh_quality.hpp"
#include "freerun/json_input.hpp"
#include "unstructured_meshes.hpp"

using namespace freerun;
using namespace freerun::cfd;
namespace fs = std::filesystem;

namespace {
Mesh sheared_box(double a) {
  BoxSpec s;
  s.nx = s.ny = 4;
  s.nz = 2;
  return make_box_mesh(s, [a](const Vec3& p) { return Vec3(p.x() + a * p.y(), p.y(), p.z()); });
}

fs::path dir() {
  const fs::path d = fs::temp_directory_path() / ("freerun-quality-test-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// a case on the polyMesh `mesh` (written here), with `mesh_keys` added to its mesh object
CfdCase case_on(const Mesh& mesh, const std::string& name, const nlohmann::json& mesh_keys) {
  const fs::path pm = dir() / (name + "-polyMesh");
  write_polymesh(mesh, pm.string());
  nlohmann::json j = nlohmann::json::parse(
      std::ifstream(std::string(FREERUN_SOURCE_DIR) + "/results/suboff-resistance/cases/wallres-medium-5.92kn.json"));
  j["mesh"] = {{"kind", "polymesh"}, {"path", pm.string()}};
  for (const auto& [k, v] : mesh_keys.items()) j["mesh"][k] = v;
  j["boundaries"] = nlohmann::json::object();
  for (const auto& p : mesh.patches) j["boundaries"][p.name] = {{"type", "velocity_inlet"}};
  j["forces"]["patches"] = {mesh.patches[0].name};
  const fs::path file = dir() / (name + ".json");
  std::ofstream(file) << j.dump(2);
  return read_cfd_case(file.string());
}

std::string refusal(const CfdCase& c) {
  try {
    check_case_against_mesh(c, load_case_mesh(c));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(MeshQualityLimits, NonOrthogonalityBeyondTheLimitIsRefusedWithCountWorstValueAndPlace) {
  const double beyond = std::atan(12.0) * 180 / 3.14159265358979323846;  // 85.236 deg
  EXPECT_NEAR(mesh_quality(sheared_box(12)).max_non_orthogonality_deg, beyond, 1e-9);
  EXPECT_NEAR(mesh_quality(sheared_box(12)).max_normalised_skewness, 0.0, 1e-9);
  const std::string e = refusal(case_on(sheared_box(12), "sheared12", nlohmann::json::object()));
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find("/mesh/max_non_orthogonality_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("at most 85 deg"), std::string::npos) << e;
  EXPECT_NE(e.find("32 of 32 cells"), std::string::npos) << e;  // every cell has such a face
  EXPECT_NE(e.find("worst 85.236"), std::string::npos) << e;
  EXPECT_NE(e.find(" at ("), std::string::npos) << e;
  EXPECT_EQ(e.find("max_skewness"), std::string::npos) << e;  // 0 inside, 12 on the boundary (limit 20)
  // within the limit, or with the limit raised by the case key: accepted
  EXPECT_EQ(refusal(case_on(sheared_box(11), "sheared11", nlohmann::json::object())), "");
  EXPECT_EQ(refusal(case_on(sheared_box(12), "sheared12-raised", {{"max_non_orthogonality_deg", 86}})), "");
}

TEST(MeshQualityLimits, SkewnessBeyondTheLimitIsRefused) {
  const Mesh m = test::split_hex_box(4);
  const MeshQuality q = mesh_quality(m);
  std::printf("split-hex box: non-orthogonality %.2f deg, skewness %.4f internal, %.4f boundary\n",
              q.max_non_orthogonality_deg, q.max_normalised_skewness, q.max_boundary_normalised_skewness);
  ASSERT_GT(q.max_normalised_skewness, 0.1);
  EXPECT_EQ(refusal(case_on(m, "split", nlohmann::json::object())), "");
  const std::string e = refusal(case_on(m, "split-strict", {{"max_skewness", q.max_normalised_skewness / 2}}));
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find("/mesh/max_skewness"), std::string::npos) << e;
  EXPECT_NE(e.find("worst " + format_number(q.max_normalised_skewness)), std::string::npos) << e;
}

TEST(MeshQualityLimits, LimitsOutOfRangeAreCaseErrors) {
  try {
    case_on(sheared_box(1), "bad-limit", {{"max_non_orthogonality_deg", 95}});
    ADD_FAILURE() << "no error for a 95 deg limit";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/mesh/max_non_orthogonality_deg"), std::string::npos) << e.what();
  }
}
