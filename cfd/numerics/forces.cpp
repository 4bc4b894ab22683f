#include "cfd/numerics/forces.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace freerun::cfd {

void WedgeSector::revolve(const Vec3& ref_point, Vec3& F, Vec3& M) const {
  const Vec3 a = axis.normalized();
  const Vec3 Mc = M + (ref_point - axis_point).cross(F);  // about the axis point
  F = sectors * a.dot(F) * a;
  M = sectors * a.dot(Mc) * a + (axis_point - ref_point).cross(F);
}

std::optional<WedgeSector> wedge_sector(const Mesh& m) {
  std::vector<int> w;
  for (std::size_t p = 0; p < m.patches.size(); ++p)
    if (m.patches[p].kind == PatchKind::wedge && m.patches[p].size > 0) w.push_back(static_cast<int>(p));
  if (w.size() != 2) return std::nullopt;
  const int f0 = m.patches[w[0]].start, f1 = m.patches[w[1]].start;
  const Vec3 n0 = m.Sf[f0] / m.magSf[f0], n1 = m.Sf[f1] / m.magSf[f1];
  WedgeSector s;
  s.axis = n0.cross(n1);
  if (s.axis.norm() < 1e-12) return std::nullopt;  // parallel planes: no sector
  s.axis.normalize();
  if (s.axis.dot(Vec3::UnitX()) < 0 || (s.axis.x() == 0 && s.axis.dot(Vec3::Ones()) < 0)) s.axis = -s.axis;
  Eigen::Matrix3d A;
  A.row(0) = n0.transpose();
  A.row(1) = n1.transpose();
  A.row(2) = s.axis.transpose();
  s.axis_point = A.fullPivLu().solve(Vec3(n0.dot(m.Cf[f0]), n1.dot(m.Cf[f1]), 0.0));
  const double ang = 3.14159265358979323846 - std::acos(std::clamp(n0.dot(n1), -1.0, 1.0));
  s.sectors = 2 * 3.14159265358979323846 / ang;
  return s;
}

PatchForces patch_forces(const FvMesh& fm, const FlowState& s, const std::vector<double>& nu_eff, int patch,
                         const ForceReference& ref, const FrameState* frame) {
  const Mesh& m = fm.mesh();
  const Patch& p = m.patches[patch];
  const int ni = m.n_internal_faces();
  PatchForces out;
  out.patch = p.name;
  for (int f = p.start; f < p.start + p.size; ++f) {
    const int k = f - ni, P = m.owner[f];
    const Vec3 n = m.Sf[f] / m.magSf[f];
    const Vec3 Fp = ref.rho * s.p.b[k] * m.Sf[f];
    Vec3 du = s.U.c[P] - s.U.b[k];
    if (frame) du -= frame->w_NM_M.cross(m.C[P] - m.Cf[f]);
    du -= du.dot(n) * n;
    const Vec3 Fv = ref.rho * nu_eff[f] * du * m.magSf[f] / fm.boundary_distance()[k];
    const Vec3 r = m.Cf[f] - ref.point;
    out.pressure_N += Fp;
    out.viscous_N += Fv;
    out.pressure_moment_Nm += r.cross(Fp);
    out.viscous_moment_Nm += r.cross(Fv);
  }
  if (ref.wedge) {
    ref.wedge->revolve(ref.point, out.pressure_N, out.pressure_moment_Nm);
    ref.wedge->revolve(ref.point, out.viscous_N, out.viscous_moment_Nm);
  }
  auto tr = [&](Vec3& v) { v = ref.R_BM * v; };
  tr(out.pressure_N);
  tr(out.viscous_N);
  tr(out.pressure_moment_Nm);
  tr(out.viscous_moment_Nm);
  return out;
}

PropellerLoads propeller_loads(const PatchForces& f, const Vec3& thrust_direction, const Vec3& rotation_axis) {
  const Vec3 eT = thrust_direction.normalized(), eW = rotation_axis.normalized();
  PropellerLoads out;
  out.patch = f.patch;
  out.thrust_N = f.total_N().dot(eT);
  out.torque_Nm = -f.total_moment_Nm().dot(eW);
  out.viscous_thrust_N = f.viscous_N.dot(eT);
  out.viscous_torque_Nm = -f.viscous_moment_Nm.dot(eW);
  return out;
}

OpenWaterPoint open_water_point(double T, double Q, double rho, double n, double D, double V) {
  OpenWaterPoint o;
  o.J = V / (n * D);
  o.KT = T / (rho * n * n * std::pow(D, 4));
  o.KQ = Q / (rho * n * n * std::pow(D, 5));
  o.eta0 = o.KQ != 0 ? o.J * o.KT / (2 * 3.14159265358979323846 * o.KQ) : 0.0;
  return o;
}

}  // namespace freerun::cfd
