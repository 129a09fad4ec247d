#include "commands.hpp"

namespace quell::cli {

void add_ss_command(CLI::App&) {}

}  // namespace quell::cli
