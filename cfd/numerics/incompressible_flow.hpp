#pragma once
// Incompressible (U)RANS flow on a collocated grid, pressure-velocity coupling by
//  - SIMPLE (Patankar & Spalding 1972) for steady flow, and
//  - PIMPLE: outer (SIMPLE) iterations around PISO pressure correctors (Issa 1986) for
//    transient flow with Euler or BDF2 time derivatives,
// with the momentum interpolation of Rhie & Chow (1983) in OpenFOAM's form: face fluxes
// phi = (HbyA)_f . S - (rAU)_f |S|^2/(d.S) (p_N - p_P) (+ non-orthogonal correction), so the
// pressure is coupled through compact face differences while the cell velocity uses the
// cell-centred pressure gradient. Equations (kinematic pressure p/rho):
//   fvm::ddt(U) + fvm::div(phi, U) - fvm::laplacian(nu_eff, U) - fvc::div(nu_eff dev2(grad U^T))
//       == -fvc::grad(p) + momentum sources
//   fvm::laplacian(rAU, p) == fvc::div(phiHbyA)
//
// Hooks: MomentumSource (actuator disks, lifting surfaces, MMS forcing) adds explicit and
// implicit per-cell momentum sources. A moving vehicle (issue 5) is solved in its body-fixed
// frame (cfd/numerics/moving_frame.hpp, set_frame): U is then the earth-relative velocity in mesh
// axes, phi the flux relative to the mesh (phi = U_f . S - phi_frame, OpenFOAM's
// makeRelative), the momentum equation gains the explicit source -w x U, and the walls of
// the moving patches take U = u_frame(x_f, t). Without a frame everything reduces to the
// fixed-mesh equations above. The MeshMotion hook (points moved between steps) is not used:
// the rigid motion is carried by the frame instead.
#include <memory>
#include <string>
#include <vector>

#include "cfd/numerics/field.hpp"
#include "cfd/numerics/fv_operators.hpp"
#include "cfd/numerics/linear_solver.hpp"
#include "cfd/numerics/moving_frame.hpp"

namespace freerun::cfd {

struct FlowState {
  VectorField U;            ///< m/s
  ScalarField p;            ///< kinematic pressure p/rho, m^2/s^2
  std::vector<double> phi;  ///< volumetric face flux, m^3/s (all faces)
  // time levels for PIMPLE
  std::vector<Vec3> U_old, U_old_old;
  std::vector<double> phi_old, phi_old_old;
  double time = 0;
  int time_step = 0;
  int iteration = 0;
};

/// Explicit (su, per volume) and implicit (sp, per volume, coefficient of U) momentum
/// source: the momentum equation gets + su + sp U on the right-hand side.
class MomentumSource {
 public:
  virtual ~MomentumSource() = default;
  virtual void add(const Mesh& mesh, const FlowState& state, std::vector<Vec3>& su, std::vector<double>& sp) const = 0;
};

/// Rigid mesh motion between time steps (issue 5): returns true if the mesh moved.
class MeshMotion {
 public:
  virtual ~MeshMotion() = default;
  virtual bool move(Mesh& mesh, double time) = 0;
};

/// Turbulence closure seen by the flow solver.
class TurbulenceModel {
 public:
  virtual ~TurbulenceModel() = default;
  virtual std::string name() const = 0;
  /// Effective viscosity on every face (walls: the wall-function value where active).
  virtual std::vector<double> nu_eff_faces() const = 0;
  /// Effective viscosity per cell.
  virtual std::vector<double> nu_eff_cells() const = 0;
  /// Solve the model's transport equations for the current flow.
  virtual void correct(const FlowState& s, const std::vector<Mat3>& gradU) = 0;
  /// The explicit part of the turbulent stress in the momentum equation, added to `source`
  /// (per cell, integrated over the cell, right-hand side): a Reynolds-stress model's
  /// -div(R) less the effective-viscosity terms it reports through nu_eff_faces (the flow's
  /// Laplacian with gradient `gradU`, non-orthogonal correction `nonorth`, and its transpose
  /// stress if `transpose`). Eddy-viscosity models have none.
  virtual void add_explicit_stress(const FlowState& s, const std::vector<Mat3>& gradU, bool nonorth, bool transpose,
                                   std::vector<Vec3>& source) const {
    (void)s, (void)gradU, (void)nonorth, (void)transpose, (void)source;
  }
  /// Initial residuals of the last correct(), by equation name.
  virtual std::vector<std::pair<std::string, double>> residuals() const { return {}; }
};

/// nu + nu_t per cell: an eddy-viscosity closure's nu_eff_cells.
std::vector<double> effective_viscosity_cells(double nu, const std::vector<double>& nut);
/// nu + nu_t per face: nu_t linear between the cells on internal faces, the owner's on boundary
/// faces except walls (`is_wall_face` per boundary face), where it is `wall_nut` of the face
/// (a wall function's value) or zero when `wall_nut` is null.
std::vector<double> effective_viscosity_faces(const Mesh& m, double nu, const std::vector<double>& nut,
                                              const std::vector<char>& is_wall_face, const std::vector<double>* wall_nut);

/// Constant kinematic viscosity.
class LaminarModel final : public TurbulenceModel {
 public:
  LaminarModel(const Mesh& m, double nu) : m_(&m), nu_(nu) {}
  std::string name() const override { return "laminar"; }
  std::vector<double> nu_eff_faces() const override { return std::vector<double>(m_->n_faces(), nu_); }
  std::vector<double> nu_eff_cells() const override { return std::vector<double>(m_->n_cells, nu_); }
  void correct(const FlowState&, const std::vector<Mat3>&) override {}

