// The appended SUBOFF (AFF-8) as snappyHexMesh cases, without OpenFOAM: the case files
// written (surfaces, background box with odd counts, snappy dictionary naming every part,
// a wall condition and a forces object per part, meshing before the solver in run.sh),
// the rudder deflection mixed to the four planes by the vehicle's cruciform rows, a part
// that snappy missed named at collection, and the forces of the parts in the record.
#include <map>
#include <regex>
#include <sstream>

#include "cfd/mesh/appended_surface.hpp"
#include "cfd/openfoam/foam_environment.hpp"
#include "cfd/openfoam/openfoam_captive.hpp"
#include "cfd/openfoam/snappy_mesh.hpp"
#include "identification/captive_record.hpp"
#include "test_support.hpp"

namespace freerun::cfd::openfoam {
namespace {

using namespace testing;

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* parts[] = {"hull", "sail", "upper_rudder", "stbd_sternplane", "lower_rudder", "port_sternplane"};

CaptiveCfdOptions aff8(const fs::path& out) {
  CaptiveCfdOptions o;
  o.programme = source("cases/suboff/programme-aff8-openfoam.json");
  o.vehicle = source("cases/suboff/vehicle-aff8.json");
  o.mesh = source("cases/suboff/openfoam-aff8-mesh.json");
  o.level = "medium";
  o.out = out.string();
  o.write_only = true;
  return o;
}

TEST(OpenFoamAppended, WriteOnlyWritesTheSnappyCaseOfEveryPart) {
  ScopedEnv no_foam("WM_PROJECT_DIR", "/nonexistent-openfoam");
  const fs::path dir = scratch();
  std::ostringstream log;
  const auto s = run_captive_campaign(aff8(dir / "out"), log);
  ASSERT_EQ(s.cases.size(), 2u) << log.str();
  const fs::path c = s.cases[0];
  for (const char* f : {"system/blockMeshDict", "system/snappyHexMeshDict", "system/meshQualityDict",
                        "system/controlDict", "run.sh", "case.json"})
    EXPECT_TRUE(fs::exists(c / f)) << f;
  EXPECT_FALSE(fs::exists(c / "constant" / "polyMesh"));  // run.sh meshes
  for (const auto& e : fs::recursive_directory_iterator(c)) {
    if (!e.is_regular_file() || e.path().extension() == ".stl" || e.path().extension() == ".txt") continue;
    const std::string t = read_all(e.path());
    if (e.path().filename() == "run.sh") continue;
    for (const char* banned : {"#codeStream", "#calc", "coded", "$"})
      EXPECT_EQ(t.find(banned), std::string::npos) << e.path() << " uses " << banned;
  }
  // background: 0.2 m cells, odd counts across so the axis is at cell centres
  const std::string bm = read_all(c / "system/blockMeshDict");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(bm, m, std::regex("hex \\(0 1 2 3 4 5 6 7\\) \\(([0-9]+) ([0-9]+) ([0-9]+)\\)"))) << bm;
  EXPECT_EQ(std::stoi(m[1]), 63);  // (2.2 + 4.356 + 6) / 0.2 = 62.8
  EXPECT_EQ(std::stoi(m[2]) % 2, 1);
  EXPECT_EQ(std::stoi(m[3]) % 2, 1);
  const std::string sn = read_all(c / "system/snappyHexMeshDict");
  const std::string ctl = read_all(c / "system/controlDict");
  const std::string U = read_all(c / "initial/U");
  for (const char* p : parts) {
    SCOPED_TRACE(p);
    EXPECT_TRUE(fs::exists(c / "constant/triSurface" / (std::string(p) + ".stl")));
    EXPECT_NE(sn.find(std::string(p) + ".stl\n"), std::string::npos);
    EXPECT_TRUE(std::regex_search(sn, std::regex(std::string("\n        ") + p + "\n        \\{\n            level \\(")));
    EXPECT_NE(ctl.find(std::string("    forces_") + p + "\n"), std::string::npos);
    EXPECT_NE(ctl.find(std::string("patches         (") + p + ");"), std::string::npos);
    EXPECT_NE(U.find(std::string("    ") + p + "\n    {\n        type            noSlip;"), std::string::npos);
  }
  EXPECT_NE(ctl.find("patches         (hull sail upper_rudder stbd_sternplane lower_rudder port_sternplane);"),
            std::string::npos);
  EXPECT_NE(sn.find("level (3 3);"), std::string::npos);  // hull at the medium level
  EXPECT_NE(sn.find("level (4 4);"), std::string::npos);  // sail and planes
  EXPECT_NE(sn.find("addLayers       true;"), std::string::npos);
  EXPECT_NE(sn.find("nSurfaceLayers 3;"), std::string::npos);
  EXPECT_NE(sn.find("implicitFeatureSnap true;"), std::string::npos);
  // run.sh: mesh, check the parts, then solve
  const std::string sh = read_all(c / "run.sh");
  const auto b = sh.find("step blockMesh"), sx = sh.find("step snappyHexMesh snappyHexMesh -overwrite"),
             ck = sh.find("step checkMesh"), pc = sh.find("missed part"), so = sh.find("step simpleFoam");
  ASSERT_NE(so, std::string::npos) << sh;
  EXPECT_TRUE(b < sx && sx < ck && ck < pc && pc < so) << sh;
  EXPECT_NE(sh.find("for p in hull sail upper_rudder stbd_sternplane lower_rudder port_sternplane"), std::string::npos);
  // the tow: no deflection; the rudder run: +10 deg on the upper and -10 on the lower rudder
  // (cruciform rows +1 / -1 of the vehicle), sternplanes 0
  const auto tj = load_json_file((c / "case.json").string());
  for (int i = 2; i < 6; ++i) EXPECT_EQ(tj["plane_deflection_deg"][parts[i]].get<double>(), 0.0);
  const auto rj = load_json_file((fs::path(s.cases[1]) / "case.json").string());
  EXPECT_NEAR(rj["plane_deflection_deg"]["upper_rudder"].get<double>(), 10, 1e-12);
  EXPECT_NEAR(rj["plane_deflection_deg"]["lower_rudder"].get<double>(), -10, 1e-12);
  EXPECT_EQ(rj["plane_deflection_deg"]["stbd_sternplane"].get<double>(), 0.0);
  EXPECT_EQ(rj["plane_deflection_deg"]["port_sternplane"].get<double>(), 0.0);
  // and the deflected STL differs from the tow's for the rudders only
  for (const char* p : parts) {
    const bool rudder = std::string(p).find("rudder") != std::string::npos;
    const std::string a = read_all(c / "constant/triSurface" / (std::string(p) + ".stl"));
    const std::string r = read_all(fs::path(s.cases[1]) / "constant/triSurface" / (std::string(p) + ".stl"));
    EXPECT_EQ(a != r, rudder) << p;
  }
}

TEST(OpenFoamAppended, DeflectionWithoutSternPlanesIsBadInput) {
  const fs::path dir = scratch();
  nlohmann::json m = load_json_file(source("cases/suboff/openfoam-aff8-mesh.json"));
  m["appendages"] = {"sail"};
  m.erase("stern_position");
  m.erase("level_planes");
  write_file(dir / "mesh.json", m.dump(1));
  auto o = aff8(dir / "out");
  o.mesh = (dir / "mesh.json").string();
  std::ostringstream log;
  try {
    run_captive_campaign(o, log);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run 'rudder"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stern_planes"), std::string::npos) << e.what();
  }
  // an unknown appendage and a missing "appendages" are named too
  m["appendages"] = {"sail", "ring_wing"};
  write_file(dir / "mesh.json", m.dump(1));
  EXPECT_THROW(read_snappy_mesh_spec((dir / "mesh.json").string()), InputError);
  m.erase("appendages");
  write_file(dir / "mesh.json", m.dump(1));
  try {
    read_snappy_mesh_spec((dir / "mesh.json").string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("appendages"), std::string::npos) << e.what();
  }
}

/// Fabricated outputs of the tow case: boundary with `faces` per part, checkMesh, and
/// steady forces per part (X = drag_i along mesh +x) and their total.
void fake_run(const fs::path& c, const std::vector<int>& faces, const std::vector<double>& drag, int iterations = 300) {
  const auto cj = load_json_file((c / "case.json").string());
  write_file(c / "freerun-started", "");
  std::string bnd = "FoamFile\n{\n    version 2.0;\n}\n\n9\n(\n";
  for (const char* p : {"inlet", "outlet", "farfield"})
    bnd += std::string("    ") + p + "\n    {\n        type            patch;\n        nFaces          100;\n        startFace 0;\n    }\n";
  for (std::size_t i = 0; i < 6; ++i)
    if (faces[i] >= 0)
      bnd += std::string("    ") + parts[i] + "\n    {\n        type            wall;\n        inGroups        1(wall);\n"
             "        nFaces          " + std::to_string(faces[i]) + ";\n        startFace       0;\n    }\n";
  write_file(c / "constant/polyMesh/boundary", bnd + ")\n");
  write_file(c / "log.checkMesh", "Mesh stats\n    points:           200000\n    cells:            123456\n");
  double total = 0;
  for (double d : drag) total += d;
  auto dat = [&](double d, const char* what) {
    std::string f = dat_header(what);
    for (int i = 1; i <= iterations; ++i) {
      std::ostringstream r;
      r.precision(12);
      r << i << "\t(" << d << " 0 0)\t(" << 0.2 * d << " 0 0)\t(" << 0.8 * d << " 0 0)\n";
      f += r.str();
    }
    return f;
  };
  write_file(c / "postProcessing/forces/0/force.dat", dat(total, "Force"));
  write_file(c / "postProcessing/forces/0/moment.dat", dat(0, "Moment"));
  for (std::size_t i = 0; i < 6; ++i) {
    write_file(c / "postProcessing" / ("forces_" + std::string(parts[i])) / "0/force.dat", dat(drag[i], "Force"));
    write_file(c / "postProcessing" / ("forces_" + std::string(parts[i])) / "0/moment.dat", dat(0, "Moment"));
  }
  write_file(c / "log.simpleFoam", "SIMPLE solution converged in " + std::to_string(iterations) + " iterations\nEnd\n");
  write_file(c / "freerun-status", "case_id=" + cj["case_id"].get<std::string>() + " exit=0\n");
}

TEST(OpenFoamAppended, CollectionNamesAMissedPartAndRecordsTheForceOfEachPart) {
  const fs::path dir = scratch();
  std::ostringstream log;
  auto o = aff8(dir / "out");
  run_captive_campaign(o, log);
  const fs::path c = dir / "out/cases/tow";
  o.write_only = false;
  o.collect = true;
  const std::vector<double> drag{80, 12, 2.5, 2.5, 2.5, 2.5};
  // the lower rudder came out with 12 faces: missed
  fake_run(c, {40000, 3000, 900, 900, 12, 900}, drag);
  auto s = run_captive_campaign(o, log);
  ASSERT_FALSE(s.failed.empty());
  EXPECT_NE(s.failed[0].find("tow: snappyHexMesh missed part 'lower_rudder' (12 faces"), std::string::npos) << s.failed[0];
  // no sail patch at all
  fake_run(c, {40000, -1, 900, 900, 900, 900}, drag);
  s = run_captive_campaign(o, log);
  EXPECT_NE(s.failed[0].find("missed part 'sail' (no patch"), std::string::npos) << s.failed[0];
  // all there: the record holds the total, the sidecar each part (body X = -mesh x)
  fake_run(c, {40000, 3000, 900, 900, 900, 900}, drag);
  s = run_captive_campaign(o, log);
  ASSERT_EQ(s.records.size(), 1u) << (s.failed.empty() ? "" : s.failed[0]);
  const auto rec = identification::read_record(s.records[0]);
  EXPECT_NEAR(rec.samples.back().tau[0], -102.0, 1e-9);
  EXPECT_EQ(rec.producer["mesh"]["cells"], 123456);
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_NEAR(rec.producer["part_forces_body_axes"][parts[i]]["X_N"].get<double>(), -drag[i], 1e-9) << parts[i];
}

}  // namespace
}  // namespace freerun::cfd::openfoam

