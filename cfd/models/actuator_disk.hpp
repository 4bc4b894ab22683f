#pragma once
// Body-force propeller: an actuator disk with the Hough & Ordway (1965) radial
// distribution (physics.md section 5; seed Part 3B, section 5.2.3). With r' = r/R_P,
// r'_h = R_H/R_P and r* = (r' - r'_h)/(1 - r'_h), the momentum sources per unit volume are
//
//   f_x     = A_x r* sqrt(1 - r*)
//   f_theta = A_theta r* sqrt(1 - r*) / (r* (1 - r'_h) + r'_h)
//
// over the disk R_H <= r <= R_P, |axial| <= dx/2; radial source zero. A_x and A_theta
// are set so that the volume integrals over the cells the disk occupies give exactly the
// thrust T and the torque Q (the discrete normalisation; the analytic values
//   A_x = 105 T / (8 pi dx (3 R_H + 4 R_P)(R_P - R_H)),
//   A_theta = 105 Q / (8 pi dx R_P (3 R_H + 4 R_P)(R_P - R_H))
// are what it converges to, which a test checks). The force on the fluid is -T along the
// disk axis (the axis points the way the thrust pushes the vehicle) and swirls the fluid
// with the propeller (+Q about the axis for a right-handed propeller, whose rotation
// vector points forward); the vehicle receives the opposite.
//
// T and Q come from K_T(J), K_Q(J) (propulsion.hpp) with J from the mean axial inflow
// over a plane `inflow_offset` (default 0.1 D) upstream of the disk, relative to the
// disk, updated every time step (seed Figure 5-7).
#include <functional>
#include <string>
#include <vector>

#include "cfd/numerics/incompressible_flow.hpp"
#include "freerun/propulsion.hpp"

namespace freerun::cfd {

struct ActuatorDiskGeometry {
  Vec3 centre = Vec3::Zero();   ///< mesh coordinates, m
  Vec3 axis = Vec3::UnitX();    ///< unit: the direction the thrust pushes the vehicle
  double hub_radius = 0.0;      ///< R_H, m
  double tip_radius = 0.0;      ///< R_P, m
  double thickness = 0.0;       ///< dx, m
  int rotation_sign = 1;        ///< +1: rotation vector along +axis (right-handed propeller)
  double inflow_offset = 0.0;   ///< distance of the inflow plane ahead of the disk; 0: 0.1 D
  double inflow_thickness = 0.0;///< slab thickness for the plane average; 0: dx
};

/// Radial weight functions of Hough & Ordway, r* in [0, 1].
double hough_ordway_axial(double r_star);
double hough_ordway_tangential(double r_star, double r_hub_ratio);

class ActuatorDisk final : public MomentumSource {
 public:
  /// Throws std::invalid_argument for a bad geometry; InputError when no cell centre
  /// lies in the disk.
  ActuatorDisk(const Mesh& mesh, const ActuatorDiskGeometry& g, double density);
  /// Recompute the cells in the disk and the inflow plane (after mesh motion).
  void locate(const Mesh& mesh, const ActuatorDiskGeometry& g);

  /// Prescribed thrust (N) and torque (N m) for the next step.
  void set_load(double thrust, double torque);
  /// Mean inflow velocity along -axis (the speed of advance) over the inflow plane;
  /// `frame_velocity(x)` is the velocity of the disk's frame at x (zero for a fixed mesh).
  double inflow_speed(const Mesh& mesh, const std::vector<Vec3>& U,
                      const std::function<Vec3(const Vec3&)>& frame_velocity = {}) const;
  /// Set T and Q from the propeller curves at rotational speed n (rev/s); returns J.
  double set_load_from_curves(const PropellerCurves& curves, double diameter, double n, double inflow);

  void add(const Mesh& mesh, const FlowState& state, std::vector<Vec3>& su, std::vector<double>& sp) const override;

  /// Discrete volume integrals of the applied sources (the force and the moment about the
  /// axis on the fluid), for checks.
  double integrated_thrust(const Mesh& mesh) const;
  double integrated_torque(const Mesh& mesh) const;
  double Ax() const { return Ax_; }
  double Atheta() const { return At_; }
  std::size_t cells() const { return cells_.size(); }
  double thrust() const { return T_; }
  double torque() const { return Q_; }

 private:
  struct DiskCell {
    int cell;
    double wx, wt;   ///< radial weights
    Vec3 e_theta;    ///< tangential unit vector, rotation sense
    double r;        ///< radius, m
  };
  ActuatorDiskGeometry g_;
  double rho_;
  std::vector<DiskCell> cells_;
  std::vector<int> inflow_cells_;
  double Sx_ = 0, St_ = 0;  ///< sum w_x V and sum w_t r V over the disk cells
  double T_ = 0, Q_ = 0, Ax_ = 0, At_ = 0;
};

}  // namespace freerun::cfd
