#include "freerun/control_planes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace freerun {

PlaneAngles ControlPlanes::mix(const EffectiveAngles& e) const {
  PlaneAngles out(planes.size());
  for (std::size_t i = 0; i < planes.size(); ++i)
    out[i] = planes[i].a_r * e.delta_r + planes[i].a_s * e.delta_s + planes[i].a_b * e.delta_b;
  return out;
}

EffectiveAngles ControlPlanes::unmix(const PlaneAngles& a) const {
  double nr = 0, dr = 0, ns = 0, ds = 0, nb = 0, db = 0;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const auto& p = planes[i];
    nr += p.a_r * a[i];
    dr += p.a_r * p.a_r;
    ns += p.a_s * a[i];
    ds += p.a_s * p.a_s;
    nb += p.a_b * a[i];
    db += p.a_b * p.a_b;
  }
  return {dr > 0 ? nr / dr : 0.0, ds > 0 ? ns / ds : 0.0, db > 0 ? nb / db : 0.0};
}

PlaneAngles ControlPlanes::limited_commands(const EffectiveAngles& e) const {
  auto out = mix(e);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = std::clamp(out[i], -planes[i].angle_limit, planes[i].angle_limit);
  return out;
}

void ControlPlanes::actuator_rates(const double* commanded, const double* actual,
                                   double* rates) const {
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const double r = (commanded[i] - actual[i]) / servo_time_constant;
    rates[i] = std::clamp(r, -planes[i].rate_limit, planes[i].rate_limit);
  }
}

double ControlPlanes::max_effective_rudder() const {
  double m = std::numeric_limits<double>::infinity();
  for (const auto& p : planes)
    if (p.a_r != 0.0) m = std::min(m, p.angle_limit / std::abs(p.a_r));
  return m;
}

std::vector<ControlPlane> standard_stern_planes(SternConfiguration c) {
  std::vector<ControlPlane> out;
  auto add = [&](const char* name, double ar, double as, double dihedral_deg) {
    ControlPlane p;
    p.name = name;
    p.a_r = ar;
    p.a_s = as;
    p.dihedral = dihedral_deg * 3.14159265358979323846 / 180.0;
    out.push_back(p);
  };
  if (c == SternConfiguration::x_stern) {
    add("up_port", 1, 1, 135);
    add("up_stbd", 1, -1, 45);
    add("down_stbd", -1, -1, -45);
    add("down_port", -1, 1, -135);
  } else {
    add("upper_rudder", 1, 0, 90);
    add("lower_rudder", -1, 0, -90);
    add("stbd_sternplane", 0, -1, 0);
    add("port_sternplane", 0, 1, 180);
  }
  return out;
}

std::vector<ControlPlane> standard_sail_planes() {
  std::vector<ControlPlane> out(2);
  out[0].name = "sail_stbd";
  out[0].a_b = 1;
  out[0].dihedral = 0;
  out[1].name = "sail_port";
  out[1].a_b = -1;
  out[1].dihedral = 3.14159265358979323846;
  return out;
}

}  // namespace freerun