namespace freerun::cfd::openfoam {
namespace {

// The boundary file snappyHexMesh wrote for the AFF-8 tow (134,523 cells,
// results/openfoam-appended): every part found, with its face count.
TEST(OpenFoamAppended, ReadsTheBoundaryThatSnappyWrote) {
  const fs::path c = testing::scratch();
  fs::create_directories(c / "constant/polyMesh");
  fs::copy_file(testing::data("aff8-boundary"), c / "constant/polyMesh/boundary");
  const auto f = read_boundary_faces(c.string());
  ASSERT_EQ(f.size(), 9u);
  EXPECT_EQ(f[0], (std::pair<std::string, int>{"inlet", 225}));
  std::map<std::string, int> n(f.begin(), f.end());
  EXPECT_EQ(n["hull"], 9862);
  EXPECT_EQ(n["sail"], 1164);
  for (const char* p : {"upper_rudder", "stbd_sternplane", "lower_rudder", "port_sternplane"}) EXPECT_EQ(n[p], 334) << p;
  const std::vector<std::string> parts{"hull", "sail", "upper_rudder", "stbd_sternplane", "lower_rudder", "port_sternplane"};
  EXPECT_EQ(missed_parts(parts, 200, c.string()), "");
  const std::string m = missed_parts(parts, 1000, c.string());
  EXPECT_EQ(m.find("'hull'"), std::string::npos) << m;
  EXPECT_NE(m.find("snappyHexMesh missed part 'upper_rudder' (334 faces, at least 1000 expected)"), std::string::npos) << m;
}

}  // namespace
}  // namespace freerun::cfd::openfoam

