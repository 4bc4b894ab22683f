#include "freerun/hull_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "freerun/input_error.hpp"
#include "freerun/json_input.hpp"
#include "freerun/units.hpp"

namespace freerun {

namespace {
constexpr double ft = 0.3048;
}

double HullForm::slope(double x) const {
  const double L = length();
  const double h = 1e-7 * L;
  const double a = std::max(0.0, x - h), b = std::min(L, x + h);
  return (radius(b) - radius(a)) / (b - a);
}

double HullForm::max_radius() const {
  double r = 0.0;
  const int n = 2000;
  for (int i = 0; i <= n; ++i) r = std::max(r, radius(length() * i / n));
  return r;
}

Mat3 HullProperties::solid_inertia(double mass_kg) const {
  Mat3 I = Mat3::Zero();
  I(0, 0) = mass_kg * ixx_per_mass;
  I(1, 1) = mass_kg * iyy_per_mass;
  I(2, 2) = mass_kg * iyy_per_mass;
  return I;
}

HullProperties hull_properties(const HullForm& hull, int stations) {
  const double L = hull.length();
  HullProperties p;
  p.length_m = L;
  double V = 0, S = 0, Mx = 0, Ixx = 0, Iyy0 = 0, Ixx2 = 0;
  auto xs = [&](int i) { return 0.5 * L * (1.0 - std::cos(pi * i / stations)); };
  double x0 = 0.0, r0 = hull.radius(0.0);
  for (int i = 1; i <= stations; ++i) {
    const double x1 = xs(i), r1 = hull.radius(x1);
    const double dx = x1 - x0;
    const double dV = pi * dx * (r0 * r0 + r0 * r1 + r1 * r1) / 3.0;
    const double xm = 0.5 * (x0 + x1);
    V += dV;
    S += pi * (r0 + r1) * std::hypot(dx, r1 - r0);
    Mx += dV * xm;
    // disc of radius r: Ixx = 1/2 m r^2, Iyy (own) = 1/4 m r^2
    const double r2 = 0.5 * (r0 * r0 + r1 * r1);
    Ixx += dV * 0.5 * r2;
    Iyy0 += dV * 0.25 * r2;
    Ixx2 += dV * xm * xm;
    x0 = x1;
    r0 = r1;
  }
  p.volume_m3 = V;
  p.wetted_area_m2 = S;
  p.x_centroid_m = Mx / V;
  p.ixx_per_mass = Ixx / V;
  p.iyy_per_mass = (Iyy0 + Ixx2) / V - p.x_centroid_m * p.x_centroid_m;
  return p;
}

// ---- SUBOFF -----------------------------------------------------------------------------

double SuboffHull::radius_ft(double x) {
  constexpr double rmax = r_max_ft;
  if (x <= 0.0 || x >= length_ft) return 0.0;
  if (x <= 3.333333) {
    const double a = 0.3 * x - 1.0;
    const double a3 = a * a * a, a4 = a3 * a;
    const double poly = 1.126395101 * x * a4 + 0.442874707 * x * x * a3 + 1.0 - a4 * (1.2 * x + 1.0);
    return rmax * std::pow(std::max(poly, 0.0), 1.0 / 2.1);
  }
  if (x <= 10.645833) return rmax;
  if (x <= 13.979167) {
    constexpr double rh = 0.1175, K0 = 10.0, K1 = 44.6244;
    const double xi = (13.979167 - x) / 3.333333;
    const double x2 = xi * xi, x3 = x2 * xi, x4 = x3 * xi, x5 = x4 * xi, x6 = x5 * xi;
    const double s = rh * rh + rh * K0 * x2 + (20.0 - 20.0 * rh * rh - 4.0 * rh * K0 - K1 / 3.0) * x3 +
                     (-45.0 + 45.0 * rh * rh + 6.0 * rh * K0 + K1) * x4 +
                     (36.0 - 36.0 * rh * rh - 4.0 * rh * K0 - K1) * x5 +
                     (-10.0 + 10.0 * rh * rh + rh * K0 + K1 / 3.0) * x6;
    return rmax * std::sqrt(std::max(s, 0.0));
  }
  const double c = 3.2 * x - 44.733333;
  return 0.1175 * rmax * std::sqrt(std::max(0.0, 1.0 - c * c));
}

double SuboffHull::length() const { return length_ft * ft; }
double SuboffHull::radius(double x) const { return radius_ft(x / ft) * ft; }
double SuboffHull::max_radius() const { return r_max_ft * ft; }

// ---- spheroid ---------------------------------------------------------------------------

ProlateSpheroid::ProlateSpheroid(double length_m, double diameter_m)
    : length_(length_m), diameter_(diameter_m) {
  if (!(length_m > 0) || !(diameter_m > 0))
    throw InputError("", "", "a spheroid with positive length and diameter",
                     format_number(length_m) + ", " + format_number(diameter_m));
}

double ProlateSpheroid::radius(double x) const {
  const double s = 2.0 * x / length_ - 1.0;
  return s <= -1.0 || s >= 1.0 ? 0.0 : 0.5 * diameter_ * std::sqrt(1.0 - s * s);
}

// ---- tabulated --------------------------------------------------------------------------

TabulatedHull::TabulatedHull(std::vector<double> x_m, std::vector<double> r_m, std::string source)
    : x_(std::move(x_m)), source_(std::move(source)) {
  Diagnostics d;
  if (x_.size() < 3 || x_.size() != r_m.size())
    d.add(source_, "/offsets", "at least 3 offsets with as many radii as stations",
          std::to_string(x_.size()) + " stations, " + std::to_string(r_m.size()) + " radii");
  d.throw_if_any();
  if (std::abs(x_.front()) > 1e-12) d.add(source_, "/offsets/x_m/0", "0 (the nose)", format_number(x_.front()));
  for (std::size_t i = 1; i < x_.size(); ++i)
    if (!(x_[i] > x_[i - 1]))
      d.add(source_, "/offsets/x_m/" + std::to_string(i), "x increasing", format_number(x_[i]));
  for (std::size_t i = 0; i < r_m.size(); ++i)
    if (!(r_m[i] >= 0))
      d.add(source_, "/offsets/r_m/" + std::to_string(i), "a radius >= 0", format_number(r_m[i]));
  d.throw_if_any();
  const std::size_t n = x_.size();
  a_.resize(n);
  for (std::size_t i = 0; i < n; ++i) a_[i] = r_m[i] * r_m[i];
  // Fritsch-Carlson monotone slopes
  std::vector<double> delta(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) delta[i] = (a_[i + 1] - a_[i]) / (x_[i + 1] - x_[i]);
  da_.assign(n, 0.0);
  da_[0] = delta[0];
  da_[n - 1] = delta[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (delta[i - 1] * delta[i] <= 0) {
      da_[i] = 0;
    } else {
      const double h0 = x_[i] - x_[i - 1], h1 = x_[i + 1] - x_[i];
      const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
      da_[i] = (w1 + w2) / (w1 / delta[i - 1] + w2 / delta[i]);
    }
  }
}

double TabulatedHull::radius(double x) const {
  if (x <= x_.front() || x >= x_.back()) return std::sqrt(std::max(0.0, x <= x_.front() ? a_.front() : a_.back()));
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - x_.begin()) - 1;
  const double h = x_[i + 1] - x_[i], t = (x - x_[i]) / h;
  const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t),
               h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
  const double a = h00 * a_[i] + h10 * h * da_[i] + h01 * a_[i + 1] + h11 * h * da_[i + 1];
  return std::sqrt(std::max(0.0, a));
}

