#pragma once
// The vehicle in prescribed motion: the flow solved in the body-fixed mesh frame M, which
// moves rigidly relative to the earth frame N (the "moving domain" of the thesis, done as
// a non-inertial frame rather than by moving the points; the two are the same rigid motion).
//
// Frame kinematics at time t, expressed in mesh axes: v_NO_M, the velocity relative to the
// earth of a point O of the frame (x_O in mesh coordinates), and w_NM_M, the frame's angular
// velocity. The earth velocity of the mesh point x is
//
//   u_frame(x, t) = v_NO_M(t) + w_NM_M(t) x (x - x_O).
//
// Absolute-velocity formulation (Beddhu, Taylor & Whitfield 1996, J. Comput. Phys. 128;
// OpenFOAM's MRF/SRF in absolute form): the unknown U is the velocity of the fluid relative
// to the earth, expressed in the moving axes; the fluxes are relative to the mesh,
//
//   dU/dt|_M + div((U - u_frame) U) + w x U = -grad p + div(nu_eff (grad U + grad U^T))
//   div U = div(U - u_frame) = 0          (div u_frame = 0 for a rigid motion)
//
// Derivation: at a point fixed in M, d/dt of the earth-frame components of u is
// du/dt|_N + (u_frame . grad) u; changing to the rotating basis subtracts w x u; so the
// material derivative du/dt|_N + (u . grad) u equals dU/dt|_M + ((U - u_frame) . grad) U
// + w x U. No d(w)/dt x r or dv_O/dt term appears because U is the absolute velocity, so
// the form holds unchanged for time-dependent translation and rotation (PMM). p is the
// ordinary (kinematic) pressure, without centrifugal part; the stress of a rigid motion
// is zero, so the viscous term is that of U.
//
// Boundary conditions in this form: the far field at rest in the earth frame is U = 0;
// a wall of the vehicle moves with the frame, U = u_frame(x_f, t); inflow/outflow
// switching is decided by the relative flux.
//
// Discrete grid flux (geometric conservation): the frame's volume flux through a face,
// phi_frame = v_O . S_f + w . (sum over the face's triangles of (c_t - x_O) x S_t), with
// the same triangles (edge, point average) as the mesh geometry. Because the triangles of
// neighbouring faces share edges, the sum over a closed cell is exactly zero to round-off
// for any polyhedral mesh (also with non-planar faces): a rigid motion creates no
// spurious sources.
#include <functional>
#include <vector>

#include "cfd/mesh/mesh.hpp"

namespace freerun::cfd {

/// Rigid motion of the mesh frame relative to the earth at one instant, mesh axes.
struct FrameState {
  Vec3 v_NO_M = Vec3::Zero();  ///< m/s, earth velocity of the point x_O
  Vec3 w_NM_M = Vec3::Zero();  ///< rad/s
  Vec3 x_O = Vec3::Zero();     ///< m, the point whose velocity is v_NO_M
  /// Earth velocity of the mesh point x, m/s.
  Vec3 velocity_at(const Vec3& x) const { return v_NO_M + w_NM_M.cross(x - x_O); }
};

/// Prescribed motion of the mesh frame as a function of time.
class FrameMotion {
 public:
  virtual ~FrameMotion() = default;
  virtual FrameState at(double t) const = 0;
};

/// A motion constant in time (straight tow, static drift, rotating arm).
class SteadyFrameMotion final : public FrameMotion {
 public:
  explicit SteadyFrameMotion(FrameState s) : s_(s) {}
  FrameState at(double) const override { return s_; }

 private:
  FrameState s_;
};

/// A motion given by a function of time (PMM, ramps).
class FunctionFrameMotion final : public FrameMotion {
 public:
  explicit FunctionFrameMotion(std::function<FrameState(double)> f) : f_(std::move(f)) {}
  FrameState at(double t) const override { return f_(t); }

 private:
  std::function<FrameState(double)> f_;
};

/// Face moments sum_t c_t x S_t (about the mesh origin) for the exact grid flux.
class FrameFluxGeometry {
 public:
  explicit FrameFluxGeometry(const Mesh& m);
  /// Volume flux of u_frame through every face, m^3/s (face normal direction).
  std::vector<double> face_flux(const Mesh& m, const FrameState& s) const;
  /// The flux of one face.
  double face_flux(const Mesh& m, const FrameState& s, int f) const;

 private:
  std::vector<Vec3> moment_;  ///< per face, m^3
};

}  // namespace freerun::cfd
