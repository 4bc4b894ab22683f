// The vehicle in prescribed motion (cfd/moving_frame.hpp): the grid flux is exactly
// divergence-free on warped cells; an empty domain in uniform, rotating and PMM motion
// stays at rest; a static drift solved as a moving body gives the forces of the same drift
// solved as an inclined inflow; Taylor-Couette flow solved in a rotating frame (two frame
// rates) matches the exact velocity, pressure rise and torque, and the fixed-frame solution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfd/forces.hpp"
#include "cfd/incompressible_flow.hpp"
#include "cfd/moving_frame.hpp"
#include "cfd/revolution_mesher.hpp"
#include "test_util.hpp"

using namespace freerun::cfd;

namespace {

constexpr double pi = 3.14159265358979323846;

FlowSettings settings(DdtScheme ddt, double dt) {
  FlowSettings fs;
  fs.grad_U = fs.grad_p = GradientSettings{GradScheme::least_squares, false};
  fs.div_U = ConvectionScheme::linear_upwind;
  fs.ddt = ddt;
  fs.dt = dt;
  fs.alpha_U = 0.7;
  fs.alpha_p = 0.3;
  fs.outer_correctors = 2;
  fs.pressure_correctors = 2;
  fs.U_solver = test::solver("pbicgstab", 1e-14, 0.0, 200);
  fs.p_solver = test::solver("pcg", 1e-14, 0.0, 1000);
  return fs;
}

/// A warped box with non-planar faces (every coordinate perturbed).
Mesh warped_box(int n) {
  BoxSpec s;
  s.lo = Vec3(-1, -1, -1);
  s.hi = Vec3(1, 1, 1);
  s.nx = s.ny = s.nz = n;
  s.names = {"far", "far", "far", "far", "far", "far"};
  return make_box_mesh(s, [](const Vec3& p) {
    const double a = 0.08 * (1 - p.x() * p.x()) * (1 - p.y() * p.y()) * (1 - p.z() * p.z());
    return Vec3(p.x() + a * std::sin(3 * p.y() + 1), p.y() + a * std::cos(2 * p.z()), p.z() + a * std::sin(2 * p.x()));
  });
}

/// Fields for a far field at rest in the earth frame on every patch: U = 0 on inflow,
/// zero gradient on outflow; p = 0.
void far_field_at_rest(const Mesh& m, FlowState& st) {
  st.U = VectorField("U", m, Vec3::Zero());
  st.p = ScalarField("p", m, 0.0);
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    st.U.patch_bc[p] = BcKind::inlet_outlet;
    st.p.patch_bc[p] = BcKind::fixed_value;
  }
}

double max_abs(const FlowState& st) {
  double e = 0;
  for (const auto& u : st.U.c) e = std::max(e, u.lpNorm<Eigen::Infinity>());
  for (double p : st.p.c) e = std::max(e, std::abs(p));
  return e;
}

}  // namespace

TEST(MovingFrame, GridFluxIsDivergenceFreeOnWarpedCells) {
  const Mesh m = warped_box(5);
  FrameFluxGeometry g(m);
  FrameState s;
  s.v_NO_M = Vec3(1.3, -0.4, 0.7);
  s.w_NM_M = Vec3(0.3, -1.1, 2.0);
  s.x_O = Vec3(0.2, 5.0, -0.3);
  const auto phi = g.face_flux(m, s);
  const auto d = fvc::div(m, phi);
  double worst = 0, naive = 0, scale = 0;
  std::vector<double> phi_centre(m.n_faces());
  for (int f = 0; f < m.n_faces(); ++f) {
    phi_centre[f] = s.velocity_at(m.Cf[f]).dot(m.Sf[f]);
    scale = std::max(scale, std::abs(phi[f]));
  }
  const auto dn = fvc::div(m, phi_centre);
  for (int c = 0; c < m.n_cells; ++c) worst = std::max(worst, std::abs(d[c])), naive = std::max(naive, std::abs(dn[c]));
  std::printf("grid flux: max |div| %.2e (face-centre flux: %.2e), max |phi| %.2e\n", worst, naive, scale);
  EXPECT_LT(worst, 1e-14 * scale * 10);
  // the face-centre flux u_frame(C_f) . S_f is not conservative on these non-planar faces
  EXPECT_GT(naive, 1e3 * worst);
}

