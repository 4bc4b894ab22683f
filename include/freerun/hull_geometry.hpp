#pragma once
// Axisymmetric hull forms (bodies of revolution). x runs aft from the nose, 0 <= x <= L;
// radius(x) is the local hull radius R(x). Used by the CFD mesher (cfd/revolution_mesher)
// and by the fast model's vehicle files and mass-property estimates.
//
// Forms:
//  - SuboffHull: DARPA SUBOFF bare hull, Groves, Huang & Chang 1989 (DTRC/SHD-1298-01),
//    Table 1, exactly as in shared/data/reference.md section 1.1, including the
//    R = R_MAX * (polynomial)^(1/2.1) bow step of the DARPA2GEN listing. Model scale:
//    L = 14.291666 ft = 4.356 m, R_MAX = 5/6 ft.
//  - ProlateSpheroid: R(x) = (D/2) sqrt(1 - (2x/L - 1)^2).
//  - TabulatedHull: offsets (x_i, R_i); R^2 (the sectional area / pi) is interpolated by a
//    monotone piecewise-cubic Hermite (Fritsch & Carlson 1980), so that a blunt nose
//    R ~ sqrt(x) is reproduced smoothly and no overshoot appears between offsets.
//  - Bb2Hull: a documented parametric stand-in for the DST/MARIN BB2 (Joubert 2006) hull,
//    for which no offsets are published (spec/physics.md section 6):
//        nose  0 <= x <= Ln:            R = R0 [1 - (1 - x/Ln)^n]^(1/n)       (super-ellipse)
//        middle Ln <= x <= L - Lt - Lc: R = R0
//        tail  xi = (x - x_t0)/Lt in [0,1]: R = Rt + (R0 - Rt)(1 - xi^m)     (power law)
//        cap   Lc = Rt, R = Rt sqrt(1 - ((x - x_c0)/Lc)^2)                    (hemisphere)
//    with R0 = 0.2615 m (B = 0.523 m) and L = 3.826 m. Ln and Lt are chosen so that the hull
//    plus a casing (0.055 m high above the hull top, 0.20 m wide, over the parallel middle
//    body) plus a sail (NACA 0020 section, chord 0.60 m, leading edge 0.957 m from the nose,
//    0.305 m high above the deck, tip 0.883 m above the keel) displace 0.703976 m^3 with the
//    centre of buoyancy 1.76 m from the nose. Default parameters: n = 2.0, m = 2.0,
//    Rt = 0.02 m, Ln = Bb2Hull::default_nose_length_m, Lt = Bb2Hull::default_tail_length_m
//    = 0.670663 m and 1.105183 m (hull 0.663952 m^3 + casing 0.024979 m^3 + sail
//    0.015044 m^3 = 0.703976 m^3, LCB 1.76000 m; stated in cfd/README.md and checked in
//    tests/core/hull_geometry_test.cpp).
//
// Integrated properties (volume, wetted area, centroid, homogeneous-solid inertia) by
// frustum quadrature on cosine-clustered stations, which resolves the infinite slope at
// blunt ends.
#include <memory>
#include <string>
#include <vector>

#include "freerun/kinematics.hpp"

namespace freerun {

class HullForm {
 public:
  virtual ~HullForm() = default;
  virtual std::string name() const = 0;
  /// Overall length L, m.
  virtual double length() const = 0;
  /// Local radius R(x), m, for 0 <= x <= L (0 outside).
  virtual double radius(double x) const = 0;
  /// dR/dx by a central difference (one-sided at the ends; may be large at blunt ends).
  virtual double slope(double x) const;
  /// Largest radius, m.
  virtual double max_radius() const;
};

/// Volume, surface and mass properties of a body of revolution.
struct HullProperties {
  double volume_m3 = 0.0;
  double wetted_area_m2 = 0.0;
  double x_centroid_m = 0.0;   ///< LCB from the nose, m
  double length_m = 0.0;
  /// Inertia of a homogeneous solid of the hull's shape with the given mass about its
  /// centroid, in body axes (x forward, y starboard, z down): diag(Ixx, Iyy, Izz).
  Mat3 solid_inertia(double mass_kg) const;
  double ixx_per_mass = 0.0;  ///< Ixx / m, m^2
  double iyy_per_mass = 0.0;  ///< Iyy / m about the centroid, m^2
};

/// Frustum quadrature with `stations` cosine-clustered stations.
HullProperties hull_properties(const HullForm& hull, int stations = 200000);

class SuboffHull final : public HullForm {
 public:
  std::string name() const override { return "suboff"; }
  double length() const override;
  double radius(double x) const override;
  double max_radius() const override;
  /// Radius in feet at x in feet (the report's own units).
  static double radius_ft(double x_ft);
  static constexpr double length_ft = 14.291666;
  static constexpr double r_max_ft = 5.0 / 6.0;
};

class ProlateSpheroid final : public HullForm {
 public:
  ProlateSpheroid(double length_m, double diameter_m);
  std::string name() const override { return "prolate_spheroid"; }
  double length() const override { return length_; }
  double radius(double x) const override;
  double max_radius() const override { return 0.5 * diameter_; }

 private:
  double length_, diameter_;
};

class TabulatedHull final : public HullForm {
 public:
  /// x strictly increasing from 0 to L, radii >= 0. Throws InputError otherwise.
  TabulatedHull(std::vector<double> x_m, std::vector<double> r_m, std::string source = "");
  std::string name() const override { return "tabulated"; }
  double length() const override { return x_.back(); }
  double radius(double x) const override;

 private:
  std::vector<double> x_, a_, da_;  // a = R^2 and its PCHIP slopes
  std::string source_;
};

class Bb2Hull final : public HullForm {
 public:
  static constexpr double default_length_m = 3.826;
  static constexpr double default_radius_m = 0.2615;
  static constexpr double default_nose_length_m = 0.670663;
  static constexpr double default_tail_length_m = 1.105183;
  static constexpr double default_tail_radius_m = 0.02;
  struct Parameters {
    double length_m = default_length_m;
    double radius_m = default_radius_m;
    double nose_length_m = default_nose_length_m;
    double tail_length_m = default_tail_length_m;  ///< power-law tail, without the cap
    double tail_radius_m = default_tail_radius_m;  ///< radius where the cap starts
    double nose_exponent = 2.0;
    double tail_exponent = 2.0;
  };
  Bb2Hull() : Bb2Hull(Parameters{}) {}
  explicit Bb2Hull(Parameters p);
  std::string name() const override { return "bb2"; }
  double length() const override { return p_.length_m; }
  double radius(double x) const override;
  double max_radius() const override { return p_.radius_m; }
  const Parameters& parameters() const { return p_; }

  /// The casing and sail that enter the displacement match (not meshed in issue 4).
  struct Appendages {
    double casing_height_m = 0.055, casing_width_m = 0.20;
    double sail_le_m = 0.957, sail_chord_m = 0.60, sail_thickness_ratio = 0.20;
    double sail_height_m = 0.305;
  };
  struct Displacement {
    double hull_m3, casing_m3, sail_m3, total_m3;
    double x_cb_m;  ///< LCB of the total from the nose
  };
  Displacement displacement() const;
  Displacement displacement(const Appendages& a) const;

 private:
  Parameters p_;
};

/// Hull form by name: "suboff", "spheroid6" (6:1, L = 1.5 m), "bb2".
std::unique_ptr<HullForm> make_hull(const std::string& name);

}  // namespace freerun
