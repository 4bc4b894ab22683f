#pragma once
// Mesh quality report (definitions as in OpenFOAM's checkMesh):
//  - non-orthogonality of a face: angle between the face normal and the owner-neighbour
//    centre vector d (boundary faces: the vector from the cell centre to the face centre);
//  - skewness: |x_f - x_i| / |d|, x_i the point where the line between the cell centres
//    crosses the face plane (boundary faces: relative to the face-centre distance);
//  - cell aspect ratio: largest over smallest face area of a cell... reported as the
//    square root, a length ratio (1 for a cube; 10 for a 10:1:1 box);
//  - volumes: smallest, largest, total, and the largest ratio between neighbours.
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
  Vec3 worst_non_orthogonal_at = Vec3::Zero(), worst_skew_at = Vec3::Zero();  ///< face centres, m
  std::string text() const;
};

MeshQuality mesh_quality(const Mesh& mesh);

}  // namespace freerun::cfd
