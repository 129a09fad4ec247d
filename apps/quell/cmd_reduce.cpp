#include "commands.hpp"

namespace quell::cli {

void add_reduction_commands(CLI::App&) {}

}  // namespace quell::cli
