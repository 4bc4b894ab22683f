#pragma once
// SSG/LRR-omega Reynolds-stress model (SSGLRR-RSM-w2012 of the NASA Turbulence Modeling
// Resource, turbmodels.larc.nasa.gov/rsm-ssglrr.html; Cecora, Radespiel, Eisfeld & Probst,
// AIAA J. 53(3) 2015; Eisfeld, Rumsey & Togiti, AIAA J. 54(5) 2016), incompressible form:
//
//   D R_ij/Dt = P_ij + Pi_ij - (2/3) eps delta_ij + div[(nu I + D R / (C_mu omega)) grad R_ij]
//   D omega/Dt = alpha_w (omega / k) P_kk / 2 - beta_w omega^2 + div[(nu + sigma_w k / omega) grad omega]
//                + sigma_d / omega max(grad k . grad omega, 0)
//   P_ij = -R_ik dU_j/dx_k - R_jk dU_i/dx_k,  k = R_ii / 2,  eps = C_mu k omega,  C_mu = 0.09
//   a_ij = R_ij / k - (2/3) delta_ij
//   Pi_ij = -(C1 eps + C1* P_kk/2) a_ij + C2 eps (a_ik a_kj - a:a delta_ij / 3)
//           + (C3 - C3* sqrt(a:a)) k S*_ij + C4 k (a_ik S_jk + a_jk S_ik - (2/3) a:S delta_ij)
//           + C5 k (a_ik W_jk + a_jk W_ik)
// Every coefficient is blended phi = F1 phi_LRR + (1 - F1) phi_SSG with SST's F1 (Menter 1994),
// F1 = tanh(zeta^4), zeta = min[max(sqrt(k) / (C_mu omega d), 500 nu / (omega d^2)),
// 4 sigma_w,SSG k / (CD d^2)], CD = max(sigma_d,SSG / omega grad k . grad omega, 1e-10).
// Coefficients (LRR near walls / SSG outside): alpha_w 0.5556 / 0.44, beta_w 0.075 / 0.0828,
// sigma_w 0.5 / 0.856, sigma_d 0 / 1.712, C1 1.8 / 1.7, C1* 0 / 0.9, C2 0 / 1.05, C3 0.8 / 0.8,
// C3* 0 / 0.65, C4 (18 C2_LRR + 12) / 22 / 0.625, C5 (-14 C2_LRR + 20) / 22 / 0.2,
// D 0.75 C_mu / 0.22, with C2_LRR = 0.52. Diffusion: the generalised gradient diffusion of
// Daly & Harlow (GGD), the tensor operator fvm::laplacian_tensor (fv_operators.hpp).
//
// Momentum coupling (OpenFOAM's ReynoldsStress::divDevRhoReff): the momentum equation takes
// an effective viscosity nu + nu_t, nu_t = k / omega, implicitly (its Laplacian and transpose
// stress terms) and the explicit remainder -div(R) - [div(nu_t grad U) + div(nu_t dev2(grad U^T))]
// with the same discretisation as the implicit terms, so that at convergence the momentum
// equation holds -div(R) exactly and nu_t only stabilises the iterations.
//
// Walls (the standard treatment of sst_model.hpp, Menter 1994): R_ij = 0 and
// omega = 10 * 6 nu / (beta_w,LRR d1^2) on the wall faces, d1 the wall distance of the first
// cell centre; low-Re only. Free stream: R_ij = (2/3) k_inf delta_ij. Symmetry planes and
// wedges: the mirror image of the tensor, R_b = (R_P + M R_P M) / 2, M = I - 2 n n (lagged one
// iteration): on a plane normal to z, R_xz = R_yz = 0 and the others zero gradient, as the
// resource states.
// Realizability (after every solve, per cell): R_ii >= 1e-16 m^2/s^2 (the floor SstModel puts
// on k) and |R_ij| <= sqrt(R_ii R_jj) (Schwarz), the off-diagonal clipped to the bound;
// omega >= 1e-10.
// Source linearisation: (C1 C_mu omega + C1* max(P_kk/2, 0) / k + C_mu omega / 3) R_ij (the
// return-to-isotropy part of Pi_ij and a share of the dissipation) is implicit, the same amount
// of the previous R_ij explicit (consistent at convergence); the omega destruction is implicit;
// the rest explicit with the latest fields. Turbulence convection: the case's div_turbulence.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "cfd/numerics/incompressible_flow.hpp"

