#pragma once
// Mesh quality report (definitions as in OpenFOAM's checkMesh):
//  - non-orthogonality of a face: angle between the face normal and the owner-neighbour
//    centre vector d (boundary faces: the vector from the cell centre to the face centre);
//  - skewness: |x_f - x_i| / |d|, x_i the point where the line between the cell centres
//    crosses the face plane (boundary faces: relative to the face-centre distance);
//  - cell aspect ratio: largest over smallest face area of a cell... reported as the
//    square root, a length ratio (1 for a cube; 10 for a 10:1:1 box);
//  - volumes: smallest, largest, total, and the largest ratio between neighbours;
//  - OpenFOAM's normalised face skewness (primitiveMeshTools::faceSkewness, the limit of
//    checkMesh): |x_f - x_i| over the larger of 0.2 |d| and the distance from the face
//    centre to the face's points along x_f - x_i; boundary faces with x_i the foot of the
//    normal from the cell centre (boundaryFaceSkewness).
//
// require_mesh_quality refuses a mesh beyond the limits the solver runs on (QualityLimits),
// naming the number of cells at fault, the worst value, its face, cells and position.
#include <string>

#include "cfd/mesh/mesh.hpp"

namespace freerun::cfd {

struct MeshQuality {
  int n_cells = 0, n_faces = 0, n_internal_faces = 0, n_points = 0;
  double min_volume = 0, max_volume = 0, total_volume = 0, max_volume_ratio = 0;
  double max_non_orthogonality_deg = 0, mean_non_orthogonality_deg = 0;
  int faces_above_70_deg = 0;
  double max_skewness = 0;
  double max_aspect_ratio = 0;
  int worst_non_orthogonal_face = -1, worst_skew_face = -1, worst_aspect_cell = -1;
  /// OpenFOAM's normalised skewness, internal and boundary faces, with the worst faces
  double max_normalised_skewness = 0, max_boundary_normalised_skewness = 0;
  int worst_normalised_skew_face = -1, worst_boundary_normalised_skew_face = -1;
  Vec3 worst_non_orthogonal_at = Vec3::Zero(), worst_skew_at = Vec3::Zero();  ///< face centres, m
  std::string text() const;
};

MeshQuality mesh_quality(const Mesh& mesh);

/// The limits a mesh must meet before the solver runs on it (case keys
/// mesh/max_non_orthogonality_deg, mesh/max_skewness, mesh/max_boundary_skewness).
/// Non-orthogonality of internal faces 85 deg: the over-relaxed correction's implicit
/// coefficient |S|^2/(d.S) is 11.5 times |S|/|d| there and the explicit part dominates
/// (checkMesh warns above 70 deg; snappyHexMesh's default meshQualityDict keeps 65 deg).
/// Skewness (OpenFOAM's normalised definition) 4 on internal faces and 20 on boundary
/// faces: checkMesh's maxInternalSkewness and maxBoundarySkewness.
struct QualityLimits {
  double max_non_orthogonality_deg = 85;
  double max_skewness = 4;
  double max_boundary_skewness = 20;
};

/// Throws InputError (file `source`, JSON path `key_prefix` + the limit's key, e.g.
/// "/mesh/max_skewness") for every limit the mesh exceeds: how many cells have a face
/// beyond it, of how many, the worst value, its face, cells and position, and the limit.
void require_mesh_quality(const Mesh& mesh, const QualityLimits& limits, const std::string& source,
                          const std::string& key_prefix);

}  // namespace freerun::cfd
