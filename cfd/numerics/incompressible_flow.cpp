#include "cfd/numerics/incompressible_flow.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace freerun::cfd {

std::vector<double> laplacian_flux(const FvMesh& fm, const std::vector<double>& gamma, const ScalarField& f,
                                   const std::vector<Vec3>& grad, bool nonorth) {
  const Mesh& m = fm.mesh();
  const int ni = m.n_internal_faces();
  std::vector<double> flux(m.n_faces(), 0.0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < ni; ++i) {
    const int P = m.owner[i], N = m.neighbour[i];
    const Vec3 d = m.C[N] - m.C[P];
    const Vec3& S = m.Sf[i];
    const double dS = d.dot(S);
    double fl = gamma[i] * S.squaredNorm() / dS * (f.c[N] - f.c[P]);
    if (nonorth) {
      const double w = m.weight[i];
      const Vec3 gf = w * grad[P] + (1 - w) * grad[N];
      fl += gamma[i] * gf.dot(S - d * (S.squaredNorm() / dS));
    }
    if (fm.corrections().skew) fl += gamma[i] * S.squaredNorm() / dS * (grad[N] - grad[P]).dot(fm.midpoint_offset()[i]);
    flux[i] = fl;
  }
  const bool bnonorth = nonorth && fm.corrections().boundary_nonorthogonal;
  for (int i = ni; i < m.n_faces(); ++i) {
    const int k = i - ni;
    const BcKind bc = f.patch_bc[fm.face_patch()[k]];
    if (f.dirichlet(bc, k)) {
      flux[i] = gamma[i] * m.magSf[i] / fm.boundary_distance()[k] * (f.fixed[k] - f.c[m.owner[i]]);
      if (bnonorth) flux[i] += gamma[i] * grad[m.owner[i]].dot(boundary_nonorthogonal_part(m, i));
    } else if (bc == BcKind::cyclic) {
      // as fvm::laplacian's cyclic face: the partner's cell N turned to this side
      const int P = m.owner[i], N = m.owner[m.cyclic.partner[k]];
      const Vec3 d = m.cyclic.neighbour_centre[k] - m.C[P];
      const Vec3& S = m.Sf[i];
      const double dS = d.dot(S);
      double fl = gamma[i] * S.squaredNorm() / dS * (f.c[N] - f.c[P]);
      if (nonorth) {
        const double w = m.cyclic.weight[k];
        const Vec3 gf = w * grad[P] + (1 - w) * rotate_grad(m.cyclic.R[k], grad[N]);
        fl += gamma[i] * gf.dot(S - d * (S.squaredNorm() / dS));
      }
      flux[i] = fl;
    }
  }
  return flux;
}

IncompressibleFlow::IncompressibleFlow(const FvMesh& fm, FlowSettings s, TurbulenceModel& turbulence)
    : fm_(fm), s_(std::move(s)), turb_(turbulence) {
  U_solver_ = make_linear_solver(s_.U_solver);
  p_solver_ = make_linear_solver(s_.p_solver);
}

void IncompressibleFlow::update_velocity_boundaries(FlowState& s) const {
  update_boundary(fm_.mesh(), fm_.face_patch(), s.U, s.phi);
}

void IncompressibleFlow::set_frame(const FrameMotion* frame, std::vector<int> moving_walls) {
  frame_ = frame;
  moving_walls_ = std::move(moving_walls);
  if (frame_ && !frame_geometry_) frame_geometry_ = std::make_unique<FrameFluxGeometry>(fm_.mesh());
}

std::vector<double> IncompressibleFlow::frame_flux(double t) const {
  if (!frame_) return std::vector<double>(fm_.mesh().n_faces(), 0.0);
  return frame_geometry_->face_flux(fm_.mesh(), frame_->at(t));
}

void IncompressibleFlow::move_frame(FlowState& s) {
  if (frame_) {
    const Mesh& m = fm_.mesh();
    frame_now_ = frame_->at(s.time);
    phi_frame_ = frame_geometry_->face_flux(m, frame_now_);
    if (s_.ddt != DdtScheme::steady) {
      phi_frame_old_ = frame_flux(s.time - s_.dt);
      phi_frame_old_old_ = frame_flux(s.time - 2 * s_.dt);
    }
    const int ni = m.n_internal_faces();
    for (int p : moving_walls_)
      for (int f = m.patches[p].start; f < m.patches[p].start + m.patches[p].size; ++f)
        s.U.fixed[f - ni] = frame_now_.velocity_at(m.Cf[f]);
  }
  update_freestream(s);  // the free stream relative to the mesh has moved with it
}

