#include "cfd/models/actuator_disk.hpp"

#include <cmath>
#include <stdexcept>

namespace freerun::cfd {

double hough_ordway_axial(double rs) {
  if (rs <= 0 || rs >= 1) return 0.0;
  return rs * std::sqrt(1.0 - rs);
}

double hough_ordway_tangential(double rs, double rh) {
  if (rs <= 0 || rs >= 1) return 0.0;
  return rs * std::sqrt(1.0 - rs) / (rs * (1.0 - rh) + rh);
}

ActuatorDisk::ActuatorDisk(const Mesh& mesh, const ActuatorDiskGeometry& g, double density) : rho_(density) {
  locate(mesh, g);
}

void ActuatorDisk::locate(const Mesh& mesh, const ActuatorDiskGeometry& gin) {
  g_ = gin;
  if (!(g_.tip_radius > 0 && g_.hub_radius >= 0 && g_.hub_radius < g_.tip_radius && g_.thickness > 0))
    throw std::invalid_argument("actuator disk: need 0 <= hub radius < tip radius and a positive thickness");
  g_.axis.normalize();
  if (g_.inflow_offset <= 0) g_.inflow_offset = 0.1 * 2.0 * g_.tip_radius;
  if (g_.inflow_thickness <= 0) g_.inflow_thickness = g_.thickness;
  const double rh = g_.hub_radius / g_.tip_radius;
  cells_.clear();
  inflow_cells_.clear();
  Sx_ = St_ = 0;
  const Vec3 plane = g_.centre + g_.inflow_offset * g_.axis;  // upstream = forward
  for (int c = 0; c < mesh.n_cells; ++c) {
    const Vec3 d = mesh.C[c] - g_.centre;
    const double a = d.dot(g_.axis);
    const Vec3 radial = d - a * g_.axis;
    const double r = radial.norm();
    if (std::abs((mesh.C[c] - plane).dot(g_.axis)) <= 0.5 * g_.inflow_thickness && r <= g_.tip_radius)
      inflow_cells_.push_back(c);
    if (std::abs(a) > 0.5 * g_.thickness || r < g_.hub_radius || r > g_.tip_radius || r <= 0) continue;
    const double rs = (r / g_.tip_radius - rh) / (1.0 - rh);
    DiskCell dc;
    dc.cell = c;
    dc.r = r;
    dc.wx = hough_ordway_axial(rs);
    dc.wt = hough_ordway_tangential(rs, rh);
    dc.e_theta = g_.rotation_sign * g_.axis.cross(radial / r);
    Sx_ += dc.wx * mesh.V[c];
    St_ += dc.wt * r * mesh.V[c];
    cells_.push_back(dc);
  }
  if (cells_.empty() || !(Sx_ > 0) || !(St_ > 0))
    throw InputError("", "actuator disk", "cell centres inside the disk (refine the mesh at the propeller)",
                     "no cell centre between the hub and tip radii within the disk thickness");
  set_load(T_, Q_);
}

void ActuatorDisk::set_load(double thrust, double torque) {
  T_ = thrust;
  Q_ = torque;
  Ax_ = T_ / Sx_;  // so that sum A_x w_x V = T exactly on this mesh
  At_ = Q_ / St_;  // and sum A_theta w_t r V = Q
}

double ActuatorDisk::inflow_speed(const Mesh& mesh, const std::vector<Vec3>& U,
                                  const std::function<Vec3(const Vec3&)>& frame) const {
  double sum = 0, vol = 0;
  for (int c : inflow_cells_) {
    const Vec3 rel = U[c] - (frame ? frame(mesh.C[c]) : Vec3::Zero());
    sum += -rel.dot(g_.axis) * mesh.V[c];
    vol += mesh.V[c];
  }
  return vol > 0 ? sum / vol : 0.0;
}

double ActuatorDisk::set_load_from_curves(const PropellerCurves& curves, double D, double n, double inflow) {
  if (n <= 0) {
    set_load(0, 0);
    return 0;
  }
  const double J = inflow / (n * D);
  const double D4 = D * D * D * D;
  set_load(rho_ * n * n * D4 * curves.KT(J), rho_ * n * n * D4 * D * curves.KQ(J));
  return J;
}

void ActuatorDisk::add(const Mesh&, const FlowState&, std::vector<Vec3>& su, std::vector<double>&) const {
  for (const auto& d : cells_)
    su[d.cell] += (-Ax_ * d.wx * g_.axis + At_ * d.wt * d.e_theta) / rho_;
}

double ActuatorDisk::integrated_thrust(const Mesh& mesh) const {
  std::vector<Vec3> su(mesh.n_cells, Vec3::Zero());
  std::vector<double> sp(mesh.n_cells, 0.0);
  add(mesh, FlowState{}, su, sp);
  Vec3 F = Vec3::Zero();
  for (int c = 0; c < mesh.n_cells; ++c) F += rho_ * su[c] * mesh.V[c];
  return -F.dot(g_.axis);
}

double ActuatorDisk::integrated_torque(const Mesh& mesh) const {
  std::vector<Vec3> su(mesh.n_cells, Vec3::Zero());
  std::vector<double> sp(mesh.n_cells, 0.0);
  add(mesh, FlowState{}, su, sp);
  Vec3 M = Vec3::Zero();
  for (int c = 0; c < mesh.n_cells; ++c) M += (mesh.C[c] - g_.centre).cross(rho_ * su[c] * mesh.V[c]);
  return g_.rotation_sign * M.dot(g_.axis);
}

}  // namespace freerun::cfd
