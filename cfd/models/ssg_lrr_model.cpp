#include "cfd/models/ssg_lrr_model.hpp"

#include <algorithm>
#include <cmath>

#include "cfd/models/sst_model.hpp"

namespace freerun::cfd {

namespace {
constexpr double Cmu = 0.09;
constexpr double C2_LRR = 0.52;  // the resource's value for the log layer of a flat plate
// index pairs of the components xx, yy, zz, xy, xz, yz
constexpr int comp_i[6] = {0, 1, 2, 0, 0, 1};
constexpr int comp_j[6] = {0, 1, 2, 1, 2, 2};
const char* const comp_name[6] = {"Rxx", "Ryy", "Rzz", "Rxy", "Rxz", "Ryz"};
inline double blend(double F1, double a, double b) { return F1 * a + (1 - F1) * b; }
}  // namespace

Mat3 to_mat(const Sym6& r) {
  Mat3 m;
  m << r[0], r[3], r[4], r[3], r[1], r[5], r[4], r[5], r[2];
  return m;
}
Sym6 to_sym(const Mat3& m) { return {m(0, 0), m(1, 1), m(2, 2), m(0, 1), m(0, 2), m(1, 2)}; }

SsgLrrCoefficients ssg_lrr_coefficients(double F1) {
  SsgLrrCoefficients c;
  c.alpha_w = blend(F1, 0.5556, 0.44);
  c.beta_w = blend(F1, 0.075, 0.0828);
  c.sigma_w = blend(F1, 0.5, 0.856);
  c.sigma_d = blend(F1, 0.0, 1.712);
  c.C1 = blend(F1, 1.8, 1.7);
  c.C1s = blend(F1, 0.0, 0.9);
  c.C2 = blend(F1, 0.0, 1.05);
  c.C3 = blend(F1, 0.8, 0.8);
  c.C3s = blend(F1, 0.0, 0.65);
  c.C4 = blend(F1, 0.5 * (18 * C2_LRR + 12) / 11, 0.625);
  c.C5 = blend(F1, 0.5 * (-14 * C2_LRR + 20) / 11, 0.2);
  c.D = blend(F1, 0.75 * Cmu, 0.22);
  return c;
}

namespace {
/// P_ij and the pressure-strain Pi_ij; R, G(i, j) = dU_i/dx_j
struct PointTerms {
  Mat3 P, Pi;
  double k, Pk, eps;
};
PointTerms point_terms(const Mat3& R, double omega, const Mat3& G, const SsgLrrCoefficients& c) {
  PointTerms t;
  const Mat3 I = Mat3::Identity();
  t.k = std::max(0.5 * R.trace(), 1e-300);
  const Mat3 a = R / t.k - (2.0 / 3.0) * I;
  const Mat3 S = 0.5 * (G + G.transpose()), W = 0.5 * (G - G.transpose());
  const Mat3 Sstar = S - S.trace() / 3.0 * I;
  t.P = -(R * G.transpose() + G * R);
  t.Pk = 0.5 * t.P.trace();
  t.eps = Cmu * t.k * omega;
  const double aa = (a.array() * a.array()).sum(), aS = (a.array() * S.array()).sum();
  t.Pi = -(c.C1 * t.eps + c.C1s * t.Pk) * a + c.C2 * t.eps * (a * a - aa / 3.0 * I) +
         (c.C3 - c.C3s * std::sqrt(aa)) * t.k * Sstar + c.C4 * t.k * (a * S + S * a - (2.0 / 3.0) * aS * I) +
         c.C5 * t.k * (W * a - a * W);
  return t;
}
}  // namespace

SsgLrrRates ssg_lrr_point_rates(const Mat3& R, double omega, const Mat3& G, double F1) {
  const auto c = ssg_lrr_coefficients(F1);
  const auto t = point_terms(R, omega, G, c);
  SsgLrrRates r;
  r.dR = t.P + t.Pi - (2.0 / 3.0) * t.eps * Mat3::Identity();
  r.domega = c.alpha_w * omega / t.k * t.Pk - c.beta_w * omega * omega;
  return r;
}

SsgLrrModel::SsgLrrModel(const FvMesh& fm, SsgLrrSettings s, const ScalarField& k, ScalarField omega)
    : fm_(fm), s_(std::move(s)), omega_(std::move(omega)) {
  const Mesh& m = fm.mesh();
  const int ni = m.n_internal_faces(), nb = m.n_faces() - ni;
  y_ = cfd::wall_distance(m);
  F1_.assign(m.n_cells, 1.0);
  is_wall_face_.assign(nb, 0);
  is_mirror_face_.assign(nb, 0);
  for (int c = 0; c < 6; ++c) {
    const bool diag = c < 3;
    ScalarField& r = R_[c];
    r = ScalarField(comp_name[c], m, 0.0);
    r.patch_bc = k.patch_bc;
    for (int i = 0; i < m.n_cells; ++i) r.c[i] = diag ? (2.0 / 3.0) * k.c[i] : 0.0;
    for (int f = 0; f < nb; ++f) r.fixed[f] = diag ? (2.0 / 3.0) * k.fixed[f] : 0.0;
  }
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    const bool wall = m.patches[p].kind == PatchKind::wall;
    const bool mirror = !wall && k.patch_bc[p] == BcKind::symmetry;
    if (wall) omega_.patch_bc[p] = BcKind::fixed_value;
    for (auto& r : R_)
      if (wall || mirror) r.patch_bc[p] = BcKind::fixed_value;
    for (int f = m.patches[p].start; f < m.patches[p].start + m.patches[p].size; ++f) {
      is_wall_face_[f - ni] = wall;
      is_mirror_face_[f - ni] = mirror;
      if (!wall) continue;
      // Menter (1994), as SstWallTreatment::standard: R_ij = 0, omega = 10 * 6 nu / (beta1 d1^2)
      const double d1 = fm.boundary_distance()[f - ni];
      for (auto& r : R_) r.fixed[f - ni] = 0.0;
      omega_.fixed[f - ni] = 10 * 6 * s_.nu / (0.075 * d1 * d1);
    }
  }
  solver_ = make_linear_solver(s_.solver);
  update_boundaries(FlowState{});
  update_nut();
}

