#include "freerun/coefficients.hpp"

#include <cmath>

#include "freerun/json_checks.hpp"
#include "freerun/json_input.hpp"
#include "freerun/version.hpp"

namespace freerun {

std::vector<double> CoefficientSet::values() const {
  std::vector<double> v(entries.size(), 0.0);
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (entries[i]) v[i] = entries[i]->value;
  return v;
}

bool CoefficientSet::has(std::string_view name) const {
  auto i = term_index(name);
  return i && entries[*i].has_value();
}

double CoefficientSet::value(std::string_view name) const {
  auto i = term_index(name);
  return (i && entries[*i]) ? entries[*i]->value : 0.0;
}

void CoefficientSet::set(std::string_view name, double value, std::string source) {
  auto i = term_index(name);
  if (!i) throw std::invalid_argument("no hydrodynamic term named " + std::string(name));
  CoefficientEntry e;
  e.value = value;
  e.source = std::move(source);
  entries[*i] = e;
}

std::size_t CoefficientSet::count() const {
  std::size_t n = 0;
  for (const auto& e : entries) n += e.has_value();
  return n;
}

int plane_sign_parity(const HydroTerm& t) {
  int n = 0;
  for (int i = 0; i < t.n_factors; ++i)
    n += (t.factors[i] == Factor::dr || t.factors[i] == Factor::ds);
  return n;
}

CoefficientSet parse_coefficients(const nlohmann::json& j, const std::string& file,
                                  Diagnostics& diag) {
  CoefficientSet c;
  JsonObjectReader r(j, file, "", diag);
  if (!r.valid()) return c;
  const std::string tag = r.string("freerun", "");
  r.require(tag == "coefficients", "freerun", "\"coefficients\" (the file type)", "\"" + tag + "\"");
  c.vehicle = r.string("vehicle", "");
  c.description = r.optional_string("description").value_or("");
  c.reference_length = r.quantity("reference_length", Dimension::length, 1.0);
  const std::string form = r.choice("form", {"prime", "dimensional"});
  const std::string convention = r.choice("plane_sign_convention", {"freerun", "sname"});
  double half_rho = 1.0, L = 1.0;
  if (form == "dimensional") {
    half_rho = 0.5 * r.quantity("density", Dimension::density, 1000.0);
    L = r.quantity("length", Dimension::length, 1.0);
  }
  if (const auto* prov = r.raw("provenance")) c.provenance = *prov;
  auto terms = r.object("terms");
  for (const auto& name : terms.keys()) {
    auto idx = term_index(name);
    const nlohmann::json* raw = terms.raw(name);
    if (!idx) {
      // suggest the nearest term names
      std::string hint;
      for (const auto& t : hydrodynamic_terms())
        if (t.name.size() >= 2 && name.size() >= 2 && t.name[0] == name[0] &&
            (t.name.find(name.substr(1)) != std::string::npos ||
             name.find(std::string(t.name.substr(1))) != std::string::npos))
          hint += (hint.empty() ? "" : ", ") + std::string(t.name);
      terms.error(name, "a term of the hydrodynamic term table" +
                            (hint.empty() ? std::string() : " (close: " + hint + ")"),
                  "unknown term '" + name + "'");
      continue;
    }
    const HydroTerm& t = hydrodynamic_terms()[*idx];
    const double scale =
        (form == "dimensional" ? 1.0 / (half_rho * std::pow(L, t.L_power)) : 1.0) *
        ((convention == "sname" && plane_sign_parity(t) % 2 == 1) ? -1.0 : 1.0);
    CoefficientEntry e;
    if (raw->is_number()) {
      e.value = raw->get<double>() * scale;
    } else {
      JsonObjectReader tr(*raw, file, terms.path_of(name), diag);
      if (!tr.valid()) continue;
      e.value = tr.number("value") * scale;
      if (auto se = tr.raw("std_error"); se && !se->is_null()) {
        if (se->is_number()) {
          // a negative standard error is refused (key table), the sign of `scale` is not the file's
          if (check_key_domain(tr, "std_error", se->get<double>()))
            e.std_error = std::abs(se->get<double>() * scale);
        }
        else tr.error("std_error", "a number or null", json_excerpt(*se));
      }
      e.source = tr.optional_string("source").value_or("");
      if (auto rec = tr.raw("records"); rec && rec->is_array())
        for (const auto& x : *rec)
          if (x.is_string()) e.records.push_back(x.get<std::string>());
      tr.finish();
    }
    if (!std::isfinite(e.value)) {
      terms.error(name, "a finite value", "non-finite");
      continue;
    }
    c.entries[*idx] = e;
  }
  r.finish();
  return c;
}

CoefficientSet load_coefficients(const std::string& path) {
  return load_checked(path, parse_coefficients);
}

nlohmann::json to_json(const CoefficientSet& c) {
  nlohmann::json j;
  j["freerun"] = "coefficients";
  j["vehicle"] = c.vehicle;
  if (!c.description.empty()) j["description"] = c.description;
  j["reference_length_m"] = c.reference_length;
  j["form"] = "prime";
  j["plane_sign_convention"] = "freerun";
  j["note"] =
      "Gertler & Hagen (1967) prime system: forces / (rho/2 L^2 U^2), moments / (rho/2 L^3 "
      "U^2); each term's regressor and power of L are in freerun's term table "
      "(include/freerun/hydrodynamic_terms.hpp).";
  if (!c.provenance.is_null()) j["provenance"] = c.provenance;
  nlohmann::json terms = nlohmann::json::object();
  const auto table = hydrodynamic_terms();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (!c.entries[i]) continue;
    const auto& e = *c.entries[i];
    nlohmann::json t;
    t["value"] = e.value;
    t["std_error"] = e.std_error ? nlohmann::json(*e.std_error) : nlohmann::json(nullptr);
    t["source"] = e.source;
    if (!e.records.empty()) t["records"] = e.records;
    terms[std::string(table[i].name)] = t;
  }
  j["terms"] = terms;
  return j;
}

}  // namespace freerun