// ---- BB2 parametric ---------------------------------------------------------------------

Bb2Hull::Bb2Hull(Parameters p) : p_(p) {
  const double lc = p_.tail_radius_m;
  if (!(p_.nose_length_m > 0) || !(p_.tail_length_m > 0) ||
      p_.nose_length_m + p_.tail_length_m + lc > p_.length_m || !(p_.tail_radius_m > 0) ||
      p_.tail_radius_m >= p_.radius_m)
    throw InputError("", "", "BB2 parameters with nose + tail + cap shorter than the hull",
                     "nose " + format_number(p_.nose_length_m) + " m, tail " +
                         format_number(p_.tail_length_m) + " m");
}

double Bb2Hull::radius(double x) const {
  const double L = p_.length_m, R0 = p_.radius_m, Rt = p_.tail_radius_m, Lc = Rt;
  const double xt0 = L - Lc - p_.tail_length_m, xc0 = L - Lc;
  if (x <= 0.0 || x >= L) return 0.0;
  if (x < p_.nose_length_m) {
    const double n = p_.nose_exponent;
    const double s = 1.0 - x / p_.nose_length_m;
    return R0 * std::pow(std::max(0.0, 1.0 - std::pow(s, n)), 1.0 / n);
  }
  if (x <= xt0) return R0;
  if (x <= xc0) {
    const double xi = (x - xt0) / p_.tail_length_m;
    return Rt + (R0 - Rt) * (1.0 - std::pow(xi, p_.tail_exponent));
  }
  const double s = (x - xc0) / Lc;
  return Rt * std::sqrt(std::max(0.0, 1.0 - s * s));
}