std::vector<double> SsgLrrModel::k() const {
  std::vector<double> v(R_[0].c.size());
  for (std::size_t c = 0; c < v.size(); ++c) v[c] = 0.5 * (R_[0].c[c] + R_[1].c[c] + R_[2].c[c]);
  return v;
}

void SsgLrrModel::update_nut() {
  const auto kc = k();
  nut_.resize(kc.size());
  for (std::size_t c = 0; c < kc.size(); ++c) nut_[c] = std::max(kc[c], 0.0) / std::max(omega_.c[c], 1e-300);
}

void SsgLrrModel::refresh(const FlowState& st) {
  update_boundaries(st);
  update_nut();
}

void SsgLrrModel::update_boundaries(const FlowState& st) {
  const Mesh& m = fm_.mesh();
  const int ni = m.n_internal_faces();
  // symmetry planes and wedges: the mean of the cell's tensor and its mirror image
  for (int f = ni; f < m.n_faces(); ++f) {
    const int k = f - ni;
    if (!is_mirror_face_[k]) continue;
    const int P = m.owner[f];
    Sym6 r;
    for (int c = 0; c < 6; ++c) r[c] = R_[c].c[P];
    const Vec3 n = m.Sf[f] / m.magSf[f];
    const Mat3 M = Mat3::Identity() - 2 * n * n.transpose();
    const Mat3 RP = to_mat(r);
    const Sym6 rb = to_sym(0.5 * (RP + M * RP * M));
    for (int c = 0; c < 6; ++c) R_[c].fixed[k] = rb[c];
  }
  for (auto& r : R_) update_boundary(m, fm_.face_patch(), r, st.phi);
  update_boundary(m, fm_.face_patch(), omega_, st.phi);
}

std::vector<double> SsgLrrModel::nu_eff_cells() const { return effective_viscosity_cells(s_.nu, nut_); }

std::vector<double> SsgLrrModel::nu_eff_faces() const {
  return effective_viscosity_faces(fm_.mesh(), s_.nu, nut_, is_wall_face_, nullptr);
}

