// `freerun pipeline CASE`: the chain from captive runs to fitted coefficients to fast
// predictions (and CFD free runs) to the comparison report, one stage at a time, each
// skipped when it is up to date (freerun/stages.hpp). This file only wires the stages to
// the libraries:
//   captive        engine rom: rom/virtual_captive; cfd: cfd::prepare_native_captive +
//                  run_captive_programme (the path of `freerun cfd captive --engine native`,
//                  whose per-run keys skip finished runs and resume interrupted ones, so the
//                  campaign directory is kept); openfoam: cfd::openfoam::run_captive_campaign
//   identify       identification::identify
//   fast-<m>, montecarlo-<m>   rom::simulate, rom::monte_carlo
//   cfd-<m>        cfd::run_cfd_free_run (the path of `freerun cfd simulate`), restarted from
//                  its checkpoint in a directory marked with the stage key (resume_dir)
//   refine         rom::refine_coefficients: the captive fit as prior, fitted to the CFD free
//                  runs that "refine"/"fit_to" names (output error through the fast model)
//   refined-<m>    rom::simulate with the refined set, for every manoeuvre (fitted or held out)
//   compare-<m>    write_report with the fast model (captive fit, and refined), the CFD free
//                  run and the reference
// The selected level is read and checked completely (its files, their keys, the settings
// against the programme and vehicle, the coefficient files the stages read, the term names)
// before anything is written; the other levels only when run, and all of them by `check`.
// The work directory is written in place (freerun/output_dir.hpp): locked against a second
// writer and marked unfinished until every stage has run, so that readers refuse a
// pipeline that was interrupted while a rerun skips the stages done and resumes the others.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <cstdio>

#include "app/commands.hpp"
#include "freerun/coefficients.hpp"
#include "freerun/json_input.hpp"
#include "freerun/hydrodynamic_terms.hpp"
#include "freerun/input_files.hpp"
#include "freerun/manoeuvre.hpp"
#include "freerun/output_dir.hpp"
#include "freerun/metrics.hpp"
#include "freerun/report.hpp"
#include "freerun/stage_progress.hpp"
#include "freerun/stages.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/vehicle.hpp"
#include "freerun/version.hpp"
#include "identification/captive_programme.hpp"
#include "identification/captive_record.hpp"
#include "identification/identify.hpp"
#include "rom/monte_carlo.hpp"
#include "rom/output_error_fit.hpp"
#include "rom/simulator.hpp"
#include "rom/virtual_captive.hpp"

#ifdef FREERUN_HAVE_CFD
#include "cfd/drivers/captive_options.hpp"
#include "cfd/drivers/captive_runner.hpp"
#include "cfd/drivers/free_run.hpp"
#endif
#ifdef FREERUN_HAVE_OPENFOAM
#include "cfd/openfoam/foam_case.hpp"
#include "cfd/openfoam/foam_environment.hpp"
#include "cfd/openfoam/openfoam_captive.hpp"
#endif

