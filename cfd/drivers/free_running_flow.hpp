#pragma once
// The URANS solver as the flow side of the time-stepped free-running coupling (issue 6,
// freerun/coupled_stepper.hpp): the vehicle's own motion, as the rigid-body equations
// give it, drives the body-fixed mesh frame (cfd/numerics/moving_frame.hpp, absolute-velocity
// form), and the pressure and viscous forces on the vehicle's patches come back as the
// hydrodynamic wrench. The manoeuvre logic, autopilot, mixing, actuators, propulsion and
// hydrostatics are the shared core library's, through CoupledStepper; nothing of them is
// here.
//
// One coupling step t_n -> t_n+1 is one PIMPLE time step of the case (dt of the case's
// transient controls, which must be the coupling step). The frame motion over the step is
// the linear interpolation of the body velocities nu between the ends of the step that the
// stepper proposes; earlier time levels (BDF2 needs t_n-1) use the accepted history. Each
// sub-iteration restarts the step from the accepted fields (velocity, pressure, fluxes,
// old time levels, k, omega, nu_t), so the converged step is the one PIMPLE step for the
// converged motion.
//
// Wrench: pressure + viscous force and moment on the case's force patches about the body
// origin, body axes (R_BM from the case's mesh_axes); the case's force reference point must
// be the body origin in mesh coordinates. With `actuator_disk`, the vehicle's propeller is
// an actuator disk in the flow (cfd/models/actuator_disk.hpp: Hough-Ordway loading, T and Q from
// K_T(J), K_Q(J) at the rps the stepper passes, J from the mean inflow relative to the disk
// on a plane ahead of it at the start of each step): the hull then feels the propeller
// through the flow (thrust deduction and wake come out of the solution), and the wrench
// adds the disk's reaction on the body, +T along the shaft at the propeller position and
// the torque reaction -sign Q about it; resolves_propeller() tells the stepper so.
// Control planes are actuator surfaces (cfd/models/actuator_surface.hpp) built from the vehicle's
// plane layout (hinge root, span axis from the dihedral, span, chord) with the section
// model of the settings; each plane turns with the angle the stepper's actuators give at
// the end of the step, its load comes from the inflow sampled at the start of the step
// (lagged by one step), and its force and moment are part of the wrench. On a wedge (axisymmetric) mesh only the axial
// force is carried (scaled to the full body); the motion must then be axial (surge only),
// which the adapter checks.
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cfd/models/actuator_disk.hpp"
#include "cfd/models/actuator_surface.hpp"
#include "cfd/drivers/cfd_case.hpp"
#include "cfd/numerics/forces.hpp"
#include "cfd/numerics/incompressible_flow.hpp"
#include "cfd/numerics/moving_frame.hpp"
#include "cfd/models/sst_model.hpp"
#include "freerun/coupled_stepper.hpp"

namespace freerun::cfd {

/// Frame motion over the accepted history plus the step being tried: piecewise linear in
/// time through (t, FrameState) knots, held constant outside them.
class SteppedFrameMotion final : public FrameMotion {
 public:
  FrameState at(double t) const override;
  void set_trial(double t1, const FrameState& s);  ///< the end of the step being tried
  void accept();                                   ///< the trial end becomes history
  void reset(double t0, const FrameState& s);      ///< history = one knot
  const std::vector<std::pair<double, FrameState>>& knots() const { return knots_; }
  void set_knots(std::vector<std::pair<double, FrameState>> k) {
    knots_ = std::move(k);
    have_trial_ = false;
  }

