// `freerun simulate`, `freerun sweep`, `freerun check`, `freerun terms`.
#include <filesystem>
#include <map>
#include <optional>
#include <fstream>
#include <iostream>
#include <iomanip>
#include <sstream>

#include "app/commands.hpp"
#include "freerun/coefficients.hpp"
#include "freerun/hydrodynamic_terms.hpp"
#include "freerun/json_input.hpp"
#include "freerun/manoeuvre.hpp"
#include "freerun/metrics.hpp"
#include "freerun/output_dir.hpp"
#include "freerun/input_files.hpp"
#include "freerun/trajectory.hpp"
#include "freerun/vehicle.hpp"
#include "freerun/report.hpp"
#include "freerun/svg_plot.hpp"
#include "freerun/version.hpp"
#include "identification/captive_programme.hpp"
#include "identification/captive_record.hpp"
#include "rom/monte_carlo.hpp"
#include "rom/output_error_fit.hpp"
#include "rom/simulator.hpp"
#include "rom/sweep.hpp"

namespace freerun::cli {
namespace {

struct RomOptions {
  std::string integrator = "cvode-bdf";
  double rtol = 1e-8;
  double atol = 1e-10;
  double rk4_step = 1e-3;
  std::string attitude = "quaternion";
  /// The options' domains, each error naming its option.
  void check(Diagnostics& d) const {
    if (!(rtol > 0 && rtol < 1)) d.add("", "--rtol", "a relative tolerance between 0 and 1", format_number(rtol));
    if (!(atol > 0)) d.add("", "--atol", "a positive absolute tolerance", format_number(atol));
    if (!(rk4_step > 0)) d.add("", "--rk4-step", "a positive step, s", format_number(rk4_step));
  }
  rom::SimulationSettings settings() const {
    rom::SimulationSettings s;
    s.integrator.method = integrator;
    s.integrator.rtol = rtol;
    s.integrator.atol = atol;
    s.integrator.rk4_step = rk4_step;
    s.attitude = attitude == "euler" ? rom::Attitude::euler : rom::Attitude::quaternion;
    return s;
  }
};

void add_rom_options(CLI::App* cmd, RomOptions& o) {
  cmd->add_option("--integrator", o.integrator, "ODE integrator: " + rom::integrator_method_list())
      ->check(CLI::IsMember(rom::integrator_methods()))
      ->capture_default_str();
  cmd->add_option("--rtol", o.rtol, "relative tolerance (CVODE, ARKODE, exprk4)")->capture_default_str();
  cmd->add_option("--atol", o.atol, "absolute tolerance (CVODE, ARKODE, exprk4)")->capture_default_str();
  cmd->add_option("--rk4-step", o.rk4_step, "step of the RK4 reference integrator, s")->capture_default_str();
  cmd->add_option("--attitude", o.attitude, "attitude integration: quaternion or euler")
      ->check(CLI::IsMember({"quaternion", "euler"}))
      ->capture_default_str();
}

CoefficientSet coefficients_for(const Vehicle& v, const std::string& option) {
  const std::string path = option.empty() ? v.coefficients_file : option;
  if (path.empty())
    throw InputError(v.file, "/coefficients",
                     "a coefficient file (in the vehicle file or with --coefficients)", "none");
  if (!option.empty()) require_file_reference("", "--coefficients", option, "a readable coefficient file");
  CoefficientSet c = load_coefficients(path);
  if (std::abs(c.reference_length - v.reference_length) > 1e-9 * v.reference_length)
    throw InputError(path, "/reference_length_m",
                     "the reference length of " + v.file + " (" + format_number(v.reference_length) + " m)",
                     format_number(c.reference_length) + " m");
  c.provenance["file"] = path;
  return c;
}

void simulate_action(const std::string& vehicle_file, const std::vector<std::string>& manoeuvre_files,
                     const std::string& coeff_file, const std::string& out_dir, const RomOptions& o) {
  // read and check everything before any run
  const Vehicle v = load_vehicle(vehicle_file);
  const CoefficientSet c = coefficients_for(v, coeff_file);
  std::vector<Manoeuvre> ms;
  Diagnostics diag;
  for (const auto& f : manoeuvre_files) {
    try {
      ms.push_back(parse_manoeuvre(load_json_file(f), f, diag));
      check_manoeuvre_against_vehicle(ms.back(), v, diag);
      for (std::size_t k = 0; k + 1 < ms.size(); ++k)
        if (ms[k].name == ms.back().name)
          diag.add(f, "/name", "a name no other manoeuvre of the command has (each run gets a folder of that name)",
                   "\"" + ms.back().name + "\", as in " + ms[k].file);
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) diag.add(d);
    }
  }
  o.check(diag);
  diag.throw_if_any();
  const auto s = o.settings();
  std::string err;
  if (!s.IsValid(&err)) throw InputError("", "--integrator", "valid integrator settings", err);
  std::optional<OutputDir> dir;
  if (!out_dir.empty()) dir.emplace(out_dir, OutputDir::Mode::staged);
  std::vector<rom::SimulationResult> results = rom::run_parallel(v, c, ms, s, 0);
  for (std::size_t i = 0; i < results.size(); ++i)
    if (results[i].summary.status != rom::RunStatus::completed)
      throw RunFailure(ms[i].name + " (" + ms[i].file + "): " + results[i].summary.message +
                       "; no output written");
  std::vector<std::string> names;
  std::vector<nlohmann::json> metrics;
  for (std::size_t i = 0; i < results.size(); ++i) {
    names.push_back(ms[i].name);
    metrics.push_back(results[i].metrics);
    if (dir) rom::write_simulation(results.size() == 1 ? dir->path() : dir->path() + "/" + ms[i].name, results[i], c);
  }
  if (dir) dir->commit();
  std::cout << v.name << ", coefficients " << c.provenance.value("file", "") << "\n"
            << "freerun " << version() << ", fast model (" << o.integrator << ")\n\n"
            << metrics_table(names, metrics);
  if (!out_dir.empty()) std::cout << "\nwritten to " << out_dir << "\n";
}

void sweep_action(const std::string& file, const std::string& out_dir, unsigned threads,
                  const RomOptions& o) {
  const auto def = rom::load_sweep(file);
  const Vehicle base = load_vehicle(def.vehicle_file);
  const CoefficientSet c = coefficients_for(base, def.coefficients_file);
  const auto cases = rom::sweep_cases(def);
  Diagnostics options;
  o.check(options);
  options.throw_if_any();
  std::string err;
  if (!o.settings().IsValid(&err)) throw InputError("", "--integrator", "valid integrator settings", err);
  std::optional<OutputDir> dir;
  if (!out_dir.empty()) dir.emplace(out_dir, OutputDir::Mode::staged);
  const auto results = rom::run_parallel(cases, c, o.settings(), threads);
  std::vector<std::string> keys;
  for (const auto& r : results)
    for (auto it = r.metrics.begin(); it != r.metrics.end(); ++it)
      if ((it->is_number() || it->is_null()) && std::find(keys.begin(), keys.end(), it.key()) == keys.end())
        keys.push_back(it.key());
  std::ostringstream csv;
  csv.precision(10);
  for (const auto& p : def.parameters) csv << p.key << ",";
  csv << "status";
  for (const auto& k : keys) csv << "," << k;
  csv << "\n";
  std::vector<std::string> names;
  std::vector<nlohmann::json> ms;
  for (std::size_t i = 0; i < results.size(); ++i) {
    for (double x : cases[i].values) csv << x << ",";
    const bool ok = results[i].summary.status == rom::RunStatus::completed;
    csv << (ok ? "completed" : "failed");
    for (const auto& k : keys) {
      csv << ",";
      if (ok && results[i].metrics.contains(k) && results[i].metrics[k].is_number())
        csv << results[i].metrics[k].get<double>();
    }
    csv << "\n";
    names.push_back(cases[i].manoeuvre.name);
    ms.push_back(ok ? results[i].metrics : nlohmann::json{{"failed", results[i].summary.message}});
  }
  std::cout << metrics_table(names, ms);
  if (dir) {
    const std::string& out_dir = dir->path();
    write_text_atomic(out_dir + "/sweep.csv", csv.str());
    nlohmann::json side = {{"freerun_version", version()}, {"sweep", file},
                           {"vehicle", base.resolved}, {"coefficients", c.provenance.value("file", "")},
                           {"base_manoeuvre", def.base_manoeuvre}, {"settings", rom::to_json(o.settings())}};
    for (const auto& p : def.parameters) side["parameters"][p.key] = p.values;
    for (std::size_t i = 0; i < results.size(); ++i)
      if (results[i].summary.status != rom::RunStatus::completed)
        side["failed"].push_back({{"case", cases[i].manoeuvre.name}, {"message", results[i].summary.message}});
    write_json_atomic(out_dir + "/sweep.json", side);
    // what-if plots: each headline metric against the parameter with the most values,
    // one line per value of the other (sweeps of one or two parameters)
    const std::vector<std::string> plotted = {"advance_L", "transfer_L", "tactical_diameter_L", "turning_radius_L",
                                              "overshoot1_deg", "overshoot2_deg", "max_depth_change_m",
                                              "max_pitch_change_deg", "max_roll_deg", "steady_speed_ratio"};
    int n_plots = 0;
    const std::size_t np = def.parameters.size();
    const std::size_t xi = (np == 2 && def.parameters[1].values.size() > def.parameters[0].values.size()) ? 1 : 0;
    const std::size_t si = 1 - xi;
    for (const auto& k : np <= 2 ? plotted : std::vector<std::string>{}) {
      Plot plot;
      plot.title = k + " against " + def.parameters[xi].key;
      plot.x_label = def.parameters[xi].key;
      plot.y_label = k;
      std::map<double, PlotSeries> lines;
      for (std::size_t i = 0; i < results.size(); ++i) {
        if (results[i].summary.status != rom::RunStatus::completed || !results[i].metrics.contains(k) ||
            !results[i].metrics[k].is_number())
          continue;
        const double key2 = np == 2 ? cases[i].values[si] : 0.0;
        auto& ser = lines[key2];
        ser.label = np == 2 ? def.parameters[si].key + " = " + format_number(key2) : k;
        ser.x.push_back(cases[i].values[xi]);
        ser.y.push_back(results[i].metrics[k].get<double>());
      }
      if (lines.empty()) continue;
      for (auto& [key2, ser] : lines) plot.series.push_back(ser);
      write_text_atomic(out_dir + "/sweep-" + k + ".svg", render_svg(plot));
      ++n_plots;
    }
    dir->commit();
    std::cout << "\nwritten to " << dir->final_path() << "/sweep.csv, sweep.json and " << n_plots << " plots\n";
  }
}

void montecarlo_action(const std::string& vehicle_file, const std::string& manoeuvre_file,
                       const std::string& coeff_file, const std::string& out_dir, int samples, unsigned seed,
                       double coverage, const RomOptions& o) {
  const Vehicle v = load_vehicle(vehicle_file);
  const CoefficientSet c = coefficients_for(v, coeff_file);
  Diagnostics diag;
  const Manoeuvre m = parse_manoeuvre(load_json_file(manoeuvre_file), manoeuvre_file, diag);
  check_manoeuvre_against_vehicle(m, v, diag);
  rom::MonteCarloSettings mc;
  mc.samples = samples;
  mc.seed = seed;
  mc.coverage = coverage;
  std::string err;
  if (!mc.IsValid(&err)) diag.add("", "--samples/--coverage", err, "");
  o.check(diag);
  if (diag.empty() && !o.settings().IsValid(&err)) diag.add("", "--integrator", "valid integrator settings", err);
  std::vector<std::size_t> terms;
  rom::coefficient_covariance(c, &terms);
  if (terms.empty())
    diag.add(c.provenance.value("file", ""), "/terms", "coefficients with standard errors (an identified set)",
             "no term has a std_error");
  diag.throw_if_any();
  OutputDir dir(out_dir, OutputDir::Mode::staged);
  const auto r = rom::monte_carlo(v, c, m, o.settings(), mc);
  if (r.nominal.summary.status != rom::RunStatus::completed)
    throw RunFailure(m.name + ": " + r.nominal.summary.message + "; no output written");
  const std::string& out = dir.path();
  rom::write_simulation(out, r.nominal, c);
  Trajectory lo = r.nominal.trajectory, hi = r.nominal.trajectory;
  lo.samples = r.band_low;
  hi.samples = r.band_high;
  write_trajectory_csv(out + "/band-low.csv", lo);
  write_trajectory_csv(out + "/band-high.csv", hi);
  nlohmann::json u = {{"freerun_version", version()}, {"samples", samples}, {"seed", seed},
                      {"coverage", coverage}, {"failed_samples", r.failed},
                      {"uncertain_terms", terms.size()}, {"metric_intervals", r.metric_intervals},
                      {"metric_statistics", r.metric_statistics},
                      {"note", "coefficients drawn from the multivariate normal of their values, standard errors "
                               "and correlations; bands are pointwise quantiles of each channel"}};
  write_json_atomic(out + "/uncertainty.json", u);
  dir.commit();
  std::vector<std::string> names{m.name};
  std::vector<nlohmann::json> ms{r.nominal.metrics};
  std::cout << metrics_table(names, ms) << "\n" << 100 * coverage << " % intervals over " << samples
            << " samples (" << r.failed << " failed):\n";
  for (auto it = r.metric_intervals.begin(); it != r.metric_intervals.end(); ++it)
    std::cout << "  " << std::left << std::setw(28) << it.key() << "[" << (*it)[0].get<double>() << ", "
              << (*it)[1].get<double>() << "]\n";
  std::cout << "written to " << out_dir << "\n";
}

void refine_action(const std::string& vehicle_file, const std::string& coeff_file,
                   const std::vector<std::string>& runs, const std::vector<std::string>& terms,
                   const std::string& out_file, const RomOptions& o) {
  const Vehicle v = load_vehicle(vehicle_file);
  const CoefficientSet prior = coefficients_for(v, coeff_file);
  std::vector<rom::RefinementTarget> targets;
  Diagnostics diag;
  check_output_file(out_file);
  for (const auto& r : runs) {
    const std::string side = r + "/trajectory.json";
    try {
      require_complete(r, "a run directory");
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) diag.add(d);
      continue;
    }
    if (!std::filesystem::exists(side)) {
      diag.add(r, "", "a run directory with trajectory.csv and trajectory.json (the manoeuvre it flew)", "no trajectory.json");
      continue;
    }
    const auto j = load_json_file(side);
    const std::string mf = j.value("manoeuvre", nlohmann::json::object()).value("file", std::string());
    if (const auto problem = file_problem(mf)) {
      diag.add(side, "/manoeuvre/file", "the readable manoeuvre file the run flew", "\"" + mf + "\": " + *problem);
      continue;
    }
    rom::RefinementTarget t;
    t.manoeuvre = parse_manoeuvre(load_json_file(mf), mf, diag);
    t.trajectory = read_trajectory_csv(r + "/trajectory.csv");
    targets.push_back(std::move(t));
  }
  rom::RefinementOptions opt;
  opt.terms = terms;
  opt.simulation = o.settings();
  std::string err;
  if (!opt.IsValid(&err)) diag.add("", "--terms", "valid refinement options", err);
  diag.throw_if_any();
  const auto res = rom::refine_coefficients(v, prior, targets, opt);
  std::cout << res.message << "\ntrajectory misfit (weighted RMS) " << res.initial_rms << " -> " << res.final_rms
            << "\n\n" << std::left << std::setw(10) << "term" << std::setw(14) << "prior" << std::setw(14) << "refined"
            << std::setw(14) << "posterior SE" << "shift (prior SE)\n";
  for (const auto& t : res.terms)
    std::cout << std::setw(10) << t.name << std::setw(14) << t.prior << std::setw(14) << t.refined << std::setw(14)
              << t.posterior_std_error << t.shift_in_prior_sigmas() << "\n";
  if (!res.converged) throw RunFailure("refinement did not converge: " + res.message + "; no file written");
  CoefficientSet out = res.refined;
  out.provenance["refinement"]["freerun_version"] = version();
  out.provenance["refinement"]["runs"] = runs;
  out.provenance["refinement"]["prior"] = prior.provenance.value("file", "");
  write_json_atomic(out_file, to_json(out));
  std::cout << "\nwritten to " << out_file << "\n";
}

