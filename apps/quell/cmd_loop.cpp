// Placeholder: the loop subcommand.
#include "commands.hpp"

namespace quell::cli {

void add_loop_command(CLI::App& /*app*/) {}

}  // namespace quell::cli
