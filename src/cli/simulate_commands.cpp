#include "cli/commands.hpp"

namespace freerun::cli {
void add_simulate_commands(CLI::App&) {}
}  // namespace freerun::cli
