#pragma once
// k-omega SST turbulence model, Menter, Kuntz & Langtry (2003) ("SST-2003" of the NASA
// Turbulence Modeling Resource, turbmodels.larc.nasa.gov/sst.html):
//
//   Dk/Dt = P~ - beta* k omega + div((nu + sigma_k nu_t) grad k)
//   Dw/Dt = gamma S^2 - beta omega^2 + div((nu + sigma_w nu_t) grad w)
//           + 2 (1 - F1) sigma_w2 / omega grad k . grad omega
//   nu_t = a1 k / max(a1 omega, S F2),  P = nu_t S^2,  P~ = min(P, 10 beta* k omega)
//   F1 = tanh(arg1^4), arg1 = min(max(sqrt(k)/(beta* omega d), 500 nu/(d^2 omega)),
//                                  4 sigma_w2 k / (CD_kw d^2)),
//   CD_kw = max(2 sigma_w2 grad k . grad omega / omega, 1e-10)
//   F2 = tanh(arg2^2), arg2 = max(2 sqrt(k)/(beta* omega d), 500 nu/(d^2 omega))
// with constants phi = F1 phi1 + (1 - F1) phi2: sigma_k 0.85/1.0, sigma_w 0.5/0.856,
// beta 0.075/0.0828, gamma 5/9 / 0.44, beta* = 0.09, a1 = 0.31, kappa = 0.41.
//
// Automatic wall treatment (as OpenFOAM's omegaWallFunction + nutUSpaldingWallFunction
// blending, Menter & Esch 2001): in each wall-adjacent cell omega is set to
// sqrt(omega_vis^2 + omega_log^2), omega_vis = 6 nu/(beta1 y^2), omega_log =
// sqrt(k)/(C_mu^1/4 kappa y); on wall faces nu_t,w = nu (kappa y+ / ln(E y+) - 1) for
// y+ = C_mu^1/4 sqrt(k) y / nu above 11.53 (log layer, wall function, y+ 30-100) and 0
// below (viscous sublayer resolved, y+ ~ 1). k has zero normal gradient at walls.
#include <vector>

#include "cfd/numerics/incompressible_flow.hpp"

namespace freerun::cfd {

struct SstSettings {
  double nu = 0;
  ConvectionScheme div_scheme = ConvectionScheme::upwind;
  GradientSettings grad;
  double alpha = 0.5;  ///< under-relaxation of k and omega
  LinearSolverSettings solver;
  bool nonorthogonal_correction = true;
};

class SstModel final : public TurbulenceModel {
 public:
  /// k and omega must have their patch BCs set; walls are the patches of kind wall.
  SstModel(const FvMesh& fm, SstSettings s, ScalarField k, ScalarField omega);
  std::string name() const override { return "kOmegaSST"; }
  /// Under-relaxation of k and omega from now on (a steady start before time steps).
  void set_relaxation(double alpha) { s_.alpha = alpha; }
  std::vector<double> nu_eff_faces() const override;
  std::vector<double> nu_eff_cells() const override;
  void correct(const FlowState& s, const std::vector<Mat3>& gradU) override;
  std::vector<std::pair<std::string, double>> residuals() const override { return res_; }

  ScalarField& k() { return k_; }
  ScalarField& omega() { return omega_; }
  const std::vector<double>& nut() const { return nut_; }
  const std::vector<double>& wall_distance() const { return y_; }
  const std::vector<double>& F1() const { return F1_; }
  /// Restart: set nu_t as saved and recompute the wall values.
  void set_nut(const std::vector<double>& nut) {
    nut_ = nut;
    update_wall_nut();
  }
  void refresh_boundaries(const FlowState& s) {
    update_boundary(fm_.mesh(), fm_.face_patch(), k_, s.phi);
    update_boundary(fm_.mesh(), fm_.face_patch(), omega_, s.phi);
  }
  /// y+ of the wall-adjacent cell centre per wall face (index f - n_internal, 0 elsewhere)
  std::vector<double> wall_yplus() const;

 private:
  void update_nut(const std::vector<Mat3>& gradU);
  void update_wall_nut();
  const FvMesh& fm_;
  SstSettings s_;
  ScalarField k_, omega_;
  std::vector<double> nut_, y_, F1_, nut_wall_;  // nut_wall_ per boundary face
  std::vector<char> is_wall_face_;
  std::vector<std::pair<std::string, double>> res_;
  std::unique_ptr<LinearSolver> solver_;
};

/// Distance of every cell centre to the nearest wall face (patches of kind wall).
std::vector<double> wall_distance(const Mesh& m);

}  // namespace freerun::cfd
