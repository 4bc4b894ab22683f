#include "freerun/propulsion.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "freerun/units.hpp"

namespace freerun {

double PropellerCurves::efficiency(double J) const {
  const double kq = KQ(J);
  return kq > 0 ? J * KT(J) / (2.0 * pi * kq) : 0.0;
}

std::optional<double> PropellerCurves::zero_thrust_J() const {
  double a = 0.0, fa = KT(a);
  if (fa <= 0) return std::nullopt;
  for (double b = 0.05; b <= 3.0; b += 0.05) {
    const double fb = KT(b);
    if (fb <= 0) {
      for (int i = 0; i < 80; ++i) {
        const double m = 0.5 * (a + b);
        (KT(m) > 0 ? a : b) = m;
      }
      return 0.5 * (a + b);
    }
    a = b;
  }
  return std::nullopt;
}

std::vector<double> pchip_slopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  std::vector<double> h(n - 1), delta(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    delta[i] = (y[i + 1] - y[i]) / h[i];
  }
  if (n == 2) {
    d[0] = d[1] = delta[0];
    return d;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (delta[i - 1] * delta[i] <= 0) {
      d[i] = 0.0;
    } else {  // weighted harmonic mean (Fritsch & Butland)
      const double w1 = 2 * h[i] + h[i - 1], w2 = h[i] + 2 * h[i - 1];
      d[i] = (w1 + w2) / (w1 / delta[i - 1] + w2 / delta[i]);
    }
  }
  auto end_slope = [](double h0, double h1, double d0, double d1) {
    double s = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (s * d0 <= 0) s = 0;
    else if (d0 * d1 <= 0 && std::abs(s) > 3 * std::abs(d0)) s = 3 * d0;
    return s;
  };
  d[0] = end_slope(h[0], h[1], delta[0], delta[1]);
  d[n - 1] = end_slope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
  return d;
}

double pchip_eval(const std::vector<double>& x, const std::vector<double>& y,
                  const std::vector<double>& d, double xi) {
  const std::size_t n = x.size();
  if (xi <= x.front()) return y.front() + d.front() * (xi - x.front());
  if (xi >= x.back()) return y.back() + d.back() * (xi - x.back());
  const std::size_t i = std::upper_bound(x.begin(), x.end(), xi) - x.begin() - 1;
  const double h = x[i + 1] - x[i], s = (xi - x[i]) / h;
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s),
               h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  (void)n;
  return h00 * y[i] + h10 * h * d[i] + h01 * y[i + 1] + h11 * h * d[i + 1];
}

TablePropellerCurves::TablePropellerCurves(std::vector<double> J, std::vector<double> KT,
                                           std::vector<double> KQ, std::string source)
    : J_(std::move(J)), KT_(std::move(KT)), KQ_(std::move(KQ)), source_(std::move(source)) {
  if (J_.size() < 2 || KT_.size() != J_.size() || KQ_.size() != J_.size())
    throw std::invalid_argument("propeller table needs >= 2 rows of equal length");
  for (std::size_t i = 1; i < J_.size(); ++i)
    if (!(J_[i] > J_[i - 1])) throw std::invalid_argument("propeller table J not increasing");
  dKT_ = pchip_slopes(J_, KT_);
  dKQ_ = pchip_slopes(J_, KQ_);
}

double TablePropellerCurves::KT(double J) const { return pchip_eval(J_, KT_, dKT_, J); }
double TablePropellerCurves::KQ(double J) const { return pchip_eval(J_, KQ_, dKQ_, J); }
std::string TablePropellerCurves::describe() const {
  return "table of " + std::to_string(J_.size()) + " points (" + source_ + ")";
}