// `check` runs the checks of the commands that read each file: a vehicle with the
// coefficient file it names (as `simulate` pairs them), a sweep with its cases (as `sweep`),
// a pipeline with every level's inputs (as `pipeline` before it writes), and every
// manoeuvre and captive record against the vehicle (--vehicle, or the one vehicle among
// the files), as `simulate` and `identify --vehicle` check them.
void check_action(const std::vector<std::string>& files, const std::string& vehicle_option) {
  Diagnostics all;
  std::vector<Vehicle> vehicles;
  std::vector<Manoeuvre> manoeuvres;
  std::vector<identification::CaptiveRecord> records;
  std::vector<identification::CaptiveProgramme> programmes;
  for (const auto& f : files) {
    try {
      const auto j = load_json_file(f);
      const std::string tag = j.is_object() ? j.value("freerun", std::string()) : std::string();
      Diagnostics d;
      if (tag == "vehicle") {
        const Vehicle v = parse_vehicle(j, f, d);
        if (d.empty() && !v.coefficients_file.empty()) {
          try {
            coefficients_for(v, "");
          } catch (const InputError& e) {
            for (const auto& x : e.diagnostics()) d.add(x);
          }
        }
        if (d.empty()) vehicles.push_back(v);
      } else if (tag == "manoeuvre") {
        const Manoeuvre m = parse_manoeuvre(j, f, d);
        if (d.empty()) manoeuvres.push_back(m);
      } else if (tag == "coefficients") {
        parse_coefficients(j, f, d);
      } else if (tag == "sweep") {
        const auto def = rom::load_sweep(f);
        const Vehicle base = load_vehicle(def.vehicle_file);
        coefficients_for(base, def.coefficients_file);
        (void)rom::sweep_cases(def);
      } else if (tag == "captive_programme") {
        auto prog = identification::parse_programme(j, f, d);
        if (d.empty()) programmes.push_back(std::move(prog));
      } else if (tag == "captive_record") {
        records.push_back(identification::read_record(f));
      } else if (tag == "reference_metrics") {
        load_reference_data(f);
      } else if (check_cfd_file(tag, f) || check_pipeline_file(tag, f) || check_propeller_file(tag, f)) {
      } else {
        d.add(f, "/freerun",
              "a file type: \"vehicle\", \"manoeuvre\", \"coefficients\", \"sweep\", \"captive_programme\", "
              "\"captive_record\", \"reference_metrics\", \"pipeline\", \"cfd_case\", \"cfd_mesh\", "
              "\"cfd_freerun\", \"cfd_captive\", \"body_geometry\", \"openfoam_settings\", \"openfoam_snappy_mesh\" or \"propeller\"",
              tag.empty() ? "no 'freerun' key" : "\"" + tag + "\"");
      }
      if (d.empty()) std::cout << "ok      " << f << " (" << tag << ")\n";
      else std::cout << "errors  " << f << " (" << d.size() << ")\n";
      all.append(d);
    } catch (const InputError& e) {
      std::cout << "errors  " << f << "\n";
      for (const auto& x : e.diagnostics()) all.add(x);
    }
  }
  // the pairs a command would fly: with one vehicle among the files (or --vehicle), every
  // manoeuvre and record is checked against it; several vehicles are checked on their own
  if (!vehicle_option.empty()) {
    try {
      vehicles = {load_vehicle(vehicle_option)};
    } catch (const InputError& e) {
      for (const auto& x : e.diagnostics()) all.add(x);
      vehicles.clear();
    }
  } else if (vehicles.size() > 1) {
    vehicles.clear();
  }
  for (const auto& v : vehicles)
    for (const auto& m : manoeuvres) {
      Diagnostics d;
      check_manoeuvre_against_vehicle(m, v, d);
      if (!d.empty()) std::cout << "errors  " << m.file << " with " << v.file << " (" << d.size() << ")\n";
      all.append(d);
    }
  for (const auto& v : vehicles)
    for (const auto& p : programmes) {  // as `cfd captive --vehicle` checks them
      Diagnostics d;
      identification::check_programme_against_vehicle(p, v, d);
      if (!d.empty()) std::cout << "errors  " << p.file << " with " << v.file << " (" << d.size() << ")\n";
      all.append(d);
    }
  for (const auto& v : vehicles)
    for (const auto& r : records) {  // as `identify --vehicle` checks them
      Diagnostics d;
      identification::check_record_against_vehicle(r, v, d);
      if (!d.empty()) std::cout << "errors  " << r.label() << " with " << v.file << " (" << d.size() << ")\n";
      all.append(d);
    }
  all.throw_if_any();
}

