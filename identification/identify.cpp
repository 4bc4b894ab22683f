#include "identification/identify.hpp"

#include <filesystem>

#include "freerun/json_input.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/vehicle.hpp"
#include "identification/captive_record.hpp"
#include "identification/fit_report.hpp"
#include "identification/term_selection.hpp"

namespace freerun::identification {
namespace fs = std::filesystem;

IdentifyOutcome identify(const IdentifyRequest& o) {
  const Vehicle v = load_vehicle(o.vehicle);
  std::vector<CaptiveRecord> records;
  Diagnostics diag;
  std::vector<Diagnostic> skipped;
  auto bad = [&](const Diagnostic& d) {
    if (o.skip_bad_records) skipped.push_back(d);
    else diag.add(d);
  };
  const RecordPaths found = find_record_paths(o.records);
  for (const auto& d : found.problems) bad(d);
  for (const auto& p : found.paths) {
    try {
      CaptiveRecord r = read_record(p);
      check_record_against_vehicle(r, v, diag);
      records.push_back(std::move(r));
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) bad(d);
    }
  }
  if (records.empty() && !skipped.empty())
    diag.add(o.records.front(), "", "at least one readable captive record (" + std::to_string(skipped.size()) +
                                        " problems skipped)", "none");
  std::optional<CoefficientSet> base;
  if (!o.base.empty()) {
    try {
      base = load_coefficients(o.base);
      base->provenance["file"] = o.base;
      if (std::abs(base->reference_length - v.reference_length) > 1e-9 * v.reference_length)
        diag.add(o.base, "/reference_length_m",
                 "the reference length of " + v.file + " (" + format_number(v.reference_length) + " m)",
                 format_number(base->reference_length) + " m");
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) diag.add(d);
    }
  }
  diag.throw_if_any();

  IdentifyOutcome out;
  out.skipped = skipped;
  out.records = records.size();
  out.vehicle_name = v.name;
  FitOptions fo;
  fo.add_terms = o.add;
  fo.drop_terms = o.drop;
  fo.loss = o.loss;
  fo.loss_scale = o.loss_scale;
  fo.reweight_passes = o.reweight_passes;
  fo.planes = plane_set(v.planes);
  fo.base = base ? &*base : nullptr;
  out.fit = fit_coefficients(records, fo);
  nlohmann::json numerical;
  if (o.numerical_uncertainty > 0) {
    NumericalUncertainty nu;
    nu.relative = o.numerical_uncertainty;
    nu.refits = o.numerical_refits;
    numerical = add_numerical_uncertainty(out.fit, records, fo, nu);
  }

  HarmonicRoute harmonic;
  if (out.fit.ok() && o.harmonic) {
    harmonic = harmonic_route(records);
    out.comparison = compare_routes(harmonic, out.fit);
  }
  if (!o.report.empty()) {
    out.svg = out.fit.ok() ? fs::path(o.report).replace_extension(".svg").string() : "";
    ReportInputs in;
    in.records = &records;
    in.fit = &out.fit;
    in.harmonic = out.fit.ok() && o.harmonic ? &harmonic : nullptr;
    in.comparison = out.fit.ok() && o.harmonic ? &out.comparison : nullptr;
    in.vehicle_file = o.vehicle;
    in.coefficients_file = out.fit.ok() ? o.out : "";
    in.svg_file = out.fit.ok() ? fs::path(out.svg).filename().string() : "";
    in.command = o.command;
    write_text_atomic(o.report, fit_report_markdown(in));
    if (out.fit.ok()) write_text_atomic(out.svg, residual_plot_svg(out.fit, records));
  }
  if (!out.fit.ok()) return out;
  CoefficientSet c = fitted_coefficients(out.fit, records, fo);
  if (!out.comparison.empty()) {
    nlohmann::json h = nlohmann::json::array();
    for (const auto& x : out.comparison)
      h.push_back({{"quantity", x.label}, {"harmonic", x.harmonic}, {"harmonic_std_error", x.harmonic_se},
                   {"time_domain", x.time_domain}, {"time_domain_std_error", x.time_domain_se},
                   {"agree", x.agree}});
    c.provenance["harmonic_route"] = h;
  }
  if (!o.report.empty()) c.provenance["report"] = o.report;
  if (!numerical.is_null()) c.provenance["numerical_uncertainty"] = numerical;
  for (const auto& d : skipped) c.provenance["skipped_records"].push_back(d.message());
  write_json_atomic(o.out, to_json(c));
  out.coefficients = c;
  return out;
}

}  // namespace freerun::identification
