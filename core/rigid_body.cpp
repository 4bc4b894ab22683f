#include "freerun/rigid_body.hpp"

namespace freerun {

Mat3 inertia_about_origin(const Mat3& I_G, double mass, const Vec3& r_G) {
  // I_O = I_G - m S(r_G)^2 = I_G + m (|r|^2 1 - r r^T)
  return I_G + mass * (r_G.squaredNorm() * Mat3::Identity() - r_G * r_G.transpose());
}

Mat6 rigid_body_mass_matrix(const MassProperties& mp) {
  Mat6 M = Mat6::Zero();
  const Mat3 S = skew(mp.r_G);
  M.block<3, 3>(0, 0) = mp.mass * Mat3::Identity();
  M.block<3, 3>(0, 3) = -mp.mass * S;
  M.block<3, 3>(3, 0) = mp.mass * S;
  M.block<3, 3>(3, 3) = mp.I_O;
  return M;
}

Vec6 rigid_body_coriolis(const MassProperties& mp, const Vec6& nu) {
  const Vec3 v = nu.head<3>();
  const Vec3 w = nu.tail<3>();
  Vec6 c;
  c.head<3>() = mp.mass * (w.cross(v) + w.cross(w.cross(mp.r_G)));
  c.tail<3>() = w.cross(mp.I_O * w) + mp.mass * mp.r_G.cross(w.cross(v));
  return c;
}

double kinetic_energy(const Mat6& M, const Vec6& nu) { return 0.5 * nu.dot(M * nu); }

}  // namespace freerun
