#pragma once
// PLOT3D structured grids (single block, 2-D or 3-D, whole format), as the NASA Turbulence
// Modeling Resource distributes its grids (turbmodels.larc.nasa.gov; the flat plate's
// `*.p2dfmt`):
//   formatted:   nbl (optional, must be 1); idim jdim [kdim]; then all x, all y [, all z],
//                i fastest, free-format numbers
//   unformatted: the same records as Fortran sequential records (4-byte length markers,
//                either byte order of the host, 4- or 8-byte reals, told by the length)
// A 2-D grid (x, y) becomes a mesh one cell thick in z, its two z sides symmetry planes
// (the solver's 2-D condition); a 3-D grid becomes hexahedra directly. Patches are the
// block's sides (imin, imax, jmin, jmax, kmin, kmax, or front/back for the extruded 2-D
// grid) unless a side is split by x, as the flat plate's jmin is into the symmetry ahead of
// the plate and the wall.
#include <string>
#include <vector>

#include "cfd/mesh/mesh.hpp"

namespace freerun::cfd {

struct Plot3dGrid {
  int ni = 0, nj = 0, nk = 1;  ///< points per direction (nk = 1 for a 2-D grid)
  bool two_d = false;
  std::vector<Vec3> xyz;       ///< i fastest, then j, then k
  const Vec3& at(int i, int j, int k = 0) const { return xyz[i + ni * (j + nj * k)]; }
};

/// Read a formatted or unformatted (Fortran sequential) PLOT3D grid; `dims` 2 or 3 (a 2-D
/// file has no kdim and no z). Throws InputError naming the file on anything else (several
/// blocks, short data, non-numbers, non-positive dimensions).
Plot3dGrid read_plot3d(const std::string& file, int dims);
/// Write a formatted PLOT3D grid (nbl = 1; 2-D if grid.two_d).
void write_plot3d(const Plot3dGrid& grid, const std::string& file);

/// One block side, or the part of it with x in [x_from, x_to) measured at the face centre.
struct Plot3dPatch {
  std::string side;  ///< imin imax jmin jmax kmin kmax
  std::string name;
  PatchKind kind = PatchKind::patch;
  double x_from = -1e300, x_to = 1e300;
};

/// The mesh of a grid. A 2-D grid is extruded by `thickness` in z, its z sides in patches
/// "front" and "back" of kind symmetry. Faces of a side not claimed by `patches` go to a
/// patch named after the side (kind patch). The grid's i, j (, k) must be right-handed in
/// x, y (, z); a left-handed grid is an InputError.
Mesh plot3d_mesh(const Plot3dGrid& grid, const std::vector<Plot3dPatch>& patches, double thickness, const std::string& source);

/// The flat plate of the Turbulence Modeling Resource (2DZP): jmin from x = 0 on is the wall
/// "plate" (to x = 2, the grid's end), ahead of it the symmetry plane "symmetry"; imin "inflow",
/// imax "outflow", jmax "top"; front/back symmetry. Thickness 0.01 (any: the flow is 2-D).
Mesh tmr_flat_plate_mesh(const Plot3dGrid& grid, const std::string& source);

}  // namespace freerun::cfd