TEST(MovingFrame, EmptyDomainInUniformRotatingAndPmmMotionStaysAtRest) {
  const Mesh m = warped_box(6);
  FvMesh fm(m);
  LaminarModel lam(m, 0.01);
  // (1) steady translation and rotation about an offset point, SIMPLE
  {
    FlowState st;
    far_field_at_rest(m, st);
    SteadyFrameMotion frame({Vec3(2.0, -0.5, 0.3), Vec3(0.4, 0.2, -0.8), Vec3(0.5, -3.0, 0.0)});
    IncompressibleFlow flow(fm, settings(DdtScheme::steady, 0), lam);
    flow.set_frame(&frame, {});
    flow.initialise(st);
    for (int it = 0; it < 20; ++it) flow.simple_iteration(st);
    std::printf("empty domain, steady translation + rotation: max |U|, |p| = %.2e\n", max_abs(st));
    EXPECT_LT(max_abs(st), 1e-12);
  }
  // (2) PMM combined sway, yaw and surge (time-dependent v and w), PIMPLE with BDF2
  {
    FlowState st;
    far_field_at_rest(m, st);
    const double om = 2 * pi * 0.5;
    FunctionFrameMotion frame([om](double t) {
      FrameState s;
      s.v_NO_M = Vec3(1.5 + 0.2 * std::cos(om * t), 0.3 * std::cos(om * t), 0.1 * std::sin(om * t));
      s.w_NM_M = Vec3(0.05 * std::sin(om * t), 0.0, 0.4 * std::cos(om * t));
      s.x_O = Vec3(0.1, 0.0, 0.2);
      return s;
    });
    IncompressibleFlow flow(fm, settings(DdtScheme::bdf2, 0.05), lam);
    flow.set_frame(&frame, {});
    flow.initialise(st);
    for (int n = 0; n < 10; ++n) flow.pimple_step(st);
    std::printf("empty domain, PMM sway + yaw + surge, 10 BDF2 steps: max |U|, |p| = %.2e\n", max_abs(st));
    EXPECT_LT(max_abs(st), 1e-12);
  }
}

namespace {

struct DriftResult {
  PatchForces hull;
  int iterations = 0;
};

/// Laminar flow round a 6:1 spheroid (full revolution, coarse) in steady drift beta at
/// speed U: as a moving body (frame velocity v, far field at rest) or as an inclined
/// inflow U_inf = -v past a fixed body.
DriftResult spheroid_drift(const Mesh& m, bool moving, const Vec3& v, double nu) {
  FvMesh fm(m);
  FlowState st;
  const Vec3 Uinf = moving ? Vec3::Zero() : Vec3(-v);
  st.U = VectorField("U", m, Uinf);
  st.p = ScalarField("p", m, 0.0);
  const int ni = m.n_internal_faces();
  int hull = -1;
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    const auto& n = m.patches[p].name;
    if (n == "hull") {
      hull = static_cast<int>(p);
      st.U.patch_bc[p] = BcKind::fixed_value;
      st.p.patch_bc[p] = BcKind::zero_gradient;
    } else if (n == "inlet") {
      st.U.patch_bc[p] = BcKind::fixed_value;
      st.p.patch_bc[p] = BcKind::zero_gradient;
    } else {
      st.U.patch_bc[p] = BcKind::inlet_outlet;
      st.p.patch_bc[p] = BcKind::fixed_value;
    }
    for (int f = m.patches[p].start; f < m.patches[p].start + m.patches[p].size; ++f)
      st.U.fixed[f - ni] = n == "hull" ? Vec3::Zero() : Uinf;
  }
  LaminarModel lam(m, nu);
  FlowSettings fs = settings(DdtScheme::steady, 0);
  fs.U_solver = test::solver("pbicgstab", 1e-13, 0.01, 200);
  fs.p_solver = test::solver("pcg", 1e-13, 0.01, 1000);
  IncompressibleFlow flow(fm, fs, lam);
  SteadyFrameMotion frame({v, Vec3::Zero(), Vec3::Zero()});
  if (moving) flow.set_frame(&frame, {hull});
  flow.initialise(st);
  DriftResult out;
  for (; out.iterations < 3000; ++out.iterations) {
    const auto r = flow.simple_iteration(st);
    if (std::max(r.U.maxCoeff(), r.p) < 1e-10) break;
  }
  ForceReference ref;
  ref.rho = 1000;
  out.hull = patch_forces(fm, st, lam.nu_eff_faces(), hull, ref);
  return out;
}

}  // namespace