namespace freerun::cli {
namespace {
namespace fs = std::filesystem;

/// The CFD side of a captive stage (engine "cfd" or "openfoam").
struct CfdCaptiveLevel {
  std::string settings;        ///< cfd: "cfd_captive" file (required); openfoam: "openfoam_settings" ("" defaults)
  std::string mesh;            ///< body-of-revolution spec ("" the settings case's mesh / cfd-mesh.json beside the vehicle)
  std::string mesh_level;      ///< coarse | medium | fine
  int cells_theta = 24;        ///< sectors of a full revolution made from a wedge spec (medium level)
  int threads_per_run = 1;     ///< cfd: OpenMP threads of each run
  int parallel_runs = 1;       ///< cfd: runs side by side
  int ranks_per_run = 1;       ///< openfoam: mpirun -np
};

/// CFD free runs of a level (free_runs engine "cfd").
struct CfdFreeRunLevel {
  std::string settings;        ///< "cfd_freerun" file
  std::string mesh, mesh_level;  ///< optional: generate the cases' mesh from this spec at this level
  int threads = 1;             ///< OpenMP threads of the flow solver
  std::vector<std::string> manoeuvres;  ///< files (resolved), a subset of the level's; all when not listed
};

/// Hybrid refinement of a level: the captive fit refined against CFD free runs.
struct RefineLevel {
  std::vector<std::string> fit_to;  ///< manoeuvre files (resolved), each one of the level's CFD free runs
  std::vector<std::string> terms;   ///< coefficients to refine
  double sample_interval = 1.0;     ///< s, thinning of the target samples
};

struct PipelineLevel {
  std::string name, note;
  std::string captive_engine, programme, captive_coefficients;
  double noise = 0.0;
  int seed = 1;
  CfdCaptiveLevel cfd_captive;
  std::string base;
  std::vector<std::string> add_terms, drop_terms;
  double numerical_uncertainty = 0.0;  ///< relative, of the captive records (a grid study's)
  int numerical_refits = 200;
  std::vector<std::string> manoeuvres;
  int mc_samples = 0;
  int mc_seed = 1;
  std::string free_run_engine = "none";
  CfdFreeRunLevel cfd_free_run;
  std::optional<RefineLevel> refine;
  Diagnostics errors;  ///< of this level's keys, reported when the level is run
};

struct PipelineCase {
  std::string file, name, vehicle, reference;
  std::vector<PipelineLevel> levels;
};

/// A file named by `key` of `r`, resolved against the pipeline file; an error naming the
/// key when it does not exist. Returns "" (and reports it missing) for a required key that
/// is absent, std::nullopt for an optional one.
std::optional<std::string> file_key(JsonObjectReader& r, const std::string& pipeline, const std::string& key,
                                    bool required, const std::string& what) {
  std::optional<std::string> rel;
  if (required) {
    if (!r.has(key)) {
      r.error(key, "key '" + key + "' (" + what + ")", "it missing");
      return std::string();
    }
    rel = r.string(key, "");
  } else {
    rel = r.optional_string(key);
  }
  if (!rel) return std::nullopt;
  const std::string f = resolve_relative(pipeline, *rel);
  check_file_reference(r, key, f, *rel, what);
  return f;
}

/// An optional array of strings; an error naming the key and the element otherwise.
std::vector<std::string> string_list(JsonObjectReader& r, const std::string& key, const std::string& what) {
  std::vector<std::string> out;
  const auto* a = r.raw(key);
  if (!a) return out;
  if (!a->is_array()) {
    r.error(key, what, json_excerpt(*a));
    return out;
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    if ((*a)[i].is_string())
      out.push_back((*a)[i].get<std::string>());
    else
      r.error(key + "/" + std::to_string(i), "a string (" + what + ")", json_excerpt((*a)[i]));
  }
  return out;
}

int positive_integer(JsonObjectReader& r, const std::string& key, int fallback, int minimum, const std::string& what) {
  const int n = r.optional_integer(key).value_or(fallback);
  r.require(n >= minimum, key, what + " (at least " + std::to_string(minimum) + ")", std::to_string(n));
  return n;
}

/// A run that diverged is an outcome, not a broken stage: its directory holds failed.json
/// (what, why), no trajectory; the comparison shows the others and says so.
void write_failure(const std::string& dir, const std::string& manoeuvre, const std::string& what,
                   const std::string& message) {
  fs::create_directories(dir);
  write_json_atomic(dir + "/failed.json", {{"freerun_version", version()}, {"manoeuvre", manoeuvre},
                                           {"run", what}, {"message", message}});
}
std::optional<std::string> failure_of(const std::string& dir) {
  const std::string f = dir + "/failed.json";
  if (!fs::exists(f)) return std::nullopt;
  const auto j = load_json_file(f);
  return j.value("run", std::string("a run")) + " of " + j.value("manoeuvre", std::string()) + " did not complete: " +
         j.value("message", std::string());
}

PipelineCase load_pipeline(const std::string& path) {
  const auto j = load_json_file(path);
  Diagnostics d;
  PipelineCase pc;
  pc.file = path;
  JsonObjectReader r(j, path, "", d);
  const std::string tag = r.string("freerun", "");
  r.require(tag == "pipeline", "freerun", "\"pipeline\" (the file type)", "\"" + tag + "\"");
  pc.name = r.string("name", "");
  pc.vehicle = file_key(r, path, "vehicle", true, "a vehicle file").value_or("");
  pc.reference = file_key(r, path, "reference", false, "a reference-data file").value_or("");
  auto lv = r.object("levels");
  for (const auto& name : lv.keys()) {
    // each level is checked on its own and its errors reported when it is run, so that a
    // level whose CFD files do not exist yet does not stop the others
    PipelineLevel p;
    p.name = name;
    const nlohmann::json* lj = lv.raw(name);
    JsonObjectReader l(*lj, path, lv.path_of(name), p.errors);
    p.note = l.optional_string("description").value_or("");
    {
      auto c = l.object("captive");
      p.captive_engine = c.choice("engine", {"rom", "cfd", "openfoam"});
      p.programme = file_key(c, path, "programme", true, "a captive programme file").value_or("");
      if (p.captive_engine == "rom") {
        p.captive_coefficients = file_key(c, path, "coefficients", true, "a coefficient file").value_or("");
        p.noise = c.optional_number("noise").value_or(0.0);
        c.require(std::isfinite(p.noise) && p.noise >= 0 && p.noise < 1, "noise",
                  "a force noise from 0 to 1 (a fraction of each channel's RMS)", format_number(p.noise));
        p.seed = c.optional_integer("seed").value_or(1);
      } else {
        CfdCaptiveLevel& k = p.cfd_captive;
        const bool native = p.captive_engine == "cfd";
        k.settings = file_key(c, path, "settings", native,
                              native ? "a native captive settings file (\"freerun\": \"cfd_captive\")"
                                     : "an OpenFOAM settings file (\"freerun\": \"openfoam_settings\")")
                         .value_or("");
        k.mesh = file_key(c, path, "mesh", false, "a mesh spec (\"freerun\": \"cfd_mesh\")").value_or("");
        k.mesh_level = c.choice("mesh_level", {"coarse", "medium", "fine"});
        k.cells_theta = positive_integer(c, "cells_theta", 24, 3, "sectors round the axis");
        if (native) {
          k.threads_per_run = positive_integer(c, "threads_per_run", 1, 1, "OpenMP threads of each run");
          k.parallel_runs = positive_integer(c, "parallel_runs", 1, 1, "runs side by side");
        } else {
          k.ranks_per_run = positive_integer(c, "ranks_per_run", 1, 1, "MPI ranks of each run");
        }
      }
      c.finish();
    }
    if (auto id = l.optional_object("identify")) {
      p.base = file_key(*id, path, "base", false, "a coefficient file").value_or("");
      p.add_terms = string_list(*id, "add_terms", "an array of term names");
      p.drop_terms = string_list(*id, "drop_terms", "an array of term names");
      for (const auto& [key, names] : {std::pair{"add_terms", &p.add_terms}, std::pair{"drop_terms", &p.drop_terms}})
        for (std::size_t i = 0; i < names->size(); ++i)
          if (!term_index((*names)[i]))
            id->error(std::string(key) + "/" + std::to_string(i), "a term of the term table (freerun terms)",
                      "\"" + (*names)[i] + "\"");
      p.numerical_uncertainty = id->optional_number("numerical_uncertainty").value_or(0.0);
      id->require(p.numerical_uncertainty >= 0 && p.numerical_uncertainty <= 0.5, "numerical_uncertainty",
                  "a relative uncertainty of the records' forces between 0 and 0.5", format_number(p.numerical_uncertainty));
      p.numerical_refits = positive_integer(*id, "numerical_refits", 200, 2, "refits for the numerical uncertainty");
      id->finish();
    }
    if (!l.has("manoeuvres")) l.error("manoeuvres", "an array of manoeuvre files", "it missing");
    for (std::size_t i = 0; const auto& rel : string_list(l, "manoeuvres", "an array of manoeuvre files")) {
      p.manoeuvres.push_back(resolve_relative(path, rel));
      check_file_reference(l, "manoeuvres/" + std::to_string(i), p.manoeuvres.back(), rel, "a readable manoeuvre file");
      ++i;
    }
    if (auto mc = l.optional_object("montecarlo")) {
      p.mc_samples = mc->integer("samples", 100);
      mc->require(p.mc_samples >= 2, "samples", "at least 2 coefficient sets drawn", std::to_string(p.mc_samples));
      p.mc_seed = mc->optional_integer("seed").value_or(1);
      mc->finish();
    }
    if (auto fr = l.optional_object("free_runs")) {
      p.free_run_engine = fr->choice("engine", {"none", "cfd"});
      if (p.free_run_engine == "cfd") {
        CfdFreeRunLevel& k = p.cfd_free_run;
        k.settings = file_key(*fr, path, "settings", true, "a CFD free-run settings file (\"freerun\": \"cfd_freerun\")")
                         .value_or("");
        k.mesh = file_key(*fr, path, "mesh", false, "a mesh spec (\"freerun\": \"cfd_mesh\")").value_or("");
        if (!k.mesh.empty())
          k.mesh_level = fr->choice("mesh_level", {"coarse", "medium", "fine"});
        else if (fr->has("mesh_level"))
          fr->error("mesh_level", "no mesh level without a \"mesh\" (the settings' cases name their own level)",
                    json_excerpt(*fr->raw("mesh_level")));
        k.threads = positive_integer(*fr, "threads", 1, 1, "OpenMP threads of the flow solver");
        if (fr->has("manoeuvres")) {
          const auto listed = string_list(*fr, "manoeuvres", "an array of manoeuvre files (a subset of the level's)");
          for (std::size_t i = 0; i < listed.size(); ++i) {
            const std::string f = resolve_relative(path, listed[i]);
            if (std::find(p.manoeuvres.begin(), p.manoeuvres.end(), f) == p.manoeuvres.end())
              fr->error("manoeuvres/" + std::to_string(i), "one of the level's manoeuvres (its \"manoeuvres\")",
                        "\"" + listed[i] + "\"");
            else if (std::find(k.manoeuvres.begin(), k.manoeuvres.end(), f) != k.manoeuvres.end())
              fr->error("manoeuvres/" + std::to_string(i), "each manoeuvre once", "\"" + listed[i] + "\" again");
            else
              k.manoeuvres.push_back(f);
          }
          if (listed.empty()) fr->error("manoeuvres", "at least one manoeuvre (leave the key out for all)", "[]");
        } else {
          k.manoeuvres = p.manoeuvres;
        }
      }
      fr->finish();
    }
    if (auto rf = l.optional_object("refine")) {
      RefineLevel k;
      const auto listed = string_list(*rf, "fit_to", "an array of manoeuvre files (the CFD free runs to fit)");
      if (!rf->has("fit_to") || listed.empty())
        rf->error("fit_to", "at least one of the level's CFD free-run manoeuvres", rf->has("fit_to") ? "[]" : "it missing");
      for (std::size_t i = 0; i < listed.size(); ++i) {
        const std::string f = resolve_relative(path, listed[i]);
        const auto& fm = p.cfd_free_run.manoeuvres;
        if (p.free_run_engine != "cfd" || std::find(fm.begin(), fm.end(), f) == fm.end())
          rf->error("fit_to/" + std::to_string(i), "one of the level's CFD free runs (\"free_runs\": engine \"cfd\", its manoeuvres)",
                    "\"" + listed[i] + "\"");
        else if (std::find(k.fit_to.begin(), k.fit_to.end(), f) != k.fit_to.end())
          rf->error("fit_to/" + std::to_string(i), "each manoeuvre once", "\"" + listed[i] + "\" again");
        else
          k.fit_to.push_back(f);
      }
      k.terms = string_list(*rf, "terms", "an array of term names");
      if (k.terms.empty()) rf->error("terms", "at least one term to refine", rf->has("terms") ? "[]" : "it missing");
      k.sample_interval = rf->optional_number("sample_interval_s").value_or(1.0);
      rf->require(k.sample_interval > 0, "sample_interval_s", "a positive interval (s) between the fitted samples",
                  format_number(k.sample_interval));
      rom::RefinementOptions o;
      o.terms = k.terms;
      std::string err;
      if (!k.terms.empty() && !o.IsValid(&err)) rf->error("terms", "terms the fast model can refine", err);
      rf->finish();
      p.refine = k;
    }
    l.finish();
    pc.levels.push_back(p);
  }
  r.finish();
  d.throw_if_any();
  return pc;
}

/// Remove the records (and run folders) of a campaign directory that the programme no
/// longer has, so that identification reads exactly the programme's runs.
void prune_campaign(const std::string& dir, const std::vector<std::string>& runs) {
  if (!fs::is_directory(dir)) return;
  auto known = [&](const std::string& n) { return std::find(runs.begin(), runs.end(), n) != runs.end(); };
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json" || known(e.path().stem().string())) continue;
    std::ifstream in(e.path());
    const auto j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_object() && j.value("freerun", std::string()) == "captive_record") stale.push_back(e.path());
  }
  for (const auto& f : stale) {
    fs::remove(f);
    fs::remove(fs::path(f).replace_extension(".csv"));
    fs::remove_all(fs::path(dir) / "runs" / f.stem());
  }
}