void IncompressibleFlow::update_freestream(FlowState& s) const {
  const Mesh& m = fm_.mesh();
  const int ni = m.n_internal_faces(), nb = m.n_faces() - ni;
  bool any = false;
  for (std::size_t p = 0; p < m.patches.size(); ++p)
    any = any || s.U.patch_bc[p] == BcKind::freestream_velocity || s.p.patch_bc[p] == BcKind::freestream_pressure;
  if (!any) return;
  s.U.enters.assign(nb, 0);
  for (int k = 0; k < nb; ++k) {
    const int f = ni + k;
    const double frame = frame_ ? phi_frame_[f] : 0.0;
    const double flux = s.U.fixed[k].dot(m.Sf[f]) - frame;
    // a tangent free stream (round-off either way) leaves: zero gradient U, fixed p
    s.U.enters[k] = flux < -1e-9 * (s.U.fixed[k].norm() * m.magSf[f] + std::abs(frame)) ? 1 : 0;
  }
  s.p.enters = s.U.enters;
}

void IncompressibleFlow::initialise(FlowState& s) {
  const Mesh& m = fm_.mesh();
  // a cyclic patch kind needs the mesh's coupling (couple_cyclic) on every face of the patch
  for (std::size_t p = 0; p < m.patches.size(); ++p)
    if (s.U.patch_bc[p] == BcKind::cyclic || s.p.patch_bc[p] == BcKind::cyclic)
      for (int f = m.patches[p].start; f < m.patches[p].start + m.patches[p].size; ++f)
        if (!m.cyclic.coupled(f - m.n_internal_faces()))
          throw std::logic_error("patch " + m.patches[p].name + " is cyclic in U or p but its faces are not coupled");
  bool fixed_p = false;
  for (auto bc : s.p.patch_bc) fixed_p = fixed_p || bc == BcKind::fixed_value || bc == BcKind::freestream_pressure;
  p_ref_cell_ = fixed_p ? -1 : 0;
  move_frame(s);
  if (s.phi.size() != static_cast<std::size_t>(m.n_faces())) {
    s.phi.assign(m.n_faces(), 0.0);
    update_velocity_boundaries(s);
    const auto Uf = fvc::interpolate(m, s.U);
    for (int f = 0; f < m.n_faces(); ++f) s.phi[f] = Uf[f].dot(m.Sf[f]) - (frame_ ? phi_frame_[f] : 0.0);
  }
  update_velocity_boundaries(s);
  update_boundary(m, fm_.face_patch(), s.p, s.phi);
}

