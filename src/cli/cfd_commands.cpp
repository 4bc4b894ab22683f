// `freerun mesh` and `freerun cfd ...`: owned by the cfd/ work (issue 4 onwards).
#include "cli/commands.hpp"

namespace freerun::cli {
void add_cfd_commands(CLI::App&) {}
}  // namespace freerun::cli