/// The closing comparison with the reference data: per manoeuvre the reference has, its
/// first turning metric (tactical diameter, else advance, else the first overshoot) for
/// the reference and every run of that manoeuvre, with the difference in percent.
std::string headline_against_reference(const ReferenceData& ref, const std::vector<std::string>& names,
                                       const std::vector<nlohmann::json>& metrics) {
  std::ostringstream o;
  auto num = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", x);
    return std::string(b);
  };
  bool any = false;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto it = ref.metrics.find(names[i]);  // a run of the fast model: the manoeuvre's own name
    if (it == ref.metrics.end()) continue;
    std::string key;
    for (const char* k : {"tactical_diameter_L", "advance_L", "overshoot1_deg"})
      if (it->second.contains(k) && it->second[k].is_number()) {
        key = k;
        break;
      }
    if (key.empty()) continue;
    const double r = it->second[key].get<double>();
    if (!any) o << "against " << ref.name << ":\n";
    any = true;
    o << "  " << names[i] << " " << key << ": " << ref.name << " " << num(r);
    // the manoeuvre's columns: "name", "name (refined, ...)", "name (CFD)"
    for (std::size_t j = i; j < names.size() && names[j].rfind(names[i], 0) == 0; ++j) {
      if (j > i && names[j].size() > names[i].size() && names[j][names[i].size()] != ' ') break;
      if (!metrics[j].contains(key) || !metrics[j][key].is_number()) continue;
      const double x = metrics[j][key].get<double>();
      const std::string label = j == i ? "fast model" : names[j].substr(names[i].size() + 2, names[j].size() - names[i].size() - 3);
      char pct[32];
      std::snprintf(pct, sizeof pct, "%+.1f %%", 100 * (x - r) / r);
      o << ", " << label << " " << num(x) << " (" << pct << ")";
    }
    o << "\n";
  }
  return o.str();
}