void terms_action(bool markdown) {
  const auto t = hydrodynamic_terms();
  if (markdown) std::cout << "| term | axis | L power | regressor | origin |\n|---|---|---|---|---|\n";
  for (const auto& x : t) {
    if (markdown)
      std::cout << "| " << x.name << " | " << axis_names[static_cast<int>(x.axis)] << " | " << x.L_power
                << " | " << x.regressor_text() << " | " << x.origin << " |\n";
    else
      std::cout << std::left << std::setw(11) << x.name << axis_names[static_cast<int>(x.axis)] << "  (rho/2) L^"
                << x.L_power << "  " << x.regressor_text() << (x.opt_in ? "  (opt-in: identify --add-term)" : "")
                << "\n";
  }
}

}  // namespace

void check_files(const std::vector<std::string>& files) { check_action(files, ""); }

void add_simulate_commands(CLI::App& app) {
  {
    auto* cmd = app.add_subcommand("simulate", "Run manoeuvres with the fast coefficient model");
    static std::string vehicle, coeff, out;
    static std::vector<std::string> manoeuvres;
    static RomOptions opt;
    cmd->add_option("vehicle", vehicle, "vehicle JSON")->required()->check(readable_file());
    cmd->add_option("manoeuvres", manoeuvres, "manoeuvre JSON files")->required()->check(readable_file());
    cmd->add_option("--coefficients", coeff, "coefficient file (default: the vehicle's)");
    cmd->add_option("-o,--output", out,
                    "output directory: trajectory.csv, trajectory.json, metrics.json (one subfolder per manoeuvre when several)");
    add_rom_options(cmd, opt);
    set_action(cmd, [] { simulate_action(vehicle, manoeuvres, coeff, out, opt); });
  }
  {
    auto* cmd = app.add_subcommand("sweep", "Run a grid of manoeuvre parameters in parallel");
    static std::string file, out;
    static unsigned threads = 0;
    static RomOptions opt;
    cmd->add_option("sweep", file, "sweep JSON")->required()->check(readable_file());
    cmd->add_option("-o,--output", out, "output directory for sweep.csv and sweep.json");
    cmd->add_option("-j,--threads", threads, "threads (0: all cores)")->capture_default_str();
    add_rom_options(cmd, opt);
    set_action(cmd, [] { sweep_action(file, out, threads, opt); });
  }
  {
    auto* cmd = app.add_subcommand("montecarlo", "Carry the coefficients' uncertainty through a manoeuvre");
    static std::string vehicle, manoeuvre, coeff, out;
    static int samples = 200;
    static unsigned seed = 1;
    static double coverage = 0.95;
    static RomOptions opt;
    cmd->add_option("vehicle", vehicle, "vehicle JSON")->required()->check(readable_file());
    cmd->add_option("manoeuvre", manoeuvre, "manoeuvre JSON")->required()->check(readable_file());
    cmd->add_option("--coefficients", coeff, "coefficient file with standard errors (default: the vehicle's)");
    cmd->add_option("--samples", samples, "number of coefficient sets drawn")
        ->check(key_domain("pipeline", "/levels/*/montecarlo/samples"))
        ->capture_default_str();
    cmd->add_option("--seed", seed, "random seed")->capture_default_str();
    cmd->add_option("--coverage", coverage, "central interval, e.g. 0.95")->capture_default_str();
    cmd->add_option("-o,--output", out, "output directory (the nominal run, uncertainty.json, band-low/high.csv)")->required();
    add_rom_options(cmd, opt);
    set_action(cmd, [] { montecarlo_action(vehicle, manoeuvre, coeff, out, samples, seed, coverage, opt); });
  }
  {
    auto* cmd = app.add_subcommand("refine", "Refine coefficients by an output-error fit to free-running trajectories");
    static std::string vehicle, coeff, out;
    static std::vector<std::string> runs, terms;
    static RomOptions opt;
    cmd->add_option("vehicle", vehicle, "vehicle JSON")->required()->check(readable_file());
    cmd->add_option("runs", runs, "run directories (trajectory.csv + trajectory.json) to fit")->required();
    cmd->add_option("--coefficients", coeff, "prior coefficient file (default: the vehicle's)");
    cmd->add_option("--terms", terms, "terms to refine, e.g. --terms Yv Nv Yr Nr Ndr")->required();
    cmd->add_option("-o,--output", out, "refined coefficient file")->required();
    add_rom_options(cmd, opt);
    set_action(cmd, [] { refine_action(vehicle, coeff, runs, terms, out, opt); });
  }
  {
    auto* cmd = app.add_subcommand("check", "Validate case files; report every error at once");
    static std::vector<std::string> files;
    static std::string vehicle;
    cmd->add_option("files", files, "case files")->required();
    cmd->add_option("--vehicle", vehicle,
                    "check the manoeuvres and captive records against this vehicle, as simulate and identify do "
                    "(default: the one vehicle among the files, if there is one)")
        ->check(readable_file());
    set_action(cmd, [] { check_action(files, vehicle); });
  }
  {
    auto* cmd = app.add_subcommand("terms", "List the hydrodynamic term table");
    static bool md = false;
    cmd->add_flag("--markdown", md, "as a markdown table");
    set_action(cmd, [] { terms_action(md); });
  }
}

}  // namespace freerun::cli