void SsgLrrModel::add_explicit_stress(const FlowState& st, const std::vector<Mat3>& gradU, bool nonorth, bool transpose,
                                      std::vector<Vec3>& source) const {
  const Mesh& m = fm_.mesh();
  const int ni = m.n_internal_faces(), n = m.n_cells;
  // -div(R): the face tensor linear between the cells, the boundary value on boundary faces
  auto cell_R = [&](int c) {
    Sym6 r;
    for (int i = 0; i < 6; ++i) r[i] = R_[i].c[c];
    return to_mat(r);
  };
  for (int f = 0; f < m.n_faces(); ++f) {
    Mat3 Rf;
    if (f < ni) {
      const double w = m.weight[f];
      Rf = w * cell_R(m.owner[f]) + (1 - w) * cell_R(m.neighbour[f]);
    } else {
      Sym6 r;
      for (int i = 0; i < 6; ++i) r[i] = R_[i].b[f - ni];
      Rf = to_mat(r);
    }
    const Vec3 flux = Rf * m.Sf[f];
    source[m.owner[f]] -= flux;
    if (f < ni) source[m.neighbour[f]] += flux;
  }
  // less the nu_t part of the implicit terms, with their discretisation:
  // fvc::laplacian(nu_t, U) as the value of fvm::laplacian's matrix on the current U ...
  std::vector<double> nutf = nu_eff_faces();
  for (auto& v : nutf) v -= s_.nu;
  const FvMatrix<Vec3> L = fvm::laplacian(fm_, nutf, st.U, gradU, nonorth);
  for (int c = 0; c < n; ++c) {
    Vec3 v;
    for (int i = 0; i < 3; ++i) v[i] = (L.diag[c] + L.bdiag[c][i]) * st.U.c[c][i];
    source[c] -= v - L.source[c];
  }
  for (int f = 0; f < ni; ++f) {
    source[m.owner[f]] -= L.upper[f] * st.U.c[m.neighbour[f]];
    source[m.neighbour[f]] -= L.lower[f] * st.U.c[m.owner[f]];
  }
  // ... and the transpose stress div(nu_t dev2(grad U^T)), as IncompressibleFlow adds it
  if (transpose) {
    for (int f = 0; f < m.n_faces(); ++f) {
      Mat3 G;
      if (f < ni) {
        const double w = m.weight[f];
        G = w * gradU[m.owner[f]] + (1 - w) * gradU[m.neighbour[f]];
      } else {
        G = gradU[m.owner[f]];
      }
      const Mat3 T = G - (2.0 / 3.0) * G.trace() * Mat3::Identity();
      const Vec3 flux = nutf[f] * (T.transpose() * m.Sf[f]);
      source[m.owner[f]] -= flux;
      if (f < ni) source[m.neighbour[f]] += flux;
    }
  }
}

