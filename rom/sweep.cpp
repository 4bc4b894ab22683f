#include "rom/sweep.hpp"

#include <atomic>
#include <thread>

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
  d.vehicle_file = resolve_relative(path, r.string("vehicle", ""));
  if (auto c = r.optional_string("coefficients")) d.coefficients_file = resolve_relative(path, *c);
  d.manoeuvre_file = resolve_relative(path, r.string("manoeuvre", ""));
  auto p = r.object("parameters");
  for (const auto& key : p.keys()) {
    SweepParameter sp;
    sp.pointer = key;
    sp.values = p.number_array(key);
    p.require(!sp.values.empty(), key, "a non-empty array of values", "[]");
    d.parameters.push_back(sp);
  }
  p.require(!d.parameters.empty(), "", "at least one parameter", "none");
  r.finish();
  diag.throw_if_any();
  d.base_manoeuvre = load_json_file(d.manoeuvre_file);
  for (const auto& sp : d.parameters) {
    nlohmann::json::json_pointer ptr;
    try {
      ptr = nlohmann::json::json_pointer(sp.pointer);
    } catch (const std::exception&) {
      throw InputError(path, "/parameters/" + sp.pointer, "a JSON pointer such as /turning_circle/rudder_deg",
                       "'" + sp.pointer + "'");
    }
    if (!d.base_manoeuvre.contains(ptr))
      throw InputError(path, "/parameters/" + sp.pointer,
                       "a key that exists in " + d.manoeuvre_file, "no such key there");
  }
  return d;
}

std::vector<Manoeuvre> sweep_cases(const SweepDefinition& d, std::vector<std::vector<double>>* values) {
  std::vector<Manoeuvre> out;
  std::vector<std::size_t> idx(d.parameters.size(), 0);
  Diagnostics diag;
  while (true) {
    nlohmann::json m = d.base_manoeuvre;
    std::vector<double> vals;
    std::string suffix;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const double v = d.parameters[k].values[idx[k]];
      m[nlohmann::json::json_pointer(d.parameters[k].pointer)] = v;
      vals.push_back(v);
      suffix += "_" + format_number(v);
    }
    m["name"] = m.value("name", std::string("case")) + suffix;
    out.push_back(parse_manoeuvre(m, d.manoeuvre_file + " (sweep case" + suffix + ")", diag));
    if (values) values->push_back(vals);
    std::size_t k = 0;
    while (k < idx.size() && ++idx[k] == d.parameters[k].values.size()) idx[k++] = 0;
    if (k == idx.size()) break;
  }
  diag.throw_if_any();
  return out;
}

std::vector<SimulationResult> run_parallel(const Vehicle& v, const CoefficientSet& c,
                                           const std::vector<Manoeuvre>& cases,
                                           const SimulationSettings& s, unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(1, cases.size())));
  std::vector<SimulationResult> results(cases.size());
  std::vector<std::exception_ptr> errors(cases.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < cases.size(); i = next++) {
      try {
        results[i] = simulate(v, c, cases[i], s);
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

}  // namespace freerun::rom
