#pragma once
// The reduced-order hydrodynamic force: the sum over the term table of coefficient x
// regressor (hydrodynamic_terms.hpp), split as the seed's standard equations are written:
//
//   tau_hydro = -M_A nu_dot + f(nu, delta, eta),
//
// where M_A collects the pure acceleration terms (M_A(i, j) = -(rho/2) L^k c for the term
// of axis i in acceleration j) and f every other term. The rigid-body equations move M_A
// to the left-hand side: (M_RB + M_A) nu_dot = f + tau_hydrostatic + tau_propulsion - c_RB.
//
// The model is const: coefficients are fixed at construction; for speed the terms with a
// non-zero coefficient are compiled into a flat list with their dimensional scale.
#include <vector>

#include "freerun/coefficients.hpp"
#include "freerun/kinematics.hpp"

namespace freerun::rom {

class CoefficientForceModel {
 public:
  CoefficientForceModel(const CoefficientSet& c, double density, double reference_length);

  /// Added-mass matrix M_A (6x6) in SI.
  const Mat6& added_mass() const { return added_mass_; }
  /// f(nu, delta, eta) in SI: every term except the pure acceleration terms.
  Vec6 velocity_wrench(const MotionVariables<double>& m) const;
  /// The full hydrodynamic wrench including -M_A nu_dot (for captive records).
  Vec6 wrench(const MotionVariables<double>& m) const;
  /// Straight-ahead resistance -X at speed u (N).
  double resistance(double u) const;

  double density() const { return rho_; }
  double reference_length() const { return L_; }
  std::size_t active_terms() const { return terms_.size(); }

 private:
  struct Compiled {
    std::uint8_t axis;
    std::uint8_t n;
    std::array<std::uint8_t, 5> f;
    double scale;  ///< c (rho/2) L^k
  };
  std::vector<Compiled> terms_;
  Mat6 added_mass_ = Mat6::Zero();
  double rho_, L_;
};

}  // namespace freerun::rom
