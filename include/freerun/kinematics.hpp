#pragma once
// Frames and kinematics (SNAME/ITTC, Fossen 1994 ch. 2).
//
// Earth frame N: x north, y east, z down. Body frame B: origin at the body reference
// point, x forward, y starboard, z down. Attitude by Z-Y-X Euler angles (yaw psi, pitch
// theta, roll phi) or by the unit quaternion q_NB. Velocities nu = (u, v, w, p, q, r) are
// body-axis components of the velocity of B relative to N.
//
//   p_dot_N     = R_NB(Theta) v_B                       (translational kinematics)
//   Theta_dot   = T(Theta) omega_B                      (Euler-angle rates; singular at theta = +-90 deg)
//   q_NB_dot    = 1/2 q_NB (x) (0, omega_B)             (quaternion kinematics; no singularity)
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace freerun {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

template <class T>
using Vec3T = Eigen::Matrix<T, 3, 1>;

/// Z-Y-X Euler angles in radians.
struct EulerAngles {
  double phi = 0.0;    ///< roll
  double theta = 0.0;  ///< pitch
  double psi = 0.0;    ///< yaw (heading)
};

/// R_NB: rotates body-axis components into earth-axis components (Fossen eq. 2.18).
template <class T>
Eigen::Matrix<T, 3, 3> rotation_NB(const T& phi, const T& theta, const T& psi) {
  using std::cos;
  using std::sin;
  const T cphi = cos(phi), sphi = sin(phi), cth = cos(theta), sth = sin(theta),
          cpsi = cos(psi), spsi = sin(psi);
  Eigen::Matrix<T, 3, 3> R;
  R << cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth,
      spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi,
      -sth, cth * sphi, cth * cphi;
  return R;
}

inline Mat3 rotation_NB(const EulerAngles& e) { return rotation_NB(e.phi, e.theta, e.psi); }

/// T(Theta): Euler-angle rates from body rates (Fossen eq. 2.28).
template <class T>
Eigen::Matrix<T, 3, 3> euler_rate_matrix(const T& phi, const T& theta) {
  using std::cos;
  using std::sin;
  using std::tan;
  const T cphi = cos(phi), sphi = sin(phi), cth = cos(theta), tth = tan(theta);
  Eigen::Matrix<T, 3, 3> M;
  M << T(1), sphi * tth, cphi * tth, T(0), cphi, -sphi, T(0), sphi / cth, cphi / cth;
  return M;
}

/// Euler-angle rates for given body rates.
inline Vec3 euler_rates(const EulerAngles& e, const Vec3& omega_B) {
  return euler_rate_matrix(e.phi, e.theta) * omega_B;
}

/// Unit quaternion q_NB of the Z-Y-X Euler angles.
inline Eigen::Quaterniond quaternion_from_euler(const EulerAngles& e) {
  return Eigen::AngleAxisd(e.psi, Vec3::UnitZ()) * Eigen::AngleAxisd(e.theta, Vec3::UnitY()) *
         Eigen::AngleAxisd(e.phi, Vec3::UnitX());
}

/// Z-Y-X Euler angles of q_NB; psi in (-pi, pi]. At theta = +-90 deg phi is set to 0.
inline EulerAngles euler_from_quaternion(const Eigen::Quaterniond& q_in) {
  const Eigen::Quaterniond q = q_in.normalized();
  const Mat3 R = q.toRotationMatrix();
  EulerAngles e;
  const double s = std::clamp(-R(2, 0), -1.0, 1.0);
  e.theta = std::asin(s);
  if (std::abs(s) < 1.0 - 1e-12) {
    e.phi = std::atan2(R(2, 1), R(2, 2));
    e.psi = std::atan2(R(1, 0), R(0, 0));
  } else {  // gimbal lock: only phi - psi (or phi + psi) is defined
    e.phi = 0.0;
    e.psi = std::atan2(-R(0, 1), R(1, 1));
  }
  return e;
}

/// Quaternion derivative for body rates: q_dot = 1/2 q (x) (0, omega_B).
inline Eigen::Vector4d quaternion_rate(const Eigen::Quaterniond& q, const Vec3& omega_B) {
  const Eigen::Quaterniond w(0.0, omega_B.x(), omega_B.y(), omega_B.z());
  const Eigen::Quaterniond d = q * w;
  return 0.5 * Eigen::Vector4d(d.w(), d.x(), d.y(), d.z());
}

/// Skew-symmetric cross-product matrix S(a) b = a x b.
inline Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

/// Wrap an angle to (-pi, pi].
inline double wrap_angle(double a) {
  constexpr double two_pi = 6.283185307179586;
  a = std::fmod(a + 3.141592653589793, two_pi);
  if (a < 0) a += two_pi;
  return a - 3.141592653589793;
}

}  // namespace freerun
