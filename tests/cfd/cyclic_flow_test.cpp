// Rotationally periodic boundaries in the flow solver (field.hpp BcKind::cyclic, the
// cyclic coupling of fv_operators and incompressible_flow) and the rotating frame in the
// relative-velocity form (cfd/numerics/rotating_frame.hpp), on annuli about the x axis:
//  - a swirling annular flow with a body force of period 2 pi / 3 in theta, solved on one
//    120 deg sector with cyclic sides, equals the same flow on the full revolution (a
//    conformal 360 deg mesh) cell by cell, for each convection scheme;
//  - Taylor-Couette flow solved on a cyclic sector in the frame of the inner cylinder
//    (relative velocity, Coriolis and centrifugal sources) matches the exact velocity
//    profile with second-order convergence, and the torque on each cylinder, integrated
//    patch by patch and multiplied by the number of sectors, the exact torque;
//  - the open-water coefficients of P4119's measured thrust and torque at J = 0.833 give
//    the efficiency recomputed in dtmb4119.md;
//  - fluid at rest in the earth frame, seen from the turning frame (U_r = -Omega x r),
//    stays at rest to round-off: the Coriolis and centrifugal sources balance the
//    convection of the solid-body U_r exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfd/mesh/cyclic_pairing.hpp"
#include "cfd/mesh/mesh_builder.hpp"
#include "cfd/numerics/forces.hpp"
#include "cfd/numerics/incompressible_flow.hpp"
#include "cfd/numerics/rotating_frame.hpp"
#include "test_util.hpp"

using namespace freerun::cfd;

namespace {
constexpr double pi = 3.14159265358979323846;

/// Annulus R1 < r < R2 about the x axis, 0 < theta < alpha (theta from y towards z),
/// 0 < x < L, nr x nt x nx hexahedra with radial grading; `full`: a closed revolution
/// (alpha = 2 pi, the last ring of points is the first). Patches inner, outer (walls),
/// inlet (x = 0), outlet (x = L) and, for a sector, side_a (theta = 0), side_b (alpha).
Mesh annulus(double R1, double R2, double L, double alpha, int nr, int nt, int nx, bool full) {
  MeshBuilder b;
  const int inner = b.add_patch("inner", PatchKind::wall), outer = b.add_patch("outer", PatchKind::wall);
  const int inlet = b.add_patch("inlet", PatchKind::patch), outlet = b.add_patch("outlet", PatchKind::patch);
  const int side_a = full ? -1 : b.add_patch("side_a", PatchKind::patch);
  const int side_b = full ? -1 : b.add_patch("side_b", PatchKind::patch);
  const int ntp = full ? nt : nt + 1;
  auto id = [&](int i, int j, int k) { return i + (nr + 1) * ((j % ntp) + ntp * k); };
  for (int k = 0; k <= nx; ++k)
    for (int j = 0; j < ntp; ++j)
      for (int i = 0; i <= nr; ++i) {
        const double s = double(i) / nr, r = R1 + (R2 - R1) * (0.7 * s + 0.3 * s * s), t = alpha * j / nt;
        b.add_point(Vec3(L * k / nx, r * std::cos(t), r * std::sin(t)));
      }
  for (int k = 0; k < nx; ++k)
    for (int j = 0; j < nt; ++j)
      for (int i = 0; i < nr; ++i) {
        const int v[8] = {id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
                          id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        const int tags[6] = {i == 0 ? inner : -1,           i == nr - 1 ? outer : -1,
                             !full && j == 0 ? side_a : -1, !full && j == nt - 1 ? side_b : -1,
                             k == 0 ? inlet : -1,           k == nx - 1 ? outlet : -1};
        b.add_hex(v, tags);
      }
  Mesh m = b.build("annulus");
  if (!full) couple_cyclic(m, pair_cyclic_patches(m, "side_a", "side_b", Vec3::Zero(), Vec3::UnitX(), alpha, "annulus"));
  return m;
}

FlowSettings settings(ConvectionScheme div) {
  FlowSettings fs;
  fs.grad_U = fs.grad_p = GradientSettings{GradScheme::least_squares, false};
  fs.div_U = div;
  fs.alpha_U = 0.7;
  fs.alpha_p = 0.3;
  fs.U_solver = test::solver("pbicgstab", 1e-14, 0.01, 200);
  fs.p_solver = test::solver("pcg", 1e-14, 0.01, 1000);
  return fs;
}

/// theta of a point, in [0, 2 pi)
double theta_of(const Vec3& x) {
  const double t = std::atan2(x.z(), x.y());
  return t < 0 ? t + 2 * pi : t;
}
Vec3 e_theta(const Vec3& x) {
  const double r = std::hypot(x.y(), x.z());
  return Vec3(0, -x.z() / r, x.y() / r);
}
Vec3 e_r(const Vec3& x) {
  const double r = std::hypot(x.y(), x.z());
  return Vec3(0, x.y() / r, x.z() / r);
}

/// A body force of period 2 pi / 3 in theta, with radial, swirl and axial parts.
class ThreefoldForce final : public MomentumSource {
 public:
  void add(const Mesh& m, const FlowState&, std::vector<Vec3>& su, std::vector<double>&) const override {
    for (int c = 0; c < m.n_cells; ++c) {
      const Vec3& x = m.C[c];
      const double t = theta_of(x), a = std::sin(pi * x.x()) * std::cos(3 * t + 0.4);
      su[c] += a * (0.8 * e_theta(x) + 0.5 * e_r(x) + 0.3 * Vec3::UnitX());
    }
  }
};

/// Axial inflow with a solid-body swirl, inner cylinder turning, outer at rest, the
/// threefold body force; converged steady solution.
FlowState swirl_flow(const Mesh& m, ConvectionScheme div, int* iterations) {
  FvMesh fm(m);
  FlowState st;
  st.U = VectorField("U", m, Vec3(1, 0, 0));
  st.p = ScalarField("p", m, 0.0);
  const int ni = m.n_internal_faces();
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    const std::string& n = m.patches[p].name;
    const bool cyc = n == "side_a" || n == "side_b";
    st.U.patch_bc[p] = cyc ? BcKind::cyclic : n == "outlet" ? BcKind::inlet_outlet : BcKind::fixed_value;
    st.p.patch_bc[p] = cyc ? BcKind::cyclic : n == "outlet" ? BcKind::fixed_value : BcKind::zero_gradient;
    for (int f = m.patches[p].start; f < m.patches[p].start + m.patches[p].size; ++f) {
      const Vec3& x = m.Cf[f];
      Vec3 u = Vec3::Zero();
      if (n == "inner") u = Vec3(0.6, 0, 0).cross(x);
      if (n == "inlet" || n == "outlet") u = Vec3(1, 0, 0) + Vec3(0.4, 0, 0).cross(x);
      st.U.fixed[f - ni] = u;
    }
  }
  LaminarModel lam(m, 0.02);
  IncompressibleFlow flow(fm, settings(div), lam);
  ThreefoldForce force;
  flow.add_source(&force);
  flow.initialise(st);
  int it = 0;
  for (; it < 4000; ++it) {
    const auto r = flow.simple_iteration(st);
    if (std::max(r.U.maxCoeff(), r.p) < 1e-12) break;
  }
  *iterations = it;
  return st;
}
}  // namespace