FvMatrix<Vec3> IncompressibleFlow::momentum_predictor(FlowState& s, double alpha_U, IterationResiduals& r) {
  const Mesh& m = fm_.mesh();
  update_velocity_boundaries(s);
  const auto gradU = grad_U_(fm_, s.U, s_.grad_U.for_diffusion());
  std::vector<Mat3> gradU_limited;  // scope "convection": the convection's own, limited gradient
  if (s_.grad_U.separate_diffusion_gradient() && uses_gradient(s_.div_U)) gradU_limited = fvc::grad(fm_, s.U, s_.grad_U);
  const auto& gradU_conv = gradU_limited.empty() ? gradU : gradU_limited;
  const auto nuEff = turb_.nu_eff_faces();
  FvMatrix<Vec3> UEqn = fvm::ddt(m, s_.ddt, s_.dt, s.U_old, s.U_old_old) +
                        fvm::div(fm_, s.phi, s.U, s_.div_U, gradU_conv) -
                        fvm::laplacian(fm_, nuEff, s.U, gradU, s_.nonorthogonal_correction);
  if (s_.bounded_convection && s_.ddt == DdtScheme::steady) {
    const auto divphi = fvc::div(m, s.phi);  // integrated: the diagonal coefficient itself
    for (int c = 0; c < m.n_cells; ++c) UEqn.diag[c] -= divphi[c];
  }
  if (s_.include_transpose_stress) {
    // fvc::div(nu_eff dev2(grad U^T)): explicit, per face with interpolated gradient
    const int ni = m.n_internal_faces();
    std::vector<Vec3> face_flux(m.n_faces(), Vec3::Zero());
    for (int f = 0; f < m.n_faces(); ++f) {
      Mat3 G;
      if (f < ni) {
        const double w = m.weight[f];
        G = w * gradU[m.owner[f]] + (1 - w) * gradU[m.neighbour[f]];
      } else if (s.U.patch_bc[fm_.face_patch()[f - ni]] == BcKind::cyclic) {
        const int k = f - ni;
        const double w = m.cyclic.weight[k];
        G = w * gradU[m.owner[f]] + (1 - w) * rotate_grad(m.cyclic.R[k], gradU[m.owner[m.cyclic.partner[k]]]);
      } else {
        G = gradU[m.owner[f]];
      }
      // S . (grad U)^T: component j = sum_i S_i du_i/dx_j = (G^T S)_j
      const Mat3 T = G - (2.0 / 3.0) * G.trace() * Mat3::Identity();
      face_flux[f] = nuEff[f] * (T.transpose() * m.Sf[f]);
    }
    for (int f = 0; f < m.n_faces(); ++f) {
      UEqn.source[m.owner[f]] += face_flux[f];
      if (f < ni) UEqn.source[m.neighbour[f]] -= face_flux[f];
    }
  }
  turb_.add_explicit_stress(s, gradU, s_.nonorthogonal_correction, s_.include_transpose_stress, UEqn.source);
  if (!sources_.empty()) {
    std::vector<Vec3> su(m.n_cells, Vec3::Zero());
    std::vector<double> sp(m.n_cells, 0.0);
    for (const auto* src : sources_) src->add(m, s, su, sp);
    for (int c = 0; c < m.n_cells; ++c) {
      UEqn.source[c] += su[c] * m.V[c];
      UEqn.diag[c] -= sp[c] * m.V[c];
    }
  }
  if (frame_) {
    // -w x U of the rotating basis (explicit, with the latest U)
    const Vec3 w = frame_now_.w_NM_M;
    if (w.squaredNorm() > 0)
      for (int c = 0; c < m.n_cells; ++c) UEqn.source[c] -= w.cross(s.U.c[c]) * m.V[c];
  }
  UEqn.relax(m, alpha_U, s.U.c);
  // solve(UEqn == -grad(p))
  update_boundary(m, fm_.face_patch(), s.p, s.phi);
  const auto gradp = grad_p_(fm_, s.p, s_.grad_p);
  FvMatrix<Vec3> withP = UEqn;
  for (int c = 0; c < m.n_cells; ++c) withP.source[c] -= gradp[c] * m.V[c];
  // residual per component
  {
    // normalised by the largest component's factor, so that a component that is zero to
    // round-off (2-D and axisymmetric cases) does not dominate the residual
    CsrMatrix A;
    std::vector<double> x(m.n_cells), b(m.n_cells), Ax;
    double nf_max = 1e-300;
    Vec3 res_sum = Vec3::Zero();
    for (int i = 0; i < 3; ++i) {
      to_csr(fm_, withP, i, A);
      for (int c = 0; c < m.n_cells; ++c) {
        x[c] = s.U.c[c][i];
        b[c] = withP.source[c][i];
      }
      withP.add_cyclic_explicit(m, i, s.U.c, b);
      A.multiply(x, Ax);
      double res = 0;
      for (int c = 0; c < m.n_cells; ++c) res += std::abs(b[c] - Ax[c]);
      res_sum[i] = res;
      nf_max = std::max(nf_max, residual_norm_factor(A, x, b, Ax));
    }
    r.U = res_sum / nf_max;
  }
  withP.solve(fm_, s.U.c, *U_solver_);
  update_velocity_boundaries(s);
  return UEqn;
}

