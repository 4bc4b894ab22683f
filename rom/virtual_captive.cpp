#include "rom/virtual_captive.hpp"

#include <cmath>
#include <random>

#include "freerun/json_input.hpp"
#include "freerun/version.hpp"
#include "rom/coefficient_force_model.hpp"

namespace freerun::rom {

bool CaptiveNoise::IsValid(std::string* error) const {
  if (!(fraction >= 0.0) || !std::isfinite(fraction)) {
    if (error) *error = "the noise fraction must be a finite number >= 0";
    return false;
  }
  return true;
}

nlohmann::json to_json(const CaptiveNoise& n) {
  nlohmann::json j;
  j["fraction"] = n.fraction;
  j["reference"] = n.reference == CaptiveNoise::Reference::programme ? "programme" : "record";
  j["seed"] = n.seed;
  j["definition"] =
      n.fraction == 0.0
          ? "none"
          : (n.reference == CaptiveNoise::Reference::programme
                 ? "Gaussian, independent per sample and channel, sigma_a = fraction x RMS of the "
                   "true channel a over every sample of every record of the programme (std::mt19937_64)"
                 : "Gaussian, independent per sample and channel, sigma_ka = fraction x RMS of the "
                   "true channel a over record k (std::mt19937_64)");
  return j;
}

std::vector<identification::CaptiveRecord> run_virtual_captive(
    const identification::CaptiveProgramme& prog, const CoefficientSet& coefficients,
    const CaptiveNoise& noise, const std::string& coefficients_file) {
  using namespace identification;
  std::string err;
  if (!noise.IsValid(&err)) throw InputError("", "--noise", "a valid noise setting", err);
  if (std::abs(coefficients.reference_length - prog.reference_length) > 1e-9 * prog.reference_length)
    throw InputError(coefficients_file.empty() ? "coefficients" : coefficients_file, "/reference_length_m",
                     "the reference length of the programme " + prog.file + " (" +
                         format_number(prog.reference_length) + " m)",
                     format_number(coefficients.reference_length) + " m");
  const CoefficientForceModel model(coefficients, prog.density, prog.reference_length);
  nlohmann::json producer;
  producer["name"] = "freerun captive --model rom";
  producer["model"] = "coefficient force model (term table), hydrodynamic wrench f(nu, delta, eta) - M_A nu_dot";
  producer["coefficients"] = coefficients_file;
  producer["noise"] = to_json(noise);
  producer["version"] = version();

  std::vector<CaptiveRecord> records;
  records.reserve(prog.runs.size());
  for (const auto& run : prog.runs) {
    CaptiveRecord r = record_for(prog, run);
    r.producer = producer;
    const std::size_t n = run.sample_count();
    r.samples.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      auto& s = r.samples[i];
      s.t = run.sample_time(i);
      const PrescribedMotion m = prescribed_motion(run, s.t);
      s.nu = m.nu;
      s.nu_dot = m.nu_dot;
      s.delta_r = m.delta_r;
      s.delta_s = m.delta_s;
      s.delta_b = m.delta_b;
      s.eta = m.eta;
      s.tau = model.wrench(motion_variables(m));
    }
    records.push_back(std::move(r));
  }
  if (noise.fraction == 0.0) return records;

  // noise levels, then the noise itself in record, sample, channel order
  std::vector<std::array<double, 6>> sigma(records.size());
  std::array<double, 6> sum2{};
  std::size_t total = 0;
  for (std::size_t k = 0; k < records.size(); ++k) {
    std::array<double, 6> s2{};
    for (const auto& s : records[k].samples)
      for (int a = 0; a < 6; ++a) s2[a] += s.tau(a) * s.tau(a);
    const double n = static_cast<double>(std::max<std::size_t>(1, records[k].samples.size()));
    for (int a = 0; a < 6; ++a) {
      sigma[k][a] = noise.fraction * std::sqrt(s2[a] / n);
      sum2[a] += s2[a];
    }
    total += records[k].samples.size();
  }
  if (noise.reference == CaptiveNoise::Reference::programme)
    for (auto& s : sigma)
      for (int a = 0; a < 6; ++a) s[a] = noise.fraction * std::sqrt(sum2[a] / static_cast<double>(std::max<std::size_t>(1, total)));
  std::mt19937_64 rng(noise.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (std::size_t k = 0; k < records.size(); ++k)
    for (auto& s : records[k].samples)
      for (int a = 0; a < 6; ++a) s.tau(a) += sigma[k][a] * gauss(rng);
  return records;
}

}  // namespace freerun::rom
