// Placeholder: the welch, tfestimate, fft, fir, filter, filtfilt subcommands.
#include "commands.hpp"

namespace quell::cli {

void add_signal_commands(CLI::App& /*app*/) {}

}  // namespace quell::cli
