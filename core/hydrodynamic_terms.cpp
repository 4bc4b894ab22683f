#include "freerun/hydrodynamic_terms.hpp"

namespace freerun {
namespace {

using F = Factor;
constexpr std::string_view gh = "Gertler & Hagen 1967";
constexpr std::string_view fe = "Feldman 1979 / Prestero 2001 (r|r|, q|q| rotary drag)";
constexpr std::string_view re = "Gertler & Hagen 1967 (propulsion ratio eta - 1)";
constexpr std::string_view st =
    "plane stall, cubic in the plane angle (extension beyond G&H; opt-in: identify --add-term)";
constexpr std::string_view xr = "resistance u|u| (explicit propeller model, G&H thrust terms replaced)";

constexpr HydroTerm T1(std::string_view n, Axis a, int k, F f1, std::string_view o = gh) {
  return {n, a, k, {f1, f1, f1, f1, f1}, 1, o};
}
constexpr HydroTerm T2(std::string_view n, Axis a, int k, F f1, F f2, std::string_view o = gh) {
  return {n, a, k, {f1, f2, f2, f2, f2}, 2, o};
}
constexpr HydroTerm T3(std::string_view n, Axis a, int k, F f1, F f2, F f3,
                       std::string_view o = gh) {
  return {n, a, k, {f1, f2, f3, f3, f3}, 3, o};
}
constexpr HydroTerm T4(std::string_view n, Axis a, int k, F f1, F f2, F f3, F f4,
                       std::string_view o = gh) {
  return {n, a, k, {f1, f2, f3, f4, f4}, 4, o};
}
constexpr HydroTerm T5(std::string_view n, Axis a, int k, F f1, F f2, F f3, F f4, F f5,
                       std::string_view o = gh) {
  return {n, a, k, {f1, f2, f3, f4, f5}, 5, o};
}

/// An opt-in extension term (HydroTerm::opt_in).
constexpr HydroTerm opt_in(HydroTerm t) {
  t.opt_in = true;
  return t;
}

constexpr Axis X = Axis::X, Y = Axis::Y, Z = Axis::Z, K = Axis::K, M = Axis::M, N = Axis::N;

// clang-format off
constexpr HydroTerm table[] = {
    // ---- axial force X
    T2("Xqq", X, 4, F::q, F::q),
    T2("Xrr", X, 4, F::r, F::r),
    T2("Xrp", X, 4, F::r, F::p),
    T1("Xudot", X, 3, F::udot),
    T2("Xvr", X, 3, F::v, F::r),
    T2("Xwq", X, 3, F::w, F::q),
    T2("Xuabsu", X, 2, F::u, F::abs_u, xr),
    T2("Xvv", X, 2, F::v, F::v),
    T2("Xww", X, 2, F::w, F::w),
    T4("Xdrdr", X, 2, F::u, F::u, F::dr, F::dr),
    T4("Xdsds", X, 2, F::u, F::u, F::ds, F::ds),
    T4("Xdbdb", X, 2, F::u, F::u, F::db, F::db),
    T3("Xqds", X, 3, F::u, F::q, F::ds),
    T3("Xqdb", X, 3, F::u, F::q, F::db),
    T3("Xrdr", X, 3, F::u, F::r, F::dr),
    T3("Xvdr", X, 2, F::u, F::v, F::dr),
    T3("Xwds", X, 2, F::u, F::w, F::ds),
    T3("Xwdb", X, 2, F::u, F::w, F::db),
    T3("Xvveta", X, 2, F::v, F::v, F::eta1, re),
    T3("Xwweta", X, 2, F::w, F::w, F::eta1, re),
    T5("Xdsdseta", X, 2, F::u, F::u, F::ds, F::ds, F::eta1, re),
    // ---- lateral force Y
    T1("Yrdot", Y, 4, F::rdot),
    T1("Ypdot", Y, 4, F::pdot),
    T2("Ypabsp", Y, 4, F::p, F::abs_p),
    T2("Ypq", Y, 4, F::p, F::q),
    T2("Yqr", Y, 4, F::q, F::r),
    T2("Yrabsr", Y, 4, F::r, F::abs_r, fe),
    T1("Yvdot", Y, 3, F::vdot),
    T2("Ywp", Y, 3, F::w, F::p),
    T2("Ywr", Y, 3, F::w, F::r),
    T2("Yr", Y, 3, F::u, F::r),
    T2("Yp", Y, 3, F::u, F::p),
    T3("Yabsrdr", Y, 3, F::u, F::abs_r, F::dr),
    T3("Yvabsr", Y, 3, F::sign_v, F::Vvw, F::abs_r),
    T2("Ystar", Y, 2, F::u, F::u),
    T2("Yv", Y, 2, F::u, F::v),
    T2("Yvabsv", Y, 2, F::v, F::Vvw),
    T2("Yvw", Y, 2, F::v, F::w),
    T3("Ydr", Y, 2, F::u, F::u, F::dr),
    opt_in(T5("Ydrdrdr", Y, 2, F::u, F::u, F::dr, F::dr, F::dr, st)),
    T3("Yreta", Y, 3, F::u, F::r, F::eta1, re),
    T3("Yveta", Y, 2, F::u, F::v, F::eta1, re),
    T3("Yvabsveta", Y, 2, F::v, F::Vvw, F::eta1, re),
    T4("Ydreta", Y, 2, F::u, F::u, F::dr, F::eta1, re),
    // ---- normal force Z
    T1("Zqdot", Z, 4, F::qdot),
    T2("Zpp", Z, 4, F::p, F::p),
    T2("Zrr", Z, 4, F::r, F::r),
    T2("Zrp", Z, 4, F::r, F::p),
    T2("Zqabsq", Z, 4, F::q, F::abs_q, fe),
    T1("Zwdot", Z, 3, F::wdot),
    T2("Zvr", Z, 3, F::v, F::r),
    T2("Zvp", Z, 3, F::v, F::p),
    T2("Zq", Z, 3, F::u, F::q),
    T3("Zwabsq", Z, 3, F::sign_w, F::Vvw, F::abs_q),
    T2("Zstar", Z, 2, F::u, F::u),
    T2("Zw", Z, 2, F::u, F::w),
    T2("Zwabsw", Z, 2, F::w, F::Vvw),
    T2("Zabsw", Z, 2, F::u, F::abs_w),
    T2("Zww", Z, 2, F::abs_w, F::Vvw),
    T2("Zvv", Z, 2, F::v, F::v),
    T3("Zds", Z, 2, F::u, F::u, F::ds),
    opt_in(T5("Zdsdsds", Z, 2, F::u, F::u, F::ds, F::ds, F::ds, st)),
    T3("Zdb", Z, 2, F::u, F::u, F::db),
    T3("Zqeta", Z, 3, F::u, F::q, F::eta1, re),
    T3("Zweta", Z, 2, F::u, F::w, F::eta1, re),
    T3("Zwabsweta", Z, 2, F::w, F::Vvw, F::eta1, re),
    T4("Zdseta", Z, 2, F::u, F::u, F::ds, F::eta1, re),
    // ---- rolling moment K
    T1("Kpdot", K, 5, F::pdot),
    T1("Krdot", K, 5, F::rdot),
    T2("Kqr", K, 5, F::q, F::r),
    T2("Kpq", K, 5, F::p, F::q),
    T2("Kpabsp", K, 5, F::p, F::abs_p),
    T2("Kp", K, 4, F::u, F::p),
    T2("Kr", K, 4, F::u, F::r),
    T1("Kvdot", K, 4, F::vdot),
    T2("Kwr", K, 4, F::w, F::r),
    T2("Kwp", K, 4, F::w, F::p),
    T2("Kstar", K, 3, F::u, F::u),
    T2("Kv", K, 3, F::u, F::v),
    T2("Kvabsv", K, 3, F::v, F::Vvw),
    T2("Kvw", K, 3, F::v, F::w),
    T3("Kdr", K, 3, F::u, F::u, F::dr),
    T3("Kpeta", K, 4, F::u, F::p, F::eta1, re),
    // ---- pitching moment M
    T1("Mqdot", M, 5, F::qdot),
    T2("Mpp", M, 5, F::p, F::p),
    T2("Mrr", M, 5, F::r, F::r),
    T2("Mrp", M, 5, F::r, F::p),
    T2("Mqabsq", M, 5, F::q, F::abs_q),
    T1("Mwdot", M, 4, F::wdot),
    T2("Mvr", M, 4, F::v, F::r),
    T2("Mvp", M, 4, F::v, F::p),
    T2("Mq", M, 4, F::u, F::q),
    T2("Mabswq", M, 4, F::Vvw, F::q),
    T2("Mstar", M, 3, F::u, F::u),
    T2("Mw", M, 3, F::u, F::w),
    T2("Mwabsw", M, 3, F::w, F::Vvw),
    T2("Mabsw", M, 3, F::u, F::abs_w),
    T2("Mww", M, 3, F::abs_w, F::Vvw),
    T2("Mvv", M, 3, F::v, F::v),
    T3("Mds", M, 3, F::u, F::u, F::ds),
    opt_in(T5("Mdsdsds", M, 3, F::u, F::u, F::ds, F::ds, F::ds, st)),
    T3("Mdb", M, 3, F::u, F::u, F::db),
    T3("Mqeta", M, 4, F::u, F::q, F::eta1, re),
    T3("Mweta", M, 3, F::u, F::w, F::eta1, re),
    T3("Mwabsweta", M, 3, F::w, F::Vvw, F::eta1, re),
    T4("Mdseta", M, 3, F::u, F::u, F::ds, F::eta1, re),
    // ---- yawing moment N
    T1("Nrdot", N, 5, F::rdot),
    T1("Npdot", N, 5, F::pdot),
    T2("Npq", N, 5, F::p, F::q),
    T2("Nqr", N, 5, F::q, F::r),
    T2("Nrabsr", N, 5, F::r, F::abs_r),
    T1("Nvdot", N, 4, F::vdot),
    T2("Nwr", N, 4, F::w, F::r),
    T2("Nwp", N, 4, F::w, F::p),
    T2("Nvq", N, 4, F::v, F::q),
    T2("Np", N, 4, F::u, F::p),
    T2("Nr", N, 4, F::u, F::r),
    T3("Nabsrdr", N, 4, F::u, F::abs_r, F::dr),
    T2("Nabsvr", N, 4, F::Vvw, F::r),
    T2("Nstar", N, 3, F::u, F::u),
    T2("Nv", N, 3, F::u, F::v),
    T2("Nvabsv", N, 3, F::v, F::Vvw),
    T2("Nvw", N, 3, F::v, F::w),
    T3("Ndr", N, 3, F::u, F::u, F::dr),
    opt_in(T5("Ndrdrdr", N, 3, F::u, F::u, F::dr, F::dr, F::dr, st)),
    T3("Nreta", N, 4, F::u, F::r, F::eta1, re),
    T3("Nveta", N, 3, F::u, F::v, F::eta1, re),
    T3("Nvabsveta", N, 3, F::v, F::Vvw, F::eta1, re),
    T4("Ndreta", N, 3, F::u, F::u, F::dr, F::eta1, re),
};
// clang-format on

constexpr std::string_view factor_texts[] = {
    "u", "v", "w", "p", "q", "r", "u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot",
    "|u|", "|v|", "|w|", "|p|", "|q|", "|r|", "|(v^2+w^2)^1/2|", "sign(v)", "sign(w)",
    "delta_r", "delta_s", "delta_b", "(eta-1)"};

}  // namespace

std::string_view factor_text(Factor f) { return factor_texts[static_cast<std::size_t>(f)]; }

int acceleration_index(Factor f) {
  const int i = static_cast<int>(f);
  return (i >= static_cast<int>(Factor::udot) && i <= static_cast<int>(Factor::rdot))
             ? i - static_cast<int>(Factor::udot)
             : -1;
}

std::string HydroTerm::regressor_text() const {
  std::string s;
  for (int i = 0; i < n_factors; ++i) {
    if (i) s += "*";
    s += factor_text(factors[i]);
  }
  return s;
}

int HydroTerm::acceleration() const {
  return n_factors == 1 ? acceleration_index(factors[0]) : -1;
}

std::span<const HydroTerm> hydrodynamic_terms() { return table; }

std::optional<std::size_t> term_index(std::string_view name) {
  for (std::size_t i = 0; i < std::size(table); ++i)
    if (table[i].name == name) return i;
  return std::nullopt;
}

}  // namespace freerun
