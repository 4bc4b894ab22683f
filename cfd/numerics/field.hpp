#pragma once
// Cell-centred fields with per-patch boundary conditions.
//
// A Field<T> (T = double or Vec3) holds one value per cell and one per boundary face.
// Boundary kinds per patch:
//   fixed_value    phi_b = prescribed (per face)
//   zero_gradient  phi_b = phi_P
//   symmetry       scalars: phi_b = phi_P; vectors: phi_b = phi_P - (phi_P . n) n
//                  (slip walls, symmetry planes and wedge planes, where it reproduces
//                  the axisymmetric hoop terms)
//   inlet_outlet   fixed value where the face flux enters, zero gradient where it leaves
//   freestream_velocity  fixed value where the free stream enters (`enters`), zero
//                  gradient elsewhere (OpenFOAM freestreamVelocity)
//   freestream_pressure  zero gradient where the free stream enters, fixed value
//                  elsewhere (OpenFOAM freestreamPressure)
//   empty          no contribution (kept for imported 2-D meshes)
//   cyclic         rotationally periodic (mesh.hpp, CyclicCoupling): the face couples its
//                  owner P with the partner face's cell N as an internal face does, with
//                  N's vectors turned to this side, phi_b = w phi_P + (1 - w) R phi_N
//                  (scalars: R = 1); the operators couple P and N implicitly
// The freestream kinds switch on the direction of the free stream relative to the mesh,
// which the flow solver sets per face in `enters` (IncompressibleFlow::update_freestream),
// not on the current face flux: a face to which the free stream is tangent (a far-field
// cylinder round a body) does not flip between inflow and outflow from one iteration to
// the next, as inlet_outlet faces there do.
#include <string>
#include <vector>

#include "cfd/mesh/mesh.hpp"

namespace freerun::cfd {

enum class BcKind { fixed_value, zero_gradient, symmetry, inlet_outlet, freestream_velocity, freestream_pressure, empty, cyclic };

template <class T>
struct Field {
  std::string name;
  std::vector<T> c;               ///< cell values
  std::vector<T> b;               ///< boundary-face values, index f - n_internal_faces
  std::vector<BcKind> patch_bc;   ///< per patch
  std::vector<T> fixed;           ///< prescribed boundary values (fixed_value, inlet_outlet, freestream)
  std::vector<char> enters;       ///< freestream kinds: 1 where the free stream enters (empty: nowhere)

  Field() = default;
  Field(std::string n, const Mesh& m, const T& init) : name(std::move(n)) {
    c.assign(m.n_cells, init);
    const int nb = m.n_faces() - m.n_internal_faces();
    b.assign(nb, init);
    fixed.assign(nb, init);
    patch_bc.assign(m.patches.size(), BcKind::zero_gradient);
  }
  BcKind bc_of_face(const Mesh& m, int f, const std::vector<int>& face_patch) const {
    return patch_bc[face_patch[f - m.n_internal_faces()]];
  }
  /// Does the free stream enter through boundary face k (index f - n_internal_faces)?
  bool free_stream_enters(int k) const { return !enters.empty() && enters[k] != 0; }
  /// Is boundary face k of patch kind `bc` held at its fixed value (a Dirichlet face for
  /// diffusion and the pressure equation)?
  bool dirichlet(BcKind bc, int k) const {
    return bc == BcKind::fixed_value || (bc == BcKind::freestream_pressure && !free_stream_enters(k));
  }
};

using ScalarField = Field<double>;
using VectorField = Field<Vec3>;

/// Patch index of each boundary face (index f - n_internal_faces).
std::vector<int> boundary_face_patches(const Mesh& m);

inline double dot_n(double, const Vec3&) { return 0.0; }
inline double component(const double& v, int) { return v; }
inline double& component(double& v, int) { return v; }
inline double component(const Vec3& v, int i) { return v[i]; }
inline double& component(Vec3& v, int i) { return v[i]; }
template <class T>
constexpr int n_components() {
  return std::is_same_v<T, double> ? 1 : 3;
}
/// A value of the partner side of a cyclic face turned to this side by R (scalars: as is).
inline double rotate(const Eigen::Matrix3d&, double v) { return v; }
inline Vec3 rotate(const Eigen::Matrix3d& R, const Vec3& v) { return R * v; }
/// A gradient turned by R: scalars' R g, vectors' R G R^T.
inline Vec3 rotate_grad(const Eigen::Matrix3d& R, const Vec3& g) { return R * g; }
inline Eigen::Matrix3d rotate_grad(const Eigen::Matrix3d& R, const Eigen::Matrix3d& G) { return R * G * R.transpose(); }

template <class T>
T zero() {
  if constexpr (std::is_same_v<T, double>) {
    return 0.0;
  } else {
    return Vec3::Zero();
  }
}

/// Boundary face values from the cell values and the BCs; `phi` (face fluxes, may be
/// empty) decides inflow for inlet_outlet.
template <class T>
void update_boundary(const Mesh& m, const std::vector<int>& face_patch, Field<T>& fld,
                     const std::vector<double>& phi) {
  const int ni = m.n_internal_faces();
  const int nb = m.n_faces() - ni;
#pragma omp parallel for schedule(static)
  for (int k = 0; k < nb; ++k) {
    const int f = ni + k;
    const T& cp = fld.c[m.owner[f]];
    switch (fld.patch_bc[face_patch[k]]) {
      case BcKind::fixed_value: fld.b[k] = fld.fixed[k]; break;
      case BcKind::zero_gradient:
      case BcKind::empty: fld.b[k] = cp; break;
      case BcKind::symmetry:
        if constexpr (std::is_same_v<T, double>) {
          fld.b[k] = cp;
        } else {
          const Vec3 n = m.Sf[f] / m.magSf[f];
          fld.b[k] = cp - cp.dot(n) * n;
        }
        break;
      case BcKind::inlet_outlet:
        fld.b[k] = (!phi.empty() && phi[f] < 0) ? fld.fixed[k] : cp;
        break;
      case BcKind::freestream_velocity: fld.b[k] = fld.free_stream_enters(k) ? fld.fixed[k] : cp; break;
      case BcKind::freestream_pressure: fld.b[k] = fld.free_stream_enters(k) ? cp : fld.fixed[k]; break;
      case BcKind::cyclic: {
        const double w = m.cyclic.weight[k];
        fld.b[k] = w * cp + (1 - w) * rotate(m.cyclic.R[k], fld.c[m.owner[m.cyclic.partner[k]]]);
        break;
      }
    }
  }
}

}  // namespace freerun::cfd
