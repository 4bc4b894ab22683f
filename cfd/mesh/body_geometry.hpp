#pragma once
// An appended submarine defined by its equations and sections (a "body_geometry" file such
// as cases/bb2/geometry.json), and the one generator that turns it into what the meshers
// take:
//
//  - the revolution mesher's input: tabulated hull offsets (hull and hub as one profile)
//    and the deck casing as a height over the hull, h(x, phi) = h_cl(x) f(phi)
//    (revolution_offsets, revolution_casing; read by the mesh spec's "hull": "geometry");
//  - closed, consistently oriented triangulated solids, one per part, for snappyHexMesh
//    and gmsh (make_body_surfaces; written by `freerun geometry`), with the SUBOFF writer's
//    SurfaceSolid, write_stl_ascii and checks (appended_surface.hpp).
//
// The file is given at the data's scale and axes (x aft from the data origin, y starboard,
// z up from the shaft axis) and divided by scale_ratio. Generated geometry is in the
// revolution mesher's axes: x aft from the nose tip (hull.nose.start_x_m), y starboard,
// z up, metres at model scale.
//
// Parts:
//   hull        the body of revolution with the casing on top, up to hull.tail.end_x_m,
//               closed there by a flat disc (inside the hub)
//   hub         a cylinder of hub.radius_m from hub.start_x_m (inside the hull) to
//               cylinder_end_x_m and a half ellipsoid to end_x_m
//   sail        NACA four-digit section (closed trailing edge, coefficient -0.1036)
//               extruded from root_z_m (inside the casing) to cap_start_z_m, then a cap
//               whose height at each chord station is (top_z - cap_start_z) t(x)/t_max
//   sail_stbd, sail_port   NACA four-digit planes from root_y_m (inside the sail) to the
//               tip, straight to tip_y - t_max/2 and closed by a cap of the local
//               half-thickness
//   up_stbd, up_port, down_port, down_stbd   the X-planes at 45, 135, 225, 315 deg from +y
//               toward +z: planform tabulated along the span s (leading and trailing edge,
//               thickness, linear between and beyond the stations), from inner_s_m to a
//               straight part ending at straight_tip_s_m and a cap reaching tip_s_m
//   fairing_<plane>  the fixed root fairings: a NACA four-digit foil of constant chord and
//               thickness from inner_s_m (inside the hull) to outer_s_m, flat outer end
//
// Plane deflections turn a plane about its hinge axis (the X-planes: the radial span axis
// at the hinge x; the sail planes: the lateral axis through the hinge point), right-hand
// rule about the outward span axis as in appended_surface.hpp.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cfd/mesh/appended_surface.hpp"
#include "cfd/mesh/revolution_mesher.hpp"
#include "freerun/hull_geometry.hpp"

namespace freerun::cfd {

/// A monotone piecewise-cubic interpolant (Fritsch & Carlson 1980), constant outside.
class MonotoneCubic {
 public:
  MonotoneCubic() = default;
  MonotoneCubic(std::vector<double> x, std::vector<double> y);
  double operator()(double x) const;
  bool empty() const { return x_.empty(); }

 private:
  std::vector<double> x_, y_, d_;
};

/// Piecewise-linear interpolation, extrapolated linearly beyond the first and last points.
double linear_extrapolated(const std::vector<double>& x, const std::vector<double>& y, double v);

struct BodyGeometry {
  std::string file, name;
  double scale_ratio = 1.0;  ///< given length / generated length

  // all lengths below in the file's units and axes (full scale)
  struct Hull {
    double radius = 0;
    double nose_start_x = 0, nose_length = 0, nose_inner_exponent = 2, nose_outer_exponent = 2;
    double tail_start_x = 0, tail_length = 0, tail_exponent = 2, end_x = 0;
  } hull;
  struct Casing {
    bool present = false;
    double top_z = 0;                        ///< deck height over the middle body
    std::vector<double> section_y, section_z;  ///< middle-body section, |y| and z
    double fore_end_x = 0, aft_end_x = 0;      ///< where the casing meets the hull
    std::vector<double> profile_x, profile_z;  ///< centreline top between the ends
  } casing;
  struct Sail {
    bool present = false;
    double thickness_ratio = 0, chord = 0, leading_edge_x = 0;
    double root_z = 0, cap_start_z = 0, top_z = 0;
  } sail;
  struct SailPlanes {
    bool present = false;
    double thickness_ratio = 0, chord = 0, leading_edge_x = 0, z = 0;
    double root_y = 0, tip_y = 0, hinge_chord_fraction = 0.25;
  } sail_planes;
  struct SternPlanes {
    bool present = false;
    std::vector<double> s, leading_edge_x, trailing_edge_x;  ///< planform stations
    std::vector<double> thickness_s, thickness;               ///< thickness stations
    double inner_s = 0, straight_tip_s = 0, tip_s = 0;
    double hinge_s = 0, hinge_chord_fraction = 0.25;
    bool fairing = false;
    double fairing_leading_edge_x = 0, fairing_trailing_edge_x = 0, fairing_thickness = 0;
    double fairing_inner_s = 0, fairing_outer_s = 0;
  } stern_planes;
  struct Hub {
    bool present = false;
    double start_x = 0, cylinder_end_x = 0, end_x = 0, radius = 0;
  } hub;

