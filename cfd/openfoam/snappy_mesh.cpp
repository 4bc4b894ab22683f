#include "cfd/openfoam/snappy_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cfd/mesh/appended_surface.hpp"
#include "cfd/mesh/body_geometry.hpp"
#include "cfd/mesh/revolution_mesher.hpp"
#include "cfd/openfoam/foam_environment.hpp"
#include "freerun/content_hash.hpp"
#include "freerun/hull_geometry.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/json_input.hpp"
#include "freerun/vehicle.hpp"
#include "freerun/version.hpp"

namespace freerun::cfd::openfoam {
namespace {

namespace fs = std::filesystem;
constexpr double ft = 0.3048;

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v + 0.0);
  return b;
}
std::string vec(const Vec3& v) { return "(" + num(v.x()) + " " + num(v.y()) + " " + num(v.z()) + ")"; }

std::string header(const std::string& object) {
  return "/*--------------------------------*- C++ -*----------------------------------*\\\n"
         "  Written by freerun " + std::string(version()) + " for OpenFOAM v1912: literal numbers only\n"
         "\\*---------------------------------------------------------------------------*/\n"
         "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
         "    location    \"system\";\n    object      " + object + ";\n}\n\n";
}

void put(const fs::path& p, const std::string& text, std::string& all) {
  fs::create_directories(p.parent_path());
  write_text_atomic(p.string(), text);
  all += p.filename().string() + "\n" + text;
}

int odd(int n) { return n % 2 ? n : n + 1; }

struct Box {
  double x0, x1, y, z0, z1;  // z0 < 0 < z1 (the sail makes the box taller than wide)
  int nx, ny, nz;
  double dx, dy, dz;
};

struct BodyBox {
  Vec3 lo, hi;
};

BodyBox body_box(const std::vector<SurfaceSolid>& solids) {
  BodyBox b{Vec3::Constant(1e300), Vec3::Constant(-1e300)};
  for (const auto& solid : solids)
    for (const auto& v : solid.vertices) b.lo = b.lo.cwiseMin(v), b.hi = b.hi.cwiseMax(v);
  return b;
}

// the background box about a body from its bounding box (hull axis on y = z = 0)
Box background(const SnappyMeshSpec& s, const BodyBox& body, double cell) {
  Box b;
  b.x0 = body.lo.x() - s.upstream;
  b.x1 = body.hi.x() + s.downstream;
  b.y = s.half_width;
  b.z0 = -s.half_width;
  b.z1 = s.half_width;
  b.nx = std::max(1, static_cast<int>(std::lround((b.x1 - b.x0) / cell)));
  b.ny = odd(std::max(1, static_cast<int>(std::lround(2 * b.y / cell))));
  b.nz = b.ny;
  b.dx = (b.x1 - b.x0) / b.nx;
  b.dy = 2 * b.y / b.ny;
  b.dz = (b.z1 - b.z0) / b.nz;
  return b;
}

// the background box of the analytic SUBOFF hull (nose at x = 0, tail at its length)
Box background(const SnappyMeshSpec& s, double cell_size) {
  return background(s, BodyBox{Vec3::Zero(), Vec3(SuboffHull().length(), 0.0, 0.0)}, cell_size);
}

// the planes a body_geometry file's deflections may name
bool geometry_plane(const std::string& name) {
  return name != "hull" && name != "hub" && name != "sail" && name != "casing" && name.rfind("fairing_", 0) != 0;
}

std::vector<SurfaceSolid> make_solids(const SnappyMeshSpec& s, const std::array<double, 4>& deflection) {
  if (s.hull == "geometry") {
    BodySurfaceOptions o;
    o.resolution = s.stl_resolution;
    for (const auto& [name, deg] : s.deflection_deg) o.deflection[name] = deg * 3.14159265358979323846 / 180.0;
    return make_body_surfaces(read_body_geometry(s.geometry), o);
  }
  SuboffAppendedSpec a;
  a.sail = s.sail;
  a.stern_planes = s.stern_planes;
  a.stern_te_ft = s.stern_te_ft();
  a.deflection = deflection;
  a.hull_stations = s.hull_stations;
  a.hull_sectors = s.hull_sectors;
  return make_suboff_surface(a);
}

}  // namespace

