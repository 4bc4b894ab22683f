#pragma once
// Finite-volume operators, OpenFOAM style (STYLE.md): fvm:: builds implicit matrix
// coefficients, fvc:: evaluates explicit fields. Matrix convention of fvMatrix: the term
// value is A phi - source; an equation A phi - b = 0 is solved as A phi = b.
//
//  fvm::ddt       Euler or BDF2 (constant step): (c0 phi - c1 phi^n - c2 phi^{n-1}) V / dt
//  fvm::div       convection with face flux F: implicit upwind plus a deferred correction
//                 F (phi_f^HO - phi_f^UD) to the high-order face value of the scheme:
//                 linear, linearUpwind (phi_U + grad_U . (x_f - x_U), gradient limited),
//                 vanLeer and minmod TVD limiters psi(r), r = 2 d.grad_U / (phi_D - phi_U) - 1,
//                 phi_f = phi_U + psi (phi_linear - phi_U) (bounded second order)
//  fvm::laplacian div(Gamma grad phi): over-relaxed non-orthogonal decomposition
//                 S = Delta + k, Delta = d |S|^2/(d.S); implicit Gamma |S|^2/(d.S) and
//                 explicit Gamma k . (grad phi)_f (Jasak 1996)
//  fvm::laplacian_tensor  div(Gamma grad phi), Gamma a symmetric tensor per face: its
//                 face-normal part implicit, the rest explicit (below)
//  fvm::Sp        implicit linear source sp phi
//  fvc::grad      Gauss linear or weighted least squares, optional cell limiting
//                 (Barth & Jespersen 1989)
//  fvc::div       integrated face-flux divergence
//
// Corrections for skewed and non-orthogonal cells (FaceCorrections, case keys
// schemes/skew_correction and schemes/boundary_nonorthogonal_correction; both off by
// default, so that meshes without skewness give the same results to round-off):
//  - skew: the linear face value w phi_P + (1 - w) phi_N is the value at x_f', the point
//    where the line between the cell centres crosses the face; it is moved to the face
//    centre with the interpolated cell gradient, phi_f = phi_f' + grad(phi)_f' . (x_f - x_f')
//    (OpenFOAM's skewCorrected, Ferziger & Peric 2002 sec. 9.7), in the linear and TVD
//    convection schemes and in the Gauss gradient's face values (repeated passes, the
//    gradient of the previous pass corrects the next, each cell's own terms implicit, until
//    it no longer changes: exact for a linear field on planar faces; least squares is exact
//    for it without passes); the implicit part of the face-normal gradient,
//    D (phi_N - phi_P), the gradient at the midpoint x_m of P and N, is moved to the face
//    centre with D (grad_N - grad_P) . (x_f - x_m);
//  - boundary_nonorthogonal: on a boundary face with a fixed value the diffusive flux
//    Gamma |S|^2/(d.S) (phi_b - phi_P) (d = x_f - x_P) gets the explicit part
//    Gamma k . grad_P, k = S - d |S|^2/(d.S), as on internal faces: without it the flux is
//    exact for linear fields only where the cell centre lies on the face normal through the
//    face centre (hexahedra, not tetrahedra or prisms).
// With both, every face value and flux is exact for a linear field on any mesh.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "cfd/numerics/field.hpp"
#include "cfd/numerics/fv_matrix.hpp"
#include "cfd/numerics/linear_solver.hpp"