TEST(CyclicFlow, SectorOfASwirlingAnnularFlowEqualsTheFullRevolution) {
  const int nr = 5, nt = 6, nx = 6, Z = 3;
  const Mesh sector = annulus(0.5, 1.0, 1.0, 2 * pi / Z, nr, nt, nx, false);
  const Mesh full = annulus(0.5, 1.0, 1.0, 2 * pi, nr, Z * nt, nx, true);
  ASSERT_EQ(full.n_cells, Z * sector.n_cells);
  for (const ConvectionScheme div : {ConvectionScheme::linear_upwind, ConvectionScheme::linear, ConvectionScheme::van_leer}) {
    int it_s = 0, it_f = 0;
    const FlowState s = swirl_flow(sector, div, &it_s);
    const FlowState f = swirl_flow(full, div, &it_f);
    // cell (i, j, k) of the sector is cell (i, j, k) of the full mesh's first sector; the
    // builder numbers cells alike, so match by centre
    double du = 0, dp = 0, umax = 0, pmax = 0, swirl = 0;
    for (int c = 0; c < sector.n_cells; ++c) {
      int best = -1;
      double dist = 1e300;
      for (int g = 0; g < full.n_cells; ++g)
        if (const double d = (full.C[g] - sector.C[c]).norm(); d < dist) dist = d, best = g;
      ASSERT_LT(dist, 1e-12);
      du = std::max(du, (s.U.c[c] - f.U.c[best]).norm());
      dp = std::max(dp, std::abs(s.p.c[c] - f.p.c[best]));
      umax = std::max(umax, f.U.c[best].norm());
      pmax = std::max(pmax, std::abs(f.p.c[best]));
      swirl = std::max(swirl, std::abs(f.U.c[best].dot(e_r(full.C[best]))));
    }
    // how far the full revolution's own solution is from threefold periodic: each cell of
    // its first sector against the cell 120 deg further, velocity turned
    const Eigen::Matrix3d R = rotation_about(Vec3::UnitX(), 2 * pi / Z);
    double periodic = 0;
    for (int g = 0; g < full.n_cells; ++g) {
      if (theta_of(full.C[g]) > 2 * pi / Z) continue;
      const Vec3 x2 = R * full.C[g];
      int h = 0;
      for (int q = 0; q < full.n_cells; ++q)
        if ((full.C[q] - x2).norm() < (full.C[h] - x2).norm()) h = q;
      periodic = std::max(periodic, (f.U.c[h] - R * f.U.c[g]).norm());
    }
    std::printf("cyclic sector vs full revolution (%s): %d / %d SIMPLE iterations, max |dU| %.2e of %.2f m/s, "
                "max |dp| %.2e of %.2f; the full revolution's departure from threefold periodicity %.2e m/s; "
                "largest radial velocity %.3f m/s\n",
                to_string(div).c_str(), it_s, it_f, du, umax, dp, pmax, periodic, swirl);
    EXPECT_LT(it_s, 4000);
    EXPECT_LT(it_f, 4000);
    EXPECT_GT(swirl, 0.01);  // the flow is not axisymmetric
    if (div == ConvectionScheme::van_leer) {
      // the TVD limiter acts on each Cartesian component, which a rotation mixes: the full
      // revolution's discrete solution is itself not exactly threefold periodic, and the
      // sector (periodic by construction) differs from it by that much
      EXPECT_GT(periodic, 1e-6 * umax);
      EXPECT_LT(du, 2 * periodic);
    } else {
      EXPECT_LT(periodic, 1e-10 * umax);
      EXPECT_LT(du, 1e-10 * umax);
      EXPECT_LT(dp, 1e-10 * pmax);
    }
  }
}

