// The `freerun` executable: the subcommands of app/*.cpp, and the one place outcomes
// become exit statuses (app/commands.hpp: 0 done, 2 bad input, 3 the run failed, and
// nothing else).
#include <filesystem>
#include <iostream>
#include <new>

#include "app/commands.hpp"
#include "freerun/input_error.hpp"
#include "freerun/input_files.hpp"
#include "freerun/resource_limits.hpp"
#include "freerun/version.hpp"

namespace freerun::cli {
namespace {
std::function<void()> pending_action;
}

void set_action(CLI::App* cmd, std::function<void()> action) {
  cmd->callback([action] { pending_action = action; });
}

FileToFolder add_file_to_folder(CLI::App* cmd, const std::string& name, const std::string& input_help,
                                const std::string& output_help) {
  FileToFolder o;
  cmd->add_option(name, *o.input, input_help)->required();
  cmd->add_option("-o,--output", *o.output, output_help)->required();
  return o;
}

const CLI::Validator& readable_file() {
  static const CLI::Validator v(
      [](std::string& path) -> std::string {
        if (const auto problem = file_problem(path)) return path + ": expected a readable file, found " + *problem;
        return {};
      },
      "FILE");
  return v;
}

}  // namespace freerun::cli

int main(int argc, char** argv) {
  using namespace freerun;
  CLI::App app{"freerun " + std::string(version()) +
               ": submarine manoeuvring prediction (fast coefficient model and URANS CFD)"};
  app.set_version_flag("--version", std::string(version()));
  app.footer(cli::exit_status_help);
  app.require_subcommand(1);
  app.fallthrough();
  std::string memory_limit;
  bool allow_large = false;
  app.add_flag("--allow-large", allow_large,
               "mesh and solve even when the estimated memory exceeds the limit (see --memory-limit)");
  app.add_option("--memory-limit", memory_limit,
                 "memory a mesh or solver may use, e.g. 8G or 512M (default: the machine's available memory)");
  cli::add_simulate_commands(app);
  cli::add_identification_commands(app);
  cli::add_cfd_commands(app);
  cli::add_compare_commands(app);
  cli::add_pipeline_commands(app);
  cli::add_propeller_commands(app);
  cli::add_geometry_command(app);
  cli::add_schema_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const CLI::ParseError& e) {
    std::cerr << "freerun: bad input:\n  " << e.what() << "\n(freerun " << (argc > 1 ? argv[1] : "")
              << " --help lists the options)\n";
    return 2;
  }
  try {
    set_memory_limit(memory_limit, allow_large);
    if (cli::pending_action) cli::pending_action();
  } catch (const InputError& e) {
    std::cerr << "freerun: bad input:\n";
    for (const auto& d : e.diagnostics()) std::cerr << "  " << d.message() << "\n";
    return 2;
  } catch (const cli::RunFailure& e) {
    std::cerr << "freerun: run failed: " << e.what() << "\n";
    return 3;
  } catch (const std::bad_alloc&) {
    std::cerr << "freerun: run failed: out of memory\n";
    return 3;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "freerun: run failed: " << e.path1().string() << ": " << e.code().message() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "freerun: run failed: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