  // ---- evaluation, in the file's units and axes ----
  /// Hull radius (without casing) at x.
  double hull_radius(double x) const;
  /// Radius of the hull-and-hub profile the revolution mesher takes.
  double profile_radius(double x) const;
  /// Casing height above the hull at x, phi (rad from the top, |phi| <= pi/2; 0 below).
  double casing_height(double x, double phi) const;
  /// Stern plane planform at span s: leading edge, trailing edge, thickness.
  double stern_le(double s) const { return linear_extrapolated(stern_planes.s, stern_planes.leading_edge_x, s); }
  double stern_te(double s) const { return linear_extrapolated(stern_planes.s, stern_planes.trailing_edge_x, s); }
  double stern_thickness(double s) const {
    return linear_extrapolated(stern_planes.thickness_s, stern_planes.thickness, s);
  }
  /// Hinge x of the stern planes and of the sail planes (file units).
  double stern_hinge_x() const;
  double sail_plane_hinge_x() const;
  /// Nose tip x (the generated axes' origin).
  double origin_x() const { return hull.nose_start_x; }
  /// Profile end (tail of the hub, or of the hull without a hub).
  double profile_end_x() const;

 private:
  friend BodyGeometry parse_body_geometry(const nlohmann::json&, const std::string&, Diagnostics&);
  void prepare();
  MonotoneCubic profile_h_, section_f_;
};

BodyGeometry parse_body_geometry(const nlohmann::json& j, const std::string& file, Diagnostics& d);
/// Read a "body_geometry" file through the strict reader; InputError with every problem.
BodyGeometry read_body_geometry(const std::string& file);

/// The revolution mesher's offsets (model scale, x from the nose tip): `stations` points,
/// uniform in arc length of the profile.
TabulatedHull revolution_offsets(const BodyGeometry& g, int stations = 600);
struct RevolutionOffsets {
  std::vector<double> x, r;
};
RevolutionOffsets revolution_offset_table(const BodyGeometry& g, int stations = 600);
/// The casing as the revolution mesher's CasingSpec (tabulated shape), model scale.
CasingSpec revolution_casing(const BodyGeometry& g, double fade_length);

/// Part names in the order make_body_surfaces writes them (present parts only).
std::vector<std::string> body_part_names(const BodyGeometry& g);

struct BodySurfaceOptions {
  double resolution = 0.01;  ///< target edge length along the surfaces, m (generated scale)
  std::map<std::string, double> deflection;  ///< rad, by plane name
};
std::vector<SurfaceSolid> make_body_surfaces(const BodyGeometry& g, const BodySurfaceOptions& o = {});

/// Unit outward span axis of X-plane i (0 up_stbd, 1 up_port, 2 down_port, 3 down_stbd).
Vec3 x_plane_axis(int i);
const std::vector<std::string>& x_plane_names();

/// Shortest distance from p to a triangulated surface.
double distance_to_surface(const SurfaceSolid& s, const Vec3& p);

/// Volume and exposed area of the union of closed solids by ray casting along x on a
/// (y, z) grid of the given spacing; a triangle counts as wetted when its centroid is
/// inside no other solid.
struct AssemblyMeasure {
  double volume = 0, wetted_area = 0;
  std::map<std::string, double> part_wetted_area, part_volume;
  int rays = 0, odd_rays = 0;  ///< rays with an odd number of crossings (skipped)
};
AssemblyMeasure measure_assembly(const std::vector<SurfaceSolid>& solids, double spacing);

}  // namespace freerun::cfd
