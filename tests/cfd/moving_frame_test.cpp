// The vehicle in prescribed motion (cfd/numerics/moving_frame.hpp): the grid flux is exactly
// divergence-free on warped cells; an empty domain in uniform, rotating and PMM motion
// stays at rest; a static drift solved as a moving body gives the forces of the same drift
// solved as an inclined inflow; Taylor-Couette flow solved in a rotating frame (two frame
// rates) matches the exact velocity, pressure rise and torque, and the fixed-frame solution;
// PMM sway as a moving body equals the relative-velocity form with the frame acceleration;
// a spheroid swaying in still water has the potential-flow added mass; the potential start
// in the moving frame is that of the inclined inflow, with the Munk moment.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfd/numerics/forces.hpp"
#include "cfd/numerics/incompressible_flow.hpp"
#include "cfd/numerics/moving_frame.hpp"
#include "cfd/mesh/revolution_mesher.hpp"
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
/// zero gradient on outflow; p = 0 (inlet_outlet), or the freestream kinds, which switch on
/// the free stream relative to the moving mesh instead of the face flux.
void far_field_at_rest(const Mesh& m, FlowState& st, bool freestream = false) {
  st.U = VectorField("U", m, Vec3::Zero());
  st.p = ScalarField("p", m, 0.0);
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    st.U.patch_bc[p] = freestream ? BcKind::freestream_velocity : BcKind::inlet_outlet;
    st.p.patch_bc[p] = freestream ? BcKind::freestream_pressure : BcKind::fixed_value;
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
  // (1) steady translation and rotation about an offset point, SIMPLE, with either far field
  for (const bool freestream : {false, true}) {
    FlowState st;
    far_field_at_rest(m, st, freestream);
    SteadyFrameMotion frame({Vec3(2.0, -0.5, 0.3), Vec3(0.4, 0.2, -0.8), Vec3(0.5, -3.0, 0.0)});
    IncompressibleFlow flow(fm, settings(DdtScheme::steady, 0), lam);
    flow.set_frame(&frame, {});
    flow.initialise(st);
    for (int it = 0; it < 20; ++it) flow.simple_iteration(st);
    std::printf("empty domain, steady translation + rotation (%s): max |U|, |p| = %.2e\n",
                freestream ? "freestream" : "inlet_outlet", max_abs(st));
    EXPECT_LT(max_abs(st), 1e-12);
    if (freestream) {  // the free stream enters through some faces and leaves through others
      int in = 0;
      for (char e : st.U.enters) in += e;
      EXPECT_GT(in, 0);
      EXPECT_LT(in, static_cast<int>(st.U.enters.size()));
      EXPECT_EQ(st.p.enters, st.U.enters);
    }
  }
  // (2) PMM combined sway, yaw and surge (time-dependent v and w), PIMPLE with BDF2
  for (const bool freestream : {false, true}) {
    FlowState st;
    far_field_at_rest(m, st, freestream);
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
    std::printf("empty domain, PMM sway + yaw + surge, 10 BDF2 steps (%s): max |U|, |p| = %.2e\n",
                freestream ? "freestream" : "inlet_outlet", max_abs(st));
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
DriftResult spheroid_drift(const Mesh& m, bool moving, const Vec3& v, double nu, bool freestream = false) {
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
      st.U.patch_bc[p] = freestream ? BcKind::freestream_velocity : BcKind::inlet_outlet;
      st.p.patch_bc[p] = freestream ? BcKind::freestream_pressure : BcKind::fixed_value;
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
  // mesh x runs from the nose aft: a body moving ahead at U with sway U sin(beta) to
  // starboard moves at v = U (-cos beta, sin beta, 0) in mesh axes (mesh y = body y)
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
  // the freestream far field: in the moving frame it switches on the free stream relative
  // to the mesh, so the moving body again equals the inclined inflow; the far field
  // 1.5 body lengths out changes the forces little against inlet_outlet
  const auto c = spheroid_drift(m, true, v, U * L / Re, true);
  const auto d = spheroid_drift(m, false, v, U * L / Re, true);
  const Vec3 Fc = c.hull.total_N(), Fd = d.hull.total_N();
  std::printf("freestream far field: moving body F = (%.8g, %.8g, %.8g) N (%d its), inclined inflow (%d its)\n",
              Fc.x(), Fc.y(), Fc.z(), c.iterations, d.iterations);
  ASSERT_LT(c.iterations, 3000);
  ASSERT_LT(d.iterations, 3000);
  EXPECT_LT((Fc - Fd).norm(), 1e-6 * Fd.norm());
  EXPECT_LT((c.hull.total_moment_Nm() - d.hull.total_moment_Nm()).norm(), 1e-6 * d.hull.total_moment_Nm().norm());
  EXPECT_LT((Fc - Fa).norm(), 0.05 * Fa.norm());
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

namespace {

/// The fictitious force -dv/dt of a translating frame, in the discrete form of the time
/// scheme (BDF2, Euler on the first step), for the relative-velocity formulation.
class TranslationFictitiousForce final : public MomentumSource {
 public:
  TranslationFictitiousForce(std::function<Vec3(double)> v, double dt) : v_(std::move(v)), dt_(dt) {}
  void add(const Mesh& m, const FlowState& s, std::vector<Vec3>& su, std::vector<double>&) const override {
    const double t = s.time;
    const Vec3 a = s.U_old_old.empty() ? Vec3((v_(t) - v_(t - dt_)) / dt_)
                                       : Vec3((1.5 * v_(t) - 2.0 * v_(t - dt_) + 0.5 * v_(t - 2 * dt_)) / dt_);
    for (int c = 0; c < m.n_cells; ++c) su[c] -= a;
  }

 private:
  std::function<Vec3(double)> v_;
  double dt_;
};

}  // namespace

TEST(MovingFrame, PmmSwayAsMovingBodyEqualsUnsteadyInflowWithTheFrameAcceleration) {
  // pure sway at forward speed: the absolute-velocity form in the moving frame against the
  // relative-velocity form past a fixed body (inflow -v(t), body force -dv/dt in the time
  // scheme's discrete form); with converged outer iterations the two are the same discrete
  // problem, so the hull forces agree to solver tolerance at every step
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
  FvMesh fm(m);
  const double U = 1.0, nu = 1.5 / 300, om = 2 * pi * 0.5, v0 = 0.2, dt = 0.1;
  auto v = [=](double t) { return Vec3(-U, -v0 * std::cos(om * t), 0.0); };  // mesh axes, x aft
  auto setup = [&](bool moving, FlowState& st, int& hull) {
    st.U = VectorField("U", m, moving ? Vec3::Zero() : Vec3(-v(0)));
    st.p = ScalarField("p", m, 0.0);
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
      const auto& n = m.patches[p].name;
      if (n == "hull") hull = static_cast<int>(p);
      st.U.patch_bc[p] = n == "hull" || n == "inlet" ? BcKind::fixed_value : BcKind::inlet_outlet;
      st.p.patch_bc[p] = n == "hull" || n == "inlet" ? BcKind::zero_gradient : BcKind::fixed_value;
      for (int f = m.patches[p].start; f < m.patches[p].start + m.patches[p].size; ++f)
        st.U.fixed[f - m.n_internal_faces()] = n == "hull" ? Vec3::Zero() : st.U.c[0];
    }
  };
  auto set_inflow = [&](FlowState& st, int hull, const Vec3& Uin) {
    const int ni = m.n_internal_faces();
    for (int f = ni; f < m.n_faces(); ++f)
      if (fm.face_patch()[f - ni] != hull) st.U.fixed[f - ni] = Uin;
  };
  FlowSettings fs = settings(DdtScheme::bdf2, dt);
  // momentum relaxation (also the diagonal-dominance part applied with alpha = 1, as
  // OpenFOAM's fvMatrix::relax) pulls towards the previous iterate, whose absolute velocity
  // carries the previous frame velocity: the two forms differ until the outer iterations
  // converge, so iterate them out: max |dF| 0.99, 2.8e-2, 1.2e-3, 8.7e-6 N with 2, 4, 8, 16
  // outer correctors (peak |F| 264 N)
  fs.alpha_U = 1.0;
  fs.outer_correctors = 16;
  FlowState a, b;
  int hull = -1;
  setup(true, a, hull);
  setup(false, b, hull);
  set_inflow(b, hull, -v(0));
  LaminarModel lam(m, nu);
  FunctionFrameMotion frame([&](double t) { return FrameState{v(t), Vec3::Zero(), Vec3::Zero()}; });
  IncompressibleFlow fa(fm, fs, lam), fb(fm, fs, lam);
  fa.set_frame(&frame, {hull});
  TranslationFictitiousForce fict(v, dt);
  fb.add_source(&fict);
  fa.initialise(a);
  fb.initialise(b);
  ForceReference ref;
  double worst = 0, scale = 0;
  for (int n = 1; n <= 12; ++n) {
    fa.pimple_step(a);
    set_inflow(b, hull, -v(b.time + dt));  // the inflow at the new time level
    fb.pimple_step(b);
    const Vec3 Fa = patch_forces(fm, a, lam.nu_eff_faces(), hull, ref).total_N();
    const Vec3 Fb = patch_forces(fm, b, lam.nu_eff_faces(), hull, ref).total_N();
    worst = std::max(worst, (Fa - Fb).norm());
    scale = std::max(scale, Fb.norm());
    if (n % 4 == 0) std::printf("t = %.2f s: moving body F = (%.6f, %.6f) N, unsteady inflow F = (%.6f, %.6f) N\n", a.time, Fa.x(), Fa.y(), Fb.x(), Fb.y());
  }
  std::printf("PMM sway, moving body vs unsteady inflow + frame acceleration: max |dF| %.2e N of %.2e N\n", worst, scale);
  EXPECT_LT(worst, 1e-7 * scale);
}

TEST(MovingFrame, SpheroidOscillatingInStillWaterHasThePotentialFlowAddedMass) {
  // a 6:1 spheroid swaying in water at rest (no forward speed), amplitude 5 mm at 1 Hz
  // (Keulegan-Carpenter number 2 pi a / D = 0.13, Stokes layer 1.8 mm): the force in phase
  // with the acceleration is the added mass, k2 rho V with Lamb's (1932, art. 373) k2 of
  // the prolate spheroid; checked on a coarse mesh (16 sectors, faceted section)
  RevolutionMeshSpec s;
  s.hull = "spheroid6";
  s.topology = "full";
  s.upstream = 1.5;
  s.downstream = 1.5;
  s.radius = 1.5;
  s.cells_upstream = 6;
  s.cells_body = 16;
  s.cells_downstream = 6;
  s.cells_normal = 12;
  s.cells_theta = 16;
  s.nose_spacing = 0.03;
  s.tail_spacing = 0.03;
  s.first_cell_height = 0.01;
  const Mesh m = make_revolution_mesh(s);
  FvMesh fm(m);
  const double f = 1.0, om = 2 * pi * f, a = 0.005, v0 = a * om, nu = 1e-5, rho = 1000;
  FlowState st;
  st.U = VectorField("U", m, Vec3::Zero());
  st.p = ScalarField("p", m, 0.0);
  int hull = -1;
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    const bool wall = m.patches[p].name == "hull";
    if (wall) hull = static_cast<int>(p);
    st.U.patch_bc[p] = wall ? BcKind::fixed_value : BcKind::inlet_outlet;
    st.p.patch_bc[p] = wall ? BcKind::zero_gradient : BcKind::fixed_value;
  }
  const int steps = 24, periods = 2;
  FlowSettings fs = settings(DdtScheme::bdf2, 1.0 / (f * steps));
  fs.outer_correctors = 3;
  LaminarModel lam(m, nu);
  IncompressibleFlow flow(fm, fs, lam);
  FunctionFrameMotion frame([&](double t) { return FrameState{Vec3(0, v0 * std::cos(om * t), 0), Vec3::Zero(), Vec3::Zero()}; });
  flow.set_frame(&frame, {hull});
  flow.initialise(st);
  ForceReference ref;
  ref.rho = rho;
  double Fc = 0, Fs = 0;
  for (int n = 1; n <= steps * periods; ++n) {
    flow.pimple_step(st);
    if (n > steps * (periods - 1)) {
      const double Fy = patch_forces(fm, st, lam.nu_eff_faces(), hull, ref, nullptr).total_N().y();
      Fc += 2.0 / steps * Fy * std::cos(om * st.time);
      Fs += 2.0 / steps * Fy * std::sin(om * st.time);
    }
  }
  // F = -m_a dv/dt = m_a v0 omega sin(omega t)
  const double ma = Fs / (v0 * om);
  const double A = 0.75, B = 0.125, e = std::sqrt(1 - B * B / (A * A));
  const double lg = std::log((1 + e) / (1 - e));
  const double beta0 = 1 / (e * e) - (1 - e * e) / (2 * e * e * e) * lg;
  const double k2 = beta0 / (2 - beta0);
  const double V = 4.0 / 3.0 * pi * A * B * B;
  double Vmesh = 0;  // the fluid volume deficit of the faceted hull
  {
    // divergence theorem over the hull patch (S_f points into the body): V = 1/3 sum x_f . S_f
    const Patch& hp = m.patches[hull];
    for (int fc = hp.start; fc < hp.start + hp.size; ++fc) Vmesh += m.Cf[fc].dot(m.Sf[fc]) / 3.0;
    Vmesh = std::abs(Vmesh);
  }
  std::printf("spheroid sway in still water, %d cells: added mass %.3f kg (k2 = %.4f: %.3f kg on the exact volume %.5f m^3, "
              "%.3f kg on the faceted volume %.5f m^3); damping part |Fc| / |Fs| = %.3f\n",
              m.n_cells, ma, k2, k2 * rho * V, V, k2 * rho * Vmesh, Vmesh, std::abs(Fc / Fs));
  EXPECT_NEAR(ma, k2 * rho * Vmesh, 0.05 * k2 * rho * Vmesh);  // measured: -1.1 % (-4.5 % on the exact volume)
  EXPECT_LT(std::abs(Fc), 0.2 * std::abs(Fs));
}

TEST(MovingFrame, PotentialStartInTheMovingFrameIsTheInclinedInflowOneShiftedByTheFrameVelocity) {
  // the potential start of a drifting spheroid solved in the moving frame equals the one of
  // the inclined inflow past the fixed body: same pressure, velocity shifted by the frame's;
  // and, potential flow, nearly no net force but the Munk moment (k2 - k1) rho V U^2 sin 2b / 2
  RevolutionMeshSpec s;
  s.hull = "spheroid6";
  s.topology = "full";
  s.upstream = 1.5;
  s.downstream = 3.0;
  s.radius = 1.5;
  s.cells_upstream = 6;
  s.cells_body = 16;
  s.cells_downstream = 8;
  s.cells_normal = 10;
  s.cells_theta = 16;
  s.nose_spacing = 0.03;
  s.tail_spacing = 0.03;
  s.first_cell_height = 0.01;
  const Mesh m = make_revolution_mesh(s);
  FvMesh fm(m);
  const double U = 1.0, beta = 10 * pi / 180, rho = 1000;
  const Vec3 v(-U * std::cos(beta), U * std::sin(beta), 0.0);
  auto setup = [&](bool moving, FlowState& st, int& hull) {
    const Vec3 Uinf = moving ? Vec3::Zero() : Vec3(-v);
    st.U = VectorField("U", m, Uinf);
    st.p = ScalarField("p", m, 0.0);
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
      const auto& n = m.patches[p].name;
      if (n == "hull") hull = static_cast<int>(p);
      st.U.patch_bc[p] = n == "hull" || n == "inlet" ? BcKind::fixed_value : BcKind::inlet_outlet;
      st.p.patch_bc[p] = n == "hull" || n == "inlet" ? BcKind::zero_gradient : BcKind::fixed_value;
      for (int f = m.patches[p].start; f < m.patches[p].start + m.patches[p].size; ++f)
        st.U.fixed[f - m.n_internal_faces()] = n == "hull" ? Vec3::Zero() : Uinf;
    }
  };
  FlowState a, b;
  int hull = -1;
  setup(true, a, hull);
  setup(false, b, hull);
  LaminarModel lam(m, 1e-6);
  IncompressibleFlow fa(fm, settings(DdtScheme::steady, 0), lam), fb(fm, settings(DdtScheme::steady, 0), lam);
  SteadyFrameMotion frame({v, Vec3::Zero(), Vec3::Zero()});
  fa.set_frame(&frame, {hull});
  fa.initialise(a);
  fb.initialise(b);
  fa.potential_initialise_in_frame(a, 3);
  fb.potential_initialise(b, -v, 3);
  double dU = 0, dp = 0, pmax = 0;
  for (int c = 0; c < m.n_cells; ++c) {
    dU = std::max(dU, (a.U.c[c] - v - b.U.c[c]).norm());
    dp = std::max(dp, std::abs(a.p.c[c] - b.p.c[c]));
    pmax = std::max(pmax, std::abs(b.p.c[c]));
  }
  ForceReference ref;
  ref.rho = rho;
  ref.point = Vec3(0.75, 0, 0);
  const auto F = patch_forces(fm, a, lam.nu_eff_faces(), hull, ref, nullptr);
  // Munk moment on the body, N = -(m22 - m11) u v (the potential-flow couple that turns the
  // body broadside); here u = U cos(beta), v = +U sin(beta) in body axes (mesh x runs aft,
  // mesh y = body y), so N < 0, i.e. M_z > 0 in mesh axes (mesh z = -body z); magnitude
  // (k2 - k1) rho V U^2 sin(beta) cos(beta)
  const double A = 0.75, B = 0.125, e = std::sqrt(1 - B * B / (A * A)), lg = std::log((1 + e) / (1 - e));
  const double alpha0 = 2 * (1 - e * e) / (e * e * e) * (0.5 * lg - e), beta0 = 1 / (e * e) - (1 - e * e) / (2 * e * e * e) * lg;
  const double k1 = alpha0 / (2 - alpha0), k2 = beta0 / (2 - beta0);
  const double V = 4.0 / 3.0 * pi * A * B * B;
  const double munk = (k2 - k1) * rho * V * U * U * std::sin(beta) * std::cos(beta);
  std::printf("potential start, %d cells: max |U_a - v - U_b| %.2e, max |p_a - p_b| %.2e (max |p| %.3f); pressure force "
              "(%.3f, %.3f, %.3f) N; moment about mid-length M_z(mesh) %.4f N m, Munk |N| %.4f N m (k1 %.4f, k2 %.4f)\n",
              m.n_cells, dU, dp, pmax, F.pressure_N.x(), F.pressure_N.y(), F.pressure_N.z(), F.pressure_moment_Nm.z(), munk, k1, k2);
  EXPECT_LT(dU, 1e-9);
  EXPECT_LT(dp, 1e-9 * pmax);
  // measured: -20 % on this coarse mesh (16 sectors, 4,800 cells)
  EXPECT_GT(F.pressure_moment_Nm.z(), 0.0);
  EXPECT_NEAR(F.pressure_moment_Nm.z(), munk, 0.25 * munk);
  EXPECT_LT(F.pressure_N.norm(), 0.05 * munk / A);  // d'Alembert: measured 0.21 N against the couple's scale 9.8 N
}
