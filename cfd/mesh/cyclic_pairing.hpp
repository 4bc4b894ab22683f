#pragma once
// Rotationally periodic (cyclic) boundaries: the pairing of two patches of a sector mesh
// of angle alpha about an axis, such as the two sides of a one-blade passage of a Z-bladed
// propeller (alpha = 2 pi / Z). Patch B is patch A turned by alpha about the axis (right-hand
// rule about `axis`): every face f_A of A has the partner f_B of B with
//
//   C_B = R (C_A - x_0) + x_0,   S_B = -R S_A   (outward normals opposite),
//
// R the rotation by alpha. A field that is rotationally periodic satisfies
// phi(f_B) = phi(f_A) for scalars and U(f_B) = R U(f_A) for vectors (OpenFOAM's cyclic
// patch with rotational transform). This file holds the pairing and its checks; a solver
// couples the two cells of a pair as across an internal face, with vectors from the A side
// turned by R (and by R^T from the B side).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cfd/mesh/mesh.hpp"

namespace freerun::cfd {

struct CyclicPairing {
  int patch_a = -1, patch_b = -1;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< vectors on side A to side B
  Vec3 axis_point = Vec3::Zero();                   ///< m, a point of the rotation axis
  std::vector<int> partner_of_a;  ///< global face of B for each face of A (patch order)
  std::vector<int> partner_of_b;  ///< global face of A for each face of B
  double max_centre_mismatch = 0;  ///< m, after the rotation
  double max_area_mismatch = 0;    ///< relative
};

/// Pair patches `a` and `b` of `m` (geometry computed). `tolerance` is the largest centre
/// distance after the rotation, as a fraction of the face's size sqrt(|S_A|). Throws
/// InputError naming `source`, the patch and the first face without a partner (its centre
/// and the nearest distance), or the sizes when the patches differ in face count.
CyclicPairing pair_cyclic_patches(const Mesh& m, const std::string& a, const std::string& b,
                                  const Vec3& axis_point, const Vec3& axis, double alpha,
                                  const std::string& source, double tolerance = 1e-6);

/// Couple the two patches of `c` in `m.cyclic` (mesh.hpp): each face of A gets its
/// partner on B with the rotation R^T (B's vectors to A), each face of B its partner on A
/// with R, the partner cells' centres turned accordingly, and the interpolation weights
/// from the face-normal distances of both cells. Several pairs may be coupled one after
/// the other. Call after update_geometry and before an FvMesh is built on `m`.
void couple_cyclic(Mesh& m, const CyclicPairing& c);

/// The rotation by alpha about the unit vector `axis` (Rodrigues).
Eigen::Matrix3d rotation_about(const Vec3& axis, double alpha);

}  // namespace freerun::cfd
