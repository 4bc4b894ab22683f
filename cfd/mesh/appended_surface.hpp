#pragma once
// Closed triangulated surfaces of the appended DARPA SUBOFF (issue 8 item 1; issue 5's
// "hull with sail" and "hull with four stern planes"), for surface-based meshers
// (OpenFOAM's snappyHexMesh, gmsh) and written as ASCII STL with one named solid per
// part. Geometry: Groves, Huang & Chang 1989 (DTRC/SHD-1298-01), shared/data/reference.md:
//
//   hull   section 1.1, the analytic SuboffHull revolved about the axis: cosine-clustered
//          stations, a pole vertex at nose and tail (R = 0 there)
//   sail   section 1.2: half-thickness Z1(x) (forebody, middle body, the revised 1989
//          afterbody) extruded radially from inside the hull up to y = 1.507813 ft, then
//          the ellipsoidal cap Z2 = sqrt(Z1^2 - (2 (y - 1.507813))^2), whose apex is at
//          1.5625 ft; LE x = 3.032986 ft, TE x = 4.241319 ft, at top dead centre
//   planes section 1.3: NACA 0020 thickness z/c = 0.29690 sqrt(xi) - 0.12600 xi - 0.35160
//          xi^2 + 0.28520 xi^3 - 0.10450 xi^4, chord c(r) = -0.466308 r + 0.88859 ft,
//          straight trailing edge at x = h (baseline h = 13.146284 ft), tip at R_MAX;
//          four of them at 0, 90, 180, 270 deg (cruciform): upper_rudder, stbd_sternplane,
//          lower_rudder, port_sternplane (the names of control_planes.hpp)
//
// Each part is its own closed solid; sail and planes start inside the hull (their roots
// at root_radius, below the hull surface over the whole chord), so a mesher that removes
// everything inside any solid sees the union. Enclosed volumes are the analytic ones up to
// the discretisation (checked by tests/cfd/appended_surface_test.cpp).
//
// Axes: mesh axes of the revolution mesher, x aft from the nose, y starboard, z up, metres.
//
// Plane deflection: each stern plane turns by its angle about its stock, a radial line (the
// plane's span axis, pointing away from the body) at x = stock_x. Sign as in
// control_planes.hpp: right-hand rule about the outward span axis, so +delta_r on the
// upper rudder moves its trailing edge to starboard. The stock position is NOT given by
// Groves et al. or Roddy (reference.md 1.3): freerun assumes it at the quarter chord of the
// chord at mid exposed span (exposed root at the hull radius at the trailing edge), i.e.
// stock_x = h - 0.75 c(r_mid); default_stock_x_ft() computes it.
#include <array>
#include <string>
#include <vector>

#include "freerun/kinematics.hpp"

namespace freerun::cfd {

/// A closed triangulated surface: vertices (m) and outward-oriented triangles.
struct SurfaceSolid {
  std::string name;
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

struct SuboffAppendedSpec {
  bool sail = false;
  bool stern_planes = false;
  double stern_te_ft = 13.146284;  ///< trailing-edge x of the stern planes (baseline; forward 12.729617, aft 13.562950)
  double stock_x_ft = 0;           ///< stock x; <= 0: default_stock_x_ft(stern_te_ft)
  /// Deflections (rad) of upper_rudder, stbd_sternplane, lower_rudder, port_sternplane.
  std::array<double, 4> deflection{0, 0, 0, 0};
  int hull_stations = 240, hull_sectors = 96;  ///< hull resolution
  int chord_points = 40;                       ///< points per section side (sail and planes)
  int span_levels = 16;                        ///< radial levels (sail prism and planes)
  int cap_levels = 8;                          ///< sail cap: angular steps over each half
};

/// Names of the stern planes in the order of SuboffAppendedSpec::deflection.
const std::array<std::string, 4>& suboff_plane_names();
/// Outward span axis of stern plane i, mesh axes.
Vec3 suboff_plane_axis(int i);
/// The assumed stock position (see above), ft.
double default_stock_x_ft(double stern_te_ft);

/// The solids: "hull", then "sail" and the four planes if asked for.
std::vector<SurfaceSolid> make_suboff_surface(const SuboffAppendedSpec& spec);

/// Each solid as a named ASCII STL solid, in one file.
void write_stl_ascii(const std::vector<SurfaceSolid>& solids, const std::string& file);

/// Signed enclosed volume (divergence theorem), m^3: positive for outward normals.
double enclosed_volume(const SurfaceSolid& s);

// Building blocks of the closed surfaces (SUBOFF, body_geometry.hpp, propeller_geometry.hpp).
/// Reverse every triangle if the enclosed volume is negative (normals made outward).
void orient_outward(SurfaceSolid& s);
/// The triangles between two rings of as many vertices, vertex m of `from` to vertex m of `to`.
void triangulate_band(SurfaceSolid& s, const std::vector<int>& from, const std::vector<int>& to);
/// The triangles of a body of revolution between two pole vertices: `rings` rings of
/// `sectors` vertices, vertex m of ring k at index first + k * sectors + m; a fan from the
/// pole `nose` to ring 0, strips between successive rings, a fan from the last ring to `tail`.
void triangulate_revolved(SurfaceSolid& s, int nose, int first, int rings, int sectors, int tail);
/// The triangles of a foil's tip cap: columns col[i] (i = 1 .. n - 1) of 2 M + 1 vertices
/// from the + side over the tip to the - side, a fan from the leading-edge vertex `le` to
/// col[1] and from col[n - 1] to the trailing-edge vertex `te`.
void triangulate_cap(SurfaceSolid& s, int le, int te, const std::vector<std::vector<int>>& col, int n, int M);
/// Edges not shared by exactly two triangles (0 for a closed 2-manifold), and edges whose
/// two triangles traverse them in the same direction (0 for a consistently oriented surface).
struct EdgeCheck {
  int open_or_nonmanifold = 0;
  int misoriented = 0;
};
EdgeCheck check_edges(const SurfaceSolid& s);

/// Analytic volumes (quadrature of the section formulas), m^3.
double suboff_sail_volume_above(double y_root_ft);
double suboff_plane_volume(double r_root_ft);
/// Roots used by make_suboff_surface, ft.
constexpr double suboff_sail_root_ft = 0.6;
constexpr double suboff_plane_root_ft = 0.2;

}  // namespace freerun::cfd
