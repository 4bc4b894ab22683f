#include "cfd/mesh/propeller_sections.hpp"

#include <algorithm>
#include <cmath>

#include "freerun/propulsion.hpp"
#include "freerun/units.hpp"

namespace freerun::cfd {
namespace {

constexpr double a = 0.8;  // the mean line's chordwise extent of uniform loading

// Abbott & von Doenhoff eq. 4.26 constants for a = 0.8.
const double g_a = -(a * a * (std::log(a) / 2 - 0.25) + 0.25) / (1 - a);
const double h_a =
    ((1 - a) * (1 - a) * std::log(1 - a) / 2 - (1 - a) * (1 - a) / 4) / (1 - a) + g_a;

double xlogx(double u) { return u > 0 ? u * std::log(u) : 0.0; }

struct ThicknessInterpolant {
  std::vector<double> z, T, d;  // z = sqrt(xi)
  ThicknessInterpolant() {
    for (const auto& [xi, t] : naca66_dtrc_table()) {
      z.push_back(std::sqrt(xi));
      T.push_back(t);
    }
    d = pchip_slopes(z, T);
  }
};

}  // namespace

const std::vector<std::string>& section_form_names() {
  static const std::vector<std::string> n{"naca66-dtrc-a0.8", "wageningen-b"};
  return n;
}

std::optional<SectionForm> section_form_from_name(std::string_view name) {
  if (name == "naca66-dtrc-a0.8") return SectionForm::naca66_dtrc_a08;
  if (name == "wageningen-b") return SectionForm::wageningen_b;
  return std::nullopt;
}

std::string section_form_name(SectionForm f) {
  return f == SectionForm::naca66_dtrc_a08 ? "naca66-dtrc-a0.8" : "wageningen-b";
}

const std::vector<std::pair<double, double>>& naca66_dtrc_table() {
  static const std::vector<std::pair<double, double>> t{
      {0.0000, 0.0000}, {0.0125, 0.2088}, {0.0250, 0.2932}, {0.0500, 0.4132}, {0.0750, 0.5050},
      {0.1000, 0.5814}, {0.1500, 0.7042}, {0.2000, 0.8000}, {0.3000, 0.9274}, {0.4000, 0.9904},
      {0.4500, 1.0000}, {0.5000, 0.9924}, {0.6000, 0.9306}, {0.7000, 0.8070}, {0.8000, 0.6220},
      {0.9000, 0.3754}, {0.9500, 0.2286}, {1.0000, 0.0666}};
  return t;
}

const std::vector<std::pair<double, double>>& a08_table() {
  static const std::vector<std::pair<double, double>> t{
      {0.0000, 0.0000}, {0.0125, 0.0907}, {0.0250, 0.1586}, {0.0500, 0.2712}, {0.0750, 0.3657},
      {0.1000, 0.4482}, {0.1500, 0.5869}, {0.2000, 0.6993}, {0.3000, 0.8635}, {0.4000, 0.9615},
      {0.4500, 0.9881}, {0.5000, 1.0000}, {0.6000, 0.9786}, {0.7000, 0.8892}, {0.8000, 0.7027},
      {0.9000, 0.3586}, {0.9500, 0.1713}, {1.0000, 0.0000}};
  return t;
}

double naca66_dtrc_thickness(double xi) {
  static const ThicknessInterpolant f;
  const double z = std::sqrt(std::clamp(xi, 0.0, 1.0));
  return std::max(0.0, pchip_eval(f.z, f.T, f.d, z));
}

double a08_camber_cli1(double x) {
  x = std::clamp(x, 0.0, 1.0);
  const double am = a - x, om = 1 - x;
  const double bracket = (am * am * (am != 0 ? std::log(std::abs(am)) : 0.0) / 2 -
                          om * om * (om > 0 ? std::log(om) : 0.0) / 2 + (om * om - am * am) / 4) /
                             (1 - a) -
                         xlogx(x) + g_a - h_a * x;
  return bracket / (2 * pi * (a + 1));
}

double a08_slope_cli1(double x) {
  // d/dx of eq. 4.26; -ln x is singular at the leading edge, where the thickness vanishes.
  x = std::clamp(x, 1e-12, 1.0);
  const double am = a - x;
  const double bracket =
      (xlogx(1 - x) - (am > 0 ? xlogx(am) : -xlogx(-am))) / (1 - a) - std::log(x) - 1 - h_a;
  return bracket / (2 * pi * (a + 1));
}

double a08_max_camber_cli1() {
  static const double m = [] {
    double lo = 0.3, hi = 0.7;  // golden-section search for the maximum
    const double gr = (std::sqrt(5.0) - 1) / 2;
    for (int i = 0; i < 200; ++i) {
      const double c = hi - gr * (hi - lo), d = lo + gr * (hi - lo);
      if (a08_camber_cli1(c) > a08_camber_cli1(d)) hi = d;
      else lo = c;
    }
    return a08_camber_cli1(0.5 * (lo + hi));
  }();
  return m;
}

bool sharp_trailing_edge(SectionForm f) { return f == SectionForm::wageningen_b; }

namespace {
SectionPoint naca_point(const SectionShape& s, double xi, double side) {
  const double k = s.camber / a08_max_camber_cli1();
  const double yc = k * a08_camber_cli1(xi);
  const double th = std::atan(k * a08_slope_cli1(xi));
  const double yt = 0.5 * s.thickness * naca66_dtrc_thickness(xi);
  return {xi - side * yt * std::sin(th), yc + side * yt * std::cos(th)};
}

double b_back(const SectionShape& s, double xi) {
  const double b = s.thickness_position;
  const double P = xi <= b ? (b - xi) / b : (xi - b) / (1 - b);
  return s.thickness * std::max(0.0, 1 - P * P);
}
}  // namespace

SectionPoint SectionShape::upper(double xi) const {
  if (form == SectionForm::wageningen_b) return {xi, b_back(*this, xi)};
  return naca_point(*this, xi, +1);
}

SectionPoint SectionShape::lower(double xi) const {
  if (form == SectionForm::wageningen_b) return {xi, 0.0};
  return naca_point(*this, xi, -1);
}

}  // namespace freerun::cfd