TEST(MovingFrame, SteadyDriftAsMovingBodyEqualsInclinedInflow) {
  RevolutionMeshSpec s;
  s.hull = "spheroid6";
  s.topology = "full";
  s.upstream = 1.5;
  s.downstream = 3.0;
  s.radius = 1.5;
  s.cells_upstream = 6;
  s.cells_body = 14;
  s.cells_downstream = 8;
  s.cells_normal = 8;
  s.cells_theta = 8;
  s.nose_spacing = 0.05;
  s.tail_spacing = 0.05;
  s.first_cell_height = 0.02;
  const Mesh m = make_revolution_mesh(s);
  // mesh x runs from the nose aft: a body moving ahead at U with drift beta moves at
  // v = U (-cos beta, sin beta, 0) in mesh axes (body y starboard = mesh y here)
  const double U = 1.0, beta = 10 * pi / 180, L = 1.5, Re = 300;
  const Vec3 v(-U * std::cos(beta), U * std::sin(beta), 0.0);
  const auto a = spheroid_drift(m, true, v, U * L / Re);
  const auto b = spheroid_drift(m, false, v, U * L / Re);
  const Vec3 Fa = a.hull.total_N(), Fb = b.hull.total_N();
  const Vec3 Ma = a.hull.total_moment_Nm(), Mb = b.hull.total_moment_Nm();
  std::printf("spheroid drift 10 deg, %d cells: moving body F = (%.8g, %.8g, %.8g) N, M_z = %.8g N m (%d its)\n"
              "                             inclined inflow F = (%.8g, %.8g, %.8g) N, M_z = %.8g N m (%d its)\n",
              m.n_cells, Fa.x(), Fa.y(), Fa.z(), Ma.z(), a.iterations, Fb.x(), Fb.y(), Fb.z(), Mb.z(), b.iterations);
  ASSERT_LT(a.iterations, 3000);
  ASSERT_LT(b.iterations, 3000);
  // a real side force and yaw moment, the same in both formulations
  EXPECT_GT(std::abs(Fa.y()), 0.05 * Fa.norm());
  EXPECT_LT((Fa - Fb).norm(), 1e-6 * Fb.norm());
  EXPECT_LT((Ma - Mb).norm(), 1e-6 * Mb.norm());
  EXPECT_LT((a.hull.viscous_N - b.hull.viscous_N).norm(), 1e-6 * b.hull.viscous_N.norm());
}

namespace {

/// Annulus R1 < r < R2, nr x nt cells, one cell thick in z (symmetry front and back),
/// patches "inner", "outer" (walls).
Mesh annulus(double R1, double R2, int nr, int nt) {
  MeshBuilder b;
  const int inner = b.add_patch("inner", PatchKind::wall), outer = b.add_patch("outer", PatchKind::wall);
  const int sym = b.add_patch("sides", PatchKind::symmetry);
  const double h = 0.05;
  auto id = [&](int i, int j, int k) { return i + (nr + 1) * ((j % nt) + nt * k); };
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j < nt; ++j)
      for (int i = 0; i <= nr; ++i) {
        const double r = R1 + (R2 - R1) * i / nr, t = 2 * pi * j / nt;
        b.add_point(Vec3(r * std::cos(t), r * std::sin(t), k * h));
      }
  for (int j = 0; j < nt; ++j)
    for (int i = 0; i < nr; ++i) {
      const int v[8] = {id(i, j, 0), id(i + 1, j, 0), id(i + 1, j + 1, 0), id(i, j + 1, 0),
                        id(i, j, 1), id(i + 1, j, 1), id(i + 1, j + 1, 1), id(i, j + 1, 1)};
      const int tags[6] = {i == 0 ? inner : -1, i == nr - 1 ? outer : -1, -1, -1, sym, sym};
      b.add_hex(v, tags);
    }
  return b.build("annulus");
}

