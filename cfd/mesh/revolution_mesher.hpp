#pragma once
// Built-in mesher for bodies of revolution (freerun/hull_geometry.hpp).
//
// A structured grid in the meridian (x, r) half plane is revolved about the x axis. The
// lower boundary runs along the axis from the inlet to the nose, over the hull to the
// tail and along the axis to the outlet; grid lines leave it along the (smoothed) surface
// normal and blend into straight lines to the outer cylinder r = radius_m, so cells are
// hexahedra fitted to the hull, orthogonal at the wall. Axial spacing: Vinokur (1983)
// two-sided tanh stretching in arc length over the hull with prescribed spacings at nose
// and tail, one-sided stretching upstream and downstream. Wall-normal spacing: one-sided
// Vinokur stretching from the first cell height. Cells touching the axis have a collapsed
// edge and become prisms.
//
// Topologies: "wedge" (one cell of angle wedge_angle about the x-y plane, patches
// wedge_neg and wedge_pos of kind wedge, for axisymmetric straight-ahead flow) and "full"
// (cells_theta sectors round the axis). Patches: inlet, outlet, farfield, hull (wall).
//
// Casing (full topology only): a deck casing on top of the hull (the +z side of the mesh,
// which is up in body axes for mesh_axes x_aft), meshed by moving the grid points radially
// outward by the casing height h(x, y) at the wall, faded out with the distance from the
// wall; its wall faces form the patch "casing" (wall), so its forces are reported apart
// from the hull's. The cross-section: full height where |y| <= deck_half_width on the hull,
// a cosine blend to zero at foot_half_width; along x: full height between full_from and
// full_to (from the nose), cosine tapers of taper_fore and taper_aft outside.
//
// Levels: level "medium" uses the given counts; "coarse" and "fine" divide and multiply
// every count (and the nose/tail spacings and first cell height) by the refinement ratio
// r, rounded, so a coarse/medium/fine series has a constant ratio for the GCI.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cfd/mesh/mesh.hpp"
#include "freerun/hull_geometry.hpp"
#include "freerun/json_input.hpp"

