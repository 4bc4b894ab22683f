#pragma once
// Face-addressed unstructured polyhedral mesh (the OpenFOAM polyMesh layout).
//
// Every face is a polygon with a point list; internal faces have an owner cell P and a
// neighbour cell N with P < N and the face normal (right-hand rule on the point order)
// pointing from P to N; boundary faces have only an owner, their normal points out of the
// domain. Internal faces come first, in upper-triangular order (by owner, then
// neighbour); boundary faces follow, grouped into named patches that each hold a
// contiguous range. Geometry follows OpenFOAM's primitiveMesh: face centre and area
// vector by triangle decomposition about the point average, cell centre and volume by
// pyramid decomposition about the face-centre average.
//
// MeshMotion hook (issue 5): a rigid motion of the whole mesh is `transform_points`
// followed by `update_geometry`; the swept volume of each face per step (for grid
// fluxes) is computed from old and new points by `face_swept_volumes`.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "freerun/input_error.hpp"

namespace freerun::cfd {

using Vec3 = Eigen::Vector3d;

/// Kind of a boundary patch as far as geometry is concerned (the physical boundary
/// condition is chosen by the case file).
enum class PatchKind { patch, wall, symmetry, wedge, empty };
std::string to_string(PatchKind k);
PatchKind patch_kind_from_string(const std::string& s, bool* ok = nullptr);

/// Rotationally periodic coupling of boundary faces (cyclic_pairing.hpp, couple_cyclic):
/// per boundary face (index f - n_internal_faces), the partner face on the other side of
/// the pair, the rotation that brings the partner side's vectors to this side, the centre
/// of the partner's cell seen from this side (turned back by the pair's rotation), and
/// the owner's linear interpolation weight across the coupled face. Empty without
/// cyclic patches. Geometry-dependent: set after update_geometry, before an FvMesh is made
/// on the mesh.
struct CyclicCoupling {
  std::vector<int> partner;                ///< global partner face, -1: not coupled
  std::vector<Eigen::Matrix3d> R;          ///< partner-side vectors -> this side
  std::vector<Vec3> neighbour_centre;      ///< m, partner cell centre in this side's coordinates
  std::vector<double> weight;              ///< owner weight w: phi_f = w phi_P + (1 - w) R phi_N
  bool any() const { return !partner.empty(); }
  bool coupled(int k) const { return !partner.empty() && partner[k] >= 0; }
};

struct Patch {
  std::string name;
  PatchKind kind = PatchKind::patch;
  int start = 0;  ///< first face
  int size = 0;   ///< number of faces
};

class Mesh {
 public:
  // ---- topology (input) ----
  std::vector<Vec3> points;
  std::vector<int> face_offsets{0};  ///< CSR: points of face f are face_points[off[f]..off[f+1])
  std::vector<int> face_points;
  std::vector<int> owner;      ///< per face
  std::vector<int> neighbour;  ///< per internal face
  std::vector<Patch> patches;
  int n_cells = 0;

  int n_faces() const { return static_cast<int>(owner.size()); }
  int n_internal_faces() const { return static_cast<int>(neighbour.size()); }
  int face_size(int f) const { return face_offsets[f + 1] - face_offsets[f]; }
  const int* face_begin(int f) const { return face_points.data() + face_offsets[f]; }
  void add_face(const std::vector<int>& pts);
  /// Patch index by name, -1 if none.
  int find_patch(const std::string& name) const;

  // ---- geometry (derived, by update_geometry) ----
  std::vector<Vec3> Cf;        ///< face centres
  std::vector<Vec3> Sf;        ///< face area vectors
  std::vector<double> magSf;   ///< face areas
  std::vector<Vec3> C;         ///< cell centres
  std::vector<double> V;       ///< cell volumes
  std::vector<double> weight;  ///< linear interpolation weight of the owner, internal faces
  /// CSR cell -> faces (every face of the cell), for cell-parallel gathers.
  std::vector<int> cell_face_offsets, cell_faces;
  /// Rotationally periodic boundary faces (empty: none).
  CyclicCoupling cyclic;

  /// Compute face and cell geometry and the cell-face lists. Cheap to call after motion.
  void update_geometry();
  /// Apply x -> R x + t to every point (does not update geometry).
  void transform_points(const Eigen::Matrix3d& R, const Vec3& t);
  double total_volume() const;
};

/// Structural and geometric validity. Every problem is one Diagnostic, with the file
/// name given (e.g. the polyMesh directory): non-positive volumes, open cells, faces with
/// fewer than three points, out-of-range or inconsistent owner/neighbour (owner must be
/// below neighbour, normal from owner to neighbour), patches that do not tile the boundary
/// faces, cells without faces. Requires update_geometry() to have been called unless the
/// topology itself is broken (then geometry checks are skipped).
Diagnostics check_mesh(const Mesh& mesh, const std::string& source);
/// The labels alone (face sizes, point, owner and neighbour labels, patch tiling): what
/// must hold before update_geometry() may run on a mesh read from a file.
Diagnostics check_mesh_topology(const Mesh& mesh, const std::string& source);
/// check_mesh, then throw InputError if anything was found.
void validate_mesh(const Mesh& mesh, const std::string& source);

}  // namespace freerun::cfd
