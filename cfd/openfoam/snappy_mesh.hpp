#pragma once
// A snappyHexMesh mesh of the appended SUBOFF for the OpenFOAM backend (issue 8 item 1):
// the mesh spec file ("freerun": "openfoam_snappy_mesh", given with --mesh) names the
// appendages explicitly and the background box, refinement and layers; the case gets
//
//   constant/triSurface/<part>.stl  one closed solid per part (cfd/mesh/appended_surface.hpp),
//                                   the stern planes turned by the run's deflections
//   system/blockMeshDict            the background box: patches inlet (x min), outlet
//                                   (x max), farfield (the four sides); odd cell counts
//                                   across y and z, so that the hull axis passes through
//                                   cell centres (openfoam-debian12.md 6.8)
//   system/snappyHexMeshDict        one surface per part (its patch), refinement levels
//                                   per part, a near box and a wake box, implicit feature
//                                   snapping (no surfaceFeatureExtract), optional layers
//   system/meshQualityDict          literal quality controls
//
// and run.sh meshes (blockMesh, snappyHexMesh -overwrite, checkMesh) before the solver
// and stops with an error naming any part whose patch came out with fewer than
// min_patch_faces faces (snappy can silently miss a thin body; openfoam-debian12.md 6.8).
// Every number written is a literal.
//
// Levels: --level coarse / medium / fine shift every refinement level by -1 / 0 / +1
// (cell size ratio 2), or, with "refinement_ratio" r, keep the levels and divide the
// background cell size (so every cell size, and the first layer's thickness) by r^shift.
//
// The hull is SUBOFF (Groves et al., cfd/mesh/appended_surface.hpp) or, with "hull":
// "geometry", the parts of a "body_geometry" file (cfd/mesh/body_geometry.hpp: BB2's hull,
// casing, sail, sail planes, X-planes, fairings, hub), its planes turned by
// "deflection_deg" about their hinges before meshing. "layer_first_cell" sizes the first
// prism layer from a target y+ ({"yplus", "speed_m_s", "kinematic_viscosity_m2ps"}, the
// flat-plate skin friction at the hull length: revolution_mesher.hpp's
// first_cell_height_for_yplus); without it the layers are relative to the local cell.
//
// `freerun mesh SPEC --level L -o DIR` meshes such a spec with blockMesh, snappyHexMesh
// and checkMesh (mesh_with_snappy) and reports freerun's own mesh quality of the result.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "freerun/kinematics.hpp"

namespace freerun::cfd::openfoam {

struct SnappyMeshSpec {
  std::string file;                 ///< where it was read from
  std::string hull = "suboff";      ///< "suboff" or "geometry"
  std::string geometry;             ///< hull "geometry": the body_geometry file (resolved path)
  double stl_resolution = 0.01;     ///< hull "geometry": edge length of its STL, m (generated scale)
  std::map<std::string, double> deflection_deg;  ///< plane deflections, deg, by part name
  double refinement_ratio = 0;      ///< > 1: cell size ratio between levels; 0: level shift (ratio 2)
  double first_layer_thickness = 0;  ///< -1: sized from layer_first_cell (write_snappy_files); 0: relative layers
  double layer_yplus = 0, layer_speed = 0, layer_nu = 0;  ///< layer_first_cell: target y+, speed m/s, nu m^2/s
  bool sail = false, stern_planes = false;  ///< "appendages": ["sail", "stern_planes"] (required, may be [])
  std::string stern_position = "baseline";  ///< forward | baseline | aft (required with stern_planes)
  double upstream = 0, downstream = 0, half_width = 0;  ///< m: box from nose, from tail, |y|,|z| (required)
  double cell_size = 0;             ///< m, background cells (required); counts rounded, y/z made odd
  int level_hull = 0, level_sail = 0, level_planes = 0;  ///< surface levels (min)
  int feature_levels = 0;           ///< max surface level = min + this (where curvature exceeds 30 deg)
  int level_near = 0, level_wake = 0;  ///< box levels
  double near_margin = 0;           ///< m: near box = body box grown by this
  double wake_length = 0, wake_radius = 0;  ///< m: wake box from the nose to tail + wake_length, |y|,|z| < wake_radius
  int layers = 0;                   ///< prism layers on every wall (0: none)
  double layer_expansion = 1.2, layer_final_thickness = 0.5;  ///< relative to the local cell
  int min_patch_faces = 0;          ///< a part with fewer faces is an error
  int hull_stations = 240, hull_sectors = 96;  ///< STL resolution

  /// Wall patches in order: hull, sail, the four planes (as asked for).
  std::vector<std::string> wall_patches() const;
  double stern_te_ft() const;
};

/// Read and check the spec (InputError naming the file and key).
SnappyMeshSpec read_snappy_mesh_spec(const std::string& file);
/// Whether a JSON file is a snappy mesh spec (its "freerun" tag).
bool is_snappy_mesh_spec(const std::string& file);

/// Write the STLs, blockMeshDict, snappyHexMeshDict and meshQualityDict into the case
/// (level_shift -1/0/+1 from --level; deflections in suboff_plane_names() order, rad).
/// Each file's text is appended to `all` (for the case id).
void write_snappy_files(const SnappyMeshSpec& s, int level_shift, const std::array<double, 4>& deflection,
                        const std::string& case_dir, std::string& all);

/// The shell lines of run.sh that mesh the case and check the patches (sets status).
std::string snappy_run_steps(const SnappyMeshSpec& s);

/// Face counts of constant/polyMesh/boundary, by patch ("" name -> -1 if unreadable).
std::vector<std::pair<std::string, int>> read_boundary_faces(const std::string& case_dir);
/// "" if every one of `parts` has a patch of at least min_faces faces, else which were missed.
std::string missed_parts(const std::vector<std::string>& parts, int min_faces, const std::string& case_dir);
/// Cells of the mesh from log.checkMesh, or -1.
int checkmesh_cells(const std::string& case_dir);

/// The deflections of the SUBOFF stern planes in suboff_plane_names() order, rad.
std::array<double, 4> suboff_deflections(const SnappyMeshSpec& s);

/// Mesh the spec in `case_dir` at level_shift -1/0/+1: the STLs and dictionaries
/// (write_snappy_files), then blockMesh, snappyHexMesh -overwrite and checkMesh, each
/// logged to case_dir/log.<step>, and the parts' patch check. A step that fails throws
/// FoamError naming the step, its exit status and its log.
void mesh_with_snappy(const SnappyMeshSpec& s, int level_shift, const std::string& case_dir);

}  // namespace freerun::cfd::openfoam