std::array<double, 4> suboff_deflections(const SnappyMeshSpec& s) {
  std::array<double, 4> d{};
  for (int i = 0; i < 4; ++i) {
    const auto it = s.deflection_deg.find(suboff_plane_names()[i]);
    if (it != s.deflection_deg.end()) d[i] = it->second * 3.14159265358979323846 / 180.0;
  }
  return d;
}

std::vector<std::string> SnappyMeshSpec::wall_patches() const {
  if (hull == "geometry") return body_part_names(read_body_geometry(geometry));
  std::vector<std::string> p{"hull"};
  if (sail) p.push_back("sail");
  if (stern_planes)
    for (const auto& n : suboff_plane_names()) p.push_back(n);
  return p;
}

double SnappyMeshSpec::stern_te_ft() const {
  return stern_position == "forward" ? 12.729617 : stern_position == "aft" ? 13.562950 : 13.146284;
}

bool is_snappy_mesh_spec(const std::string& file) {
  try {
    const auto j = load_json_file(file);
    return j.is_object() && j.value("freerun", "") == "openfoam_snappy_mesh";
  } catch (const std::exception&) {
    return false;
  }
}

SnappyMeshSpec read_snappy_mesh_spec(const std::string& file) {
  const nlohmann::json j = load_json_file(file);
  Diagnostics d;
  JsonObjectReader r(j, file, "", d);
  SnappyMeshSpec s;
  s.file = file;
  const std::string tag = r.string("freerun");
  r.require(tag == "openfoam_snappy_mesh", "freerun", "the file type \"openfoam_snappy_mesh\"", "\"" + tag + "\"");
  r.optional_string("note");
  s.hull = r.choice("hull", {"suboff", "geometry"});
  if (s.hull == "geometry") {
    const std::string g = r.string("geometry");
    if (!g.empty()) s.geometry = resolve_relative(file, g);
    if (!g.empty() && !fs::is_regular_file(s.geometry))
      r.error("geometry", "a readable \"body_geometry\" file", "'" + g + "' (" + s.geometry + ")");
    if (const auto v = r.optional_quantity("stl_resolution", Dimension::length)) s.stl_resolution = *v;
    if (r.has("appendages")) r.error("appendages", "no appendages with hull \"geometry\" (its file has the parts)", j["appendages"].dump());
  } else if (!j.contains("appendages") || !j["appendages"].is_array()) {
    r.error("appendages", "an array of appendage names (\"sail\", \"stern_planes\"; [] for the bare hull)",
            j.contains("appendages") ? j["appendages"].dump() : "nothing");
  } else {
    for (std::size_t i = 0; i < j["appendages"].size(); ++i) {
      const auto& a = j["appendages"][i];
      const std::string v = a.is_string() ? a.get<std::string>() : a.dump();
      if (v == "sail") s.sail = true;
      else if (v == "stern_planes") s.stern_planes = true;
      else d.add(file, "/appendages/" + std::to_string(i), "\"sail\" or \"stern_planes\"", v);
    }
  }
  if (s.hull == "suboff") (void)r.raw("appendages");  // mark it read
  if (s.stern_planes) s.stern_position = r.choice("stern_position", {"forward", "baseline", "aft"});
  else if (r.has("stern_position")) r.error("stern_position", "no stern_position without stern_planes", j["stern_position"].dump());
  auto positive = [&](const char* key, double& v) {
    v = r.quantity(key, Dimension::length, 0.0);  // domains: the key table
  };
  positive("upstream", s.upstream);
  positive("downstream", s.downstream);
  positive("half_width", s.half_width);
  positive("cell_size", s.cell_size);
  positive("near_margin", s.near_margin);
  positive("wake_length", s.wake_length);
  positive("wake_radius", s.wake_radius);
  auto level = [&](const char* key, int& v) {
    v = r.integer(key, -1);
  };
  level("level_hull", s.level_hull);
  const bool geometry = s.hull == "geometry";  // its sail, planes and fairings
  if (s.sail || geometry) level("level_sail", s.level_sail);
  if (s.stern_planes || geometry) level("level_planes", s.level_planes);
  s.feature_levels = r.integer("feature_levels", -1);
  level("level_near", s.level_near);
  level("level_wake", s.level_wake);
  s.layers = r.integer("layers", -1);
  if (s.layers > 0) {
    s.layer_expansion = r.number("layer_expansion_ratio", 0);
    if (!r.has("layer_first_cell")) s.layer_final_thickness = r.number("layer_final_thickness", 0);
  }
  if (auto first = r.optional_object("layer_first_cell")) {
    if (s.layers <= 0) r.error("layer_first_cell", "no layer_first_cell without layers", j["layer_first_cell"].dump());
    s.layer_yplus = first->number("yplus");
    const double U = first->quantity("speed", Dimension::velocity);
    const double nu = first->number("kinematic_viscosity_m2ps");
    first->finish();
    // the flat-plate estimate at the body's length; the thickness is set in write_snappy_files
    s.first_layer_thickness = -1;
    s.layer_speed = U, s.layer_nu = nu;
  }
  if (const auto v = r.optional_number("refinement_ratio")) s.refinement_ratio = *v;
  if (auto defl = r.optional_object("deflection_deg")) {
    const std::vector<std::string> names =
        s.hull == "geometry" && d.empty() && !s.geometry.empty()
            ? body_part_names(read_body_geometry(s.geometry))
            : std::vector<std::string>(suboff_plane_names().begin(), suboff_plane_names().end());
    for (const auto& k : defl->keys()) {
      const bool plane = std::find(names.begin(), names.end(), k) != names.end() && (s.hull == "suboff" || geometry_plane(k));
      if (!plane) {
        defl->error(k, "a plane of the " + std::string(s.hull == "suboff" ? "SUBOFF stern planes" : "geometry file's planes"),
                    "'" + k + "'");
        continue;
      }
      s.deflection_deg[k] = defl->number(k);
    }
    if (s.hull == "suboff" && !s.stern_planes && !s.deflection_deg.empty())
      r.error("deflection_deg", "deflections only with stern_planes", j["deflection_deg"].dump());
    defl->finish();
  }
  s.min_patch_faces = r.integer("min_patch_faces", -1);
  if (const auto v = r.optional_integer("stl_hull_stations")) s.hull_stations = *v;
  if (const auto v = r.optional_integer("stl_hull_sectors")) s.hull_sectors = *v;
  if (s.wake_radius > s.half_width) r.error("wake_radius_m", "a wake box inside the background box", format_number(s.wake_radius));
  r.finish();
  d.throw_if_any();
  return s;
}