void IncompressibleFlow::pressure_corrector(FlowState& s, const FvMatrix<Vec3>& UEqn, double alpha_p,
                                            IterationResiduals& r, bool first) {
  const Mesh& m = fm_.mesh();
  const int ni = m.n_internal_faces();
  std::vector<double> rAU(m.n_cells);
  for (int c = 0; c < m.n_cells; ++c) rAU[c] = m.V[c] / UEqn.A(c);
  const std::vector<Vec3> H = UEqn.H(m, s.U.c);
  VectorField HbyA = s.U;
  for (int c = 0; c < m.n_cells; ++c) HbyA.c[c] = H[c] / UEqn.A(c);
  update_boundary(m, fm_.face_patch(), HbyA, s.phi);
  // face fluxes of HbyA; boundary faces where U is prescribed keep U_b . S
  std::vector<double> rAUf(m.n_faces());
  std::vector<double> phiHbyA(m.n_faces());
  // with the skewness correction, HbyA at the face centre (not at x_f', where the line
  // between the cell centres crosses the face) from its interpolated gradient
  std::vector<Mat3> gradHbyA;
  if (fm_.corrections().skew) gradHbyA = fvc::grad(fm_, HbyA, s_.grad_U.for_diffusion());
  for (int f = 0; f < ni; ++f) {
    const double w = m.weight[f];
    const int P = m.owner[f], N = m.neighbour[f];
    rAUf[f] = w * rAU[P] + (1 - w) * rAU[N];
    Vec3 h = w * HbyA.c[P] + (1 - w) * HbyA.c[N];
    if (!gradHbyA.empty()) h += (w * gradHbyA[P] + (1 - w) * gradHbyA[N]) * fm_.skew_vector()[f];
    phiHbyA[f] = h.dot(m.Sf[f]);
  }
  for (int f = ni; f < m.n_faces(); ++f) {
    const int k = f - ni;
    rAUf[f] = rAU[m.owner[f]];
    if (m.cyclic.coupled(k) && s.p.patch_bc[fm_.face_patch()[k]] == BcKind::cyclic) {
      const double w = m.cyclic.weight[k];
      rAUf[f] = w * rAU[m.owner[f]] + (1 - w) * rAU[m.owner[m.cyclic.partner[k]]];
    }
    const BcKind bc = s.U.patch_bc[fm_.face_patch()[k]];
    const bool prescribed = bc == BcKind::fixed_value || (bc == BcKind::inlet_outlet && s.phi[f] < 0) ||
                            (bc == BcKind::freestream_velocity && s.U.free_stream_enters(k));
    phiHbyA[f] = prescribed ? s.U.b[k].dot(m.Sf[f]) : HbyA.b[k].dot(m.Sf[f]);
  }
  // fluxes relative to the moving mesh (OpenFOAM MRF makeRelative); a moving wall is
  // impermeable exactly (u_frame(x_f) . S_f differs from the face integral on warped faces)
  if (frame_) {
    for (int f = 0; f < m.n_faces(); ++f) phiHbyA[f] -= phi_frame_[f];
    for (int p : moving_walls_)
      for (int f = m.patches[p].start; f < m.patches[p].start + m.patches[p].size; ++f) phiHbyA[f] = 0.0;
  }
  if (s_.ddt != DdtScheme::steady && !s.phi_old.empty()) {
    // ddtCorr (OpenFOAM ddtPhiCorr with coupling coefficient 1): keeps the flux
    // consistent with the time derivative so results do not depend on the time step
    const auto Uold = [&](const std::vector<Vec3>& u, int f) {
      const double w = m.weight[f];
      return Vec3(w * u[m.owner[f]] + (1 - w) * u[m.neighbour[f]]);
    };
    const bool bdf2 = s_.ddt == DdtScheme::bdf2 && !s.U_old_old.empty();
    // with a frame: absolute old fluxes, phi_old + phi_frame(t_old)
    const bool fr = frame_ != nullptr;
    for (int f = 0; f < ni; ++f) {
      double c = (s.phi_old[f] + (fr ? phi_frame_old_[f] : 0.0) - Uold(s.U_old, f).dot(m.Sf[f]));
      if (bdf2)
        c = 2.0 * c - 0.5 * (s.phi_old_old[f] + (fr ? phi_frame_old_old_[f] : 0.0) - Uold(s.U_old_old, f).dot(m.Sf[f]));
      phiHbyA[f] += rAUf[f] / s_.dt * c;
    }
  }
  // pressure equation with non-orthogonal correctors
  const std::vector<double> p_prev = s.p.c;
  const int n_nonorth = 1 + s_.nonorthogonal_correctors;
  std::vector<double> pflux;
  CsrMatrix A;
  for (int nc = 0; nc < n_nonorth; ++nc) {
    update_boundary(m, fm_.face_patch(), s.p, s.phi);
    const auto gradp = grad_p_(fm_, s.p, s_.grad_p);
    FvMatrix<double> pEqn = fvm::laplacian(fm_, rAUf, s.p, gradp, s_.nonorthogonal_correction);
    const auto divPhi = fvc::div(m, phiHbyA);
    for (int c = 0; c < m.n_cells; ++c) pEqn.source[c] += divPhi[c];
    if (p_ref_cell_ >= 0) {
      pEqn.source[p_ref_cell_] += pEqn.diag[p_ref_cell_] * 0.0;
      pEqn.diag[p_ref_cell_] += pEqn.diag[p_ref_cell_];
    }
    // solve -laplacian for a positive-definite matrix
    FvMatrix<double> neg = -pEqn;
    const SolverPerformance perf = neg.solve(fm_, s.p.c, *p_solver_);
    if (first && nc == 0) r.p = perf.initial_residual;
    update_boundary(m, fm_.face_patch(), s.p, s.phi);
    if (nc == n_nonorth - 1) pflux = laplacian_flux(fm_, rAUf, s.p, gradp, s_.nonorthogonal_correction);
  }
  for (int f = 0; f < m.n_faces(); ++f) s.phi[f] = phiHbyA[f] - pflux[f];
  // continuity error
  {
    const auto d = fvc::div(m, s.phi);
    double e = 0, a = 0;
    for (int c = 0; c < m.n_cells; ++c) e += std::abs(d[c]);
    for (int f = 0; f < m.n_faces(); ++f) a += std::abs(s.phi[f]);
    r.continuity = e / std::max(a, 1e-300);
  }
  // explicit pressure relaxation, then the velocity correction with the relaxed pressure
  for (int c = 0; c < m.n_cells; ++c) s.p.c[c] = p_prev[c] + alpha_p * (s.p.c[c] - p_prev[c]);
  update_boundary(m, fm_.face_patch(), s.p, s.phi);
  const auto gradp = grad_p_(fm_, s.p, s_.grad_p);
  for (int c = 0; c < m.n_cells; ++c) s.U.c[c] = HbyA.c[c] - rAU[c] * gradp[c];
  update_velocity_boundaries(s);
}