namespace {
struct BTerm {
  double C;
  int s, t, u, v;
};
// Oosterveld & van Oossanen (1975), as tabulated by Bernitsas, Ray & Kinley (1981);
// reference.md section 5.2 (K_Q term 28 = +0.00110903).
constexpr BTerm kt_terms[] = {
    {0.00880496, 0, 0, 0, 0},   {-0.204554, 1, 0, 0, 0},    {0.166351, 0, 1, 0, 0},
    {0.158114, 0, 2, 0, 0},     {-0.147581, 2, 0, 1, 0},    {-0.481497, 1, 1, 1, 0},
    {0.415437, 0, 2, 1, 0},     {0.0144043, 0, 0, 0, 1},    {-0.0530054, 2, 0, 0, 1},
    {0.0143481, 0, 1, 0, 1},    {0.0606826, 1, 1, 0, 1},    {-0.0125894, 0, 0, 1, 1},
    {0.0109689, 1, 0, 1, 1},    {-0.133698, 0, 3, 0, 0},    {0.00638407, 0, 6, 0, 0},
    {-0.00132718, 2, 6, 0, 0},  {0.168496, 3, 0, 1, 0},     {-0.0507214, 0, 0, 2, 0},
    {0.0854559, 2, 0, 2, 0},    {-0.0504475, 3, 0, 2, 0},   {0.0104650, 1, 6, 2, 0},
    {-0.00648272, 2, 6, 2, 0},  {-0.00841728, 0, 3, 0, 1},  {0.0168424, 1, 3, 0, 1},
    {-0.00102296, 3, 3, 0, 1},  {-0.0317791, 0, 3, 1, 1},   {0.0186040, 1, 0, 2, 1},
    {-0.00410798, 0, 2, 2, 1},  {-0.000606848, 0, 0, 0, 2}, {-0.00498190, 1, 0, 0, 2},
    {0.00259830, 2, 0, 0, 2},   {-0.000560528, 3, 0, 0, 2}, {-0.00163652, 1, 2, 0, 2},
    {-0.000328787, 1, 6, 0, 2}, {0.000116502, 2, 6, 0, 2},  {0.000690904, 0, 0, 1, 2},
    {0.00421749, 0, 3, 1, 2},   {0.0000565229, 3, 6, 1, 2}, {-0.00146564, 0, 3, 2, 2},
};
constexpr BTerm kq_terms[] = {
    {0.00379368, 0, 0, 0, 0},    {0.00886523, 2, 0, 0, 0},    {-0.0322410, 1, 1, 0, 0},
    {0.00344778, 0, 2, 0, 0},    {-0.0408811, 0, 1, 1, 0},    {-0.108009, 1, 1, 1, 0},
    {-0.0885381, 2, 1, 1, 0},    {0.188561, 0, 2, 1, 0},      {-0.00370871, 1, 0, 0, 1},
    {0.00513696, 0, 1, 0, 1},    {0.0209449, 1, 1, 0, 1},     {0.00474319, 2, 1, 0, 1},
    {-0.00723408, 2, 0, 1, 1},   {0.00438388, 1, 1, 1, 1},    {-0.0269403, 0, 2, 1, 1},
    {0.0558082, 3, 0, 1, 0},     {0.0161886, 0, 3, 1, 0},     {0.00318086, 1, 3, 1, 0},
    {0.0158960, 0, 0, 2, 0},     {0.0471729, 1, 0, 2, 0},     {0.0196283, 3, 0, 2, 0},
    {-0.0502782, 0, 1, 2, 0},    {-0.0300550, 3, 1, 2, 0},    {0.0417122, 2, 2, 2, 0},
    {-0.0397722, 0, 3, 2, 0},    {-0.00350024, 0, 6, 2, 0},   {-0.0106854, 3, 0, 0, 1},
    {0.00110903, 3, 3, 0, 1},    {-0.000313912, 0, 6, 0, 1},  {0.00359850, 3, 0, 1, 1},
    {-0.00142121, 0, 6, 1, 1},   {-0.00383637, 1, 0, 2, 1},   {0.0126803, 0, 2, 2, 1},
    {-0.00318278, 2, 3, 2, 1},   {0.00334268, 0, 6, 2, 1},    {-0.00183491, 1, 1, 0, 2},
    {0.000112451, 3, 2, 0, 2},   {-0.0000297228, 3, 6, 0, 2}, {0.000269551, 1, 0, 1, 2},
    {0.000832650, 2, 0, 1, 2},   {0.00155334, 0, 2, 1, 2},    {0.000302683, 0, 6, 1, 2},
    {-0.000184300, 0, 0, 2, 2},  {-0.000425399, 0, 3, 2, 2},  {0.0000869243, 3, 3, 2, 2},
    {-0.000465900, 0, 6, 2, 2},  {0.0000554194, 1, 6, 2, 2},
};

}  // namespace

