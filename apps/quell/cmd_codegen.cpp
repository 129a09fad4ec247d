// Placeholder: `quell codegen` and `quell hil` (issue 8).
#include "commands.hpp"

namespace quell::cli {

void add_codegen_commands(CLI::App& /*app*/) {}

}  // namespace quell::cli