 private:
  const Mesh* m_;
  double nu_;
};

struct FlowSettings {
  GradientSettings grad_U, grad_p;
  ConvectionScheme div_U = ConvectionScheme::linear_upwind;
  bool nonorthogonal_correction = true;
  int nonorthogonal_correctors = 0;  ///< extra pressure solves per corrector
  /// skewness and boundary non-orthogonal corrections (fv_operators.hpp); the drivers give
  /// them to the FvMesh, whose operators apply them
  FaceCorrections corrections;
  DdtScheme ddt = DdtScheme::steady;
  double dt = 0;
  double alpha_U = 0.7, alpha_p = 0.3;  ///< SIMPLE relaxation (PIMPLE: 1 on the final outer)
  int outer_correctors = 1, pressure_correctors = 1;  ///< PIMPLE
  LinearSolverSettings U_solver, p_solver;
  bool include_transpose_stress = true;  ///< fvc::div(nu_eff dev2(grad U^T))
  /// steady runs: fvm::div(phi, U) - fvm::Sp(fvc::div(phi), U), OpenFOAM's "bounded Gauss":
  /// keeps the momentum matrix diagonally dominant while phi is not yet conservative
  bool bounded_convection = false;
};

struct IterationResiduals {
  Vec3 U = Vec3::Zero();
  double p = 0;
  double continuity = 0;  ///< sum |div phi| / sum(V) * (L/U) scale-free: sum|div phi| / sum|phi|
  std::vector<std::pair<std::string, double>> turbulence;
};

class IncompressibleFlow {
 public:
  IncompressibleFlow(const FvMesh& fm, FlowSettings s, TurbulenceModel& turbulence);
  const FlowSettings& settings() const { return s_; }
  void add_source(const MomentumSource* s) { sources_.push_back(s); }
  /// Solve in the moving frame `frame` (not owned; nullptr: fixed frame). The fixed-value
  /// velocity of the patches `moving_walls` follows the frame, U_b = u_frame(x_f, t); every
  /// other fixed value is an earth-frame velocity (0 for a far field at rest). Call before
  /// initialise().
  void set_frame(const FrameMotion* frame, std::vector<int> moving_walls);
  const FrameMotion* frame() const { return frame_; }
  /// The frame's volume flux through every face at time t (zeros without a frame).
  std::vector<double> frame_flux(double t) const;
  /// Fixed-pressure patches exist? If not, p is pinned in cell 0.
  bool pressure_reference_needed() const { return p_ref_cell_ >= 0; }

  /// Boundary values and face fluxes consistent with the initial fields.
  void initialise(FlowState& s);
  /// Potential-flow initial field (OpenFOAM potentialFoam): solve laplacian(Phi) =
  /// div(phi0) for the flux phi0 of the current U (fixed-value Phi = 0 where p is fixed,
  /// zero gradient elsewhere), phi = phi0 - grad(Phi) . S, U -= grad(Phi), and the
  /// Bernoulli pressure p = (|U_ref|^2 - |U|^2) / 2. Removes the flux into the body of a
  /// uniform start, which on wall cells of y+ ~ 1 makes the first SIMPLE iterations
  /// diverge at high Reynolds number. Returns the final linear-solver residual.
  double potential_initialise(FlowState& s, const Vec3& U_ref, int nonorthogonal_correctors);
  /// The same in the moving frame (set_frame): the potential flow of the frame-relative
  /// velocity U - u_frame at the state's time (far field moving at -u_frame, the moving walls
  /// at rest), converted back to the earth-frame U; U_ref = -v_O.
  double potential_initialise_in_frame(FlowState& s, int nonorthogonal_correctors);
  /// One SIMPLE iteration: momentumPredictor(); pressureCorrector(); turbulence->correct().
  IterationResiduals simple_iteration(FlowState& s);
  /// One PIMPLE time step of size settings().dt.
  IterationResiduals pimple_step(FlowState& s);

 private:
  FvMatrix<Vec3> momentum_predictor(FlowState& s, double alpha_U, IterationResiduals& r);
  void pressure_corrector(FlowState& s, const FvMatrix<Vec3>& UEqn, double alpha_p, IterationResiduals& r,
                          bool first);
  void update_velocity_boundaries(FlowState& s) const;
  /// Where the free stream enters (U.enters, p.enters) for the freestream kinds: the sign of
  /// (U_fixed - u_frame) . S_f on each face, the free stream relative to the mesh.
  void update_freestream(FlowState& s) const;
  /// moveMesh() of the algorithm: the frame at the state's time, its grid fluxes at the
  /// current and old time levels, the moving-wall velocities, and where the free stream
  /// enters (update_freestream); at the start of every iteration or time step.
  void move_frame(FlowState& s);

  const FvMesh& fm_;
  FlowSettings s_;
  TurbulenceModel& turb_;
  std::vector<const MomentumSource*> sources_;
  std::unique_ptr<LinearSolver> U_solver_, p_solver_;
  int p_ref_cell_ = -1;
  const FrameMotion* frame_ = nullptr;
  std::unique_ptr<FrameFluxGeometry> frame_geometry_;
  std::vector<int> moving_walls_;
  FrameState frame_now_;
  std::vector<double> phi_frame_, phi_frame_old_, phi_frame_old_old_;  ///< empty without a frame
  /// The gradients of p and U, each computed once per distinct field (CachedGradient).
  fvc::CachedGradient<double> grad_p_;
  fvc::CachedGradient<Vec3> grad_U_;
};

/// Face fluxes of the Laplacian term gamma grad(phi) . S for a solved field (internal
/// faces and fixed-value boundary faces; zero elsewhere).
std::vector<double> laplacian_flux(const FvMesh& fm, const std::vector<double>& gamma, const ScalarField& f,
                                   const std::vector<Vec3>& grad, bool nonorth);

}  // namespace freerun::cfd
