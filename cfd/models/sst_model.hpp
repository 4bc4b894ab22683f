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
// Wall treatments (SstSettings::wall, case key turbulence.wall_treatment):
//   cell_blended (the treatment of every freerun result before it was named; as OpenFOAM's
//     omegaWallFunction + nutkWallFunction, Menter & Esch 2001): in each wall-adjacent cell
//     omega is fixed at sqrt(omega_vis^2 + omega_log^2), omega_vis = 6 nu/(beta1 y^2),
//     omega_log = sqrt(k)/(C_mu^1/4 kappa y), y the cell centre's wall distance; on wall
//     faces nu_t,w = nu (kappa y+ / ln(E y+) - 1) for y+ = C_mu^1/4 sqrt(k) y / nu above
//     11.53 (log layer, wall function, y+ 30-100) and 0 below. k has zero normal gradient.
//   standard (Menter 1994; the Turbulence Modeling Resource's SST, CFL3D, FUN3D): k = 0 and
//     omega = 10 * 6 nu / (beta1 d1^2) on the wall face, d1 the wall distance of the first
//     cell centre (the "next point away from the wall" of a cell-centred code); nu_t,w = 0.
//     Low-Re only: the wall cell must lie in the viscous sublayer.
//   sublayer_corrected (y+-robust, low-Re): the standard wall values, and the omega
//     equation corrected by the analytic sublayer solution (see sst_model.cpp): each cell gets
//     as an explicit source the residual of omega_vis(d) = 6 nu/(beta1 d^2), d the distance to
//     the wall surface, in the discrete sublayer balance (two-point molecular fluxes, the wall
//     flux, beta1 omega_P^2 V), so that omega_vis, which solves nu omega'' = beta1 omega^2
//     exactly, also solves the discrete equation; weighted by the sublayer's share of
//     Menter's blend, omega_vis^2 / (omega_vis^2 + omega_log^2), it vanishes where omega_vis
//     is small against omega_log (y+ above about 10).
//   automatic: per wall face, sublayer_corrected where the wall cell lies below y+ 11.53 and a
//     wall function above it, y+ taken as sqrt(|u_P| y_P / nu) (exact in the sublayer, u+ y+ =
//     y+^2, and above y+ in the log layer, so a wall cell in the log layer is recognised from
//     the start). The wall function: omega fixed in the wall cell as cell_blended, the wall
//     shear from Spalding's law (kappa 0.41, B 5.0) through the wall cell, k's production there
//     tau_w C_mu^1/4 sqrt(k_P) / (kappa y_P), k zero gradient (its wall value the cell's,
//     lagged). Measured on the TMR plate: docs/validation/flat-plate.md section 2(b).
#include <string>
#include <vector>

#include "cfd/mesh/wall_distance.hpp"
#include "cfd/numerics/incompressible_flow.hpp"

namespace freerun::cfd {

enum class SstWallTreatment { cell_blended, standard, sublayer_corrected, automatic };
std::string to_string(SstWallTreatment w);
/// From the case key's value; `ok` false (and cell_blended returned) if unknown.
SstWallTreatment sst_wall_treatment_from_string(const std::string& s, bool* ok);

struct SstSettings {
  double nu = 0;
  SstWallTreatment wall = SstWallTreatment::automatic;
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
  void add_sublayer_correction(std::vector<double>& source) const;
  /// automatic: which wall faces take the wall function (from U of the last iteration)
  void update_wall_function_faces(const FlowState& s);
  std::vector<char> wall_function_face_;  // per boundary face
  std::vector<double> d_surface_;  // sublayer_corrected, automatic: wall_surface_distance
  const FvMesh& fm_;
  SstSettings s_;
  ScalarField k_, omega_;
  std::vector<double> nut_, y_, F1_, nut_wall_;  // nut_wall_ per boundary face
  std::vector<char> is_wall_face_;
  std::vector<std::pair<std::string, double>> res_;
  std::unique_ptr<LinearSolver> solver_;
};

}  // namespace freerun::cfd
