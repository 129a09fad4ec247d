// Placeholder: the excite, transmissibility subcommands.
#include "commands.hpp"

namespace quell::cli {

void add_vibration_commands(CLI::App& /*app*/) {}

}  // namespace quell::cli