void write_snappy_files(const SnappyMeshSpec& s, int shift, const std::array<double, 4>& deflection,
                        const std::string& case_dir, std::string& all) {
  const fs::path dir(case_dir);
  // surfaces
  const auto solids = make_solids(s, deflection);
  const BodyBox body = body_box(solids);
  // the cell size ratio between levels: 2 by level shift, or the stated ratio
  const double cell_scale = s.refinement_ratio > 0 ? std::pow(s.refinement_ratio, -shift) : 1.0;
  if (s.refinement_ratio > 0) shift = 0;
  double first_layer = 0;
  if (s.first_layer_thickness != 0)
    first_layer = cell_scale * first_cell_height_for_yplus(s.layer_yplus, s.layer_speed, body.hi.x() - body.lo.x(), s.layer_nu);
  const fs::path tri = dir / "constant" / "triSurface";
  fs::remove_all(tri);
  fs::create_directories(tri);
  for (const auto& solid : solids) {
    const fs::path f = tri / (solid.name + ".stl");
    write_stl_ascii({solid}, f.string());
    all += f.filename().string() + "\n" + file_hash(f.string());
  }
  write_stl_ascii(solids, (tri / "all-parts.stl.txt").string());  // the whole body, one named solid per part (for viewers)

  const Box b = s.hull == "geometry" ? background(s, body, s.cell_size * cell_scale) : background(s, s.cell_size * cell_scale);
  {
    std::string t = header("blockMeshDict");
    t += "convertToMeters 1;\n\nvertices\n(\n";
    const double xs[2] = {b.x0, b.x1}, ys[2] = {-b.y, b.y}, zs[2] = {b.z0, b.z1};
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
          const int ii = (j == 0) ? i : 1 - i;  // 0 1 2 3 counter-clockwise in x-y
          t += "    " + vec(Vec3(xs[ii], ys[j], zs[k])) + "\n";
        }
    t += ");\n\nblocks\n(\n    hex (0 1 2 3 4 5 6 7) (" + std::to_string(b.nx) + " " + std::to_string(b.ny) + " " +
         std::to_string(b.nz) + ") simpleGrading (1 1 1)\n);\n\nedges\n(\n);\n\n";
    t += "boundary\n(\n"
         "    inlet\n    {\n        type patch;\n        faces\n        (\n            (0 4 7 3)\n        );\n    }\n"
         "    outlet\n    {\n        type patch;\n        faces\n        (\n            (1 2 6 5)\n        );\n    }\n"
         "    farfield\n    {\n        type patch;\n        faces\n        (\n            (0 1 5 4)\n"
         "            (3 7 6 2)\n            (0 3 2 1)\n            (4 5 6 7)\n        );\n    }\n);\n\n"
         "mergePatchPairs\n(\n);\n";
    put(dir / "system" / "blockMeshDict", t, all);
  }
  auto lv = [&](int l) { return std::max(0, l + shift); };
  {
    const bool geo = s.hull == "geometry";
    const double L = geo ? body.hi.x() : SuboffHull().length(), R = SuboffHull::r_max_ft * ft;
    const double top = s.sail ? 1.5625 * ft : R;
    const double m = s.near_margin;
    // the near box about the body (SUBOFF: hull radius and sail top, as before)
    const Vec3 near_lo = geo ? Vec3(body.lo - Vec3::Constant(m)) : Vec3(-m, -R - m, -R - m);
    const Vec3 near_hi = geo ? Vec3(body.hi + Vec3::Constant(m)) : Vec3(L + m, R + m, top + m);
    const double x_nose = geo ? body.lo.x() : 0.0;
    std::string t = header("snappyHexMeshDict");
    t += std::string("castellatedMesh true;\nsnap            true;\naddLayers       ") + (s.layers > 0 ? "true" : "false") +
         ";\n\ngeometry\n{\n";
    for (const auto& solid : solids)
      t += "    " + solid.name + ".stl\n    {\n        type triSurfaceMesh;\n        name " + solid.name + ";\n    }\n";
    t += "    nearBox\n    {\n        type searchableBox;\n        min " + vec(near_lo) +
         ";\n        max " + vec(near_hi) + ";\n    }\n";
    t += "    wakeBox\n    {\n        type searchableBox;\n        min " +
         vec(Vec3(x_nose - m, -s.wake_radius, -s.wake_radius)) + ";\n        max " +
         vec(Vec3(L + s.wake_length, s.wake_radius, s.wake_radius)) + ";\n    }\n}\n\n";
    t += "castellatedMeshControls\n{\n    maxLocalCells   3000000;\n    maxGlobalCells  6000000;\n"
         "    minRefinementCells 0;\n    maxLoadUnbalance 0.10;\n    nCellsBetweenLevels 3;\n    features\n    (\n    );\n"
         "    refinementSurfaces\n    {\n";
    for (const auto& solid : solids) {
      // the hull and the casing at the hull's level; the small hub with the planes and fairings
      const bool body_part = solid.name == "hull" || solid.name == "casing";
      const int l = lv(body_part ? s.level_hull : solid.name == "sail" ? s.level_sail : s.level_planes);
      t += "        " + solid.name + "\n        {\n            level (" + std::to_string(l) + " " + std::to_string(l + s.feature_levels) +
           ");\n            patchInfo\n            {\n                type wall;\n            }\n        }\n";
    }
    t += "    }\n    resolveFeatureAngle 30;\n    refinementRegions\n    {\n"
         "        nearBox\n        {\n            mode inside;\n            levels ((1e15 " + std::to_string(lv(s.level_near)) +
         "));\n        }\n        wakeBox\n        {\n            mode inside;\n            levels ((1e15 " +
         std::to_string(lv(s.level_wake)) + "));\n        }\n    }\n";
    // a point in the water, at a non-dyadic fraction of a background cell (never on a face)
    const Vec3 loc(b.x0 + 1.4321 * b.dx, -b.y + 1.4321 * b.dy, b.z0 + 1.4321 * b.dz);
    t += "    locationInMesh " + vec(loc) + ";\n    allowFreeStandingZoneFaces true;\n}\n\n";
    t += "snapControls\n{\n    nSmoothPatch    3;\n    tolerance       2.0;\n    nSolveIter      50;\n    nRelaxIter      5;\n"
         "    nFeatureSnapIter 10;\n    implicitFeatureSnap true;\n    explicitFeatureSnap false;\n"
         "    multiRegionFeatureSnap false;\n}\n\n";
    t += std::string("addLayersControls\n{\n    relativeSizes   ") + (first_layer > 0 ? "false" : "true") +
         ";\n    layers\n    {\n";
    for (const auto& solid : solids)
      t += "        " + solid.name + "\n        {\n            nSurfaceLayers " + std::to_string(s.layers) + ";\n        }\n";
    if (first_layer > 0)  // absolute: the first layer from the target y+, growing by the expansion ratio
      t += "    }\n    expansionRatio  " + num(s.layer_expansion) + ";\n    firstLayerThickness " + num(first_layer) +
           ";\n    minThickness    " + num(0.1 * first_layer) + ";\n    nGrow           0;\n    featureAngle    60;\n";
    else
      t += "    }\n    expansionRatio  " + num(s.layer_expansion) + ";\n    finalLayerThickness " +
           num(s.layer_final_thickness) + ";\n    minThickness    0.1;\n    nGrow           0;\n    featureAngle    60;\n";
    t += "    slipFeatureAngle 30;\n    nRelaxIter      3;\n    nSmoothSurfaceNormals 1;\n    nSmoothNormals  3;\n"
         "    nSmoothThickness 10;\n    maxFaceThicknessRatio 0.5;\n    maxThicknessToMedialRatio 0.3;\n"
         "    minMedialAxisAngle 90;\n    nBufferCellsNoExtrude 0;\n    nLayerIter      50;\n}\n\n";
    t += "meshQualityControls\n{\n    #include \"meshQualityDict\"\n}\n\nmergeTolerance 1e-6;\n";
    put(dir / "system" / "snappyHexMeshDict", t, all);
  }
  put(dir / "system" / "meshQualityDict",
      header("meshQualityDict") +
          "maxNonOrtho     65;\nmaxBoundarySkewness 20;\nmaxInternalSkewness 4;\nmaxConcave      80;\n"
          "minVol          1e-13;\nminTetQuality   1e-15;\nminArea         -1;\nminTwist        0.02;\n"
          "minDeterminant  0.001;\nminFaceWeight   0.05;\nminVolRatio     0.01;\nminTriangleTwist -1;\n"
          "nSmoothScale    4;\nerrorReduction  0.75;\nrelaxed\n{\n    maxNonOrtho     75;\n}\n",
      all);
}

