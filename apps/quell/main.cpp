// quell: the command-line front end. Exit codes: 0 success, 2 bad input or usage (the message
// names the input and what is wrong) or memory exhausted, 3 an internal error (a bug: please
// report it).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>

#include "commands.hpp"
#include "dss_command.hpp"
#include "quell/base/error.hpp"
#include "quell/base/heap.hpp"
#include "quell/base/utf8.hpp"

namespace quell::cli {

void print_json(const nlohmann::json& result) { std::cout << result.dump() << '\n'; }

CLI::Option* add_model_argument(CLI::App& command, std::string& path) {
  return command.add_option("SYS", path, "state-space model file (.mat or .json)")->required();
}

}  // namespace quell::cli

int main(int argc, char** argv) {
  quell::keep_freed_memory();
  constexpr int kBadInput = 2;
  constexpr int kInternalError = 3;
  CLI::App app{"quell: active vibration control of flexible structures and manipulators"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "quell 0.1.0");
  quell::cli::add_info_command(app);
  quell::cli::add_poles_command(app);
  quell::cli::add_norm_command(app);
  quell::cli::add_bode_commands(app);
  quell::cli::add_c2d_command(app);
  quell::cli::add_sim_commands(app);
  quell::cli::add_gram_commands(app);
  quell::cli::add_riccati_commands(app);
  quell::cli::add_modal_commands(app);
  quell::cli::add_ss_command(app);
  quell::cli::add_reduction_commands(app);
  quell::cli::add_transient_commands(app);
  quell::cli::add_lqr_commands(app);
  quell::cli::add_hinf_commands(app);
  quell::cli::add_signal_commands(app);
  quell::cli::add_vibration_commands(app);
  quell::cli::add_loop_command(app);
  quell::cli::add_hardware_commands(app);
  quell::cli::add_run_command(app);
  quell::cli::add_codegen_commands(app);
  quell::cli::add_margin_commands(app);
  quell::cli::add_zero_commands(app);
  quell::cli::add_place_command(app);
  quell::cli::add_minreal_commands(app);
  quell::cli::add_d2c_commands(app);
  quell::cli::add_dss_command(app);
  try {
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