/// Run a level; with `check_only`, stop after the checks of every input of every stage
/// (what `freerun check` runs), before anything is written.
void pipeline_action(const std::string& file, const std::string& level_name, const std::string& out_opt,
                     const std::vector<std::string>& force, bool check_only = false) {
  const PipelineCase pc = load_pipeline(file);
  const PipelineLevel* L = nullptr;
  std::string names;
  for (const auto& l : pc.levels) {
    names += (names.empty() ? "" : ", ") + l.name;
    if (l.name == level_name) L = &l;
  }
  if (!L) throw InputError(file, "/levels", "a level named '" + level_name + "' (" + names + ")", "none");
  L->errors.throw_if_any();
  const std::string at = "/levels/" + L->name;
  const std::string work = out_opt.empty() ? "out/pipeline/" + pc.name + "-" + L->name : out_opt;
  const std::string captive_dir = work + "/captive";
  // every input checked before any stage runs
  const Vehicle v = load_vehicle(pc.vehicle);
  Diagnostics diag;
  const auto programme = identification::parse_programme(load_json_file(L->programme), L->programme, diag);
  if (diag.empty()) identification::check_programme_against_vehicle(programme, v, diag);
  if (L->captive_engine == "openfoam" && diag.empty()) {
    // as the native engine's setup checks it (cfd::prepare_native_captive)
    if (v.name != programme.vehicle)
      diag.add(pc.vehicle, "/name", "the programme's vehicle \"" + programme.vehicle + "\" (" + L->programme + ")",
               "\"" + v.name + "\"");
    if (std::abs(v.reference_length - programme.reference_length) > 1e-9 * programme.reference_length)
      diag.add(pc.vehicle, "/reference_length_m",
               "the programme's reference length " + format_number(programme.reference_length) + " m",
               format_number(v.reference_length) + " m");
  }
  std::vector<Manoeuvre> ms;
  for (std::size_t i = 0; i < L->manoeuvres.size(); ++i) {
    const std::string& f = L->manoeuvres[i];
    try {
      ms.push_back(parse_manoeuvre(load_json_file(f), f, diag));
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) diag.add(d);
      continue;
    }
    check_manoeuvre_against_vehicle(ms.back(), v, diag);
    for (std::size_t k = 0; k + 1 < ms.size(); ++k)
      if (ms[k].name == ms.back().name)
        diag.add(file, at + "/manoeuvres/" + std::to_string(i),
                 "manoeuvres of distinct names (each has its folders fast/<name>, report/<name>...)",
                 "\"" + ms.back().name + "\" (" + f + "), as " + ms[k].file);
  }
  // the coefficient files the stages read, as the stages read them
  auto check_coefficients = [&](const std::string& f, const std::string& key, double L_ref, const std::string& of) {
    try {
      const CoefficientSet c = load_coefficients(f);
      if (std::abs(c.reference_length - L_ref) > 1e-9 * L_ref)
        diag.add(f, "/reference_length_m",
                 "the reference length of " + of + " (" + format_number(L_ref) + " m), as " + file + " " + key + " uses it",
                 format_number(c.reference_length) + " m");
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) diag.add(d);
    }
  };
  if (L->captive_engine == "rom" && diag.empty())
    check_coefficients(L->captive_coefficients, at + "/captive/coefficients", programme.reference_length, L->programme);
  if (!L->base.empty()) check_coefficients(L->base, at + "/identify/base", v.reference_length, pc.vehicle);
  if (!pc.reference.empty()) {
    try {
      (void)load_reference_data(pc.reference);
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) diag.add(d);
    }
  }
  diag.throw_if_any();
  const bool cfd_free = L->free_run_engine == "cfd";
  auto has_cfd_free_run = [&](std::size_t i) {
    const auto& fm = L->cfd_free_run.manoeuvres;
    return cfd_free && std::find(fm.begin(), fm.end(), L->manoeuvres[i]) != fm.end();
  };