double IncompressibleFlow::potential_initialise(FlowState& s, const Vec3& U_ref, int nonorthogonal_correctors) {
  const Mesh& m = fm_.mesh();
  const int ni = m.n_internal_faces();
  update_velocity_boundaries(s);
  std::vector<double> phi0(m.n_faces()), one(m.n_faces(), 1.0);
  for (int f = 0; f < ni; ++f) {
    const double w = m.weight[f];
    phi0[f] = (w * s.U.c[m.owner[f]] + (1 - w) * s.U.c[m.neighbour[f]]).dot(m.Sf[f]);
  }
  for (int f = ni; f < m.n_faces(); ++f) phi0[f] = s.U.b[f - ni].dot(m.Sf[f]);
  ScalarField Phi = s.p;  // the pressure's boundary kinds: fixed where p is fixed
  std::fill(Phi.c.begin(), Phi.c.end(), 0.0);
  std::fill(Phi.fixed.begin(), Phi.fixed.end(), 0.0);
  double res = 0;
  std::vector<double> flux;
  const auto divPhi = fvc::div(m, phi0);
  for (int nc = 0; nc <= nonorthogonal_correctors; ++nc) {
    update_boundary(m, fm_.face_patch(), Phi, phi0);
    const auto g = fvc::grad(fm_, Phi, s_.grad_p);
    FvMatrix<double> eq = fvm::laplacian(fm_, one, Phi, g, s_.nonorthogonal_correction);
    for (int c = 0; c < m.n_cells; ++c) eq.source[c] += divPhi[c];
    if (p_ref_cell_ >= 0) eq.diag[p_ref_cell_] += eq.diag[p_ref_cell_];
    FvMatrix<double> neg = -eq;
    res = neg.solve(fm_, Phi.c, *p_solver_).final_residual;
    update_boundary(m, fm_.face_patch(), Phi, phi0);
    if (nc == nonorthogonal_correctors) flux = laplacian_flux(fm_, one, Phi, g, s_.nonorthogonal_correction);
  }
  for (int f = 0; f < m.n_faces(); ++f) s.phi[f] = phi0[f] - flux[f];
  // U from the conservative fluxes (fvc::reconstruct): U_c = (sum S S / |S|)^-1 sum S phi / |S|,
  // so that wall cells at a stagnation point get no velocity into the wall
  for (int c = 0; c < m.n_cells; ++c) {
    Mat3 T = Mat3::Zero();
    Vec3 r = Vec3::Zero();
    for (int k = m.cell_face_offsets[c]; k < m.cell_face_offsets[c + 1]; ++k) {
      const int f = m.cell_faces[k];
      if (m.magSf[f] <= 0) continue;
      T += m.Sf[f] * m.Sf[f].transpose() / m.magSf[f];
      r += m.Sf[f] * (s.phi[f] / m.magSf[f]);  // the orientation of S cancels
    }
    s.U.c[c] = T.colPivHouseholderQr().solve(r);
    s.p.c[c] = 0.5 * (U_ref.squaredNorm() - s.U.c[c].squaredNorm());
  }
  update_velocity_boundaries(s);
  update_boundary(m, fm_.face_patch(), s.p, s.phi);
  return res;
}

