#pragma once
// Propeller open-water curves and propulsion forces (physics.md section 5).
//
//   J = V_A / (n D),  T = rho n^2 D^4 K_T(J),  Q = rho n^2 D^5 K_Q(J),
//   eta_0 = J K_T / (2 pi K_Q),  V_A = u_P (1 - w),
//
// n in revolutions per second, u_P the axial velocity at the propeller disk, w the
// Taylor wake fraction. The hull receives the thrust reduced by the thrust deduction,
// (1 - t) T, along the shaft at the propeller position, and the torque reaction
// -s Q about x, s = +1 for a right-handed propeller (clockwise seen from astern).
//
// Curves come from a table (J, K_T, K_Q) interpolated by monotone piecewise-cubic
// Hermite polynomials (Fritsch & Carlson 1980), or, when nothing is measured, from the
// Wageningen B-series polynomials (Oosterveld & van Oossanen 1975, coefficients as
// tabulated by Bernitsas, Ray & Kinley 1981; shared/data/reference.md section 5.2),
// valid for Re(0.75R) = 2e6, optionally with the Reynolds-number correction.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "freerun/kinematics.hpp"

namespace freerun {

/// Open-water characteristics K_T(J), K_Q(J).
class PropellerCurves {
 public:
  virtual ~PropellerCurves() = default;
  virtual double KT(double J) const = 0;
  virtual double KQ(double J) const = 0;
  virtual std::string describe() const = 0;
  double efficiency(double J) const;
  /// The smallest J > 0 at which K_T = 0 (zero thrust), or nullopt.
  std::optional<double> zero_thrust_J() const;
};

/// Monotone piecewise-cubic Hermite interpolation of a table; linear beyond its ends.
class TablePropellerCurves final : public PropellerCurves {
 public:
  TablePropellerCurves(std::vector<double> J, std::vector<double> KT, std::vector<double> KQ,
                       std::string source);
  double KT(double J) const override;
  double KQ(double J) const override;
  std::string describe() const override;
  const std::vector<double>& J() const { return J_; }

 private:
  std::vector<double> J_, KT_, KQ_, dKT_, dKQ_;
  std::string source_;
};

/// Wageningen B-series: blades Z, pitch ratio P/D, expanded area ratio A_E/A_0.
class WageningenBCurves final : public PropellerCurves {
 public:
  WageningenBCurves(int blades, double pitch_ratio, double area_ratio,
                    std::optional<double> reynolds = std::nullopt);
  double KT(double J) const override;
  double KQ(double J) const override;
  std::string describe() const override;

 private:
  int Z_;
  double PD_, AE_;
  std::optional<double> Re_;
  std::array<double, 4> kt_{}, kq_{};  ///< the series folded into cubics in J
};

/// Monotone cubic Hermite slopes (Fritsch-Carlson) for a table.
std::vector<double> pchip_slopes(const std::vector<double>& x, const std::vector<double>& y);
/// Evaluate the monotone cubic Hermite interpolant; linear extrapolation outside.
double pchip_eval(const std::vector<double>& x, const std::vector<double>& y,
                  const std::vector<double>& d, double xi);

struct PropellerForce {
  double J = 0, KT = 0, KQ = 0;
  double thrust = 0;  ///< T, N
  double torque = 0;  ///< Q, N m
  Vec6 wrench_on_hull = Vec6::Zero();  ///< ((1 - t) T along x at the propeller, -s Q), body axes
};

struct Propeller {
  double diameter = 0.0;         ///< D, m
  Vec3 position = Vec3::Zero();  ///< disk centre, body axes, m
  double wake_fraction = 0.0;    ///< w
  double thrust_deduction = 0.0; ///< t
  int rotation_sign = 1;         ///< +1 right-handed, -1 left-handed
  double hub_radius = 0.0;       ///< R_H, m (for the CFD actuator disk)
  double disk_thickness = 0.0;   ///< dx, m (for the CFD actuator disk)
  std::shared_ptr<const PropellerCurves> curves;

  /// Forces at rotational speed n (rev/s) for body velocity nu (rho in kg/m^3).
  PropellerForce force(double n, const Vec6& nu, double rho) const;
  /// Axial inflow at the disk from the body motion, u + (omega x r_P)_x.
  double axial_velocity(const Vec6& nu) const;
};

/// The rotational speed (rev/s) at which the net thrust (1 - t) T balances `resistance`
/// (N, positive) at straight-ahead speed u; nullopt when no n in (0, n_max] can.
std::optional<double> self_propulsion_rps(const Propeller& p, double rho, double u,
                                          double resistance, double n_max = 100.0);

}  // namespace freerun
