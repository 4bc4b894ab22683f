#pragma once
// The one table of hydrodynamic terms (physics.md section 3): Gertler & Hagen (1967)
// standard submarine equations with the revisions of Feldman (1979) that the reduced
// model carries. Each term is (name, axis, power of L, regressor); its dimensional
// contribution to the axis is
//
//     coefficient' * (rho/2) L^k * regressor(u, v, w, p, q, r, u_dot, ..., delta, eta)
//
// and, because k follows from the regressor's dimensions, the same term evaluated on
// prime variables (u' = u/U, r' = r L/U, v_dot' = v_dot L/U^2, q_dot' = q_dot L^2/U^2)
// gives the prime force F/((rho/2) L^2 U^2) or moment M/((rho/2) L^3 U^2) directly:
// the simulator calls it with SI variables, the identification with prime ones.
//
// Coefficient files are JSON keyed by these names. Names follow G&H with ASCII for the
// symbols: `abs` for |.|, `dot` for a time derivative, `dr ds db` for delta_r,
// delta_s, delta_b (rudder, sternplane, sail plane), `star` for the zero-angle *, `eta`
// for the (eta - 1) propulsion-ratio terms. In cross-flow terms |v| and |w| stand for
// |(v^2 + w^2)^(1/2)| as in G&H (`Yvabsv` = v |(v^2+w^2)^(1/2)|).
//
// Control angles use freerun's convention (control_planes.hpp): delta_r > 0 turns to
// starboard, delta_s > 0 and delta_b > 0 pitch the bow up.
//
// Adding a term is one line in hydrodynamic_terms.cpp; the test checks that every line
// is dimensionally consistent. Terms marked opt-in (the cubic plane terms Y'dr^3, N'dr^3,
// Z'ds^3, M'ds^3, for the planes' stall) are fitted only when a fit names them.
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace freerun {

enum class Axis : std::uint8_t { X, Y, Z, K, M, N };
constexpr std::array<std::string_view, 6> axis_names{"X", "Y", "Z", "K", "M", "N"};
inline bool is_moment(Axis a) { return a == Axis::K || a == Axis::M || a == Axis::N; }

/// Factors a regressor is a product of.
enum class Factor : std::uint8_t {
  u, v, w, p, q, r,
  udot, vdot, wdot, pdot, qdot, rdot,
  abs_u, abs_v, abs_w, abs_p, abs_q, abs_r,
  Vvw,      ///< |(v^2 + w^2)^(1/2)|, the G&H cross-flow speed
  sign_v,   ///< v/|v|
  sign_w,   ///< w/|w|
  dr, ds, db,
  eta1,     ///< eta - 1, eta = u_c/u the command-speed ratio
  count
};
constexpr std::size_t factor_count = static_cast<std::size_t>(Factor::count);

/// Text of a factor for regressor strings ("u", "|v|", "delta_r", ...).
std::string_view factor_text(Factor f);
/// Acceleration index 0..5 of u_dot..r_dot, or -1.
int acceleration_index(Factor f);

struct HydroTerm {
  std::string_view name;
  Axis axis;
  int L_power;                    ///< k in (rho/2) L^k
  std::array<Factor, 5> factors;  ///< first n_factors used
  int n_factors;
  std::string_view origin;        ///< "G&H 1967", "Feldman 1979 / Prestero 2001", ...
  /// An extension beyond the standard set (the planes' stall): a fit takes it only when
  /// asked (`freerun identify --add-term`), never because a record excites it, so the
  /// standard model of every existing fit stays what it was.
  bool opt_in = false;

  /// "u*r", "v*|(v^2+w^2)^1/2|", "u^2*delta_r" ...
  std::string regressor_text() const;
  /// Acceleration index of a pure added-mass term (u_dot..r_dot), else -1.
  int acceleration() const;
};

/// Every term, grouped by axis in G&H order.
std::span<const HydroTerm> hydrodynamic_terms();
/// Index of a term by name.
std::optional<std::size_t> term_index(std::string_view name);
inline std::size_t term_count() { return hydrodynamic_terms().size(); }

/// The motion variables a regressor reads (SI, or prime for non-dimensional use).
template <class T>
struct MotionVariables {
  T u{0}, v{0}, w{0}, p{0}, q{0}, r{0};
  T udot{0}, vdot{0}, wdot{0}, pdot{0}, qdot{0}, rdot{0};
  T dr{0}, ds{0}, db{0};
  T eta{1};
};

template <class T>
T abs_value(const T& x) {
  using std::abs;
  return abs(x);
}

/// All factor values of a motion state.
template <class T>
std::array<T, factor_count> factor_values(const MotionVariables<T>& m) {
  using std::sqrt;
  std::array<T, factor_count> f;
  f[0] = m.u; f[1] = m.v; f[2] = m.w; f[3] = m.p; f[4] = m.q; f[5] = m.r;
  f[6] = m.udot; f[7] = m.vdot; f[8] = m.wdot; f[9] = m.pdot; f[10] = m.qdot; f[11] = m.rdot;
  f[12] = abs_value(m.u); f[13] = abs_value(m.v); f[14] = abs_value(m.w);
  f[15] = abs_value(m.p); f[16] = abs_value(m.q); f[17] = abs_value(m.r);
  const T vw2 = m.v * m.v + m.w * m.w;
  f[18] = vw2 > T(0) ? T(sqrt(vw2)) : T(0);
  f[19] = m.v > T(0) ? T(1) : (m.v < T(0) ? T(-1) : T(0));
  f[20] = m.w > T(0) ? T(1) : (m.w < T(0) ? T(-1) : T(0));
  f[21] = m.dr; f[22] = m.ds; f[23] = m.db;
  f[24] = m.eta - T(1);
  return f;
}

/// Regressor of one term from precomputed factor values.
template <class T>
T regressor(const HydroTerm& term, const std::array<T, factor_count>& f) {
  T x = f[static_cast<std::size_t>(term.factors[0])];
  for (int i = 1; i < term.n_factors; ++i) x *= f[static_cast<std::size_t>(term.factors[i])];
  return x;
}

/// Prime (non-dimensional) wrench sum_i c_i regressor_i on prime variables, or the
/// dimensional one on SI variables when `half_rho` (rho/2) and `L` are given.
/// `coefficients` is indexed like hydrodynamic_terms().
template <class C, class T>
std::array<T, 6> term_wrench(const C* coefficients, const MotionVariables<T>& m,
                             double half_rho = 1.0, double L = 1.0, bool include_accel = true) {
  const auto f = factor_values(m);
  std::array<T, 6> tau;
  tau.fill(T(0));
  const auto terms = hydrodynamic_terms();
  for (std::size_t i = 0; i < terms.size(); ++i) {
    if (!include_accel && terms[i].acceleration() >= 0) continue;
    const double scale = half_rho * std::pow(L, terms[i].L_power);
    tau[static_cast<std::size_t>(terms[i].axis)] += T(coefficients[i]) * T(scale) * regressor(terms[i], f);
  }
  return tau;
}

}  // namespace freerun