namespace freerun::cfd {

/// Symmetric tensor R by components: xx, yy, zz, xy, xz, yz.
using Sym6 = std::array<double, 6>;
Mat3 to_mat(const Sym6& r);
Sym6 to_sym(const Mat3& m);

/// The point (source) terms of SSG/LRR-omega, no transport: dR_ij/dt and d omega/dt of a
/// homogeneous flow with velocity gradient G(i, j) = dU_i/dx_j, at blending F1. The flow
/// solver's sources are these (split for implicit treatment); the homogeneous-shear test
/// integrates them in time.
struct SsgLrrRates {
  Mat3 dR;
  double domega = 0;
};
SsgLrrRates ssg_lrr_point_rates(const Mat3& R, double omega, const Mat3& G, double F1);

struct SsgLrrCoefficients {
  double alpha_w, beta_w, sigma_w, sigma_d, C1, C1s, C2, C3, C3s, C4, C5, D;
};
/// The blended coefficients phi = F1 phi_LRR + (1 - F1) phi_SSG.
SsgLrrCoefficients ssg_lrr_coefficients(double F1);

struct SsgLrrSettings {
  double nu = 0;
  ConvectionScheme div_scheme = ConvectionScheme::upwind;
  GradientSettings grad;
  double alpha = 0.5;  ///< under-relaxation of R_ij and omega
  LinearSolverSettings solver;
  bool nonorthogonal_correction = true;
};

class SsgLrrModel final : public TurbulenceModel {
 public:
  /// k and omega carry the case's boundary kinds and inflow values (as for SstModel); R_ij
  /// takes (2/3) k delta_ij on fixed-value and inlet-outlet faces; walls are the patches of
  /// kind wall.
  SsgLrrModel(const FvMesh& fm, SsgLrrSettings s, const ScalarField& k, ScalarField omega);
  std::string name() const override { return "SSGLRR-omega"; }
  void set_relaxation(double alpha) { s_.alpha = alpha; }
  std::vector<double> nu_eff_faces() const override;
  std::vector<double> nu_eff_cells() const override;
  void correct(const FlowState& s, const std::vector<Mat3>& gradU) override;
  void add_explicit_stress(const FlowState& s, const std::vector<Mat3>& gradU, bool nonorth, bool transpose,
                           std::vector<Vec3>& source) const override;
  std::vector<std::pair<std::string, double>> residuals() const override { return res_; }

  /// The six components (xx, yy, zz, xy, xz, yz).
  std::array<ScalarField, 6>& R() { return R_; }
  const std::array<ScalarField, 6>& R() const { return R_; }
  ScalarField& omega() { return omega_; }
  /// k = R_ii / 2 per cell.
  std::vector<double> k() const;
  const std::vector<double>& nut() const { return nut_; }
  const std::vector<double>& F1() const { return F1_; }
  const std::vector<double>& wall_distance() const { return y_; }
  /// Restart: the fields as saved; nu_t and the boundary values recomputed.
  void refresh(const FlowState& s);

 private:
  void update_boundaries(const FlowState& s);
  void update_nut();
  const FvMesh& fm_;
  SsgLrrSettings s_;
  std::array<ScalarField, 6> R_;
  ScalarField omega_;
  std::vector<double> nut_, y_, F1_;
  std::vector<char> is_wall_face_, is_mirror_face_;  // per boundary face
  std::vector<std::pair<std::string, double>> res_;
  std::unique_ptr<LinearSolver> solver_;
};

}  // namespace freerun::cfd
