#pragma once
// Control-plane mixing, limits and actuator dynamics (physics.md section 4; seed eqs 5-1..5-6).
//
// Sign convention (seed section 5.2.1, Overpelt et al. 2015): a plane's angle is positive
// by the right-hand rule about its span axis with the thumb pointing away from the body.
// With the X-stern mixing
//
//   delta_up_port   =  delta_r + delta_s        delta_up_stbd   =  delta_r - delta_s
//   delta_down_stbd = -delta_r - delta_s        delta_down_port = -delta_r + delta_s
//
// this makes a positive effective rudder delta_r turn the vehicle to starboard (N > 0) and
// a positive effective sternplane delta_s pitch the bow up (M > 0); the autopilot gains of
// the seed's Table 5-4 are stable with exactly these signs. Note that this is the opposite
// of the SNAME convention used by Gertler & Hagen and Prestero (positive rudder = trailing
// edge to port = turn to port; positive sternplane = trailing edge down = bow down): a
// coefficient taken from such a source changes the sign of its control terms.
//
// Each plane i has a mixing row (a_r, a_s, a_b): delta_i = a_r delta_r + a_s delta_s +
// a_b delta_b. The inverse (seed 5-5, 5-6) is the least-squares one,
// delta_r = sum a_r,i delta_i / sum a_r,i^2, which for the X-stern is exactly
// (up_port - down_port + up_stbd - down_stbd)/4.
//
// A cruciform stern takes the same rule: upper rudder +delta_r, lower rudder -delta_r,
// port sternplane +delta_s, starboard sternplane -delta_s. Sail planes: starboard
// +delta_b, port -delta_b (positive delta_b lifts the bow).
//
// Actuators: each plane follows its command through a first-order servo with time
// constant tau, saturated in rate:  delta_dot = clamp((delta_c - delta)/tau, -rate, rate),
// and the command is clamped to the angle limit.
#include <array>
#include <string>
#include <vector>

#include "freerun/kinematics.hpp"

namespace freerun {

enum class SternConfiguration { x_stern, cruciform };

/// Effective control angles, radians.
struct EffectiveAngles {
  double delta_r = 0.0;  ///< effective rudder
  double delta_s = 0.0;  ///< effective sternplane
  double delta_b = 0.0;  ///< effective sail (bow) plane
};

/// Plane angles (rad) of up to max_planes planes: a fixed-capacity array, so that the
/// simulators' right-hand sides never allocate.
constexpr std::size_t max_planes = 8;
struct PlaneAngles {
  std::array<double, max_planes> a{};
  std::size_t n = 0;
  PlaneAngles() = default;
  explicit PlaneAngles(std::size_t count, double value = 0.0) : n(count) { a.fill(value); }
  std::size_t size() const { return n; }
  double& operator[](std::size_t i) { return a[i]; }
  double operator[](std::size_t i) const { return a[i]; }
  double* data() { return a.data(); }
  const double* data() const { return a.data(); }
  const double* begin() const { return a.data(); }
  const double* end() const { return a.data() + n; }
};

struct ControlPlane {
  std::string name;        ///< "up_port", "upper_rudder", "sail_stbd", ...
  Vec3 position = Vec3::Zero();  ///< hinge root, body axes, m
  /// Span-axis angle in the y-z plane, from +y (starboard) towards -z (up): the span axis
  /// (root to tip) is (0, cos d, -sin d). up_stbd 45 deg, up_port 135 deg, upper rudder 90 deg.
  double dihedral = 0.0;
  double span = 0.0;       ///< m (0 when unknown)
  double chord = 0.0;      ///< mean chord, m (0 when unknown)
  double a_r = 0.0, a_s = 0.0, a_b = 0.0;  ///< mixing row
  double angle_limit = 30.0 * 3.14159265358979323846 / 180.0;  ///< rad
  double rate_limit = 30.46 * 3.14159265358979323846 / 180.0;  ///< rad/s
};

struct ControlPlanes {
  SternConfiguration stern = SternConfiguration::x_stern;
  std::vector<ControlPlane> planes;  ///< stern planes first, then sail planes
  double servo_time_constant = 0.05; ///< s

  std::size_t size() const { return planes.size(); }
  /// Plane angles for the effective angles (not limited).
  PlaneAngles mix(const EffectiveAngles& e) const;
  /// Effective angles from plane angles (least-squares inverse).
  EffectiveAngles unmix(const PlaneAngles& plane_angles) const;
  /// Plane commands clamped to each plane's angle limit.
  PlaneAngles limited_commands(const EffectiveAngles& e) const;
  /// Servo rates for each plane, limited in rate.
  void actuator_rates(const double* commanded, const double* actual, double* rates) const;
  /// Largest |delta_r| that mixing can give with every plane inside its limit when
  /// delta_s = delta_b = 0.
  double max_effective_rudder() const;
};

/// The standard planes of a stern configuration with the seed's mixing rows.
std::vector<ControlPlane> standard_stern_planes(SternConfiguration c);
/// The port and starboard sail planes.
std::vector<ControlPlane> standard_sail_planes();

}  // namespace freerun