namespace freerun::cfd::openfoam {
namespace {

// `freerun mesh` on a snappy spec (issue 23 item 2), without OpenFOAM: the levels a stated
// cell size ratio apart, the first prism layer from the target y+ (absolute sizes), the
// deflections and the body_geometry hull (BB2's parts as patches), and bad keys named.
TEST(OpenFoamAppended, MeshSpecLevelsLayersDeflectionsAndGeometryHull) {
  const fs::path dir = scratch();
  auto text = [](const fs::path& p) { return read_all(p); };
  const auto s = read_snappy_mesh_spec(source("cases/suboff/appended-mesh.json"));
  EXPECT_NEAR(s.refinement_ratio, std::sqrt(2.0), 1e-12);
  EXPECT_EQ(s.layer_yplus, 30);
  std::string all;
  write_snappy_files(s, -1, suboff_deflections(s), (dir / "coarse").string(), all);
  write_snappy_files(s, 0, suboff_deflections(s), (dir / "medium").string(), all);
  // background counts: 0.2 m at medium, 0.2 sqrt(2) at coarse; surface levels unchanged
  const std::string bm = text(dir / "medium/system/blockMeshDict"), bc = text(dir / "coarse/system/blockMeshDict");
  const double L = 4.356, length = 2.2 + L + 6.0;
  EXPECT_NE(bm.find("(" + std::to_string(std::lround(length / 0.2)) + " 15 15)"), std::string::npos) << bm;
  EXPECT_NE(bc.find("(" + std::to_string(std::lround(length / (0.2 * std::sqrt(2.0)))) + " 11 11)"), std::string::npos) << bc;
  const std::string sm = text(dir / "medium/system/snappyHexMeshDict"), sc = text(dir / "coarse/system/snappyHexMeshDict");
  EXPECT_NE(sm.find("level (3 3)"), std::string::npos);
  EXPECT_NE(sc.find("level (3 3)"), std::string::npos);
  // the first layer: y+ 30 at 3.046 m/s on the 4.356 m body, h = 2 y+ nu / u_tau, c_f = 0.026 Re^(-1/7)
  // (the writer takes the body's length from its surfaces: to 1e-5)
  const double Re = 3.046 * L / 1.004e-6, utau = 3.046 * std::sqrt(0.5 * 0.026 * std::pow(Re, -1.0 / 7.0));
  const double h = 2 * 30 * 1.004e-6 / utau;
  auto first_layer = [](const std::string& t) {
    const auto k = t.find("firstLayerThickness");
    return k == std::string::npos ? -1.0 : std::atof(t.c_str() + k + 20);
  };
  EXPECT_NE(sm.find("relativeSizes   false"), std::string::npos);
  EXPECT_NEAR(first_layer(sm), h, 1e-5 * h);
  EXPECT_NEAR(first_layer(sc), h * std::sqrt(2.0), 1e-5 * h);
  // a deflection turns the plane's surface; a plane the hull does not have is named
  nlohmann::json j = nlohmann::json::parse(text(source("cases/suboff/appended-mesh.json")));
  j["deflection_deg"] = {{"upper_rudder", 10.0}};
  write_file(dir / "defl.json", j.dump(1));
  const auto d = read_snappy_mesh_spec((dir / "defl.json").string());
  EXPECT_NEAR(suboff_deflections(d)[0], 10.0 * M_PI / 180, 1e-12);
  write_snappy_files(d, 0, suboff_deflections(d), (dir / "defl").string(), all);
  EXPECT_NE(text(dir / "defl/constant/triSurface/upper_rudder.stl"), text(dir / "medium/constant/triSurface/upper_rudder.stl"));
  EXPECT_EQ(text(dir / "defl/constant/triSurface/lower_rudder.stl"), text(dir / "medium/constant/triSurface/lower_rudder.stl"));
  j["deflection_deg"] = {{"bow_plane", 10.0}};
  write_file(dir / "defl.json", j.dump(1));
  try {
    read_snappy_mesh_spec((dir / "defl.json").string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/deflection_deg/bow_plane"), std::string::npos) << e.what();
  }
  // BB2 from its geometry file: every part a wall patch of its own (the casing is part of the hull's solid)
  const auto b = read_snappy_mesh_spec(source("cases/bb2/appended-mesh.json"));
  const auto walls = b.wall_patches();
  for (const char* p : {"hull", "sail", "sail_stbd", "up_stbd", "fairing_down_port", "hub"})
    EXPECT_NE(std::find(walls.begin(), walls.end(), p), walls.end()) << p;
  write_snappy_files(b, 0, suboff_deflections(b), (dir / "bb2").string(), all);
  const std::string sb = text(dir / "bb2/system/snappyHexMeshDict");
  for (const auto& p : walls) EXPECT_NE(sb.find("        " + p + "\n        {\n            level"), std::string::npos) << p;
}

}  // namespace
}  // namespace freerun::cfd::openfoam
