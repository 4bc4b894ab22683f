#include "cfd/models/sst_model.hpp"

#include <algorithm>
#include <cmath>

namespace freerun::cfd {

namespace {
constexpr double betaStar = 0.09, a1 = 0.31, kappa = 0.41, E = 9.8;
constexpr double sk1 = 0.85, sw1 = 0.5, b1 = 0.075, g1 = 5.0 / 9.0;
constexpr double sk2 = 1.0, sw2 = 0.856, b2 = 0.0828, g2 = 0.44;
inline double blend(double F1, double a, double b) { return F1 * a + (1 - F1) * b; }
}  // namespace

std::string to_string(SstWallTreatment w) {
  switch (w) {
    case SstWallTreatment::cell_blended: return "cell_blended";
    case SstWallTreatment::standard: return "standard";
    case SstWallTreatment::sublayer_corrected: return "sublayer_corrected";
    case SstWallTreatment::automatic: return "automatic";
  }
  return "?";
}

SstWallTreatment sst_wall_treatment_from_string(const std::string& s, bool* ok) {
  if (ok) *ok = true;
  if (s == "standard") return SstWallTreatment::standard;
  if (s == "sublayer_corrected") return SstWallTreatment::sublayer_corrected;
  if (s == "automatic") return SstWallTreatment::automatic;
  if (s != "cell_blended" && ok) *ok = false;
  return SstWallTreatment::cell_blended;
}

SstModel::SstModel(const FvMesh& fm, SstSettings s, ScalarField k, ScalarField omega)
    : fm_(fm), s_(std::move(s)), k_(std::move(k)), omega_(std::move(omega)) {
  const Mesh& m = fm.mesh();
  y_ = cfd::wall_distance(m);
  if (s_.wall == SstWallTreatment::sublayer_corrected || s_.wall == SstWallTreatment::automatic)
    d_surface_ = wall_surface_distance(m);
  nut_.assign(m.n_cells, 0.0);
  for (int c = 0; c < m.n_cells; ++c) nut_[c] = k_.c[c] / std::max(omega_.c[c], 1e-300);
  F1_.assign(m.n_cells, 1.0);
  const int ni = m.n_internal_faces();
  is_wall_face_.assign(m.n_faces() - ni, 0);
  for (int f = ni; f < m.n_faces(); ++f)
    is_wall_face_[f - ni] = m.patches[fm.face_patch()[f - ni]].kind == PatchKind::wall;
  nut_wall_.assign(m.n_faces() - ni, 0.0);
  wall_function_face_.assign(m.n_faces() - ni, s_.wall == SstWallTreatment::cell_blended ? 1 : 0);
  if (s_.wall != SstWallTreatment::cell_blended) {
    // Menter (1994): k = 0 and omega = 10 * 6 nu / (beta1 d1^2) on the wall faces
    for (std::size_t p = 0; p < m.patches.size(); ++p)
      if (m.patches[p].kind == PatchKind::wall) k_.patch_bc[p] = omega_.patch_bc[p] = BcKind::fixed_value;
    for (int f = ni; f < m.n_faces(); ++f) {
      if (!is_wall_face_[f - ni]) continue;
      const double d1 = fm.boundary_distance()[f - ni];
      k_.fixed[f - ni] = 0.0;
      omega_.fixed[f - ni] = 10 * 6 * s_.nu / (b1 * d1 * d1);
    }
  }
  solver_ = make_linear_solver(s_.solver);
  update_boundary(m, fm.face_patch(), k_, {});
  update_boundary(m, fm.face_patch(), omega_, {});
}

std::vector<double> SstModel::nu_eff_cells() const { return effective_viscosity_cells(s_.nu, nut_); }

std::vector<double> SstModel::nu_eff_faces() const {
  return effective_viscosity_faces(fm_.mesh(), s_.nu, nut_, is_wall_face_, &nut_wall_);
}

std::vector<double> SstModel::wall_yplus() const {
  const Mesh& m = fm_.mesh();
  const int ni = m.n_internal_faces();
  std::vector<double> yp(m.n_faces() - ni, 0.0);
  const double cmu25 = std::pow(betaStar, 0.25);
  for (int f = ni; f < m.n_faces(); ++f) {
    if (!is_wall_face_[f - ni]) continue;
    const int P = m.owner[f];
    yp[f - ni] = cmu25 * std::sqrt(std::max(k_.c[P], 0.0)) * fm_.boundary_distance()[f - ni] / s_.nu;
  }
  return yp;
}

void SstModel::update_wall_nut() {
  const auto yp = wall_yplus();
  for (std::size_t k = 0; k < yp.size(); ++k) {
    if (!is_wall_face_[k]) continue;
    if (s_.wall == SstWallTreatment::automatic) {
      if (!wall_function_face_[k]) nut_wall_[k] = 0.0;  // else set by update_wall_function_faces
      continue;
    }
    nut_wall_[k] = wall_function_face_[k] && yp[k] > 11.53 ? s_.nu * (kappa * yp[k] / std::log(E * yp[k]) - 1.0) : 0.0;
  }
}

void SstModel::update_nut(const std::vector<Mat3>& gradU) {
  const Mesh& m = fm_.mesh();
#pragma omp parallel for schedule(static)
  for (int c = 0; c < m.n_cells; ++c) {
    const Mat3 Sij = 0.5 * (gradU[c] + gradU[c].transpose());
    const double S = std::sqrt(2.0 * Sij.squaredNorm());
    const double k = std::max(k_.c[c], 0.0), w = std::max(omega_.c[c], 1e-300), d = y_[c];
    const double arg2 = std::max(2 * std::sqrt(k) / (betaStar * w * d), 500 * s_.nu / (d * d * w));
    const double F2 = std::tanh(arg2 * arg2);
    nut_[c] = a1 * k / std::max(a1 * w, S * F2);
  }
  update_wall_nut();
}

void SstModel::update_wall_function_faces(const FlowState& st) {
  const Mesh& m = fm_.mesh();
  const int ni = m.n_internal_faces();
  for (int f = ni; f < m.n_faces(); ++f) {
    const int k = f - ni;
    if (!is_wall_face_[k]) continue;
    const int P = m.owner[f];
    const Vec3 n = m.Sf[f] / m.magSf[f];
    Vec3 du = st.U.c[P] - st.U.b[k];
    du -= du.dot(n) * n;
    const double yP = fm_.boundary_distance()[k];
    const double uP = du.norm();
    wall_function_face_[k] = std::sqrt(uP * yP / s_.nu) > 11.53;
    k_.fixed[k] = wall_function_face_[k] ? std::max(k_.c[P], 0.0) : 0.0;  // zero gradient, lagged, on wall-function faces
    if (!wall_function_face_[k]) continue;
    // wall shear from Spalding's (1961) law of the wall through the wall cell (OpenFOAM's
    // nutUSpaldingWallFunction), kappa = 0.41, B = 5.0: the profile SST itself gives on the
    // resolved plate (the resource's SST u+ within 1.4 % of it for y+ 30 to 200,
    // flatplate_u+y+_sstv.dat), valid through the buffer layer where the log law is not
    auto spalding_yplus = [](double up) {
      const double ku = kappa * up;
      return up + std::exp(-kappa * 5.0) * (std::exp(ku) - 1 - ku - ku * ku / 2 - ku * ku * ku / 6);
    };
    double lo = 1e-12, hi = std::sqrt(uP * 10 / yP * s_.nu) + uP;  // u_tau bracket
    for (int it = 0; it < 100; ++it) {
      const double ut = 0.5 * (lo + hi);
      (spalding_yplus(uP / ut) > yP * ut / s_.nu ? lo : hi) = ut;
    }
    const double ut = 0.5 * (lo + hi);
    nut_wall_[k] = std::max(0.0, ut * ut * yP / std::max(uP, 1e-300) - s_.nu);
  }
}

void SstModel::add_sublayer_correction(std::vector<double>& source) const {
  // omega_vis = A / d^2, A = 6 nu / beta1, solves nu omega'' = beta1 omega^2 (the viscous
  // sublayer's balance of the omega equation) exactly, but not the discrete balance: the
  // two-point face flux D (omega_N - omega_P) misses the steep 1/d^2 profile by tens of percent
  // where the cells are not small against d (the first ten cells above the wall on any
  // stretched grid; they lie in the buffer layer when the first cell's y+ is near 1). Each cell
  // gets, as an explicit source, the residual of omega_vis in the discrete sublayer balance,
  //   R_P = beta1 omega_vis,P^2 V_P - sum_f D_f (omega_vis,N - omega_vis,P) - wall flux,
  // so that the point values omega_vis(d_P) solve the discrete sublayer equation exactly (a
  // defect correction by the known near-wall solution; it vanishes as the grid is refined). The
  // residual is taken with the point value of the destruction, beta1 omega_P^2 V_P, as the
  // equation has it. The exact face fluxes of omega_vis in place of the discrete ones are not
  // the same: they sum to the cell integral of beta1 omega_vis^2 (1.56 times the point value
  // in the second cell of a grid stretched by 1.1), and with them c_f on the TMR plate still
  // lost 2 % at a first spacing of y+ 1.46 (none with the residual form).
  // d is the distance to the wall surface (wall_surface_distance): the distance to the wall's
  // plane put a sublayer under the symmetry line ahead of the plate, drove omega there below
  // zero and stalled the omega residual at 0.2 to 0.33.
  const Mesh& m = fm_.mesh();
  const int ni = m.n_internal_faces();
  const double A = 6 * s_.nu / b1;
  // molecular diffusivity only: nu omega'' = beta1 omega^2 is the balance where nu_t << nu.
  // Weighted per cell by the sublayer's share of Menter's blended omega, phi = omega_vis^2 /
  // (omega_vis^2 + omega_log^2), omega_log = sqrt(k) / (C_mu^1/4 kappa d): 1 in the sublayer,
  // 0.5 at y+ ~ 10, under 0.02 in the log layer, so that a wall cell in the log layer (wall
  // functions) and the cells above it are left as they are.
  const double cmu25 = std::pow(betaStar, 0.25);
  std::vector<double> wv(m.n_cells), R(m.n_cells);
  for (int c = 0; c < m.n_cells; ++c) {
    const double d = d_surface_[c];
    wv[c] = A / (d * d);
    R[c] = b1 * wv[c] * wv[c] * m.V[c];
  }
  for (int f = 0; f < ni; ++f) {
    const int P = m.owner[f], N = m.neighbour[f];
    const Vec3 d = m.C[N] - m.C[P];
    const double flux = s_.nu * m.Sf[f].squaredNorm() / d.dot(m.Sf[f]) * (wv[N] - wv[P]);  // into P
    R[P] -= flux;
    R[N] += flux;
  }
  std::vector<char> wall_function_cell(m.n_cells, 0);
  for (int f = ni; f < m.n_faces(); ++f) {
    if (!is_wall_face_[f - ni]) continue;
    const int P = m.owner[f];
    if (wall_function_face_[f - ni]) {
      wall_function_cell[P] = 1;  // omega fixed there
      continue;
    }
    R[P] -= s_.nu * m.magSf[f] / fm_.boundary_distance()[f - ni] * (omega_.fixed[f - ni] - wv[P]);
  }
  for (int c = 0; c < m.n_cells; ++c) {
    if (wall_function_cell[c]) continue;
    const double wl = std::sqrt(std::max(k_.c[c], 0.0)) / (cmu25 * kappa * d_surface_[c]);
    source[c] += wv[c] * wv[c] / (wv[c] * wv[c] + wl * wl) * R[c];
  }
}

void SstModel::correct(const FlowState& st, const std::vector<Mat3>& gradU) {
  const Mesh& m = fm_.mesh();
  const int ni = m.n_internal_faces();
  const int n = m.n_cells;
  if (s_.wall == SstWallTreatment::automatic) update_wall_function_faces(st);
  update_boundary(m, fm_.face_patch(), k_, st.phi);
  update_boundary(m, fm_.face_patch(), omega_, st.phi);
  // the limited gradients only for the convection reconstruction when the limiter's
  // scope is "convection"; cross-diffusion and non-orthogonal correction take gk, gw
  const GradientSettings gd = s_.grad.for_diffusion();
  const auto gk = fvc::grad(fm_, k_, gd);
  const auto gw = fvc::grad(fm_, omega_, gd);
  std::vector<Vec3> gk_limited, gw_limited;
  if (s_.grad.separate_diffusion_gradient() && uses_gradient(s_.div_scheme)) {
    gk_limited = fvc::grad(fm_, k_, s_.grad);
    gw_limited = fvc::grad(fm_, omega_, s_.grad);
  }
  const auto& gk_conv = gk_limited.empty() ? gk : gk_limited;
  const auto& gw_conv = gw_limited.empty() ? gw : gw_limited;
  std::vector<double> S2(n), CD(n), Pk(n), divphi = fvc::div(m, st.phi);
#pragma omp parallel for schedule(static)
  for (int c = 0; c < n; ++c) {
    const Mat3 Sij = 0.5 * (gradU[c] + gradU[c].transpose());
    S2[c] = 2.0 * Sij.squaredNorm();
    const double k = std::max(k_.c[c], 0.0), w = std::max(omega_.c[c], 1e-300), d = y_[c];
    const double gkgw = gk[c].dot(gw[c]);
    CD[c] = 2.0 * sw2 * gkgw / w;
    const double CDkw = std::max(CD[c], 1e-10);
    const double arg1 = std::min(std::max(std::sqrt(k) / (betaStar * w * d), 500 * s_.nu / (d * d * w)),
                                 4 * sw2 * k / (CDkw * d * d));
    F1_[c] = std::tanh(std::pow(arg1, 4));
    Pk[c] = std::min(nut_[c] * S2[c], 10 * betaStar * k * w);
    divphi[c] /= m.V[c];
  }
  if (s_.wall == SstWallTreatment::automatic) {
    // wall-function cells: k's production from the wall shear and the log law's velocity
    // gradient, G = tau_w u*/(kappa y_P), u* = C_mu^1/4 sqrt(k_P) (OpenFOAM's
    // omegaWallFunction); nu_t S^2 from the cell gradient, about u_P / y_P across a
    // log-layer cell, is several times too large there (measured: c_f +35 % at y+ 76)
    const double cmu25 = std::pow(betaStar, 0.25);
    std::vector<double> G(n, 0.0);
    std::vector<int> cnt(n, 0);
    for (int f = ni; f < m.n_faces(); ++f) {
      const int kf = f - ni;
      if (!is_wall_face_[kf] || !wall_function_face_[kf]) continue;
      const int P = m.owner[f];
      const Vec3 nf = m.Sf[f] / m.magSf[f];
      Vec3 du = st.U.c[P] - st.U.b[kf];
      du -= du.dot(nf) * nf;
      const double yP = fm_.boundary_distance()[kf];
      const double tau = (s_.nu + nut_wall_[kf]) * du.norm() / yP;
      G[P] += tau * cmu25 * std::sqrt(std::max(k_.c[P], 0.0)) / (kappa * yP);
      ++cnt[P];
    }
    for (int c = 0; c < n; ++c)
      if (cnt[c]) Pk[c] = G[c] / cnt[c];
  }
  auto face_diffusivity = [&](double s1, double s2) {
    std::vector<double> g(m.n_faces());
    for (int f = 0; f < m.n_faces(); ++f) {
      if (f < ni) {
        const double w = m.weight[f];
        const int P = m.owner[f], N = m.neighbour[f];
        g[f] = s_.nu + w * blend(F1_[P], s1, s2) * nut_[P] + (1 - w) * blend(F1_[N], s1, s2) * nut_[N];
      } else {
        const int P = m.owner[f];
        g[f] = s_.nu + (is_wall_face_[f - ni] ? 0.0 : blend(F1_[P], s1, s2) * nut_[P]);
      }
    }
    return g;
  };
  res_.clear();
  // omega equation
  {
    std::vector<double> sp(n);
    for (int c = 0; c < n; ++c) {
      const double w = std::max(omega_.c[c], 1e-300);
      sp[c] = blend(F1_[c], b1, b2) * w - divphi[c] + (CD[c] < 0 ? -(1 - F1_[c]) * CD[c] / w : 0.0);
    }
    const auto gamma_w = face_diffusivity(sw1, sw2);
    FvMatrix<double> wEqn = fvm::div(fm_, st.phi, omega_, s_.div_scheme, gw_conv) -
                            fvm::laplacian(fm_, gamma_w, omega_, gw, s_.nonorthogonal_correction) +
                            fvm::Sp<double>(m, sp);
    for (int c = 0; c < n; ++c) {
      const double src = blend(F1_[c], g1, g2) * std::min(S2[c], Pk[c] / std::max(nut_[c], 1e-300));
      wEqn.source[c] += (std::max(src, 0.0) + (CD[c] > 0 ? (1 - F1_[c]) * CD[c] : 0.0)) * m.V[c];
    }
    if (s_.wall == SstWallTreatment::sublayer_corrected || s_.wall == SstWallTreatment::automatic)
      add_sublayer_correction(wEqn.source);
    wEqn.relax(m, s_.alpha, omega_.c);
    if (s_.wall == SstWallTreatment::standard || s_.wall == SstWallTreatment::sublayer_corrected) {
      const auto perf = wEqn.solve(fm_, omega_.c, *solver_);
      res_.push_back({"omega", perf.initial_residual});
      for (auto& w : omega_.c) w = std::max(w, 1e-10);
      update_boundary(m, fm_.face_patch(), omega_, st.phi);
    } else {
    // cell_blended, and automatic's wall-function faces: omega fixed in the wall-adjacent cells
    const double cmu25 = std::pow(betaStar, 0.25);
    std::vector<double> wsum(n, 0.0);
    std::vector<int> wcount(n, 0);
    for (int f = ni; f < m.n_faces(); ++f) {
      if (!is_wall_face_[f - ni] || !wall_function_face_[f - ni]) continue;
      const int P = m.owner[f];
      const double y = fm_.boundary_distance()[f - ni];
      const double wv = 6 * s_.nu / (b1 * y * y);
      const double wl = std::sqrt(std::max(k_.c[P], 0.0)) / (cmu25 * kappa * y);
      wsum[P] += std::sqrt(wv * wv + wl * wl);
      ++wcount[P];
    }
    // Fixed by elimination (fvMatrix::setValues), not by a large-diagonal penalty: a
    // penalty of 1e10 diag made the normalised omega residual ~1e-13, below the solver
    // tolerance, so that omega was no longer solved once the start transient had passed.
    std::vector<int> wall_cells;
    std::vector<double> wall_values;
    for (int c = 0; c < n; ++c) {
      if (!wcount[c]) continue;
      wall_cells.push_back(c);
      wall_values.push_back(wsum[c] / wcount[c]);
      omega_.c[c] = wall_values.back();
    }
    wEqn.set_values(m, wall_cells, wall_values);
    const auto perf = wEqn.solve(fm_, omega_.c, *solver_);
    res_.push_back({"omega", perf.initial_residual});
    for (auto& w : omega_.c) w = std::max(w, 1e-10);
    update_boundary(m, fm_.face_patch(), omega_, st.phi);
    }
  }
  // k equation
  {
    std::vector<double> sp(n);
    for (int c = 0; c < n; ++c) sp[c] = betaStar * std::max(omega_.c[c], 1e-300) - divphi[c];
    FvMatrix<double> kEqn = fvm::div(fm_, st.phi, k_, s_.div_scheme, gk_conv) -
                            fvm::laplacian(fm_, face_diffusivity(sk1, sk2), k_, gk, s_.nonorthogonal_correction) +
                            fvm::Sp<double>(m, sp);
    for (int c = 0; c < n; ++c) kEqn.source[c] += Pk[c] * m.V[c];
    kEqn.relax(m, s_.alpha, k_.c);
    const auto perf = kEqn.solve(fm_, k_.c, *solver_);
    res_.push_back({"k", perf.initial_residual});
    for (auto& k : k_.c) k = std::max(k, 1e-16);
    update_boundary(m, fm_.face_patch(), k_, st.phi);
  }
  update_nut(gradU);
}

}  // namespace freerun::cfd