std::string snappy_run_steps(const SnappyMeshSpec& s) {
  std::string sh;
  sh += "step blockMesh blockMesh\n";
  sh += "[ $status = 0 ] && step snappyHexMesh snappyHexMesh -overwrite\n";
  sh += "[ $status = 0 ] && step checkMesh checkMesh\n";
  sh += "# snappyHexMesh can miss a thin part without an error: each part's patch needs " +
        std::to_string(s.min_patch_faces) + " faces\n";
  sh += "if [ $status = 0 ]; then\n  for p in";
  for (const auto& p : s.wall_patches()) sh += " " + p;
  sh += "; do\n    n=$(awk -v p=\"$p\" '$1 == p {f = 1} f && $1 == \"nFaces\" {gsub(\";\", \"\", $2); print $2; exit}' "
        "constant/polyMesh/boundary)\n";
  sh += "    if [ -z \"$n\" ] || [ \"$n\" -lt " + std::to_string(s.min_patch_faces) +
        " ]; then echo \"snappyHexMesh missed part $p (${n:-no} faces)\" | tee -a log.partCheck; status=3; fi\n";
  sh += "  done\nfi\n";
  return sh;
}

std::vector<std::pair<std::string, int>> read_boundary_faces(const std::string& case_dir) {
  std::vector<std::pair<std::string, int>> out;
  std::ifstream in(fs::path(case_dir) / "constant" / "polyMesh" / "boundary");
  if (!in) return out;
  std::string line, name;
  bool body = false;  // past the FoamFile header
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::string a, b;
    w >> a >> b;
    if (a.empty()) continue;
    if (a == "FoamFile") continue;
    if (!body && a == "}") {
      body = true;
      continue;
    }
    if (!body) continue;
    if (b.empty() && a != "{" && a != "}" && a != "(" && a != ")" && std::isalpha(static_cast<unsigned char>(a[0])))
      name = a;
    if (a == "nFaces" && !name.empty()) {
      out.emplace_back(name, std::atoi(b.c_str()));
      name.clear();
    }
  }
  return out;
}