struct CouetteResult {
  double u_rms_error = 0;     ///< of u_theta, relative to Omega R1
  double dp = 0, dp_exact = 0;  ///< p(outermost cells) - p(innermost cells)
  double torque = 0, torque_exact = 0;  ///< on the outer cylinder per unit depth, kinematic
  double torque_inner = 0;              ///< on the inner cylinder
};

/// Inner cylinder turning at Omega1, outer at rest; solved in a frame turning at
/// frame_rate about the axis (0: the fixed frame). The inner wall is a moving wall of
/// the frame when frame_rate == Omega1, else a fixed earth-frame velocity.
CouetteResult couette(int nr, int nt, double frame_rate) {
  const double R1 = 1, R2 = 2, Om = 1, nu = 0.5;
  const Mesh m = annulus(R1, R2, nr, nt);
  FvMesh fm(m);
  FlowState st;
  st.U = VectorField("U", m, Vec3::Zero());
  st.p = ScalarField("p", m, 0.0);
  const int ni = m.n_internal_faces();
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    const bool wall = m.patches[p].kind == PatchKind::wall;
    st.U.patch_bc[p] = wall ? BcKind::fixed_value : BcKind::symmetry;
    st.p.patch_bc[p] = wall ? BcKind::zero_gradient : BcKind::symmetry;
    for (int f = m.patches[p].start; f < m.patches[p].start + m.patches[p].size; ++f)
      st.U.fixed[f - ni] = m.patches[p].name == "inner" ? Vec3(Vec3(0, 0, Om).cross(m.Cf[f])) : Vec3::Zero();
  }
  LaminarModel lam(m, nu);
  FlowSettings fs = settings(DdtScheme::steady, 0);
  fs.U_solver = test::solver("pbicgstab", 1e-13, 0.01, 200);
  fs.p_solver = test::solver("pcg", 1e-13, 0.01, 1000);
  IncompressibleFlow flow(fm, fs, lam);
  SteadyFrameMotion frame({Vec3::Zero(), Vec3(0, 0, frame_rate), Vec3::Zero()});
  if (frame_rate != 0) flow.set_frame(&frame, frame_rate == Om ? std::vector<int>{0} : std::vector<int>{});
  flow.initialise(st);
  for (int it = 0; it < 5000; ++it) {
    const auto r = flow.simple_iteration(st);
    if (std::max(r.U.maxCoeff(), r.p) < 1e-11) break;
  }
  const double A = -Om * R1 * R1 / (R2 * R2 - R1 * R1), B = Om * R1 * R1 * R2 * R2 / (R2 * R2 - R1 * R1);
  auto ut = [&](double r) { return A * r + B / r; };
  // p(r) = int u^2 / r dr = A^2 r^2 / 2 + 2 A B ln r - B^2 / (2 r^2)
  auto pex = [&](double r) { return A * A * r * r / 2 + 2 * A * B * std::log(r) - B * B / (2 * r * r); };
  CouetteResult out;
  double e = 0, pin = 0, pout = 0, rin = 0, rout = 0;
  int n_in = 0, n_out = 0;
  const double dr = (R2 - R1) / nr;
  for (int c = 0; c < m.n_cells; ++c) {
    const Vec3 x = m.C[c];
    const double r = x.head<2>().norm();
    const Vec3 et(-x.y() / r, x.x() / r, 0);
    e += std::pow(st.U.c[c].dot(et) - ut(r), 2);
    if (r < R1 + dr) pin += st.p.c[c], rin += r, ++n_in;
    if (r > R2 - dr) pout += st.p.c[c], rout += r, ++n_out;
  }
  out.u_rms_error = std::sqrt(e / m.n_cells) / (Om * R1);
  out.dp = pout / n_out - pin / n_in;
  out.dp_exact = pex(rout / n_out) - pex(rin / n_in);
  ForceReference ref;
  ref.rho = 1;
  const FrameState fr = frame.at(0);
  const auto Fo = patch_forces(fm, st, lam.nu_eff_faces(), 1, ref);
  const auto Fi = patch_forces(fm, st, lam.nu_eff_faces(), 0, ref, frame_rate == Om ? &fr : nullptr);
  out.torque = Fo.total_moment_Nm().z() / 0.05;
  out.torque_inner = Fi.total_moment_Nm().z() / 0.05;
  out.torque_exact = 4 * pi * nu * Om * R1 * R1 * R2 * R2 / (R2 * R2 - R1 * R1);
  return out;
}

}  // namespace

