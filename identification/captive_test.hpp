#pragma once
// Captive tests (physics.md section 7; ITTC 7.5-02-06-02 captive model test procedure):
// the test types of a towing-tank or CFD captive campaign, and the motion each one
// prescribes as a function of time. This is THE definition of the prescribed motion: the
// fast model's virtual captive runs (rom/virtual_captive.hpp) and the CFD captive runs
// both evaluate prescribed_motion(), so that the two produce records of the same test.
//
// Body axes at the record's reference point (x forward, y starboard, z down); U is the
// run's speed (the carriage speed), also the speed of the prime system of its record.
//
// Static tests (constant motion over the record):
//   straight_tow           u = U
//   static_drift           u = U cos(alpha) cos(beta), v = -U sin(beta),
//   static_incidence         w = U sin(alpha) cos(beta), so that beta = atan(-v/u) (ITTC
//   drift_and_deflection     drift, as in the trajectory files) when alpha = 0 and
//   plane_sweep              alpha = atan(w/u) (incidence) when beta = 0
//   rotating_arm           the same with r = r' U / L (horizontal arm) or q = q' U / L
//                          (vertical arm); the arm radius is L / r'
//   every static test      plane angles delta_r, delta_s, delta_b constant
// Planar motion mechanism (PMM), displacement xi(t) = a sin(omega t), omega = 2 pi f:
//   pmm_pure_sway          v = a omega cos(omega t)            (a: lateral amplitude, m)
//   pmm_pure_heave         w = a omega cos(omega t)            (a: vertical amplitude, m)
//   pmm_pure_surge         u = U + a omega cos(omega t)        (a: axial amplitude, m)
//   pmm_pure_yaw           r = a omega cos(omega t), v = 0     (a: yaw amplitude psi0, rad)
//   pmm_pure_pitch         q = a omega cos(omega t), w = 0     (a: pitch amplitude theta0, rad)
//   pmm_pure_roll          p = a omega cos(omega t)            (a: roll amplitude phi0, rad)
// with u = U (except surge) and nu_dot the exact time derivative. PMM motions are defined
// in body axes with u held at U: a mechanism that keeps the carriage speed constant
// instead differs by O((a omega / U)^2) in u; a pure-yaw mechanism of sway amplitude y0
// gives psi0 = atan(y0 omega / U).
//
// eta (G&H's command-speed ratio u_c/u) is 1 unless a test sets it: propeller-ratio terms
// are excited only by tests off the self-propulsion point.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "freerun/hydrodynamic_terms.hpp"
#include "freerun/kinematics.hpp"

namespace freerun::identification {

enum class TestType {
  straight_tow,
  static_drift,
  static_incidence,
  rotating_arm,
  plane_sweep,
  drift_and_deflection,
  pmm_pure_sway,
  pmm_pure_yaw,
  pmm_pure_heave,
  pmm_pure_pitch,
  pmm_pure_roll,
  pmm_pure_surge,
};

std::string_view test_type_name(TestType t);
std::optional<TestType> parse_test_type(std::string_view name);
/// Names of every test type, for messages.
std::string test_type_list();
bool is_pmm(TestType t);

/// One run of a captive programme: one record. SI units.
struct CaptiveRun {
  std::string name;             ///< unique in its programme; the record's file stem
  TestType type = TestType::straight_tow;
  double reference_length = 0;  ///< L, m (rotating-arm rates r = r' U / L)
  double speed = 0;             ///< U, m/s
  // static parameters
  double drift = 0;             ///< beta, rad
  double incidence = 0;         ///< alpha, rad
  double r_prime = 0;           ///< horizontal rotating arm r' = r L / U
  double q_prime = 0;           ///< vertical rotating arm q' = q L / U
  double delta_r = 0, delta_s = 0, delta_b = 0;  ///< effective plane angles, rad
  double eta = 1;               ///< command-speed ratio
  // PMM parameters
  double amplitude = 0;         ///< a of xi = a sin(omega t): m (sway, heave, surge) or rad
  double frequency = 0;         ///< f, Hz
  int cycles = 0;               ///< whole periods recorded after the settling time
  // sampling
  double duration = 0;          ///< s, recorded time after settle (PMM: cycles / f)
  double sample_interval = 0;   ///< s (PMM: a whole number of samples per period)
  double settle = 0;            ///< s, leading transient of the record, not fitted

  double omega() const { return 2.0 * 3.14159265358979323846 * frequency; }
  double period() const { return frequency > 0 ? 1.0 / frequency : 0.0; }
  /// Number of samples of the record (settle included).
  std::size_t sample_count() const;
  /// Time of sample i: i * sample_interval.
  double sample_time(std::size_t i) const { return static_cast<double>(i) * sample_interval; }
  /// Test parameters with unit-suffixed keys, as in programme and sidecar files.
  nlohmann::json parameters() const;
};

/// The prescribed state at time t: nu, nu_dot, plane angles, eta.
struct PrescribedMotion {
  Vec6 nu = Vec6::Zero();       ///< (u, v, w, p, q, r), m/s and rad/s
  Vec6 nu_dot = Vec6::Zero();   ///< m/s^2 and rad/s^2
  double delta_r = 0, delta_s = 0, delta_b = 0;  ///< rad
  double eta = 1;
};

PrescribedMotion prescribed_motion(const CaptiveRun& run, double t);

/// The motion as the term table's variables (SI).
MotionVariables<double> motion_variables(const PrescribedMotion& m);

/// The PMM oscillating variable (index into nu: 0..5) of a PMM test type, else -1.
int pmm_variable(TestType t);

}  // namespace freerun::identification