namespace {
struct SrfCouette {
  double u_rms_error = 0;  ///< absolute u_theta against the exact profile, relative to Omega R1
  double u_r_max = 0;      ///< largest radial or axial absolute velocity / (Omega R1)
  double Q_inner = 0, Q_outer = 0, Q_exact = 0;  ///< shaft torques of the whole wheel, N m (rho = 1)
  int iterations = 0;
};

/// Taylor-Couette flow, R1 = 1 (turning at Omega = 1), R2 = 2 (at rest), on a cyclic
/// sector of 2 pi / Z and length L, solved in the frame of the inner cylinder in the
/// relative-velocity form. `inner_turns` false: both cylinders at rest in the earth frame.
SrfCouette srf_couette(int nr, int nt, int Z, bool inner_turns) {
  const double R1 = 1, R2 = 2, L = 0.2, Om = 1, nu = 0.5;
  Mesh m = annulus(R1, R2, L, 2 * pi / Z, nr, nt, 1, false);
  FvMesh fm(m);
  const RotatingFrame frame{Vec3(Om, 0, 0), Vec3::Zero()};
  FlowState st;
  st.U = VectorField("U", m, Vec3::Zero());
  st.p = ScalarField("p", m, 0.0);
  const int ni = m.n_internal_faces();
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    const std::string& n = m.patches[p].name;
    const bool cyc = n == "side_a" || n == "side_b", wall = n == "inner" || n == "outer";
    st.U.patch_bc[p] = cyc ? BcKind::cyclic : wall ? BcKind::fixed_value : BcKind::symmetry;
    st.p.patch_bc[p] = cyc ? BcKind::cyclic : wall ? BcKind::zero_gradient : BcKind::symmetry;
    for (int f = m.patches[p].start; f < m.patches[p].start + m.patches[p].size; ++f) {
      // absolute wall velocities, converted to the frame
      const Vec3 u_abs = n == "inner" && inner_turns ? Vec3(Vec3(Om, 0, 0).cross(m.Cf[f])) : Vec3::Zero();
      st.U.fixed[f - ni] = frame.relative_velocity(m.Cf[f], u_abs);
    }
  }
  for (int c = 0; c < m.n_cells; ++c) st.U.c[c] = frame.relative_velocity(m.C[c], Vec3::Zero());
  LaminarModel lam(m, nu);
  FlowSettings fs = settings(ConvectionScheme::linear_upwind);
  IncompressibleFlow flow(fm, fs, lam);
  RotatingFrameSource srf(frame);
  flow.add_source(&srf);
  flow.initialise(st);
  SrfCouette out;
  // at rest in the earth frame the start is the solution: its residuals are round-off
  // over round-off, so a fixed number of iterations
  for (; out.iterations < (inner_turns ? 5000 : 50); ++out.iterations) {
    const auto r = flow.simple_iteration(st);
    if (inner_turns && std::max(r.U.maxCoeff(), r.p) < 1e-10) break;
  }
  const double A = inner_turns ? -Om * R1 * R1 / (R2 * R2 - R1 * R1) : 0.0;
  const double B = inner_turns ? Om * R1 * R1 * R2 * R2 / (R2 * R2 - R1 * R1) : 0.0;
  double e = 0;
  for (int c = 0; c < m.n_cells; ++c) {
    const Vec3& x = m.C[c];
    const double r = std::hypot(x.y(), x.z());
    const Vec3 u = frame.absolute_velocity(x, st.U.c[c]);
    e += std::pow(u.dot(e_theta(x)) - (A * r + B / r), 2);
    out.u_r_max = std::max(out.u_r_max, std::hypot(u.dot(e_r(x)), u.x()) / (Om * R1));
  }
  out.u_rms_error = std::sqrt(e / m.n_cells) / (Om * R1);
  // torques patch by patch, the whole wheel from one sector
  ForceReference ref;
  ref.rho = 1;
  ref.wedge = WedgeSector{Vec3::Zero(), Vec3::UnitX(), double(Z)};
  const auto nuEff = lam.nu_eff_faces();
  // the outer wall is at rest in the earth frame: it moves at -Omega x r in the frame
  const FrameState outer_motion{Vec3::Zero(), -frame.omega, Vec3::Zero()};
  const auto inner = propeller_loads(patch_forces(fm, st, nuEff, m.find_patch("inner"), ref), Vec3::UnitX(), frame.omega);
  const auto outer =
      propeller_loads(patch_forces(fm, st, nuEff, m.find_patch("outer"), ref, &outer_motion), Vec3::UnitX(), frame.omega);
  out.Q_inner = inner.torque_Nm;
  out.Q_outer = outer.torque_Nm;
  out.Q_exact = 4 * pi * nu * B * L;
  return out;
}
}  // namespace