TEST(MovingFrame, TaylorCouetteInRotatingFramesMatchesTheExactSolution) {
  const auto fixed = couette(8, 48, 0.0);
  const auto co = couette(8, 48, 1.0);      // frame turning with the inner cylinder
  const auto half = couette(8, 48, 0.5);    // frame turning at half its rate
  const auto co2 = couette(16, 96, 1.0);
  for (const auto& [name, r] : {std::pair{"fixed frame      ", fixed}, std::pair{"frame = inner    ", co},
                                std::pair{"frame = inner/2  ", half}, std::pair{"frame = inner, x2", co2}})
    std::printf("Couette %s: u_theta RMS error %.3e, dp %.5f (exact %.5f), torque outer %.5f inner %.5f (exact +-%.5f)\n",
                name, r.u_rms_error, r.dp, r.dp_exact, r.torque, r.torque_inner, r.torque_exact);
  const double order = std::log2(co.u_rms_error / co2.u_rms_error);
  std::printf("Couette in the co-rotating frame: observed order %.2f\n", order);
  // velocity: second order, the same error in every frame
  for (const auto& r : {fixed, co, half}) EXPECT_LT(r.u_rms_error, 0.015);
  EXPECT_LT(co2.u_rms_error, 0.004);
  EXPECT_GT(order, 1.8);
  EXPECT_LT(std::abs(co.u_rms_error - fixed.u_rms_error), 0.05 * fixed.u_rms_error);
  EXPECT_LT(std::abs(half.u_rms_error - fixed.u_rms_error), 0.05 * fixed.u_rms_error);
  // pressure rise: the solver's discretisation error at this resolution is 14 % (8 cells)
  // and 6 % (16 cells) in every frame; a sign error in -w x U would add about
  // 2 Omega int u_theta dr ~ 1 (six times the exact rise)
  EXPECT_NEAR(co2.dp, co2.dp_exact, 0.10 * co2.dp_exact);
  EXPECT_NEAR(co.dp, fixed.dp, 0.03 * fixed.dp);
  EXPECT_NEAR(half.dp, fixed.dp, 0.03 * fixed.dp);
  // torque on the outer cylinder (a wall at rest) in every frame, and on the inner cylinder
  // in the frame turning with it (wall shear from the frame-relative velocity); the wall
  // gradient (U_P - U_b)/y_P of forces.hpp is first order: 4-5 % at 8 cells, half at 16
  for (const auto& r : {fixed, co, half}) EXPECT_NEAR(r.torque, r.torque_exact, 0.06 * r.torque_exact);
  EXPECT_NEAR(co2.torque, co2.torque_exact, 0.035 * co2.torque_exact);
  EXPECT_NEAR(co.torque_inner, -co.torque_exact, 0.06 * co.torque_exact);
  EXPECT_NEAR(co2.torque_inner, -co2.torque_exact, 0.035 * co2.torque_exact);
  EXPECT_NEAR(co.torque, fixed.torque, 0.01 * fixed.torque);
}
