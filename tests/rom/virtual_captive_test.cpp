// Virtual captive runs on the fast model: the record holds the hydrodynamic wrench of the
// term table (with -M_A nu_dot), the noise has the stated level and is reproducible.
#include "rom/virtual_captive.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "freerun/json_input.hpp"

namespace freerun::rom {
namespace {

using identification::CaptiveProgramme;
using identification::TestType;

std::string source(const std::string& rel) { return std::string(FREERUN_SOURCE_DIR) + "/" + rel; }

const CoefficientSet& truth() {
  static const CoefficientSet c = load_coefficients(source("cases/bb2/coefficients-provisional.json"));
  return c;
}

CaptiveProgramme programme(double rate) {
  nlohmann::json j = load_json_file(source("cases/bb2/programme-standard.json"));
  j["sample_rate_Hz"] = rate;
  Diagnostics d;
  auto p = identification::parse_programme(j, "programme-standard.json", d);
  d.throw_if_any();
  return p;
}

TEST(VirtualCaptive, PureSwayRecordHoldsTheHydrodynamicForceWithAddedMass) {
  const auto prog = programme(10.0);
  const auto records = run_virtual_captive(prog, truth());
  const double rho = 1000.0, L = 3.826, U = 1.19, h = 0.5 * rho;
  const auto& c = truth();
  for (const auto& r : records) {
    if (r.run.type != TestType::pmm_pure_sway) continue;
    for (const auto& s : r.samples) {
      // G&H: Y = (rho/2) L^2 (Y'v u v + Y'v|v| v |v|) + (rho/2) L^3 Y'vdot v_dot, N likewise
      const double v = s.nu(1), vd = s.nu_dot(1);
      const double Y = h * L * L * (c.value("Yv") * U * v + c.value("Yvabsv") * v * std::abs(v)) +
                       h * L * L * L * c.value("Yvdot") * vd;
      const double N = h * L * L * L * (c.value("Nv") * U * v + c.value("Nvabsv") * v * std::abs(v));
      const double K = h * L * L * L * c.value("Kv") * U * v;
      const double X = h * L * L * (c.value("Xuabsu") * U * U);
      EXPECT_NEAR(s.tau(1), Y, 1e-12 * std::abs(Y) + 1e-12);
      EXPECT_NEAR(s.tau(5), N, 1e-12 * std::abs(N) + 1e-12);
      EXPECT_NEAR(s.tau(3), K, 1e-12 * std::abs(K) + 1e-12);
      EXPECT_NEAR(s.tau(0), X, 1e-12 * std::abs(X));
      EXPECT_EQ(s.tau(2), 0.0);
    }
    // the added-mass force is there: at the crossing of zero velocity (t = T/4) Y is all inertia
    const std::size_t per_cycle = r.samples.size() / static_cast<std::size_t>(r.run.cycles);
    if (per_cycle % 4) continue;
    const auto& q = r.samples[per_cycle / 4];
    EXPECT_NEAR(q.t, r.run.period() / 4, 1e-12);
    EXPECT_NEAR(q.tau(1), h * L * L * L * c.value("Yvdot") * q.nu_dot(1), 1e-9 * std::abs(q.tau(1)));
  }
}

TEST(VirtualCaptive, NoiseHasTheStatedLevelAndIsReproducible) {
  const auto prog = programme(10.0);
  const auto clean = run_virtual_captive(prog, truth());
  CaptiveNoise n;
  n.fraction = 0.02;
  n.seed = 42;
  const auto a = run_virtual_captive(prog, truth(), n);
  const auto b = run_virtual_captive(prog, truth(), n);
  n.seed = 43;
  const auto c = run_virtual_captive(prog, truth(), n);
  std::array<double, 6> rms2{}, noise2{};
  std::size_t count = 0;
  bool same = true, differ = false;
  for (std::size_t k = 0; k < clean.size(); ++k)
    for (std::size_t i = 0; i < clean[k].samples.size(); ++i, ++count)
      for (int x = 0; x < 6; ++x) {
        const double t = clean[k].samples[i].tau(x), e = a[k].samples[i].tau(x) - t;
        rms2[x] += t * t;
        noise2[x] += e * e;
        same = same && a[k].samples[i].tau(x) == b[k].samples[i].tau(x);
        differ = differ || a[k].samples[i].tau(x) != c[k].samples[i].tau(x);
      }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differ);
  for (int x = 0; x < 6; ++x) {
    // sigma_a = 2 % of the channel's RMS over the programme; ~12000 samples: 1.3 % sampling error
    const double ratio = std::sqrt(noise2[x] / count) / (0.02 * std::sqrt(rms2[x] / count));
    EXPECT_NEAR(ratio, 1.0, 0.05) << x;
  }
  EXPECT_NE(a.front().producer["noise"]["definition"].get<std::string>().find("RMS of the true channel"),
            std::string::npos);
}

TEST(VirtualCaptive, CoefficientsOfAnotherReferenceLengthAreRejected) {
  CoefficientSet c = truth();
  c.reference_length = 4.356;
  EXPECT_THROW(run_virtual_captive(programme(5.0), c, {}, "x.json"), InputError);
  CaptiveNoise n;
  n.fraction = -1;
  EXPECT_THROW(run_virtual_captive(programme(5.0), truth(), n), InputError);
}

}  // namespace
}  // namespace freerun::rom
