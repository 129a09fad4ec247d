#include "commands.hpp"

namespace quell::cli {

void add_transient_commands(CLI::App&) {}

}  // namespace quell::cli
