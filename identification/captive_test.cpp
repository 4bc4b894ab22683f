#include "identification/captive_test.hpp"

#include <array>
#include <cmath>

#include "freerun/units.hpp"

namespace freerun::identification {
namespace {

struct TypeName {
  TestType type;
  std::string_view name;
};
constexpr std::array<TypeName, 12> type_names{{
    {TestType::straight_tow, "straight_tow"},
    {TestType::static_drift, "static_drift"},
    {TestType::static_incidence, "static_incidence"},
    {TestType::rotating_arm, "rotating_arm"},
    {TestType::plane_sweep, "plane_sweep"},
    {TestType::drift_and_deflection, "drift_and_deflection"},
    {TestType::pmm_pure_sway, "pmm_pure_sway"},
    {TestType::pmm_pure_yaw, "pmm_pure_yaw"},
    {TestType::pmm_pure_heave, "pmm_pure_heave"},
    {TestType::pmm_pure_pitch, "pmm_pure_pitch"},
    {TestType::pmm_pure_roll, "pmm_pure_roll"},
    {TestType::pmm_pure_surge, "pmm_pure_surge"},
}};

}  // namespace

std::string_view test_type_name(TestType t) {
  for (const auto& x : type_names)
    if (x.type == t) return x.name;
  return "?";
}

std::optional<TestType> parse_test_type(std::string_view name) {
  for (const auto& x : type_names)
    if (x.name == name) return x.type;
  return std::nullopt;
}

std::string test_type_list() {
  std::string s;
  for (const auto& x : type_names) s += (s.empty() ? "" : ", ") + std::string(x.name);
  return s;
}

bool is_pmm(TestType t) { return pmm_variable(t) >= 0; }

int pmm_variable(TestType t) {
  switch (t) {
    case TestType::pmm_pure_surge: return 0;
    case TestType::pmm_pure_sway: return 1;
    case TestType::pmm_pure_heave: return 2;
    case TestType::pmm_pure_roll: return 3;
    case TestType::pmm_pure_pitch: return 4;
    case TestType::pmm_pure_yaw: return 5;
    default: return -1;
  }
}

std::size_t CaptiveRun::sample_count() const {
  if (sample_interval <= 0) return 0;
  // PMM: whole periods without the closing sample (it repeats the first one), so that
  // the record is periodic on its grid; static: both ends.
  const double total = settle + duration;
  const auto n = static_cast<std::size_t>(std::llround(total / sample_interval));
  return is_pmm(type) ? n : n + 1;
}

nlohmann::json CaptiveRun::parameters() const {
  nlohmann::json j;
  j["speed_mps"] = speed;
  if (is_pmm(type)) {
    const bool angular = type == TestType::pmm_pure_yaw || type == TestType::pmm_pure_pitch ||
                         type == TestType::pmm_pure_roll;
    if (angular) j["amplitude_deg"] = to_deg(amplitude);
    else j["amplitude_m"] = amplitude;
    j["frequency_Hz"] = frequency;
    j["cycles"] = cycles;
  } else {
    j["duration_s"] = duration;
    // the defining angle of a static drift or incidence test is required when read back,
    // also at 0 (the straight run of a sweep)
    if (drift != 0 || type == TestType::static_drift) j["drift_deg"] = to_deg(drift);
    if (incidence != 0 || type == TestType::static_incidence) j["incidence_deg"] = to_deg(incidence);
    if (type == TestType::rotating_arm) {
      if (q_prime != 0) j["q_prime"] = q_prime;
      else j["r_prime"] = r_prime;
    }
    if (delta_r != 0) j["rudder_deg"] = to_deg(delta_r);
    if (delta_s != 0) j["sternplane_deg"] = to_deg(delta_s);
    if (delta_b != 0) j["sailplane_deg"] = to_deg(delta_b);
  }
  if (eta != 1) j["eta"] = eta;
  j["sample_rate_Hz"] = 1.0 / sample_interval;
  if (settle > 0) j["settle_s"] = settle;
  return j;
}

PrescribedMotion prescribed_motion(const CaptiveRun& run, double t) {
  PrescribedMotion m;
  const double U = run.speed;
  m.eta = run.eta;
  m.delta_r = run.delta_r;
  m.delta_s = run.delta_s;
  m.delta_b = run.delta_b;
  const int k = pmm_variable(run.type);
  if (k < 0) {
    const double cb = std::cos(run.drift), sb = std::sin(run.drift);
    const double ca = std::cos(run.incidence), sa = std::sin(run.incidence);
    m.nu(0) = U * ca * cb;
    m.nu(1) = -U * sb;
    m.nu(2) = U * sa * cb;
    m.nu(4) = run.q_prime * U / run.reference_length;
    m.nu(5) = run.r_prime * U / run.reference_length;
    return m;
  }
  const double w = run.omega();
  m.nu(0) = U;
  m.nu(k) += run.amplitude * w * std::cos(w * t);
  m.nu_dot(k) = -run.amplitude * w * w * std::sin(w * t);
  return m;
}

MotionVariables<double> motion_variables(const PrescribedMotion& m) {
  MotionVariables<double> x;
  x.u = m.nu(0); x.v = m.nu(1); x.w = m.nu(2);
  x.p = m.nu(3); x.q = m.nu(4); x.r = m.nu(5);
  x.udot = m.nu_dot(0); x.vdot = m.nu_dot(1); x.wdot = m.nu_dot(2);
  x.pdot = m.nu_dot(3); x.qdot = m.nu_dot(4); x.rdot = m.nu_dot(5);
  x.dr = m.delta_r; x.ds = m.delta_s; x.db = m.delta_b;
  x.eta = m.eta;
  return x;
}

}  // namespace freerun::identification
