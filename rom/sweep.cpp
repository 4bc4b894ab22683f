#include "rom/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <functional>
#include <thread>

#include "freerun/input_files.hpp"
#include "freerun/json_input.hpp"

namespace freerun::rom {

SweepDefinition load_sweep(const std::string& path) {
  const auto j = load_json_file(path);
  Diagnostics diag;
  SweepDefinition d;
  d.file = path;
  JsonObjectReader r(j, path, "", diag);
  const std::string tag = r.string("freerun", "");
  r.require(tag == "sweep", "freerun", "\"sweep\" (the file type)", "\"" + tag + "\"");
  const std::string vehicle_rel = r.string("vehicle", "");
  d.vehicle_file = resolve_relative(path, vehicle_rel);
  const bool vehicle_ok = check_file_reference(r, "vehicle", d.vehicle_file, vehicle_rel, "a readable vehicle file");
  if (auto c = r.optional_string("coefficients")) {
    d.coefficients_file = resolve_relative(path, *c);
    check_file_reference(r, "coefficients", d.coefficients_file, *c, "a readable coefficient file");
  }
  const std::string manoeuvre_rel = r.string("manoeuvre", "");
  d.manoeuvre_file = resolve_relative(path, manoeuvre_rel);
  const bool manoeuvre_ok =
      check_file_reference(r, "manoeuvre", d.manoeuvre_file, manoeuvre_rel, "a readable manoeuvre file");
  (void)vehicle_ok, (void)manoeuvre_ok;
  auto p = r.object("parameters");
  for (const auto& key : p.keys()) {
    SweepParameter sp;
    sp.key = key;
    sp.vehicle = key.rfind("vehicle:", 0) == 0;
    sp.pointer = sp.vehicle ? key.substr(8) : key;
    sp.values = p.number_array(key);
    p.require(!sp.values.empty(), key, "a non-empty array of values", "[]");
    d.parameters.push_back(sp);
  }
  p.require(!d.parameters.empty(), "", "at least one parameter", "none");
  r.finish();
  diag.throw_if_any();
  d.base_manoeuvre = load_json_file(d.manoeuvre_file);
  d.base_vehicle = load_json_file(d.vehicle_file);
  for (const auto& sp : d.parameters) {
    nlohmann::json::json_pointer ptr;
    try {
      ptr = nlohmann::json::json_pointer(sp.pointer);
    } catch (const std::exception&) {
      diag.add(path, "/parameters/" + sp.key,
               "a JSON pointer such as /turning_circle/rudder_deg or vehicle:/autopilot/Pz_degpm",
               "'" + sp.key + "'");
      continue;
    }
    const auto& base = sp.vehicle ? d.base_vehicle : d.base_manoeuvre;
    if (!base.contains(ptr))
      diag.add(path, "/parameters/" + sp.key,
               "a key that exists in " + (sp.vehicle ? d.vehicle_file : d.manoeuvre_file),
               "no such key there");
  }
  diag.throw_if_any();
  return d;
}

std::vector<SweepCase> sweep_cases(const SweepDefinition& d) {
  std::vector<SweepCase> out;
  std::vector<std::size_t> idx(d.parameters.size(), 0);
  Diagnostics diag;
  while (true) {
    nlohmann::json m = d.base_manoeuvre, v = d.base_vehicle;
    SweepCase c;
    std::string suffix;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const auto& p = d.parameters[k];
      const double x = p.values[idx[k]];
      (p.vehicle ? v : m)[nlohmann::json::json_pointer(p.pointer)] = x;
      c.values.push_back(x);
      suffix += "_" + format_number(x);
    }
    m["name"] = m.value("name", std::string("case")) + suffix;
    const std::string where = " (sweep case" + suffix + ")";
    Diagnostics here;
    c.vehicle = parse_vehicle(v, d.vehicle_file, here);
    c.manoeuvre = parse_manoeuvre(m, d.manoeuvre_file + where, here);
    if (here.empty()) check_manoeuvre_against_vehicle(c.manoeuvre, c.vehicle, here);
    // a problem with a swept value is the sweep's: it names the sweep file and its key
    for (Diagnostic e : here.items()) {
      for (std::size_t k = 0; k < idx.size(); ++k) {
        const auto& p = d.parameters[k];
        const std::string& base_file = p.vehicle ? d.vehicle_file : d.manoeuvre_file;
        const bool same_file = e.file == base_file || e.file.rfind(d.manoeuvre_file + " (", 0) == 0;
        if (!same_file || (e.path != p.pointer && e.path.rfind(p.pointer + "/", 0) != 0)) continue;
        e.expected += " (the value for " + p.pointer + " of " + base_file + ")";
        e.file = d.file;
        e.path = "/parameters/" + p.key + "/" + std::to_string(idx[k]);
        break;
      }
      const auto& seen = diag.items();
      if (std::none_of(seen.begin(), seen.end(), [&](const Diagnostic& x) { return x.message() == e.message(); }))
        diag.add(e);
    }
    out.push_back(std::move(c));
    std::size_t k = 0;
    while (k < idx.size() && ++idx[k] == d.parameters[k].values.size()) idx[k++] = 0;
    if (k == idx.size()) break;
  }
  diag.throw_if_any();
  return out;
}

namespace {
std::vector<SimulationResult> parallel(std::size_t n, unsigned threads,
                                       const std::function<SimulationResult(std::size_t)>& run) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(1, n)));
  std::vector<SimulationResult> results(n);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        results[i] = run(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  return results;
}
}  // namespace

std::vector<SimulationResult> run_parallel(const Vehicle& v, const CoefficientSet& c,
                                           const std::vector<Manoeuvre>& cases,
                                           const SimulationSettings& s, unsigned threads) {
  return parallel(cases.size(), threads, [&](std::size_t i) { return simulate(v, c, cases[i], s); });
}

std::vector<SimulationResult> run_parallel(const std::vector<SweepCase>& cases, const CoefficientSet& c,
                                           const SimulationSettings& s, unsigned threads) {
  return parallel(cases.size(), threads,
                  [&](std::size_t i) { return simulate(cases[i].vehicle, c, cases[i].manoeuvre, s); });
}

}  // namespace freerun::rom