std::string missed_parts(const std::vector<std::string>& parts, int min_faces, const std::string& case_dir) {
  const auto faces = read_boundary_faces(case_dir);
  std::string why;
  for (const auto& p : parts) {
    int n = -1;
    for (const auto& [name, f] : faces)
      if (name == p) n = f;
    if (n < min_faces)
      why += (why.empty() ? "" : "; ") + std::string("snappyHexMesh missed part '") + p + "' (" +
             (n < 0 ? std::string("no patch") : std::to_string(n) + " faces") + ", at least " +
             std::to_string(min_faces) + " expected)";
  }
  return why;
}

int checkmesh_cells(const std::string& case_dir) {
  std::ifstream in(fs::path(case_dir) / "log.checkMesh");
  std::string line;
  while (std::getline(in, line)) {
    const auto k = line.find("cells:");
    if (k != std::string::npos && line.find_first_not_of(" \t") == k) return std::atoi(line.c_str() + k + 6);
  }
  return -1;
}

}  // namespace freerun::cfd::openfoam

namespace freerun::cfd::openfoam {

void mesh_with_snappy(const SnappyMeshSpec& s, int level_shift, const std::string& case_dir) {
  const FoamInstallation foam = require_openfoam(false);
  const fs::path dir(case_dir);
  std::string all;
  write_snappy_files(s, level_shift, suboff_deflections(s), case_dir, all);
  // the dictionaries blockMesh, snappyHexMesh and checkMesh read besides the mesh's own; 17
  // digits write every point as the double it is, so that snappyHexMesh reads blockMesh's
  // mesh as the OpenFOAM backend's cases (binary) do and builds the same mesh from the spec
  // (at 12 digits the points differ by up to 37 mm in the coarse appended SUBOFF's tail cap)
  put(dir / "system" / "controlDict",
      header("controlDict") +
          "application     snappyHexMesh;\nstartFrom       startTime;\nstartTime       0;\nstopAt          endTime;\n"
          "endTime         0;\ndeltaT          1;\nwriteControl    timeStep;\nwriteInterval   1;\nwriteFormat     ascii;\n"
          "writePrecision  17;\nwriteCompression off;\ntimeFormat      general;\nrunTimeModifiable false;\n",
      all);
  put(dir / "system" / "fvSchemes",
      header("fvSchemes") +
          "ddtSchemes\n{\n    default         steadyState;\n}\ngradSchemes\n{\n    default         Gauss linear;\n}\n"
          "divSchemes\n{\n    default         none;\n}\nlaplacianSchemes\n{\n    default         Gauss linear corrected;\n}\n"
          "interpolationSchemes\n{\n    default         linear;\n}\nsnGradSchemes\n{\n    default         corrected;\n}\n",
      all);
  put(dir / "system" / "fvSolution", header("fvSolution") + "solvers\n{\n}\n", all);
  fs::remove_all(dir / "constant" / "polyMesh");
  const std::pair<const char*, const char*> steps[] = {
      {"blockMesh", "blockMesh"}, {"snappyHexMesh", "snappyHexMesh -overwrite"}, {"checkMesh", "checkMesh"}};
  for (const auto& [name, command] : steps) {
    const std::string script = std::string("step-") + name + ".sh";
    write_text_atomic((dir / script).string(), std::string("set -e\n") + command + "\n");
    const std::string log = (dir / (std::string("log.") + name)).string();
    const int rc = run_script(foam, case_dir, script, log);
    fs::remove(dir / script);
    // checkMesh exits 0 also when it finds failed checks; freerun's own quality follows
    if (rc != 0)
      throw FoamError(std::string(name) + " failed (exit status " + std::to_string(rc) + "): see " + log);
  }
  const std::string missed = missed_parts(s.wall_patches(), s.min_patch_faces, case_dir);
  if (!missed.empty()) throw FoamError(missed + ": see " + (dir / "log.snappyHexMesh").string());
}

}  // namespace freerun::cfd::openfoam