 private:
  std::vector<std::pair<double, FrameState>> knots_;  ///< accepted, increasing t
  bool have_trial_ = false;
  std::pair<double, FrameState> trial_;
};

/// Section model and numerics shared by the actuator-surface planes of a free run (the
/// geometry comes from the vehicle's plane layout).
struct PlaneSurfaceModel {
  double hinge_fraction = 0.25, thickness = 0, aspect_ratio_factor = 2, cd0 = 0, oswald = 0.9;
  double alpha_stall = 0, alpha_width = 0;  ///< rad
  int strips = 8;
  InflowSampling sampling = InflowSampling::ahead;  ///< of the planes and the sail
  std::vector<std::string> omit;  ///< vehicle planes the flow does not carry (held, or no geometry)
  /// The vehicle's fixed sail as one more actuator surface (deflection 0) with this
  /// section model, its own slab thickness and strips.
  bool carry_sail = false;
  double sail_thickness = 0;  ///< m
  int sail_strips = 0;
  /// The settings file the model was read from ("" when built in memory): the surfaces'
  /// errors found on the mesh name it, with the key under "/planes" or "/sail".
  std::string file;
};

/// The actuator surface of a vehicle's fixed sail: hinge root on the deck at
/// hinge_fraction chord behind the leading edge, span axis up (-z body), constant chord,
/// the model's section coefficients (aspect_ratio_factor 2: the deck as reflection plane,
/// A_eff = 2 h / c), the sail's slab thickness and strips. Named "sail".
LiftingPlane sail_lifting_plane(const Sail& sail, const PlaneSurfaceModel& model);

/// The search for the self-propulsion point in a steady start: the rpm at which the actuator
/// disk's thrust balances the towed vehicle's axial force (hull, planes and sail at zero
/// deflection, with the disk's suction on the hull) at the initial speed.
struct SelfPropulsionSearch {
  double rps = 0;         ///< in: the first guess; out: the self-propulsion rps
  double tolerance = 0;   ///< |net X| / T at which the search has converged
  int interval = 0;       ///< SIMPLE iterations between rpm updates
  /// The steady flow's force tolerance during the search (0: the steady case's own): with
  /// the disk in, a flow that settles into a small limit cycle may need a looser one.
  double flow_force_tolerance = 0;
};

/// The self-propulsion point a steady start found.
struct SelfPropulsionPoint {
  double rps = 0, thrust_N = 0, torque_Nm = 0, J = 0;
  double net_X_N = 0;     ///< axial force on the towed vehicle with the disk at the end
  int updates = 0;        ///< rpm updates
};

struct FreeRunningFlowReport {
  int run_up_steps = 0;               ///< captive run-up before the release
  int steady_start_iterations = 0;    ///< SIMPLE iterations of a steady start (0: none)
  std::optional<SelfPropulsionPoint> self_propulsion;  ///< of a steady start with the search
  int steps = 0;                      ///< accepted PIMPLE steps
  long pimple_steps = 0;              ///< including sub-iterations
  IterationResiduals last_residuals;
  std::vector<PatchForces> forces;    ///< per force patch, last accepted step, body axes
  double thrust_N = 0, torque_Nm = 0, J = 0;  ///< actuator disk, last accepted step
  std::vector<std::string> plane_names;       ///< the planes carried as actuator surfaces
  std::vector<PlaneLoad> plane_loads;         ///< their loads, last accepted step
};

class CfdFreeRunningFlow final : public CoupledFlow {
 public:
  /// `c`: a transient case (the mesh, fluid, turbulence, boundaries, schemes, PIMPLE
  /// controls, forces) whose far field is at rest in the earth frame; `body_origin_M`: the
  /// body origin in mesh coordinates. Throws InputError for a case that does not fit.
  CfdFreeRunningFlow(const CfdCase& c, const Vec3& body_origin_M);
  /// With the vehicle's propeller as an actuator disk (the vehicle needs a propeller with
  /// curves, hub radius and disk thickness).
  CfdFreeRunningFlow(const CfdCase& c, const Vec3& body_origin_M, const Vehicle& v, bool actuator_disk);
  bool resolves_propeller() const override { return disk_ != nullptr; }
  bool fixed_step() const override { return true; }  ///< the case's constant PIMPLE step
  /// The actuator disk's T, Q and J of the last accepted step.
  bool propeller_force(PropellerForce* pf) const override {
    if (!disk_) return false;
    pf->J = report_.J;
    pf->thrust = report_.thrust_N;
    pf->torque = report_.torque_Nm;
    return true;
  }
  /// Carry the vehicle's control planes as actuator surfaces (all but model.omit), and its
  /// sail (deflection 0) when model.carry_sail. Throws InputError for a plane without span
  /// or chord that is not omitted, or for carry_sail on a vehicle without a sail.
  void attach_planes(const Vehicle& v, const PlaneSurfaceModel& model);
  ~CfdFreeRunningFlow() override;

