// Placeholder: the augw, hinfsyn, mixsyn subcommands.
#include "commands.hpp"

namespace quell::cli {

void add_hinf_commands(CLI::App& /*app*/) {}

}  // namespace quell::cli
