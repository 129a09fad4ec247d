// Placeholder: the actuator and sensor subcommands.
#include "commands.hpp"

namespace quell::cli {

void add_hardware_commands(CLI::App& /*app*/) {}

}  // namespace quell::cli
