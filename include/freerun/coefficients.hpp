#pragma once
// A hydrodynamic coefficient set: values of the terms of hydrodynamic_terms.hpp, keyed
// by term name, each with its standard error and where it came from (DESIGN.md
// "Formats"). Values are held in the Gertler & Hagen prime system on the reference
// length of the file. A file may instead give dimensional SI values (Prestero's
// convention, "form": "dimensional", with density_kgpm3 and length_m): each is divided by
// (rho/2) L^k on load. A file in the SNAME plane-sign convention ("plane_sign_convention":
// "sname") has the sign of every term odd in delta_r or delta_s changed on load, so that
// inside freerun all sets use freerun's convention (control_planes.hpp).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "freerun/hydrodynamic_terms.hpp"
#include "freerun/input_error.hpp"

namespace freerun {

struct CoefficientEntry {
  double value = 0.0;                ///< prime value
  std::optional<double> std_error;   ///< prime standard error
  std::string source;                ///< citation, method or "fit"
  std::vector<std::string> records;  ///< captive records it was fitted from
};

struct CoefficientSet {
  std::string vehicle;
  std::string description;
  double reference_length = 0.0;     ///< m, the L of the prime system
  std::vector<std::optional<CoefficientEntry>> entries;  ///< indexed like hydrodynamic_terms()
  nlohmann::json provenance;         ///< free-form: fit report summary, file, version

  CoefficientSet() : entries(term_count()) {}
  /// Values indexed like hydrodynamic_terms(); absent terms are zero.
  std::vector<double> values() const;
  bool has(std::string_view name) const;
  double value(std::string_view name) const;  ///< 0 if absent
  void set(std::string_view name, double value, std::string source = "");
  std::size_t count() const;
};

CoefficientSet load_coefficients(const std::string& path);
CoefficientSet parse_coefficients(const nlohmann::json& j, const std::string& file,
                                  Diagnostics& diag);
/// Prime values as a coefficient file (form "prime", freerun sign convention).
nlohmann::json to_json(const CoefficientSet& c);

/// Number of delta_r and delta_s factors of a term (odd -> sign flips between conventions).
int plane_sign_parity(const HydroTerm& t);

}  // namespace freerun