WageningenBCurves::WageningenBCurves(int blades, double pitch_ratio, double area_ratio,
                                     std::optional<double> reynolds)
    : Z_(blades), PD_(pitch_ratio), AE_(area_ratio), Re_(reynolds) {
  // every term is C J^s (...): fold the series into cubics in J once
  for (const auto& c : kt_terms)
    kt_[c.s] += c.C * std::pow(PD_, c.t) * std::pow(AE_, c.u) * std::pow(double(Z_), c.v);
  for (const auto& c : kq_terms)
    kq_[c.s] += c.C * std::pow(PD_, c.t) * std::pow(AE_, c.u) * std::pow(double(Z_), c.v);
}

double WageningenBCurves::KT(double J) const {
  double kt = kt_[0] + J * (kt_[1] + J * (kt_[2] + J * kt_[3]));
  if (Re_ && *Re_ > 2e6) {
    const double L = std::log10(*Re_) - 0.301, A = AE_, P = PD_, Z = Z_;
    kt += 0.000353485 - 0.00333758 * A * J * J - 0.00478125 * A * P * J +
          0.000257792 * L * L * A * J * J + 0.0000643192 * L * std::pow(P, 6) * J * J -
          0.0000110636 * L * L * std::pow(P, 6) * J * J - 0.0000276305 * L * Z * A * J * J +
          0.0000954000 * L * Z * A * P * J + 0.0000032049 * L * Z * Z * A * P * P * P * J;
  }
  return kt;
}

double WageningenBCurves::KQ(double J) const {
  double kq = kq_[0] + J * (kq_[1] + J * (kq_[2] + J * kq_[3]));
  if (Re_ && *Re_ > 2e6) {
    const double L = std::log10(*Re_) - 0.301, A = AE_, P = PD_, Z = Z_;
    kq += -0.000591412 + 0.00696898 * P - 0.0000666654 * Z * std::pow(P, 6) + 0.0160818 * A * A -
          0.000938091 * L * P - 0.000595930 * L * P * P + 0.0000782099 * L * L * P * P +
          0.0000052199 * L * Z * A * J * J - 0.00000088528 * L * L * Z * A * P * J +
          0.0000230171 * L * Z * std::pow(P, 6) - 0.00000184341 * L * L * Z * std::pow(P, 6) -
          0.00400252 * L * A * A + 0.000220915 * L * L * A * A;
  }
  return kq;
}

std::string WageningenBCurves::describe() const {
  std::ostringstream s;
  s << "Wageningen B" << Z_ << "-" << static_cast<int>(std::lround(AE_ * 100)) << " P/D = " << PD_
    << " (Oosterveld & van Oossanen 1975)";
  if (Re_) s << " with Reynolds correction at Re = " << *Re_;
  return s.str();
}

double Propeller::axial_velocity(const Vec6& nu) const {
  const Vec3 v = nu.head<3>(), w = nu.tail<3>();
  return (v + w.cross(position)).x();
}

PropellerForce Propeller::force(double n, const Vec6& nu, double rho) const {
  PropellerForce f;
  if (n <= 0.0 || !curves) return f;
  const double VA = axial_velocity(nu) * (1.0 - wake_fraction);
  f.J = VA / (n * diameter);
  f.KT = curves->KT(f.J);
  f.KQ = curves->KQ(f.J);
  const double D2 = diameter * diameter;
  f.thrust = rho * n * n * D2 * D2 * f.KT;
  f.torque = rho * n * n * D2 * D2 * diameter * f.KQ;
  const Vec3 F(f.thrust * (1.0 - thrust_deduction), 0, 0);
  f.wrench_on_hull.head<3>() = F;
  f.wrench_on_hull.tail<3>() = position.cross(F);
  f.wrench_on_hull(3) += -rotation_sign * f.torque;
  return f;
}

std::optional<double> self_propulsion_rps(const Propeller& p, double rho, double u,
                                          double resistance, double n_max) {
  Vec6 nu = Vec6::Zero();
  nu(0) = u;
  auto surplus = [&](double n) { return p.force(n, nu, rho).wrench_on_hull(0) - resistance; };
  // thrust grows with n at fixed u; bracket then bisect
  double lo = 1e-6, hi = 0.5;
  while (surplus(hi) < 0) {
    lo = hi;
    hi *= 1.5;
    if (hi > n_max) return std::nullopt;
  }
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double m = 0.5 * (lo + hi);
    (surplus(m) < 0 ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

}  // namespace freerun
