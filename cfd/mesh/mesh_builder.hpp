#pragma once
// Assemble a face-addressed Mesh from cells given as lists of outward-oriented polygons
// (hexahedra, prisms, degenerate hexahedra with collapsed edges, ...). Shared faces are
// matched by their point sets; an unmatched face is a boundary face and is put in the
// patch its cell face was tagged with. Repeated consecutive points in a polygon are
// removed and polygons left with fewer than three distinct points (collapsed faces on
// an axis) are dropped, so a hexahedron with one collapsed edge becomes a prism.
// Result: internal faces in upper-triangular order, boundary faces grouped by patch in
// the order the patches were declared.
#include <functional>
#include <string>
#include <vector>

#include "cfd/mesh/mesh.hpp"

namespace freerun::cfd {

class MeshBuilder {
 public:
  int add_patch(const std::string& name, PatchKind kind);
  int add_point(const Vec3& p);
  /// Start a new cell; returns its index.
  int begin_cell();
  /// Add an outward-oriented polygon to the current cell, with the patch it belongs to if
  /// it is a boundary face (-1: must be matched by another cell).
  void add_cell_face(const std::vector<int>& pts, int patch = -1);
  /// Hexahedron with the usual vertex order (0-3 bottom counter-clockwise seen from
  /// inside... i.e. the VTK_HEXAHEDRON order) and patch tags for the faces
  /// x-, x+, y-, y+, z- (0123), z+ (4567) in the local (i, j, k) sense.
  void add_hex(const int v[8], const int patch_of_side[6]);
  /// Build; throws InputError (with `source`) if a face is unmatched and untagged or
  /// shared by more than two cells.
  Mesh build(const std::string& source) const;

  std::vector<Vec3> points;

 private:
  struct CellFace {
    std::vector<int> pts;
    int cell;
    int patch;
  };
  std::vector<CellFace> faces_;
  std::vector<Patch> patches_;
  int n_cells_ = 0;
};

/// Box [x0,x1]x[y0,y1]x[z0,z1] of nx*ny*nz hexahedra; patches named by `names`
/// (x-, x+, y-, y+, z-, z+; the same name twice puts both sides in one patch) of kinds
/// `kinds`. `warp` (may be empty) moves each point (for non-orthogonal test meshes) and
/// `grading` (may be empty) maps the unit coordinate per direction to [0,1].
struct BoxSpec {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Ones();
  int nx = 1, ny = 1, nz = 1;
  std::vector<std::string> names = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
  std::vector<PatchKind> kinds = std::vector<PatchKind>(6, PatchKind::patch);
};
Mesh make_box_mesh(const BoxSpec& spec, const std::function<Vec3(const Vec3&)>& warp = {},
                   const std::function<double(int dir, double s)>& grading = {});

}  // namespace freerun::cfd
