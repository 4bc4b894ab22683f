// `freerun captive --model rom` and `freerun identify`: issue 3.
#include "cli/commands.hpp"

namespace freerun::cli {
void add_identification_commands(CLI::App&) {}
}  // namespace freerun::cli