namespace freerun::cfd {

using Mat3 = Eigen::Matrix3d;

enum class GradScheme { gauss_linear, least_squares };
enum class ConvectionScheme { upwind, linear, linear_upwind, van_leer, minmod };
/// Whether the scheme's face value takes the cell gradient (linearUpwind, the TVD limiters).
inline bool uses_gradient(ConvectionScheme s) { return s != ConvectionScheme::upwind && s != ConvectionScheme::linear; }
enum class DdtScheme { steady, euler, bdf2 };

GradScheme grad_scheme_from_string(const std::string& s, bool* ok);
ConvectionScheme convection_scheme_from_string(const std::string& s, bool* ok);
DdtScheme ddt_scheme_from_string(const std::string& s, bool* ok);
std::string to_string(ConvectionScheme s);

/// Which corrections for skewed and non-orthogonal cells the operators apply (above).
struct FaceCorrections {
  bool skew = false;
  bool boundary_nonorthogonal = false;
};

/// Mesh with the addressing the operators need (boundary patch per face, CSR pattern,
/// least-squares matrices) and the face corrections its operators apply. Rebuild
/// geometry-dependent parts after mesh motion.
class FvMesh {
 public:
  explicit FvMesh(const Mesh& m, FaceCorrections corrections = {});
  const Mesh& mesh() const { return *m_; }
  const FaceCorrections& corrections() const { return corrections_; }
  /// x_f - x_f' per internal face (x_f' where the line between the cell centres crosses the face)
  const std::vector<Vec3>& skew_vector() const { return skew_; }
  /// x_f - (x_P + x_N) / 2 per internal face
  const std::vector<Vec3>& midpoint_offset() const { return mid_; }
  const std::vector<int>& face_patch() const { return face_patch_; }
  const CsrPattern& csr() const { return csr_; }
  const std::vector<Mat3>& lsq_inverse() const { return lsq_inv_; }
  /// |n . (x_f - x_P)| for boundary faces (index f - n_internal)
  const std::vector<double>& boundary_distance() const { return bdist_; }
  void update_geometry();
  /// Counts the calls of update_geometry (the construction's is 1): derived data keyed on it
  /// (fvc::CachedGradient) is stale once it changes.
  long geometry_version() const { return geometry_version_; }

 private:
  const Mesh* m_;
  FaceCorrections corrections_;
  std::vector<Vec3> skew_, mid_;
  std::vector<int> face_patch_;
  CsrPattern csr_;
  std::vector<Mat3> lsq_inv_;
  std::vector<double> bdist_;
  long geometry_version_ = 0;
};

/// k = S - d |S|^2/(d.S), d = x_f - x_P, of boundary face f: the part of its area vector
/// that the two-point gradient (phi_b - phi_P) / (n . d) misses.
Vec3 boundary_nonorthogonal_part(const Mesh& m, int f);

template <class T>
struct GradOf;
template <>
struct GradOf<double> {
  using type = Vec3;
  static Vec3 zero() { return Vec3::Zero(); }
};
template <>
struct GradOf<Vec3> {
  using type = Mat3;  ///< G(i, j) = d u_i / d x_j
  static Mat3 zero() { return Mat3::Zero(); }
};
template <class T>
using Grad = typename GradOf<T>::type;

inline double extrapolate(const Vec3& g, const Vec3& d) { return g.dot(d); }
inline Vec3 extrapolate(const Mat3& g, const Vec3& d) { return g * d; }

struct GradientSettings {
  GradScheme scheme = GradScheme::least_squares;
  bool limited = false;
  /// Where the limited gradient is used (case key schemes/gradient_limiter_scope): false
  /// ("all"), in every use of the field's gradient; true ("convection"), only in the
  /// convection reconstruction, while the diffusion's non-orthogonal and transpose terms
  /// and the turbulence model's strain, production and cross-diffusion take the
  /// unlimited gradient (OpenFOAM: linearUpwind with a named cellLimited gradient beside
  /// an unlimited grad(U)). The cell limiter clips the wall-normal gradient of the
  /// wall-adjacent cells wherever a face centre lies off the cell's wall-parallel plane,
  /// which starves the production of turbulence (cfd/README.md, "Gradient limiter").
  bool limit_convection_only = false;
  /// The settings for the non-convective uses of the gradient.
  GradientSettings for_diffusion() const {
    GradientSettings g = *this;
    if (limit_convection_only) g.limited = false;
    return g;
  }
  /// Whether the non-convective uses need a gradient of their own.
  bool separate_diffusion_gradient() const { return limited && limit_convection_only; }
};

namespace fvc {

template <class T>
std::vector<Grad<T>> grad(const FvMesh& fm, const Field<T>& f, const GradientSettings& s);
/// fvc::grad that keeps its last result: a call on a field whose cell values, boundary
/// values, boundary kinds and free-stream directions are those of the previous call (the
/// same FvMesh, settings and geometry) returns the stored gradient instead of computing it
/// again, the same numbers bit for bit. SIMPLE takes the pressure gradient of the same p
/// twice per iteration (the momentum predictor's and the pressure corrector's first pass),
/// and the velocity gradient of the same U (the turbulence model's, then the next momentum
/// predictor's).
template <class T>
class CachedGradient {
 public:
  std::vector<Grad<T>> operator()(const FvMesh& fm, const Field<T>& f, const GradientSettings& s);
  /// Calls answered from the stored gradient and calls computed, since construction.
  long hits() const { return hits_; }
  long misses() const { return misses_; }

