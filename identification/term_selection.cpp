#include "identification/term_selection.hpp"

#include <array>
#include <bit>

namespace freerun::identification {
namespace {

bool lateral(Axis a) { return a == Axis::Y || a == Axis::K || a == Axis::N; }

constexpr std::array<const char*, 15> variable_names{
    "v", "w", "p", "q", "r", "u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot",
    "delta_r", "delta_s", "delta_b", "eta"};

std::uint32_t factor_variable(Factor f, Axis axis) {
  switch (f) {
    case Factor::v: case Factor::abs_v: case Factor::sign_v: return var_v;
    case Factor::w: case Factor::abs_w: case Factor::sign_w: return var_w;
    case Factor::p: case Factor::abs_p: return var_p;
    case Factor::q: case Factor::abs_q: return var_q;
    case Factor::r: case Factor::abs_r: return var_r;
    case Factor::udot: return var_udot;
    case Factor::vdot: return var_vdot;
    case Factor::wdot: return var_wdot;
    case Factor::pdot: return var_pdot;
    case Factor::qdot: return var_qdot;
    case Factor::rdot: return var_rdot;
    case Factor::dr: return var_dr;
    case Factor::ds: return var_ds;
    case Factor::db: return var_db;
    case Factor::eta1: return var_eta;
    // the cross-flow speed |(v^2+w^2)^1/2| stands for v in the lateral equations, w in the
    // vertical ones
    case Factor::Vvw: return lateral(axis) ? var_v : var_w;
    default: return 0;  // u, |u|
  }
}

bool plain_variable(Factor f) {
  switch (f) {
    case Factor::v: case Factor::w: case Factor::p: case Factor::q: case Factor::r:
    case Factor::udot: case Factor::vdot: case Factor::wdot: case Factor::pdot:
    case Factor::qdot: case Factor::rdot: case Factor::dr: case Factor::ds: case Factor::db:
      return true;
    default: return false;
  }
}

}  // namespace

std::uint32_t term_variables(const HydroTerm& t) {
  std::uint32_t v = 0;
  for (int i = 0; i < t.n_factors; ++i) v |= factor_variable(t.factors[i], t.axis);
  return v;
}

std::string variable_text(std::uint32_t vars) {
  std::string s;
  for (std::size_t i = 0; i < variable_names.size(); ++i)
    if (vars & (1u << i)) s += (s.empty() ? "" : ", ") + std::string(variable_names[i]);
  return s.empty() ? "u" : s;
}

std::string prime_name(const HydroTerm& t) {
  std::string n(t.name);
  return n.substr(0, 1) + "'" + n.substr(1);
}

std::string join_prime_names(const std::vector<std::size_t>& terms) {
  const auto table = hydrodynamic_terms();
  std::string s;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    if (i) s += (i + 1 == terms.size()) ? " and " : ", ";
    s += prime_name(table[terms[i]]);
  }
  return s;
}

PlaneSet plane_set(const ControlPlanes& planes) {
  PlaneSet s{false, false, false};
  for (const auto& p : planes.planes) {
    s.rudder = s.rudder || p.a_r != 0.0;
    s.sternplanes = s.sternplanes || p.a_s != 0.0;
    s.sail_planes = s.sail_planes || p.a_b != 0.0;
  }
  return s;
}

bool is_core_term(const HydroTerm& t, const PlaneSet& planes) {
  if (t.axis == Axis::X) {
    const bool resistance = t.n_factors == 2 && t.factors[0] == Factor::u && t.factors[1] == Factor::abs_u;
    return resistance || t.acceleration() == 0;
  }
  // exactly one factor besides u, and that the plain variable (linear in it)
  int others = 0;
  Factor x = Factor::u;
  for (int i = 0; i < t.n_factors; ++i)
    if (t.factors[i] != Factor::u) {
      ++others;
      x = t.factors[i];
    }
  if (others != 1 || !plain_variable(x)) return false;
  const std::uint32_t v = factor_variable(x, t.axis);
  if (lateral(t.axis)) {
    const std::uint32_t ok = var_v | var_p | var_r | var_vdot | var_pdot | var_rdot;
    return (v & ok) || (v == var_dr && t.axis != Axis::K && planes.rudder);
  }
  const std::uint32_t ok = var_w | var_q | var_wdot | var_qdot | (planes.sternplanes ? var_ds : 0u) |
                           (planes.sail_planes ? var_db : 0u);
  return (v & ok) != 0;
}

std::string exciting_test(std::uint32_t vars) {
  const bool eta = vars & var_eta;
  vars &= ~static_cast<std::uint32_t>(var_eta);
  // velocities and their derivatives excite together in a PMM test: v_dot implies v etc.
  std::string base;
  switch (vars) {
    case 0: base = "a straight-tow test"; break;
    case var_v: base = "a static-drift or PMM pure-sway test"; break;
    case var_w: base = "a static-incidence or PMM pure-heave test"; break;
    case var_p: base = "a PMM pure-roll test"; break;
    case var_q: base = "a vertical rotating-arm or PMM pure-pitch test"; break;
    case var_r: base = "a rotating-arm or PMM pure-yaw test"; break;
    case var_udot: base = "a PMM pure-surge test"; break;
    case var_vdot: base = "a PMM pure-sway test"; break;
    case var_wdot: base = "a PMM pure-heave test"; break;
    case var_pdot: base = "a PMM pure-roll test"; break;
    case var_qdot: base = "a PMM pure-pitch test"; break;
    case var_rdot: base = "a PMM pure-yaw test"; break;
    case var_dr: base = "a rudder deflection sweep (plane_sweep with rudder_deg)"; break;
    case var_ds: base = "a sternplane deflection sweep (plane_sweep with sternplane_deg)"; break;
    case var_db: base = "a sail-plane deflection sweep (plane_sweep with sailplane_deg)"; break;
    case var_v | var_r: base = "a rotating-arm test with drift"; break;
    case var_w | var_q: base = "a vertical rotating-arm test with incidence"; break;
    case var_v | var_dr: base = "a combined drift and rudder deflection test (drift_and_deflection)"; break;
    case var_w | var_ds: base = "a combined incidence and sternplane deflection test (drift_and_deflection)"; break;
    case var_w | var_db: base = "a combined incidence and sail-plane deflection test (drift_and_deflection)"; break;
    case var_r | var_dr: base = "a rotating-arm test with rudder deflection"; break;
    case var_q | var_ds: base = "a vertical rotating-arm test with sternplane deflection"; break;
    case var_q | var_db: base = "a vertical rotating-arm test with sail-plane deflection"; break;
    case var_v | var_w: base = "a combined drift and incidence test (drift_and_deflection with both angles)"; break;
    default:
      base = "a test that varies " + variable_text(vars) +
             " together (no standard test type of freerun's programmes does)";
  }
  if (eta) base += " at a propeller rate off the self-propulsion point (eta != 1)";
  return base;
}

std::string separating_test(std::uint32_t vars) {
  const bool eta = vars & var_eta;
  const std::uint32_t motion = vars & ~static_cast<std::uint32_t>(var_eta);
  std::string s;
  if (std::popcount(motion) <= 1)
    s = "runs at several values of " + variable_text(motion) + ", of both signs: " + exciting_test(motion) +
        " at more amplitudes";
  else
    s = "runs in which " + variable_text(motion) + " vary independently: " + exciting_test(motion) +
        " over a grid of values";
  if (eta) s += ", and at several propeller rates (eta)";
  return s;
}

}  // namespace freerun::identification