void SsgLrrModel::correct(const FlowState& st, const std::vector<Mat3>& gradU) {
  const Mesh& m = fm_.mesh();
  const int ni = m.n_internal_faces(), n = m.n_cells;
  update_boundaries(st);
  const GradientSettings gd = s_.grad.for_diffusion();
  const bool separate = s_.grad.separate_diffusion_gradient() && uses_gradient(s_.div_scheme);
  std::array<std::vector<Vec3>, 6> gR, gR_conv;
  for (int c = 0; c < 6; ++c) {
    gR[c] = fvc::grad(fm_, R_[c], gd);
    if (separate) gR_conv[c] = fvc::grad(fm_, R_[c], s_.grad);
  }
  const auto gw = fvc::grad(fm_, omega_, gd);
  const auto gw_conv = separate ? fvc::grad(fm_, omega_, s_.grad) : std::vector<Vec3>{};
  const auto kc = k();
  std::vector<double> divphi = fvc::div(m, st.phi);
  std::vector<double> Pk(n), cross(n);
  std::vector<SsgLrrCoefficients> coef(n);
  std::vector<Mat3> Rc(n);
  std::vector<Mat3> dR(n);
  std::vector<double> sp_R(n);
#pragma omp parallel for schedule(static)
  for (int c = 0; c < n; ++c) {
    Sym6 r;
    for (int i = 0; i < 6; ++i) r[i] = R_[i].c[c];
    Rc[c] = to_mat(r);
    const double k = std::max(kc[c], 1e-300), w = std::max(omega_.c[c], 1e-300), d = y_[c];
    const Vec3 gk = 0.5 * (gR[0][c] + gR[1][c] + gR[2][c]);
    cross[c] = gk.dot(gw[c]) / w;  // grad k . grad omega / omega
    const double CD = std::max(1.712 * cross[c], 1e-10);
    const double zeta = std::min(std::max(std::sqrt(k) / (Cmu * w * d), 500 * s_.nu / (w * d * d)), 4 * 0.856 * k / (CD * d * d));
    F1_[c] = std::tanh(std::pow(zeta, 4));
    coef[c] = ssg_lrr_coefficients(F1_[c]);
    const auto t = point_terms(Rc[c], w, gradU[c], coef[c]);
    Pk[c] = t.Pk;
    dR[c] = t.P + t.Pi - (2.0 / 3.0) * t.eps * Mat3::Identity();
    // implicit: the dissipation's and the return to isotropy's share of each component
    sp_R[c] = coef[c].C1 * Cmu * w + coef[c].C1s * std::max(t.Pk, 0.0) / k + Cmu * w / 3.0;
    divphi[c] /= m.V[c];
  }
  res_.clear();
  // omega equation
  {
    std::vector<double> sp(n), gamma(m.n_faces());
    for (int c = 0; c < n; ++c) {
      const double w = std::max(omega_.c[c], 1e-300), k = std::max(kc[c], 1e-300);
      sp[c] = coef[c].beta_w * w - divphi[c] + (Pk[c] < 0 ? -coef[c].alpha_w * Pk[c] / k : 0.0);
    }
    std::vector<double> diff(n);
    for (int c = 0; c < n; ++c) diff[c] = coef[c].sigma_w * std::max(kc[c], 0.0) / std::max(omega_.c[c], 1e-300);
    for (int f = 0; f < m.n_faces(); ++f) {
      if (f < ni) {
        const double w = m.weight[f];
        gamma[f] = s_.nu + w * diff[m.owner[f]] + (1 - w) * diff[m.neighbour[f]];
      } else {
        gamma[f] = s_.nu + (is_wall_face_[f - ni] ? 0.0 : diff[m.owner[f]]);
      }
    }
    FvMatrix<double> wEqn = fvm::div(fm_, st.phi, omega_, s_.div_scheme, separate ? gw_conv : gw) -
                            fvm::laplacian(fm_, gamma, omega_, gw, s_.nonorthogonal_correction) + fvm::Sp<double>(m, sp);
    for (int c = 0; c < n; ++c) {
      const double w = std::max(omega_.c[c], 1e-300), k = std::max(kc[c], 1e-300);
      wEqn.source[c] += (coef[c].alpha_w * w / k * std::max(Pk[c], 0.0) + coef[c].sigma_d * std::max(cross[c], 0.0)) * m.V[c];
    }
    wEqn.relax(m, s_.alpha, omega_.c);
    const auto perf = wEqn.solve(fm_, omega_.c, *solver_);
    res_.push_back({"omega", perf.initial_residual});
    for (auto& w : omega_.c) w = std::max(w, 1e-10);
    update_boundary(m, fm_.face_patch(), omega_, st.phi);
  }
  // the six R_ij equations, generalised gradient diffusion with the tensor nu I + D R / (C_mu omega)
  {
    std::vector<Mat3> Dc(n);
    for (int c = 0; c < n; ++c) Dc[c] = coef[c].D / (Cmu * std::max(omega_.c[c], 1e-300)) * Rc[c];
    std::vector<Mat3> gamma(m.n_faces());
    for (int f = 0; f < m.n_faces(); ++f) {
      Mat3 g = s_.nu * Mat3::Identity();
      if (f < ni) {
        const double w = m.weight[f];
        g += w * Dc[m.owner[f]] + (1 - w) * Dc[m.neighbour[f]];
      } else if (!is_wall_face_[f - ni]) {
        g += Dc[m.owner[f]];
      }
      gamma[f] = g;
    }
    double scale = 1e-300, res = 0;
    for (int c = 0; c < n; ++c) scale = std::max(scale, kc[c]);
    std::vector<double> sp(n);
    for (int ci = 0; ci < 6; ++ci) {
      const int i = comp_i[ci], j = comp_j[ci];
      for (int c = 0; c < n; ++c) sp[c] = sp_R[c] - divphi[c];
      FvMatrix<double> REqn = fvm::div(fm_, st.phi, R_[ci], s_.div_scheme, separate ? gR_conv[ci] : gR[ci]) -
                              fvm::laplacian_tensor(fm_, gamma, R_[ci], gR[ci], s_.nonorthogonal_correction) +
                              fvm::Sp<double>(m, sp);
      for (int c = 0; c < n; ++c) REqn.source[c] += (dR[c](i, j) + sp_R[c] * Rc[c](i, j)) * m.V[c];
      REqn.relax(m, s_.alpha, R_[ci].c);
      const auto perf = REqn.solve(fm_, R_[ci].c, *solver_);
      // a component that is zero to round-off (R_xz, R_yz of a plane flow) has no residual to speak of
      double mag = 0;
      for (int c = 0; c < n; ++c) mag = std::max(mag, std::abs(R_[ci].c[c]));
      if (mag > 1e-8 * scale) res = std::max(res, perf.initial_residual);
    }
    res_.push_back({"R", res});
  }
  // realizability: R_ii >= 0 (floored as SST floors k), |R_ij| <= sqrt(R_ii R_jj)
  for (int c = 0; c < n; ++c) {
    for (int i = 0; i < 3; ++i) R_[i].c[c] = std::max(R_[i].c[c], 1e-16);
    for (int ci = 3; ci < 6; ++ci) {
      const double bound = std::sqrt(R_[comp_i[ci]].c[c] * R_[comp_j[ci]].c[c]);
      R_[ci].c[c] = std::clamp(R_[ci].c[c], -bound, bound);
    }
  }
  update_boundaries(st);
  update_nut();
}

}  // namespace freerun::cfd
