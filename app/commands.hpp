#pragma once
// The `freerun` command is wired here: one file per command group, each adding its
// subcommands to the app. Commands only parse options and call the libraries.
//
// Exit status (main.cpp maps every outcome to one of these; `freerun --help` lists them):
//   0  done
//   2  bad input: a file, key or option that is missing, unreadable or out of its domain,
//      an output path that cannot be a folder, an output folder another writer holds;
//      the message names the file and key (or the option); nothing is written
//   3  the run failed: diverged, did not converge, a fit that failed, a resource the
//      machine lacks, or an internal error; the message says what and where
// and nothing else (CLI11's own parse errors, 105 and the like, are mapped to 2).
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace freerun::cli {

/// A run that failed for a physical or numerical reason (exit status 3).
class RunFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The exit statuses, for `freerun --help`.
inline constexpr const char* exit_status_help =
    "Exit status: 0 done; 2 bad input (the message names the file and key or the option; nothing "
    "written); 3 the run failed (diverged, did not converge, out of a resource); nothing else.";

/// Check of an option naming an input file: "FILE: expected a readable file, found a
/// directory" (and "no such file", "unreadable"), so that CLI11 reports it as bad input.
const CLI::Validator& readable_file();

/// Register a subcommand's action; errors are mapped to exit codes by main().
void set_action(CLI::App* cmd, std::function<void()> action);

/// The options of a command that turns one input file into one output folder: the
/// required positional `name` and the required -o,--output.
struct FileToFolder {
  std::shared_ptr<std::string> input = std::make_shared<std::string>();
  std::shared_ptr<std::string> output = std::make_shared<std::string>();
};
FileToFolder add_file_to_folder(CLI::App* cmd, const std::string& name, const std::string& input_help,
                                const std::string& output_help);

void add_simulate_commands(CLI::App& app);  // simulate, sweep, check, main-job
void add_identification_commands(CLI::App& app);  // captive --model rom, identify
void add_cfd_commands(CLI::App& app);       // mesh, cfd ...
void add_cfd_captive_command(CLI::App& cfd_group);  // cfd captive (cfd_captive_command.cpp)
void add_cfd_freerun_command(CLI::App& cfd_group);  // cfd simulate (cfd_freerun_command.cpp)
void add_compare_commands(CLI::App& app);   // compare
void add_pipeline_commands(CLI::App& app);  // pipeline
void add_propeller_commands(CLI::App& app);  // propeller geometry (propeller_command.cpp)
void add_geometry_command(CLI::App& app);   // geometry (geometry_command.cpp)
void add_schema_commands(CLI::App& app);    // schema, keys (schema_command.cpp)

/// A CLI11 check of a numeric option against the key table's domain of the same quantity
/// in a case file (`kind`, JSON path `path`), so that both have one domain; the message
/// names the option (CLI11 prefixes it) and the domain.
CLI::Validator key_domain(const std::string& kind, const std::string& path);

/// `freerun check FILES`: each file loaded by the loader of its kind; throws InputError
/// naming every error found.
void check_files(const std::vector<std::string>& files);

/// `freerun check` for the CFD and pipeline file types ("cfd_case", "cfd_mesh",
/// "cfd_freerun", "cfd_captive", "openfoam_settings", "openfoam_snappy_mesh", "pipeline"):
/// false for another type; throws InputError naming every error it finds.
bool check_cfd_file(const std::string& tag, const std::string& file);
bool check_pipeline_file(const std::string& tag, const std::string& file);
/// `freerun check` for "propeller" case files.
bool check_propeller_file(const std::string& tag, const std::string& file);

}  // namespace freerun::cli