#ifdef FREERUN_HAVE_CFD
  cfd::CaptiveCfdOptions co;
  co.programme = L->programme;
  co.vehicle = pc.vehicle;
  co.mesh = L->cfd_captive.mesh;
  co.level = L->cfd_captive.mesh_level;
  co.cells_theta = L->cfd_captive.cells_theta;
  co.settings = L->cfd_captive.settings;
  co.out = captive_dir;
  co.command = "freerun pipeline " + file + " --level " + L->name;
  std::optional<cfd::NativeCaptiveSetup> native;
  if (L->captive_engine == "cfd") {
    co.engine = cfd::CaptiveEngine::native;
    co.np = L->cfd_captive.threads_per_run;
    co.parallel_runs = L->cfd_captive.parallel_runs;
    native = cfd::prepare_native_captive(co);
  } else if (L->captive_engine == "openfoam") {
    co.engine = cfd::CaptiveEngine::openfoam;
    co.np = L->cfd_captive.ranks_per_run;
#ifdef FREERUN_HAVE_OPENFOAM
    // the backend checks the programme, vehicle and mesh spec itself before it writes
    // anything; its numerics file and the installation are checked here, before any stage
    if (!co.settings.empty()) (void)cfd::openfoam::read_foam_numerics(co.settings);
    try {
      (void)cfd::openfoam::require_openfoam(co.np > 1);
    } catch (const cfd::openfoam::FoamError& e) {
      throw RunFailure(std::string("captive engine openfoam: ") + e.what());
    }
#else
    diag.add(file, at + "/captive/engine", "an engine this build has (it has no OpenFOAM backend: \"rom\" or \"cfd\")",
             "\"openfoam\"");
#endif
  }
  std::optional<cfd::CfdFreeRunSettings> free_settings;
  if (cfd_free) {
    free_settings = cfd::read_cfd_free_run_settings(L->cfd_free_run.settings);
    if (!L->cfd_free_run.mesh.empty())
      cfd::use_generated_mesh(*free_settings, L->cfd_free_run.mesh, L->cfd_free_run.mesh_level, file,
                              at + "/free_runs/mesh");
    for (std::size_t i = 0; i < ms.size(); ++i)
      if (has_cfd_free_run(i)) cfd::check_cfd_free_run(*free_settings, v, ms[i]);
  }
#else
  if (L->captive_engine != "rom")
    diag.add(file, at + "/captive/engine", "an engine this build has (\"rom\": it was built without the CFD solver)",
             "\"" + L->captive_engine + "\"");
  if (cfd_free)
    diag.add(file, at + "/free_runs/engine", "\"none\" (this build has no CFD solver)", "\"cfd\"");
