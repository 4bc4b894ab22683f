// The term table is dimensionally consistent, names are unique, and evaluating a term on
// prime variables gives exactly the prime force of the dimensional evaluation.
#include "freerun/hydrodynamic_terms.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace freerun;

namespace {
// (velocity degree, extra powers of L) of a factor
std::pair<int, int> dims(Factor f) {
  switch (f) {
    case Factor::u: case Factor::v: case Factor::w: case Factor::abs_u: case Factor::abs_v:
    case Factor::abs_w: case Factor::Vvw: return {1, 0};
    case Factor::p: case Factor::q: case Factor::r: case Factor::abs_p: case Factor::abs_q:
    case Factor::abs_r: return {1, 1};
    case Factor::udot: case Factor::vdot: case Factor::wdot: return {2, 1};
    case Factor::pdot: case Factor::qdot: case Factor::rdot: return {2, 2};
    default: return {0, 0};
  }
}
}  // namespace

TEST(HydrodynamicTerms, EveryTermIsDimensionallyConsistentAndUnique) {
  std::set<std::string_view> names;
  for (const auto& t : hydrodynamic_terms()) {
    EXPECT_TRUE(names.insert(t.name).second) << "duplicate " << t.name;
    EXPECT_EQ(t.name.substr(0, 1), axis_names[static_cast<int>(t.axis)]) << t.name;
    int degree = 0, extra_L = 0;
    for (int i = 0; i < t.n_factors; ++i) {
      degree += dims(t.factors[i]).first;
      extra_L += dims(t.factors[i]).second;
    }
    EXPECT_EQ(degree, 2) << t.name << " must be quadratic in velocity (" << t.regressor_text() << ")";
    EXPECT_EQ(t.L_power, 2 + extra_L + (is_moment(t.axis) ? 1 : 0)) << t.name;
    if (t.acceleration() >= 0) EXPECT_EQ(t.n_factors, 1) << t.name;
  }
  EXPECT_GE(names.size(), 120u);
  EXPECT_TRUE(term_index("Nr").has_value());
  EXPECT_FALSE(term_index("Nrr").has_value());
}

TEST(HydrodynamicTerms, PrimeEvaluationEqualsNondimensionalisedDimensionalEvaluation) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> c(-0.1, 0.1), x(-1, 1);
  std::vector<double> coeff(term_count());
  for (auto& k : coeff) k = c(rng);
  const double rho = 1025, L = 3.7, U_nom = 2.0;
  for (int trial = 0; trial < 20; ++trial) {
    MotionVariables<double> d;
    d.u = U_nom * (1 + 0.2 * x(rng)), d.v = 0.3 * x(rng), d.w = 0.3 * x(rng);
    d.p = 0.2 * x(rng), d.q = 0.1 * x(rng), d.r = 0.1 * x(rng);
    d.udot = 0.1 * x(rng), d.vdot = 0.1 * x(rng), d.wdot = 0.1 * x(rng);
    d.pdot = 0.05 * x(rng), d.qdot = 0.05 * x(rng), d.rdot = 0.05 * x(rng);
    d.dr = 0.3 * x(rng), d.ds = 0.3 * x(rng), d.db = 0.1 * x(rng), d.eta = 1 + 0.2 * x(rng);
    const double U = std::sqrt(d.u * d.u + d.v * d.v + d.w * d.w);
    MotionVariables<double> pr = d;
    pr.u = d.u / U, pr.v = d.v / U, pr.w = d.w / U;
    pr.p = d.p * L / U, pr.q = d.q * L / U, pr.r = d.r * L / U;
    pr.udot = d.udot * L / (U * U), pr.vdot = d.vdot * L / (U * U), pr.wdot = d.wdot * L / (U * U);
    pr.pdot = d.pdot * L * L / (U * U), pr.qdot = d.qdot * L * L / (U * U), pr.rdot = d.rdot * L * L / (U * U);
    const auto dim = term_wrench(coeff.data(), d, 0.5 * rho, L);
    const auto prime = term_wrench(coeff.data(), pr);
    for (int a = 0; a < 6; ++a) {
      const double scale = 0.5 * rho * L * L * U * U * (a >= 3 ? L : 1.0);
      EXPECT_NEAR(dim[a] / scale, prime[a], 1e-12 * (1 + std::abs(prime[a])));
    }
  }
}