Bb2Hull::Displacement Bb2Hull::displacement() const { return displacement(Appendages{}); }

Bb2Hull::Displacement Bb2Hull::displacement(const Appendages& a) const {
  const HullProperties hp = hull_properties(*this, 20000);
  Displacement d{};
  d.hull_m3 = hp.volume_m3;
  // casing over the parallel middle body: region between the hull circle and the deck
  // plane R0 + h, |z| <= w/2
  const double R = p_.radius_m, w = a.casing_width_m, h = a.casing_height_m;
  const double z = 0.5 * w;
  const double seg = z * std::sqrt(R * R - z * z) + R * R * std::asin(z / R);  // integral of sqrt over [-z, z]
  const double casing_area = w * (R + h) - seg;
  const double xc0 = p_.nose_length_m, xc1 = p_.length_m - p_.tail_radius_m - p_.tail_length_m;
  d.casing_m3 = casing_area * (xc1 - xc0);
  const double x_casing = 0.5 * (xc0 + xc1);
  // sail: NACA 00xx section, area and centroid by quadrature
  const double c = a.sail_chord_m, t = a.sail_thickness_ratio;
  double area = 0, moment = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double xi = (i + 0.5) / n;
    const double yt = 5 * t * c *
                      (0.2969 * std::sqrt(xi) - 0.1260 * xi - 0.3516 * xi * xi + 0.2843 * xi * xi * xi -
                       0.1015 * xi * xi * xi * xi);
    area += 2 * yt * c / n;
    moment += 2 * yt * c / n * (a.sail_le_m + xi * c);
  }
  d.sail_m3 = area * a.sail_height_m;
  const double x_sail = moment / area;
  d.total_m3 = d.hull_m3 + d.casing_m3 + d.sail_m3;
  d.x_cb_m = (d.hull_m3 * hp.x_centroid_m + d.casing_m3 * x_casing + d.sail_m3 * x_sail) / d.total_m3;
  return d;
}

std::unique_ptr<HullForm> make_hull(const std::string& name) {
  if (name == "suboff") return std::make_unique<SuboffHull>();
  if (name == "spheroid6") return std::make_unique<ProlateSpheroid>(1.5, 0.25);
  if (name == "bb2") return std::make_unique<Bb2Hull>();
  throw InputError("", "", "a hull form name (suboff, spheroid6, bb2)", "'" + name + "'");
}

}  // namespace freerun
