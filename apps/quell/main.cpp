// quell: the command-line front end. Exit codes: 0 success, 2 bad input or usage (the message
// names the input and what is wrong) or memory exhausted, 3 an internal error (a bug: please
// report it).
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "commands.hpp"
#include "quell/base/error.hpp"
#include "quell/base/heap.hpp"
#include "quell/base/utf8.hpp"

namespace quell::cli {

void print_json(const nlohmann::json& result) { std::cout << result.dump() << '\n'; }

CLI::Option* add_model_argument(CLI::App& command, std::string& path) {
  return command.add_option("SYS", path, "state-space model file (.mat or .json)")->required();
}

}  // namespace quell::cli

namespace {

// The commands each add_*_command registers. A run registers only the family of the command it
// names (argv[1]): building every command's options was 40 % of a command's start.
struct CommandFamily {
  std::string_view names;  // separated by spaces
  void (*add)(CLI::App&);
};

constexpr std::array kFamilies{
    CommandFamily{"info", quell::cli::add_info_command},
    CommandFamily{"poles", quell::cli::add_poles_command},
    CommandFamily{"norm", quell::cli::add_norm_command},
    CommandFamily{"bode sigma", quell::cli::add_bode_commands},
    CommandFamily{"c2d thiran", quell::cli::add_c2d_command},
    CommandFamily{"sim impulse step initial", quell::cli::add_sim_commands},
    CommandFamily{"gram lyap", quell::cli::add_gram_commands},
    CommandFamily{"care dare", quell::cli::add_riccati_commands},
    CommandFamily{"modal fe", quell::cli::add_modal_commands},
    CommandFamily{"ss", quell::cli::add_ss_command},
    CommandFamily{"hsv balreal reduce balred", quell::cli::add_reduction_commands},
    CommandFamily{"transient compare", quell::cli::add_transient_commands},
    CommandFamily{"lqr lqe lqg", quell::cli::add_lqr_commands},
    CommandFamily{"augw hinfsyn mixsyn h2syn", quell::cli::add_hinf_commands},
    CommandFamily{"welch tfestimate fft fir filter filtfilt", quell::cli::add_signal_commands},
    CommandFamily{"excite transmissibility", quell::cli::add_vibration_commands},
    CommandFamily{"loop", quell::cli::add_loop_command},
    CommandFamily{"actuator sensor design-feasible", quell::cli::add_hardware_commands},
    CommandFamily{"run", quell::cli::add_run_command},
    CommandFamily{"codegen hil", quell::cli::add_codegen_commands},
    CommandFamily{"margin allmargin diskmargin", quell::cli::add_margin_commands},
    CommandFamily{"zero dcgain damp", quell::cli::add_zero_commands},
    CommandFamily{"place", quell::cli::add_place_command},
    CommandFamily{"minreal ctrb obsv", quell::cli::add_minreal_commands},
    CommandFamily{"d2c d2d", quell::cli::add_d2c_commands},
    CommandFamily{"dss", quell::cli::add_dss_command},
    CommandFamily{"era", quell::cli::add_era_command},
    CommandFamily{"n4sid", quell::cli::add_n4sid_command},
    CommandFamily{"mussv robstab wcgain", quell::cli::add_robust_commands},
    CommandFamily{"update", quell::cli::add_update_command},
    CommandFamily{"sweep", quell::cli::add_sweep_command},
    CommandFamily{"ident modes fitfrf", quell::cli::add_ident_commands},
    CommandFamily{"schedule", quell::cli::add_schedule_command},
    CommandFamily{"pil", quell::cli::add_pil_command},
    CommandFamily{"musyn", quell::cli::add_musyn_command},
    CommandFamily{"ucover", quell::cli::add_ucover_command},
};

std::vector<std::string> split_names(std::string_view names) {
  std::vector<std::string> result;
  while (!names.empty()) {
    const std::size_t end = std::min(names.find(' '), names.size());
    result.emplace_back(names.substr(0, end));
    names.remove_prefix(std::min(end + 1, names.size()));
  }
  return result;
}

std::vector<std::string> subcommand_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands({})) names.push_back(command->get_name());
  return names;
}

// Every family, each checked against its entry of kFamilies (a command missing from the table
// would only be slower to start; one listed but not registered would be unreachable).
void add_all_commands(CLI::App& app) {
  for (const CommandFamily& family : kFamilies) {
    const std::size_t before = app.get_subcommands({}).size();
    family.add(app);
    std::vector<std::string> added = subcommand_names(app);
    added.erase(added.begin(), added.begin() + static_cast<std::ptrdiff_t>(before));
    if (added != split_names(family.names))
      throw std::logic_error(fmt::format("the command table lists \"{}\" for commands \"{}\"",
                                         family.names, fmt::join(added, " ")));
  }
}

// The family that defines `command`, else every family (help, --version, a misspelt command:
// CLI11 then lists or suggests them all).
void add_commands(CLI::App& app, std::string_view command) {
  for (const CommandFamily& family : kFamilies) {
    const std::vector<std::string> names = split_names(family.names);
    if (std::find(names.begin(), names.end(), command) != names.end()) {
      family.add(app);
      return;
    }
  }
  add_all_commands(app);
}

}  // namespace

int main(int argc, char** argv) {
  quell::keep_freed_memory();
  constexpr int kCheckFailed = 1;
  constexpr int kBadInput = 2;
  constexpr int kInternalError = 3;
  CLI::App app{"quell: active vibration control of flexible structures and manipulators"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "quell 0.1.0");
  try {
    add_commands(app, argc > 1 ? std::string_view(argv[1]) : std::string_view());
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "quell: {} (run with --help for usage)\n", quell::valid_utf8(e.what()));
    return kBadInput;
  } catch (const quell::Error& e) {
    fmt::print(stderr, "quell: error: {}\n", quell::valid_utf8(e.what()));
    return kBadInput;
  } catch (const quell::cli::CheckFailed& e) {
    fmt::print(stderr, "quell: {}\n", quell::valid_utf8(e.what()));
    return kCheckFailed;
  } catch (const std::bad_alloc&) {
    // A request larger than the memory the process may have (not a bug: the input asked for it).
    fmt::print(stderr, "quell: error: out of memory (the inputs ask for more than is available)\n");
    return kBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "quell: internal error: {}\n", quell::valid_utf8(e.what()));
    return kInternalError;
  }
  return 0;
}
