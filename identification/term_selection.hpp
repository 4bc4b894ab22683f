#pragma once
// Which terms of the term table a set of captive records can identify, and which test
// would excite a term they cannot (physics.md section 3; the classical captive-test
// design of Gertler & Hagen 1967 / Feldman 1979).
//
// A term is excited by a record when its prime regressor is not identically zero over the
// record's fitted samples. The model structure of a fit is
//
//   (every term some record excites) + (the core terms) + (--add-term) - (--drop-term)
//
// except that an opt-in term of the table (HydroTerm::opt_in, the planes' cubic stall
// terms) is in the structure only when --add-term names it;
// where the core terms are the linear derivatives every manoeuvring model needs: the
// resistance X'u|u| and surge added mass X'udot; on Y, K, N the terms linear in one of v,
// p, r, v_dot, p_dot, r_dot and, on Y and N, delta_r; on Z and M the terms linear in one
// of w, q, w_dot, q_dot, delta_s and delta_b (plane terms only for the planes the vehicle
// has). A core or added term that
// no record excites is an identifiability failure, reported with the test that would
// excite it, instead of a number. (The rule is applied to the table, so a term added to
// the table is classified without a second list.)
#include <cstdint>
#include <string>
#include <vector>

#include "freerun/control_planes.hpp"
#include "freerun/hydrodynamic_terms.hpp"

namespace freerun::identification {

/// The motion variables a term's regressor depends on (u excepted), as bits.
enum Variable : std::uint32_t {
  var_v = 1u << 0, var_w = 1u << 1, var_p = 1u << 2, var_q = 1u << 3, var_r = 1u << 4,
  var_udot = 1u << 5, var_vdot = 1u << 6, var_wdot = 1u << 7, var_pdot = 1u << 8,
  var_qdot = 1u << 9, var_rdot = 1u << 10, var_dr = 1u << 11, var_ds = 1u << 12,
  var_db = 1u << 13, var_eta = 1u << 14,
};
std::uint32_t term_variables(const HydroTerm& t);
/// "v, r" for messages.
std::string variable_text(std::uint32_t vars);

/// The G&H prime name of a term: "Yr" -> "Y'r".
std::string prime_name(const HydroTerm& t);
/// "Y'r", "Y'r and N'r", "Y'r, K'r and N'r".
std::string join_prime_names(const std::vector<std::size_t>& terms);

/// Which effective plane angles the vehicle has (a bare hull has none).
struct PlaneSet {
  bool rudder = true;       ///< delta_r
  bool sternplanes = true;  ///< delta_s
  bool sail_planes = true;  ///< delta_b
};
PlaneSet plane_set(const ControlPlanes& planes);

/// A core term (see above) for a vehicle with these planes.
bool is_core_term(const HydroTerm& t, const PlaneSet& planes);

/// The captive test that excites every variable of `vars` together, as advice:
/// "a rotating-arm or PMM pure-yaw test", "a rotating-arm test with drift", ...
std::string exciting_test(std::uint32_t vars);
/// Advice for separating terms that are collinear in a programme.
std::string separating_test(std::uint32_t vars);

}  // namespace freerun::identification
