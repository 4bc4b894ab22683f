// `freerun cfd simulate SETTINGS VEHICLE MANOEUVRE -o DIR [--restart]`: the 6-DOF free run
// with the URANS solver as the flow (issue 6; cfd/drivers/free_run.hpp). Exit 3 when the coupling
// or the flow fails (the message names the time and the setting to change).
#include <cstdio>
#include <iostream>

#include "app/commands.hpp"
#include "freerun/output_dir.hpp"
#include "freerun/manoeuvre.hpp"
#include "freerun/vehicle.hpp"

#ifdef FREERUN_HAVE_CFD
#include "cfd/drivers/free_run.hpp"
#endif

namespace freerun::cli {

void add_cfd_freerun_command(CLI::App& cfd_group) {
#ifdef FREERUN_HAVE_CFD
  auto* cmd = cfd_group.add_subcommand(
      "simulate", "Free-running manoeuvre with the URANS solver as the flow (same vehicle and manoeuvre files as `freerun simulate`)");
  auto settings = std::make_shared<std::string>();
  auto vehicle = std::make_shared<std::string>();
  auto manoeuvre = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto restart = std::make_shared<bool>(false);
  cmd->add_option("SETTINGS", *settings, "free-run settings (\"freerun\": \"cfd_freerun\": case, coupling, run-up)")->required();
  cmd->add_option("VEHICLE", *vehicle, "vehicle file")->required();
  cmd->add_option("MANOEUVRE", *manoeuvre, "manoeuvre file")->required();
  cmd->add_option("-o,--output", *out, "output directory")->required();
  cmd->add_flag("--restart", *restart, "continue from DIR/checkpoint.json and checkpoint.bin");
  set_action(cmd, [=] {
    using namespace freerun::cfd;
    const CfdFreeRunSettings s = read_cfd_free_run_settings(*settings);
    const Vehicle v = load_vehicle(*vehicle);
    const Manoeuvre m = load_manoeuvre(*manoeuvre);
    check_cfd_free_run(s, v, m);
    OutputDir dir(*out, OutputDir::Mode::in_place);  // the checkpoints stay for --restart
    CfdFreeRunOptions o;
    o.output_dir = *out;
    o.restart = *restart;
    const CfdFreeRunSummary r = run_cfd_free_run(s, v, m, o);
    if (!r.finished)
      throw RunFailure("free run stopped after " + std::to_string(r.steps) + " steps: " + r.last.message +
                       " (last good state checkpointed in " + *out + ")");
    std::cout << "finished " << r.steps << " steps in " << r.wall_time_s << " s; metrics:\n";
    for (const auto& [k, val] : r.metrics.items())
      if (val.is_number()) std::printf("  %-32s %.4f\n", k.c_str(), val.get<double>());
    dir.commit();
    std::cout << "written to " << *out << "\n";
  });
#else
  (void)cfd_group;
#endif
}

}  // namespace freerun::cli