TEST(CyclicFlow, TaylorCouetteInTheRotatingFrameOnACyclicSector) {
  // Z = 4: the sector's rotation has R_yy = R_zz = 0, so the swirl crosses the cyclic faces
  // through the explicit part of the coupling alone
  for (const int Z : {4, 3}) {
    const SrfCouette c1 = srf_couette(8, 6, Z, true), c2 = srf_couette(16, 12, Z, true);
    const double order = std::log2(c1.u_rms_error / c2.u_rms_error);
    std::printf("SRF Taylor-Couette, sector 2 pi/%d: u_theta rms error %.3e (8 x 6) %.3e (16 x 12), order %.2f; "
                "|u_r, u_x| max %.1e; %d / %d iterations\n",
                Z, c1.u_rms_error, c2.u_rms_error, order, c2.u_r_max, c1.iterations, c2.iterations);
    std::printf("  torque, whole wheel from one sector: inner %.5f, outer %.5f, exact %.5f N m (errors %.2f %%, %.2f %%)\n",
                c2.Q_inner, -c2.Q_outer, c2.Q_exact, 100 * (c2.Q_inner / c2.Q_exact - 1),
                100 * (-c2.Q_outer / c2.Q_exact - 1));
    EXPECT_LT(c1.iterations, 5000);
    EXPECT_LT(c2.iterations, 5000);
    EXPECT_LT(c2.u_rms_error, 0.01);
    EXPECT_GT(order, 1.7);
    EXPECT_LT(c2.u_r_max, 1e-3);
    EXPECT_NEAR(c2.Q_inner, c2.Q_exact, 0.03 * c2.Q_exact);
    EXPECT_NEAR(-c2.Q_outer, c2.Q_exact, 0.03 * c2.Q_exact);
  }
}

TEST(CyclicFlow, FluidAtRestSeenFromTheTurningFrameStaysAtRest) {
  const SrfCouette c = srf_couette(8, 6, 4, false);
  std::printf("SRF, both cylinders at rest: after %d SIMPLE iterations, largest absolute velocity %.2e "
              "(u_theta rms %.2e) of Omega R1\n",
              c.iterations, c.u_r_max, c.u_rms_error);
  EXPECT_LT(c.u_rms_error, 1e-12);
  EXPECT_LT(c.u_r_max, 1e-12);
}

TEST(CyclicFlow, OpenWaterCoefficientsOfP4119AtTheDesignPoint) {
  // dtmb4119.md section C: J = 0.833, K_T = 0.146, 10 K_Q = 0.280, eta_0 = 0.6913 (recomputed)
  const double rho = 998.2, n = 10, D = 0.3048, J = 0.833;
  const double T = 0.146 * rho * n * n * std::pow(D, 4), Q = 0.0280 * rho * n * n * std::pow(D, 5);
  const OpenWaterPoint o = open_water_point(T, Q, rho, n, D, J * n * D);
  EXPECT_NEAR(o.J, 0.833, 1e-12);
  EXPECT_NEAR(o.KT, 0.146, 1e-12);
  EXPECT_NEAR(o.KQ, 0.0280, 1e-12);
  EXPECT_NEAR(o.eta0, 0.6913, 5e-5);
}