double IncompressibleFlow::potential_initialise_in_frame(FlowState& s, int nonorthogonal_correctors) {
  if (!frame_) return potential_initialise(s, Vec3::Zero(), nonorthogonal_correctors);
  const Mesh& m = fm_.mesh();
  const int ni = m.n_internal_faces();
  const FrameState fr = frame_->at(s.time);
  const std::vector<Vec3> fixed_abs = s.U.fixed;
  for (int c = 0; c < m.n_cells; ++c) s.U.c[c] -= fr.velocity_at(m.C[c]);
  for (std::size_t k = 0; k < s.U.fixed.size(); ++k) s.U.fixed[k] -= fr.velocity_at(m.Cf[ni + static_cast<int>(k)]);
  const double res = potential_initialise(s, -fr.v_NO_M, nonorthogonal_correctors);
  for (int c = 0; c < m.n_cells; ++c) s.U.c[c] += fr.velocity_at(m.C[c]);
  s.U.fixed = fixed_abs;
  update_velocity_boundaries(s);
  return res;
}

IterationResiduals IncompressibleFlow::simple_iteration(FlowState& s) {
  IterationResiduals r;
  move_frame(s);
  const FvMatrix<Vec3> UEqn = momentum_predictor(s, s_.alpha_U, r);
  pressure_corrector(s, UEqn, s_.alpha_p, r, true);
  const auto gradU = grad_U_(fm_, s.U, s_.grad_U.for_diffusion());
  turb_.correct(s, gradU);
  r.turbulence = turb_.residuals();
  ++s.iteration;
  return r;
}

IterationResiduals IncompressibleFlow::pimple_step(FlowState& s) {
  IterationResiduals r;
  s.U_old_old = s.U_old;
  s.phi_old_old = s.phi_old;
  s.U_old = s.U.c;
  s.phi_old = s.phi;
  s.time += s_.dt;
  move_frame(s);
  for (int outer = 0; outer < s_.outer_correctors; ++outer) {
    const bool final = outer == s_.outer_correctors - 1;
    IterationResiduals ro;
    const FvMatrix<Vec3> UEqn = momentum_predictor(s, final ? 1.0 : s_.alpha_U, ro);
    for (int corr = 0; corr < s_.pressure_correctors; ++corr)
      pressure_corrector(s, UEqn, final ? 1.0 : s_.alpha_p, ro, corr == 0);
    const auto gradU = grad_U_(fm_, s.U, s_.grad_U.for_diffusion());
    turb_.correct(s, gradU);
    if (outer == 0) {
      r = ro;
      r.turbulence = turb_.residuals();
    }
  }
  ++s.time_step;
  ++s.iteration;
  return r;
}

std::vector<double> effective_viscosity_cells(double nu, const std::vector<double>& nut) {
  std::vector<double> v(nut.size());
  for (std::size_t c = 0; c < v.size(); ++c) v[c] = nu + nut[c];
  return v;
}

std::vector<double> effective_viscosity_faces(const Mesh& m, double nu, const std::vector<double>& nut,
                                              const std::vector<char>& is_wall_face, const std::vector<double>* wall_nut) {
  const int ni = m.n_internal_faces();
  std::vector<double> v(m.n_faces());
  for (int f = 0; f < ni; ++f) {
    const double w = m.weight[f];
    v[f] = nu + w * nut[m.owner[f]] + (1 - w) * nut[m.neighbour[f]];
  }
  for (int f = ni; f < m.n_faces(); ++f)
    v[f] = nu + (is_wall_face[f - ni] ? (wall_nut ? (*wall_nut)[f - ni] : 0.0) : nut[m.owner[f]]);
  return v;
}

}  // namespace freerun::cfd