 private:
  const FvMesh* fm_ = nullptr;
  long geometry_ = -1;
  GradientSettings s_;
  std::vector<T> c_, b_;
  std::vector<BcKind> bc_;
  std::vector<char> enters_;
  std::vector<Grad<T>> g_;
  long hits_ = 0, misses_ = 0;
};
/// Integrated divergence of a face flux (per cell, not divided by V).
std::vector<double> div(const Mesh& m, const std::vector<double>& phi);
/// Linear interpolation of cell values to internal faces; boundary faces take b.
template <class T>
std::vector<T> interpolate(const Mesh& m, const Field<T>& f);
std::vector<double> interpolate(const Mesh& m, const std::vector<double>& cell, const std::vector<double>& boundary);

}  // namespace fvc

namespace fvm {

template <class T>
FvMatrix<T> ddt(const Mesh& m, DdtScheme s, double dt, const std::vector<T>& old, const std::vector<T>& old_old);
template <class T>
FvMatrix<T> div(const FvMesh& fm, const std::vector<double>& phi, const Field<T>& f, ConvectionScheme s,
                const std::vector<Grad<T>>& grad);
/// div(Gamma grad phi); gamma per face (all faces). nonorth: include the explicit correction.
template <class T>
FvMatrix<T> laplacian(const FvMesh& fm, const std::vector<double>& gamma, const Field<T>& f,
                      const std::vector<Grad<T>>& grad, bool nonorth);
/// div(Gamma grad phi) with a symmetric tensor diffusivity Gamma per face (all faces), the
/// generalised gradient diffusion of the Reynolds-stress model (ssg_lrr_model.hpp): the
/// face-normal diffusivity gamma_n = S.Gamma S / |S|^2 implicitly, as fvm::laplacian, and the
/// rest of the flux, grad(phi)_f . (Gamma S - gamma_n S), explicitly with the interpolated cell
/// gradient (the owner's on fixed-value boundary faces; no flux through other boundary faces).
/// For Gamma = gamma I it is fvm::laplacian. Second order on smooth meshes (mms_test.cpp).
FvMatrix<double> laplacian_tensor(const FvMesh& fm, const std::vector<Mat3>& gamma, const Field<double>& f,
                                  const std::vector<Vec3>& grad, bool nonorth);
/// sp phi (per unit volume coefficient sp per cell).
template <class T>
FvMatrix<T> Sp(const Mesh& m, const std::vector<double>& sp);

}  // namespace fvm

template <class T>
FvMatrix<T> operator-(FvMatrix<T> a) {
  for (auto& x : a.diag) x = -x;
  for (auto& x : a.upper) x = -x;
  for (auto& x : a.lower) x = -x;
  for (auto& x : a.coupled) x = -x;
  for (auto& x : a.bdiag) x = -x;
  for (auto& x : a.source) x = -x;
  return a;
}
template <class T>
FvMatrix<T> operator+(FvMatrix<T> a, const FvMatrix<T>& b) {
  a += b;
  return a;
}
template <class T>
FvMatrix<T> operator-(FvMatrix<T> a, const FvMatrix<T>& b) {
  a += -b;
  return a;
}
/// A == su: the equation A phi - b - su V = 0 (su a per-volume cell field).
template <class T>
FvMatrix<T> operator==(FvMatrix<T> a, const std::vector<T>& su_per_volume_times_V) {
  for (std::size_t i = 0; i < a.source.size(); ++i) a.source[i] += su_per_volume_times_V[i];
  return a;
}

/// Fill a CSR matrix (component i's diagonal) from an FvMatrix.
template <class T>
void to_csr(const FvMesh& fm, const FvMatrix<T>& M, int component_index, CsrMatrix& A);

}  // namespace freerun::cfd