#endif
  diag.throw_if_any();
  if (check_only) return;

  // in place: the stage records and the CFD checkpoints let a rerun skip and resume
  OutputDir out_dir(work, OutputDir::Mode::in_place, out_opt.empty() ? "the work directory" : "--output");
  StageRunner runner(work);
  auto forced = [&](const std::string& s) {
    return std::find(force.begin(), force.end(), s) != force.end() || std::find(force.begin(), force.end(), "all") != force.end();
  };
  // the stages this level plans, in the order they run, for the progress lines
  std::vector<std::string> plan = {"captive", "identify"};
  for (std::size_t i = 0; i < ms.size(); ++i) {
    plan.push_back("fast-" + ms[i].name);
    if (L->mc_samples > 0) plan.push_back("montecarlo-" + ms[i].name);
    if (has_cfd_free_run(i)) plan.push_back("cfd-" + ms[i].name);
  }
  if (L->refine) plan.push_back("refine");
  for (const auto& m : ms) {
    if (L->refine) plan.push_back("refined-" + m.name);
    plan.push_back("compare-" + m.name);
  }
  StageProgress progress(std::cout, plan, work + "/stage-times.json");
  // runs a stage (unless up to date) between its progress lines
  auto run_stage = [&](StageSpec& s) {
    auto body = std::move(s.run);
    s.run = [&progress, &s, body] {
      progress.started(s.name);
      try {
        body();
      } catch (...) {
        progress.failed(s.name);
        throw;
      }
    };
    progress.finished(s.name, runner.run(s, forced(s.name)));
  };

  // 1. captive campaign
  {
    StageSpec s;
    s.name = "captive";
    s.outputs = {captive_dir};
    if (L->captive_engine == "rom") {
      s.inputs = programme.files;  // the file and any base it extends
      s.inputs.push_back(L->captive_coefficients);
      s.parameters = {{"engine", L->captive_engine}, {"noise", L->noise}, {"seed", L->seed}};
      s.run = [&] {
        fs::remove_all(captive_dir);
        const auto prog = identification::load_programme(L->programme);
        const CoefficientSet truth = load_coefficients(L->captive_coefficients);
        rom::CaptiveNoise noise;
        noise.fraction = L->noise;
        noise.seed = static_cast<std::uint64_t>(L->seed);
        for (const auto& r : rom::run_virtual_captive(prog, truth, noise, L->captive_coefficients))
          identification::write_record(captive_dir, r);
      };
    } else {
#ifdef FREERUN_HAVE_CFD
      // the engine's own bookkeeping skips the runs already done and resumes an
      // interrupted one from its checkpoint, so the directory is kept
      const CfdCaptiveLevel& k = L->cfd_captive;
      s.parameters = {{"engine", L->captive_engine}, {"mesh_level", k.mesh_level}, {"cells_theta", k.cells_theta}};
      if (native) {
        s.inputs = native->input_files();
      } else {
        s.inputs = programme.files;
        if (!k.settings.empty()) s.inputs.push_back(k.settings);
        const std::string mesh =
            !k.mesh.empty() ? k.mesh : (fs::path(pc.vehicle).parent_path() / "cfd-mesh.json").string();
        if (fs::exists(mesh)) s.inputs.push_back(mesh);
      }
      s.inputs.push_back(pc.vehicle);
      s.run = [&] {
        const auto prog = identification::load_programme(L->programme);
        std::vector<std::string> run_names;
        for (const auto& r : prog.runs) run_names.push_back(r.name);
        prune_campaign(captive_dir, run_names);
        std::vector<std::string> failed;
        std::size_t runs = 0;
        if (native) {
          const auto sum = cfd::run_captive_programme(native->programme, native->settings, native->options);
          runs = sum.runs.size();
          for (const auto& r : sum.runs)
            if (r.status == cfd::CaptiveRunStatus::failed || r.status == cfd::CaptiveRunStatus::stopped)
              failed.push_back(r.name + ": " + r.message);
        } else {
#ifdef FREERUN_HAVE_OPENFOAM
          try {
            const auto sum = cfd::openfoam::run_captive_campaign(co, std::cout);
            runs = sum.runs;
            failed = sum.failed;
          } catch (const cfd::openfoam::FoamError& e) {
            throw RunFailure(e.what());
          }
#endif
        }
        if (!failed.empty()) {
          std::string msg = "captive: " + std::to_string(failed.size()) + " of " + std::to_string(runs) +
                            " runs gave no record (the runs done are kept; rerun to continue):";
          for (const auto& f : failed) msg += "\n  " + f;
          throw RunFailure(msg);
        }
      };
#endif
    }
    run_stage(s);
  }
  // 2. identification
  const std::string coeff = work + "/coefficients.json", id_report = work + "/identification/report.md";
  {
    StageSpec s;
    s.name = "identify";
    s.inputs = {captive_dir, pc.vehicle};
    if (!L->base.empty()) s.inputs.push_back(L->base);
    s.parameters = {{"add", L->add_terms}, {"drop", L->drop_terms}};
    if (L->numerical_uncertainty > 0)
      s.parameters["numerical_uncertainty"] = {{"relative", L->numerical_uncertainty}, {"refits", L->numerical_refits}};
    s.outputs = {coeff, id_report};
    s.run = [&] {
      identification::IdentifyRequest rq;
      rq.records = {captive_dir};
      rq.vehicle = pc.vehicle;
      rq.out = coeff;
      rq.report = id_report;
      rq.base = L->base;
      rq.add = L->add_terms;
      rq.drop = L->drop_terms;
      rq.numerical_uncertainty = L->numerical_uncertainty;
      rq.numerical_refits = L->numerical_refits;
      rq.command = "freerun pipeline " + file + " --level " + L->name;
      fs::create_directories(work + "/identification");
      const auto res = identification::identify(rq);
      if (!res.fit.ok()) {
        std::string msg = "identification: " + std::string(identification::fit_status_name(res.fit.status));
        for (const auto& i : res.fit.issues) msg += "\n  " + i.message;
        throw RunFailure(msg + "\nsee " + id_report);
      }
    };
    run_stage(s);
  }
  // 3. fast-model manoeuvres (and their uncertainty), 4. CFD free runs, 5. comparison per manoeuvre
  auto fast_dir = [&](const Manoeuvre& m) { return work + "/fast/" + m.name; };
  auto mc_dir = [&](const Manoeuvre& m) { return work + "/montecarlo/" + m.name; };
  auto cfd_dir_of = [&](const Manoeuvre& m) { return work + "/cfd/" + m.name; };
  // the fast model's run of a manoeuvre in the report: the Monte Carlo nominal and band, or the single run
  auto fast_runs = [&](const Manoeuvre& m) { return std::vector<std::string>{L->mc_samples > 0 ? mc_dir(m) : fast_dir(m)}; };
  for (std::size_t i = 0; i < ms.size(); ++i) {
    const Manoeuvre& m = ms[i];
    const std::string fast = fast_dir(m), mc = mc_dir(m), cfd_dir = cfd_dir_of(m);
    {
      StageSpec s;
      s.name = "fast-" + m.name;
      s.inputs = {pc.vehicle, L->manoeuvres[i], coeff};
      s.outputs = {fast};
      s.run = [&] {
        CoefficientSet c = load_coefficients(coeff);
        c.provenance["file"] = coeff;
        const auto r = rom::simulate(v, c, m);
        fs::remove_all(fast);
        if (r.summary.status != rom::RunStatus::completed) {
          write_failure(fast, m.name, "the fast model", r.summary.message);
          return;
        }
        rom::write_simulation(fast, r, c);
      };
      run_stage(s);
    }
    if (L->mc_samples > 0) {
      StageSpec s;
      s.name = "montecarlo-" + m.name;
      s.inputs = {pc.vehicle, L->manoeuvres[i], coeff};
      s.parameters = {{"samples", L->mc_samples}, {"seed", L->mc_seed}};
      s.outputs = {mc};
      s.run = [&] {
        CoefficientSet c = load_coefficients(coeff);
        c.provenance["file"] = coeff;
        rom::MonteCarloSettings st;
        st.samples = L->mc_samples;
        st.seed = static_cast<unsigned>(L->mc_seed);
        const auto r = rom::monte_carlo(v, c, m, {}, st);
        fs::remove_all(mc);
        if (r.nominal.summary.status != rom::RunStatus::completed) {
          write_failure(mc, m.name, "the fast model (nominal of the Monte Carlo)", r.nominal.summary.message);
          return;
        }
        rom::write_simulation(mc, r.nominal, c);
        Trajectory lo = r.nominal.trajectory, hi = r.nominal.trajectory;
        lo.samples = r.band_low;
        hi.samples = r.band_high;
        write_trajectory_csv(mc + "/band-low.csv", lo);
        write_trajectory_csv(mc + "/band-high.csv", hi);
        write_json_atomic(mc + "/uncertainty.json", {{"freerun_version", version()}, {"samples", st.samples},
                                                     {"seed", st.seed}, {"failed_samples", r.failed},
                                                     {"metric_intervals", r.metric_intervals},
                                                     {"metric_statistics", r.metric_statistics}});
      };
      run_stage(s);
    }
    const bool cfd_run = has_cfd_free_run(i);
#ifdef FREERUN_HAVE_CFD
    if (cfd_run) {
      // the free run checkpoints: an interrupted stage resumes in its directory (resume_dir),
      // a changed input starts it afresh
      StageSpec s;
      s.name = "cfd-" + m.name;
      s.inputs = {pc.vehicle, L->manoeuvres[i]};
      for (const auto& f : cfd::free_run_input_files(*free_settings)) s.inputs.push_back(f);
      s.parameters = {{"engine", "cfd"}, {"mesh_level", L->cfd_free_run.mesh_level}};
      s.outputs = {cfd_dir};
      s.resume_dir = cfd_dir;
      s.run = [&] {
        cfd::CfdFreeRunOptions o;
        o.output_dir = cfd_dir;
        o.restart = true;  // from the checkpoint of this key's interrupted run, if there is one
        o.threads = L->cfd_free_run.threads;
        const auto r = cfd::run_cfd_free_run(*free_settings, v, m, o);
        if (!r.finished)
          throw RunFailure("cfd free run " + m.name + " stopped after " + std::to_string(r.steps) + " steps: " +
                           r.last.message + " (last good state checkpointed in " + cfd_dir + ")");
      };
      run_stage(s);
    }
#endif
  }
  // 6. hybrid refinement: the captive fit as the prior, fitted to the CFD free runs of
  // "fit_to"; then every manoeuvre with the refined set, the fitted ones and the held out
  const std::string refine_dir = work + "/refine", refined_coeff = refine_dir + "/coefficients.json";
  std::optional<std::string> refine_failure;
  std::string fitted_names;
  std::vector<std::size_t> fitted;  ///< the manoeuvres of "fit_to", in its order
  if (L->refine) {
    for (const auto& f : L->refine->fit_to)
      for (std::size_t i = 0; i < ms.size(); ++i)
        if (L->manoeuvres[i] == f) fitted.push_back(i);
    for (auto i : fitted) fitted_names += (fitted_names.empty() ? "" : ", ") + ms[i].name;
    StageSpec s;
    s.name = "refine";
    s.inputs = {pc.vehicle, coeff};
    for (auto i : fitted) {
      s.inputs.push_back(L->manoeuvres[i]);
      s.inputs.push_back(cfd_dir_of(ms[i]));
    }
    s.parameters = {{"terms", L->refine->terms}, {"sample_interval_s", L->refine->sample_interval}};
    s.outputs = {refine_dir};
    s.run = [&] {
      CoefficientSet prior = load_coefficients(coeff);
      prior.provenance["file"] = coeff;
      std::vector<rom::RefinementTarget> targets;
      std::vector<std::string> runs;
      for (auto i : fitted) {
        targets.push_back({ms[i], read_trajectory_csv(cfd_dir_of(ms[i]) + "/trajectory.csv")});
        runs.push_back(cfd_dir_of(ms[i]));
      }
      rom::RefinementOptions o;
      o.terms = L->refine->terms;
      o.sample_interval = L->refine->sample_interval;
      const auto res = rom::refine_coefficients(v, prior, targets, o);
      fs::remove_all(refine_dir);
      fs::create_directories(refine_dir);
      nlohmann::json terms = nlohmann::json::array();
      for (const auto& t : res.terms)
        terms.push_back({{"term", t.name}, {"prior", t.prior}, {"prior_std_error", t.prior_std_error},
                         {"refined", t.refined}, {"posterior_std_error", t.posterior_std_error},
                         {"change_pct", t.prior != 0 ? 100 * (t.refined - t.prior) / std::abs(t.prior) : 0.0},
                         {"shift_in_prior_std_errors", t.shift_in_prior_sigmas()}});
      write_json_atomic(refine_dir + "/refinement.json",
                        {{"freerun_version", version()}, {"prior", coeff}, {"fitted_to", runs}, {"converged", res.converged},
                         {"message", res.message}, {"iterations", res.iterations},
                         {"misfit_weighted_rms", {{"prior", res.initial_rms}, {"refined", res.final_rms}}},
                         {"terms", terms}});
      if (!res.converged) {
        write_failure(refine_dir, fitted_names, "the refinement", res.message);
        return;
      }
      CoefficientSet out = res.refined;
      out.provenance["refinement"]["freerun_version"] = version();
      out.provenance["refinement"]["runs"] = runs;
      out.provenance["refinement"]["prior"] = coeff;
      write_json_atomic(refined_coeff, to_json(out));
    };
    run_stage(s);
    refine_failure = failure_of(refine_dir);
  }
  auto refined_dir = [&](const Manoeuvre& m) { return work + "/refined/" + m.name; };
  const bool have_refined = L->refine && !refine_failure;

  // 7. comparison per manoeuvre
  std::vector<std::string> names_done, failures;
  std::vector<nlohmann::json> metrics;
  if (refine_failure) failures.push_back(*refine_failure);
  for (std::size_t i = 0; i < ms.size(); ++i) {
    const Manoeuvre& m = ms[i];
    const std::string cfd_dir = cfd_dir_of(m);
    const std::vector<std::string> runs = fast_runs(m);
    const bool cfd_run = has_cfd_free_run(i);
    const bool is_fitted = std::find(fitted.begin(), fitted.end(), i) != fitted.end();
    const std::string refined_label = std::string("fast model, refined") +
                                      (is_fitted ? " (fitted to this CFD run)" : " (held out: fitted to " + fitted_names + ")");
    if (have_refined) {
      StageSpec s;
      s.name = "refined-" + m.name;
      s.inputs = {pc.vehicle, L->manoeuvres[i], refined_coeff};
      s.outputs = {refined_dir(m)};
      s.run = [&] {
        CoefficientSet c = load_coefficients(refined_coeff);
        c.provenance["file"] = refined_coeff;
        const auto r = rom::simulate(v, c, m);
        fs::remove_all(refined_dir(m));
        if (r.summary.status != rom::RunStatus::completed) {
          write_failure(refined_dir(m), m.name, "the refined fast model", r.summary.message);
          return;
        }
        rom::write_simulation(refined_dir(m), r, c);
      };
      run_stage(s);
    } else if (L->refine) {
      progress.not_run("refined-" + m.name, "the refinement did not converge");
    }
    {
      StageSpec s;
      s.name = "compare-" + m.name;
      s.inputs = runs;
      if (cfd_run) s.inputs.push_back(cfd_dir);
      if (have_refined) s.inputs.push_back(refined_dir(m));
      if (!pc.reference.empty()) s.inputs.push_back(pc.reference);
      s.outputs = {work + "/report/" + m.name};
      s.run = [&] {
        Report rep;
        rep.title = pc.name + " " + L->name + ": " + m.name;
        if (const auto f = failure_of(runs.front()))
          rep.notes.push_back(*f);
        else
          rep.runs.push_back(load_report_run(runs.front(), L->mc_samples > 0 ? "fast model (95 % band)" : "fast model"));
        if (have_refined) {
          if (const auto f = failure_of(refined_dir(m)))
            rep.notes.push_back(*f);
          else
            rep.runs.push_back(load_report_run(refined_dir(m), refined_label));
        }
        if (cfd_run) rep.runs.push_back(load_report_run(cfd_dir, "CFD free run"));
        if (!pc.reference.empty()) rep.reference = load_reference_data(pc.reference);
        fs::remove_all(work + "/report/" + m.name);
        write_report(rep, work + "/report/" + m.name);
      };
      run_stage(s);
    }
    names_done.push_back(m.name);
    if (const auto f = failure_of(runs.front())) {
      failures.push_back(*f);
      metrics.push_back(nlohmann::json::object());
    } else {
      metrics.push_back(load_json_file(runs.front() + "/metrics.json"));
    }
    if (have_refined) {
      names_done.push_back(m.name + (is_fitted ? " (refined, fitted)" : " (refined, held out)"));
      if (const auto f = failure_of(refined_dir(m))) {
        failures.push_back(*f);
        metrics.push_back(nlohmann::json::object());
      } else {
        metrics.push_back(load_json_file(refined_dir(m) + "/metrics.json"));
      }
    }
    if (cfd_run) {
      names_done.push_back(m.name + " (CFD)");
      metrics.push_back(load_json_file(cfd_dir + "/metrics.json"));
    }
  }
  std::cout << "\n" << pc.name << ", level " << L->name << " (" << L->note << "), freerun " << version() << "\n\n"
            << metrics_table(names_done, metrics) << "\nwork directory: " << work << "\n";
  if (!ms.empty()) std::cout << "report to open: " << work << "/report/" << ms.front().name << "/report.html\n";
  if (!pc.reference.empty()) std::cout << headline_against_reference(load_reference_data(pc.reference), names_done, metrics);
  out_dir.commit();  // every stage ran; a run that did not complete is a result (failed.json)
  if (!failures.empty()) {
    std::string msg = std::to_string(failures.size()) + " run(s) did not complete (their columns are empty; the reports say why):";
    for (const auto& f : failures) msg += "\n  " + f;
    throw RunFailure(msg);
  }
}

}  // namespace

bool check_pipeline_file(const std::string& tag, const std::string& file) {
  if (tag != "pipeline") return false;
  // every level as `freerun pipeline --level L` checks it before it writes anything
  const PipelineCase pc = load_pipeline(file);
  Diagnostics all;
  for (const auto& l : pc.levels) {
    try {
      pipeline_action(file, l.name, "", {}, true);
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) all.add(d);
    }
  }
  all.throw_if_any();
  return true;
}

void add_pipeline_commands(CLI::App& app) {
  auto* cmd = app.add_subcommand("pipeline", "Captive runs -> identification -> fast predictions -> reports, skipping up-to-date stages");
  static std::string file, level = "quick", out;
  static std::vector<std::string> force;
  cmd->add_option("case", file, "pipeline JSON")->required()->check(readable_file());
  cmd->add_option("--level", level, "level of the case to run")->capture_default_str();
  cmd->add_option("-o,--output", out, "work directory (default out/pipeline/<name>-<level>)");
  cmd->add_option("--force", force, "rerun these stages even if up to date ('all' for every stage)");
  set_action(cmd, [] { pipeline_action(file, level, out, force); });
}

}  // namespace freerun::cli