namespace freerun::cfd {

/// A tabulated casing shape: height above the hull at x (from the nose) and phi (rad from
/// the top); built from a body_geometry file (cfd/mesh/body_geometry.hpp).
class CasingShape {
 public:
  virtual ~CasingShape() = default;
  virtual double height(double x, double phi) const = 0;
};

/// A deck casing on top of a full-revolution hull (see the header comment). With a
/// `shape`, the height is the shape's and the parametric fields other than height
/// (its maximum) and fade_length are unused.
struct CasingSpec {
  double height = 0;           ///< m, deck above the hull's top (0: no casing)
  double deck_half_width = 0;  ///< m, lateral half width of the full-height deck, measured on the hull
  double foot_half_width = 0;  ///< m, lateral half width where the casing meets the hull
  double full_from = 0, full_to = 0;   ///< m from the nose: full height between these
  double taper_fore = 0, taper_aft = 0;  ///< m, cosine tapers to zero height outside them
  double fade_length = 0;  ///< m, distance from the wall over which the displacement fades to 0
  std::shared_ptr<const CasingShape> shape;  ///< tabulated shape (optional)
  bool present() const { return height > 0; }
  /// Height at axial position x (from the nose) and lateral position y = r sin(phi) on
  /// the hull of radius r there, phi the angle from the top.
  double height_at(double x, double y, double r) const;
};

struct RevolutionMeshSpec {
  std::string hull = "suboff";     ///< make_hull() name
  std::string topology = "wedge";  ///< wedge | full
  /// optional: stretch the named hull to this length and maximum diameter (x and r
  /// scaled separately; <= 0: the hull's own), keys hull_length_m, hull_diameter_m
  double hull_length = 0, hull_diameter = 0;
  /// hull "geometry": offsets of a body_geometry file (key "geometry": {"file", "offsets",
  /// "casing", "casing_fade_length_m"}), x from the nose, m
  std::vector<double> offsets_x, offsets_r;
  std::string geometry_file;
  double wedge_angle = 5.0 * 3.14159265358979 / 180.0;  ///< rad
  double upstream = 0, downstream = 0, radius = 0;      ///< m: domain extents from nose/tail/axis
  int cells_upstream = 0, cells_body = 0, cells_downstream = 0, cells_normal = 0, cells_theta = 1;
  double nose_spacing = 0, tail_spacing = 0;  ///< m, axial arc-length spacing at nose and tail
  double first_cell_height = 0;               ///< m
  double refinement_ratio = 1.4142135623730951;
  /// Key "cells_theta_even" (optional, false when absent): the coarse and fine levels round
  /// their scaled sector count to the nearest even number (with 22 at medium: 16 and 32, not
  /// 16 and 31), so that every level is left-right symmetric, as a casing on top needs.
  bool cells_theta_even = false;
  /// Meridian grid. "c": the lower boundary runs along the upstream axis into the nose
  /// and from the tail along the wake axis (90 deg corners at both ends, poor cells at a
  /// blunt nose); "o": the hull alone is the lower boundary, the upstream and wake axes are
  /// the first and last wall-normal grid lines (leaving nose and tail along the normal),
  /// the outer boundary is a quarter ellipse (inlet), the cylinder (farfield) and a
  /// quarter ellipse (outlet); cells_upstream and cells_downstream are then unused.
  std::string meridian_topology = "c";
  double normal_extent = 0.1;  ///< "o": lines follow the wall normal for this fraction of their length, then turn to their outer point
  int normal_smoothing_passes = 0;  ///< "o": averaging passes of the wall normals (kinks of the profile)
  int smoothing_iterations = 0;  ///< elliptic smoothing sweeps of the meridian grid (0: algebraic grid)
  double wall_layer_fraction = 0;  ///< wall-normal layer kept from the wall: this fraction of the local wall spacing
  CasingSpec casing;  ///< optional key "casing"; full topology only
  /// Optional key "appendage_band": {"spacing_m", "distance_m"}: the wall-normal spacing
  /// grows geometrically (ratio at most 1.15) from the first cell to `spacing` (the medium
  /// level's; scaled with the level like the first cell height), stays at most `spacing`
  /// out to `distance` from the wall along every grid line, then stretches (one-sided
  /// Vinokur) to the outer boundary: the cells that span actuator-surface planes and a
  /// sail. 0: none.
  double band_spacing = 0, band_distance = 0;
  /// Optional key "axial_bands": [{"from_m", "to_m", "spacing_m"}]: over the hull between
  /// from and to (x from the nose) the spacing along the hull is at most `spacing` (the
  /// medium level's, scaled with the level), growing by at most 15 % per cell outside
  /// the band to the Vinokur spacing of cells_body; the cells along the hull are then more
  /// than cells_body (revolution_mesh_cells counts them).
  struct AxialBand {
    double from = 0, to = 0, spacing = 0;
  };
  std::vector<AxialBand> axial_bands;
  /// Optional key "sector_centre_deg" (full topology): the sectors are turned so that a
  /// row of cell centres lies at this angle from +y towards +z (45 for an X-stern's planes
  /// at 45, 135, 225 and 315 deg when the sector count is a multiple of 4); absent: the
  /// first sector starts at +y.
  std::optional<double> sector_centre_deg;
  /// The turn of the sectors, in sectors, for cells_theta (0 without sector_centre_deg).
  double sector_offset() const;
  /// Check; one Diagnostic per bad field.
  void validate(Diagnostics& d, const std::string& file) const;
};

enum class MeshLevel { coarse, medium, fine };
MeshLevel mesh_level_from_string(const std::string& s, const std::string& file);
std::string to_string(MeshLevel l);

/// Spec at a level (counts and spacings scaled by the refinement ratio).
RevolutionMeshSpec at_level(const RevolutionMeshSpec& medium, MeshLevel level);

/// First cell height for a target y+ at the first cell centre (y_P = h/2) from the flat
/// plate skin friction at Re_L, c_f = 0.026 Re_L^(-1/7) (White 2006): h = 2 y+ nu / u_tau.
double first_cell_height_for_yplus(double yplus, double speed, double length, double nu);

/// Read a "cfd_mesh" JSON file (cases/suboff/cfd-mesh.json).
RevolutionMeshSpec read_revolution_mesh_spec(const std::string& file);

/// Cells of the meridian grid times the sectors (the casing's cells not counted): the
/// size make_revolution_mesh checks against the memory limit before it allocates.
double revolution_mesh_cells(const RevolutionMeshSpec& spec);
/// Cells along the hull: cells_body, or more with axial bands.
int revolution_mesh_body_cells(const RevolutionMeshSpec& spec);

/// Memory per cell, bytes. The mesher with its polyMesh: peak resident size grows by
/// 1.46 kB per cell from the SUBOFF medium to the fine mesh (17,600 and 35,256 cells:
/// 38.1 and 63.4 MB). A solver's fields, matrices and mesh: 2.3 kB per cell resident in
/// the first iterations of the SUBOFF medium resistance run (39 MB), taken as 6 kB for
/// the turbulence model's and the linear solvers' work arrays not measured apart.
inline constexpr double mesh_bytes_per_cell = 1500.0;
inline constexpr double solver_bytes_per_cell = 6000.0;

/// Refuse (InputError naming `file` and the cell-count keys, freerun/resource_limits.hpp)
/// a spec whose mesh, with a solver when `with_solver`, exceeds the memory limit.
void check_revolution_mesh_memory(const RevolutionMeshSpec& spec, const std::string& file, bool with_solver);

Mesh make_revolution_mesh(const RevolutionMeshSpec& spec);

/// The hull of a spec: make_hull(spec.hull), stretched to hull_length / hull_diameter if given.
std::unique_ptr<HullForm> make_mesh_hull(const RevolutionMeshSpec& spec);

/// Vinokur (1983) stretching: n+1 points in [0,1] with first spacing ds0 and last ds1
/// (either may be <= 0 for "free").
std::vector<double> vinokur_distribution(int n, double ds0, double ds1);

}  // namespace freerun::cfd
