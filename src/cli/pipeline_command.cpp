// `freerun pipeline CASE`: the chain from captive runs to fitted coefficients to fast
// predictions (and CFD free runs) to the comparison report, one stage at a time, each
// skipped when it is up to date (freerun/stages.hpp). This file only wires the stages to
// the libraries.
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "cli/commands.hpp"
#include "freerun/coefficients.hpp"
#include "freerun/json_input.hpp"
#include "freerun/manoeuvre.hpp"
#include "freerun/metrics.hpp"
#include "freerun/report.hpp"
#include "freerun/stages.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/vehicle.hpp"
#include "freerun/version.hpp"
#include "identification/captive_programme.hpp"
#include "identification/captive_record.hpp"
#include "identification/identify.hpp"
#include "rom/monte_carlo.hpp"
#include "rom/simulator.hpp"
#include "rom/virtual_captive.hpp"

namespace freerun::cli {
namespace {
namespace fs = std::filesystem;

struct PipelineLevel {
  std::string name, note;
  std::string captive_engine, programme, captive_coefficients;
  double noise = 0.0;
  int seed = 1;
  std::string base;
  std::vector<std::string> add_terms, drop_terms;
  std::vector<std::string> manoeuvres;
  int mc_samples = 0;
  int mc_seed = 1;
  std::string free_run_engine = "none";
};

struct PipelineCase {
  std::string file, name, vehicle, reference;
  std::vector<PipelineLevel> levels;
};

PipelineCase load_pipeline(const std::string& path) {
  const auto j = load_json_file(path);
  Diagnostics d;
  PipelineCase pc;
  pc.file = path;
  JsonObjectReader r(j, path, "", d);
  const std::string tag = r.string("freerun", "");
  r.require(tag == "pipeline", "freerun", "\"pipeline\" (the file type)", "\"" + tag + "\"");
  pc.name = r.string("name", "");
  pc.vehicle = resolve_relative(path, r.string("vehicle", ""));
  if (auto ref = r.optional_string("reference")) pc.reference = resolve_relative(path, *ref);
  auto lv = r.object("levels");
  for (const auto& name : lv.keys()) {
    auto l = lv.object(name);
    PipelineLevel p;
    p.name = name;
    p.note = l.optional_string("description").value_or("");
    {
      auto c = l.object("captive");
      p.captive_engine = c.choice("engine", {"rom", "cfd", "openfoam"});
      p.programme = resolve_relative(path, c.string("programme", ""));
      if (p.captive_engine == "rom") {
        p.captive_coefficients = resolve_relative(path, c.string("coefficients", ""));
        p.noise = c.optional_number("noise").value_or(0.0);
        p.seed = c.optional_integer("seed").value_or(1);
      }
      c.finish();
    }
    if (auto id = l.optional_object("identify")) {
      if (auto b = id->optional_string("base")) p.base = resolve_relative(path, *b);
      if (const auto* a = id->raw("add_terms")) p.add_terms = a->get<std::vector<std::string>>();
      if (const auto* a = id->raw("drop_terms")) p.drop_terms = a->get<std::vector<std::string>>();
      id->finish();
    }
    if (const auto* m = l.raw("manoeuvres"); m && m->is_array())
      for (const auto& x : *m) p.manoeuvres.push_back(resolve_relative(path, x.get<std::string>()));
    else
      l.error("manoeuvres", "an array of manoeuvre files", m ? json_excerpt(*m) : "it missing");
    if (auto mc = l.optional_object("montecarlo")) {
      p.mc_samples = mc->integer("samples", 100);
      p.mc_seed = mc->optional_integer("seed").value_or(1);
      mc->finish();
    }
    if (auto fr = l.optional_object("free_runs")) {
      p.free_run_engine = fr->choice("engine", {"none", "cfd"});
      fr->finish();
    }
    l.finish();
    pc.levels.push_back(p);
  }
  r.finish();
  d.throw_if_any();
  return pc;
}

void pipeline_action(const std::string& file, const std::string& level_name, const std::string& out_opt,
                     const std::vector<std::string>& force) {
  const PipelineCase pc = load_pipeline(file);
  const PipelineLevel* L = nullptr;
  std::string names;
  for (const auto& l : pc.levels) {
    names += (names.empty() ? "" : ", ") + l.name;
    if (l.name == level_name) L = &l;
  }
  if (!L) throw InputError(file, "/levels", "a level named '" + level_name + "' (" + names + ")", "none");
  // every input checked before any stage runs
  const Vehicle v = load_vehicle(pc.vehicle);
  Diagnostics diag;
  identification::parse_programme(load_json_file(L->programme), L->programme, diag);
  std::vector<Manoeuvre> ms;
  for (const auto& f : L->manoeuvres) {
    ms.push_back(parse_manoeuvre(load_json_file(f), f, diag));
    check_manoeuvre_against_vehicle(ms.back(), v, diag);
  }
  if (L->captive_engine != "rom")
    diag.add(file, "/levels/" + L->name + "/captive/engine",
             "an engine this freerun can run in a pipeline (\"rom\"; the CFD captive runner of issue 5 and the "
             "OpenFOAM engine of issue 8 are not wired in yet)",
             "\"" + L->captive_engine + "\"");
  if (L->free_run_engine == "cfd")
    diag.add(file, "/levels/" + L->name + "/free_runs/engine",
             "\"none\" (CFD free runs, issue 6, are not available in this version)", "\"cfd\"");
  diag.throw_if_any();

  const std::string work = out_opt.empty() ? "out/pipeline/" + pc.name + "-" + L->name : out_opt;
  fs::create_directories(work);
  StageRunner runner(work);
  auto forced = [&](const std::string& s) {
    return std::find(force.begin(), force.end(), s) != force.end() || std::find(force.begin(), force.end(), "all") != force.end();
  };
  auto report = [&](const std::string& name, StageOutcome o) {
    std::cout << std::left << std::setw(34) << name << (o == StageOutcome::ran ? "ran" : "up to date, skipped") << "\n";
  };

  // 1. captive campaign
  const std::string captive_dir = work + "/captive";
  {
    StageSpec s;
    s.name = "captive";
    s.inputs = {L->programme, L->captive_coefficients};
    s.parameters = {{"engine", L->captive_engine}, {"noise", L->noise}, {"seed", L->seed}};
    s.outputs = {captive_dir};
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
    report(s.name, runner.run(s, forced(s.name)));
  }
  // 2. identification
  const std::string coeff = work + "/coefficients.json", id_report = work + "/identification/report.md";
  {
    StageSpec s;
    s.name = "identify";
    s.inputs = {captive_dir, pc.vehicle};
    if (!L->base.empty()) s.inputs.push_back(L->base);
    s.parameters = {{"add", L->add_terms}, {"drop", L->drop_terms}};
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
      rq.command = "freerun pipeline " + file + " --level " + L->name;
      fs::create_directories(work + "/identification");
      const auto res = identification::identify(rq);
      if (!res.fit.ok()) {
        std::string msg = "identification: " + std::string(identification::fit_status_name(res.fit.status));
        for (const auto& i : res.fit.issues) msg += "\n  " + i.message;
        throw RunFailure(msg + "\nsee " + id_report);
      }
    };
    report(s.name, runner.run(s, forced(s.name)));
  }
  // 3. fast-model manoeuvres (and their uncertainty), 4. comparison per manoeuvre
  std::vector<std::string> names_done;
  std::vector<nlohmann::json> metrics;
  for (std::size_t i = 0; i < ms.size(); ++i) {
    const Manoeuvre& m = ms[i];
    const std::string fast = work + "/fast/" + m.name, mc = work + "/montecarlo/" + m.name;
    {
      StageSpec s;
      s.name = "fast-" + m.name;
      s.inputs = {pc.vehicle, L->manoeuvres[i], coeff};
      s.outputs = {fast};
      s.run = [&] {
        CoefficientSet c = load_coefficients(coeff);
        c.provenance["file"] = coeff;
        const auto r = rom::simulate(v, c, m);
        if (r.summary.status != rom::RunStatus::completed) throw RunFailure(m.name + ": " + r.summary.message);
        fs::remove_all(fast);
        rom::write_simulation(fast, r, c);
      };
      report(s.name, runner.run(s, forced(s.name)));
    }
    std::vector<std::string> runs = {fast};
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
        if (r.nominal.summary.status != rom::RunStatus::completed) throw RunFailure(m.name + ": " + r.nominal.summary.message);
        fs::remove_all(mc);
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
      report(s.name, runner.run(s, forced(s.name)));
      runs = {mc};
    }
    {
      StageSpec s;
      s.name = "compare-" + m.name;
      s.inputs = runs;
      if (!pc.reference.empty()) s.inputs.push_back(pc.reference);
      s.outputs = {work + "/report/" + m.name};
      s.run = [&] {
        Report rep;
        rep.title = pc.name + " " + L->name + ": " + m.name;
        rep.runs.push_back(load_report_run(runs.front(), L->mc_samples > 0 ? "fast model (95 % band)" : "fast model"));
        if (!pc.reference.empty()) rep.reference = load_reference_data(pc.reference);
        fs::remove_all(work + "/report/" + m.name);
        write_report(rep, work + "/report/" + m.name);
      };
      report(s.name, runner.run(s, forced(s.name)));
    }
    names_done.push_back(m.name);
    metrics.push_back(load_json_file((L->mc_samples > 0 ? mc : fast) + "/metrics.json"));
  }
  std::cout << "\n" << pc.name << ", level " << L->name << " (" << L->note << "), freerun " << version() << "\n\n"
            << metrics_table(names_done, metrics) << "\nwork directory: " << work << "\n";
}

}  // namespace

void add_pipeline_commands(CLI::App& app) {
  auto* cmd = app.add_subcommand("pipeline", "Captive runs -> identification -> fast predictions -> reports, skipping up-to-date stages");
  static std::string file, level = "quick", out;
  static std::vector<std::string> force;
  cmd->add_option("case", file, "pipeline JSON")->required()->check(CLI::ExistingFile);
  cmd->add_option("--level", level, "level of the case to run")->capture_default_str();
  cmd->add_option("-o,--output", out, "work directory (default out/pipeline/<name>-<level>)");
  cmd->add_option("--force", force, "rerun these stages even if up to date ('all' for every stage)");
  set_action(cmd, [] { pipeline_action(file, level, out, force); });
}

}  // namespace freerun::cli
