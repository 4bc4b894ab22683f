#pragma once
// A one-blade passage of a propeller in open water, as a gmsh geometry script (.geo, the
// OpenCASCADE kernel) that `gmsh -3` turns into a tetrahedral mesh for read_gmsh.
//
// The passage is the sector of angle 2 pi / Z about the shaft (x) centred on blade_1's
// generator line (+z), between the hub radius and an outer cylinder, from an inlet plane
// upstream to an outlet plane downstream. The hub is taken as a shaft of the hub radius
// through the whole passage (the propeller case's end caps are not modelled), the blade is
// lofted through the generator's section rings (blade_rings, propeller_geometry.hpp; each
// ring two splines, back and face, the tip and root capped by filling surfaces and the
// solid sewn) and cut out of the sector. The two sides carry gmsh's periodic constraint (side_b is side_a
// turned by 2 pi / Z about +x, right-hand rule), so their faces match one for one, as
// pair_cyclic_patches needs. Physical names: inlet, outlet, outer, hub, blade, side_a,
// side_b (volume: fluid).
//
// Sizes from the level: on the blade h_b = c(0.7 R) / (8 sqrt(2)^l), l = 0, 1, 2 for
// coarse, medium, fine; in the far field h_f = 0.25 D / sqrt(2)^l, growing over 0.6 D outside
// a box about the blade row (|x| < 0.2 D, r < 1.05 R; Debian's gmsh has no ANN library for its
// Distance field); gmsh refines further where the
// blade's surface curves (12 elements per 2 pi of curvature). No prism layers: gmsh 4.8's
// boundary-layer field is two-dimensional only, so the wall cell is a tetrahedron of
// about h_b / 4 (the y+ it gives is reported by the run's wall.csv).
#include <string>

#include "cfd/mesh/propeller_geometry.hpp"

namespace freerun::cfd {

struct PassageMeshSpec {
  double upstream_over_D = 1.5;      ///< inlet plane at x = -this D
  double downstream_over_D = 3.0;    ///< outlet plane at x = +this D
  double outer_radius_over_D = 1.5;  ///< outer cylinder
  int level = 0;                     ///< 0 coarse, 1 medium, 2 fine
  PropellerResolution rings{24, 16};  ///< the generator's rings the blade is lofted through
  double size_scale = 1;             ///< all sizes times this (the tests' tiny meshes)
};

/// "coarse" | "medium" | "fine" -> 0, 1, 2; -1 otherwise.
int passage_level_from_string(const std::string& s);

/// The gmsh script of the passage of `p` (its blade_1).
std::string passage_geo(const PropellerDefinition& p, const PassageMeshSpec& s);

/// The blade's element size h_b of the spec, m.
double passage_blade_size(const PropellerDefinition& p, const PassageMeshSpec& s);

}  // namespace freerun::cfd
