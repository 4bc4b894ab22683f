#include "rom/sensitivity.hpp"

#include <atomic>
#include <thread>

namespace freerun::rom {

nlohmann::json metric_sensitivity(const Vehicle& v, const CoefficientSet& c, const Manoeuvre& m,
                                  const SimulationSettings& s, const std::vector<std::string>& metrics,
                                  double h, unsigned threads) {
  std::vector<std::size_t> active;
  for (std::size_t i = 0; i < c.entries.size(); ++i)
    if (c.entries[i] && c.entries[i]->value != 0.0) active.push_back(i);
  std::vector<CoefficientSet> sets;
  for (std::size_t i : active)
    for (double sign : {1.0, -1.0}) {
      CoefficientSet k = c;
      k.entries[i]->value *= 1.0 + sign * h;
      sets.push_back(k);
    }
  std::vector<nlohmann::json> out(sets.size());
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < sets.size(); i = next++) {
      const auto r = simulate(v, sets[i], m, s);
      out[i] = r.summary.status == RunStatus::completed ? r.metrics : nlohmann::json();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  nlohmann::json sens = nlohmann::json::object();
  const auto table = hydrodynamic_terms();
  for (const auto& name : metrics) {
    nlohmann::json row = nlohmann::json::object();
    for (std::size_t k = 0; k < active.size(); ++k) {
      const auto &p = out[2 * k], &q = out[2 * k + 1];
      if (!p.is_object() || !q.is_object() || !p.contains(name) || !q.contains(name) || !p[name].is_number() ||
          !q[name].is_number())
        continue;
      const double d = (p[name].get<double>() - q[name].get<double>()) / (2 * h);  // d metric / d ln c
      row[std::string(table[active[k]].name)] = 0.1 * d;
    }
    if (!row.empty()) sens[name] = row;
  }
  return sens;
}

}  // namespace freerun::rom