  /// Start at t0 with the body moving at nu0 through water at rest. hold_steps > 0: a
  /// captive run-up first, the body towed at nu0 from rest for hold_steps time steps
  /// (ending at t0), so that the release meets a developed flow rather than an impulsive
  /// start; 0: the impulsive start itself.
  void start(double t0, const Vec6& nu0, int hold_steps);
  /// The same after a steady start: the steady flow past the body at its initial surge
  /// velocity is solved first with the numerics of `steady` (a steady case on the same
  /// mesh: SIMPLE, its relaxation, tolerances and initial field, e.g. potential flow; its
  /// speed and direction are replaced by the body's), then carried into the moving frame
  /// (U_abs = U - U_inf, same relative fluxes, k, omega, nu_t) before the run-up. Returns
  /// the steady iterations; throws std::runtime_error when the steady start does not
  /// converge within the case's iterations.
  /// With `self_propulsion` (a flow with an actuator disk): the disk and the planes (at zero
  /// deflection) and the sail act in the steady solution too, the disk loaded from its inflow
  /// at the search's rps, and every `interval` iterations the rps is corrected, n <- n
  /// sqrt((T - X_net) / T) (the change limited to 25 %), until |X_net| <= tolerance T and
  /// the flow has converged as above: the self-propulsion point at the initial speed. The
  /// rps found is written back and the point is in report().self_propulsion.
  int start_steady(double t0, const Vec6& nu0, int hold_steps, const CfdCase& steady,
                   SelfPropulsionSearch* self_propulsion = nullptr);
  void set_progress(bool on) { progress_ = on; }

  Vec6 advance(const BodyMotion& m) override;
  void accept() override;

  /// The accepted flow state (fields, old time levels, turbulence, frame history) in
  /// binary; read_checkpoint continues from it bit for bit. InputError naming `file` for a
  /// checkpoint of another mesh or model.
  void write_checkpoint(std::ostream& o) const;
  void read_checkpoint(std::istream& in, const std::string& file);

  const FreeRunningFlowReport& report() const { return report_; }
  /// The accepted flow as a legacy-VTK file for ParaView, in mesh coordinates: U (earth
  /// frame), U_relative (relative to the moving mesh), p (N/m^2), and k, omega, nu_t with
  /// a turbulence model.
  void write_vtk(const std::string& file) const;
  int n_cells() const;
  double dt() const { return case_.flow.dt; }
  bool wedge() const { return wedge_scale_ != 1.0; }

 private:
  FrameState frame_of(const Vec6& nu) const;
  void begin(double t0, const Vec6& nu0, int hold_steps);
  void run_up(double t0, int hold_steps);
  void save_turbulence();     ///< the accepted k, omega, nu_t
  void restore_turbulence();
  bool surge_only(const Vec6& nu) const;
  Vec6 wrench(const FlowState& s, double t, std::vector<PatchForces>* per_patch) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  CfdCase case_;
  Vec3 origin_M_;
  Eigen::Matrix3d R_BM_;
  double wedge_scale_ = 1.0;
  FreeRunningFlowReport report_;
  bool progress_ = false;
  std::unique_ptr<ActuatorDisk> disk_;
  const Propeller* propeller_ = nullptr;
  Vec3 disk_centre_M_ = Vec3::Zero();
  double density_ = 0;
  std::unique_ptr<ActuatorSurfaces> planes_;
  std::vector<int> plane_index_;  ///< vehicle plane of each actuator surface (-1: the fixed sail)
};

}  // namespace freerun::cfd
