#include <iostream>

#include "app/commands.hpp"
#include "freerun/input_error.hpp"
#include "freerun/version.hpp"

namespace freerun::cli {
namespace {
std::function<void()> pending_action;
}

void set_action(CLI::App* cmd, std::function<void()> action) {
  cmd->callback([action] { pending_action = action; });
}

}  // namespace freerun::cli

int main(int argc, char** argv) {
  using namespace freerun;
  CLI::App app{"freerun " + std::string(version()) +
               ": submarine manoeuvring prediction (fast coefficient model and URANS CFD)"};
  app.set_version_flag("--version", std::string(version()));
  app.require_subcommand(1);
  cli::add_simulate_commands(app);
  cli::add_identification_commands(app);
  cli::add_cfd_commands(app);
  cli::add_compare_commands(app);
  cli::add_pipeline_commands(app);
  cli::add_propeller_commands(app);
  cli::add_geometry_command(app);
  cli::add_schema_commands(app);
  CLI11_PARSE(app, argc, argv);
  try {
    if (cli::pending_action) cli::pending_action();
  } catch (const InputError& e) {
    std::cerr << "freerun: bad input:\n";
    for (const auto& d : e.diagnostics()) std::cerr << "  " << d.message() << "\n";
    return 2;
  } catch (const cli::RunFailure& e) {
    std::cerr << "freerun: run failed: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "freerun: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
