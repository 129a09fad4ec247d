// The subcommands of the `quell` command-line tool: each add_*_command registers one (or a
// family of closely related ones) on the application, with its options and its callback.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace quell {
struct DiskMargin;
}

namespace quell::cli {

void add_info_command(CLI::App& app);
void add_poles_command(CLI::App& app);
void add_norm_command(CLI::App& app);
void add_bode_commands(CLI::App& app);  // bode, sigma
void add_c2d_command(CLI::App& app);
void add_sim_commands(CLI::App& app);      // sim, impulse, step
void add_gram_commands(CLI::App& app);     // gram, lyap
void add_riccati_commands(CLI::App& app);  // care, dare
void add_modal_commands(CLI::App& app);    // modal, fe export
void add_ss_command(CLI::App& app);
void add_reduction_commands(CLI::App& app);  // hsv, balreal, reduce
void add_transient_commands(CLI::App& app);  // transient, compare
void add_lqr_commands(CLI::App& app);        // lqr, lqe, lqg
void add_hinf_commands(CLI::App& app);       // augw, hinfsyn, mixsyn
void add_signal_commands(CLI::App& app);     // welch, tfestimate, fft, fir, filter, filtfilt
void add_vibration_commands(CLI::App& app);  // excite, transmissibility
void add_loop_command(CLI::App& app);
void add_hardware_commands(CLI::App& app);  // actuator, sensor
void add_run_command(CLI::App& app);
void add_codegen_commands(CLI::App& app);  // codegen, hil
void add_margin_commands(CLI::App& app);   // margin, allmargin, diskmargin
void add_zero_commands(CLI::App& app);     // zero, dcgain, damp
void add_place_command(CLI::App& app);
void add_minreal_commands(CLI::App& app);  // minreal, ctrb, obsv
void add_d2c_commands(CLI::App& app);      // d2c, d2d
void add_dss_command(CLI::App& app);
void add_era_command(CLI::App& app);
void add_n4sid_command(CLI::App& app);
void add_ident_commands(CLI::App& app);   // ident, modes, fitfrf
void add_robust_commands(CLI::App& app);  // mussv, robstab, wcgain
void add_update_command(CLI::App& app);
void add_sweep_command(CLI::App& app);  // sweep (export, merge)
void add_schedule_command(CLI::App& app);
void add_pil_command(CLI::App& app);
void add_musyn_command(CLI::App& app);
void add_ucover_command(CLI::App& app);

// Prints one JSON object on stdout (the --json result of a subcommand).
void print_json(const nlohmann::json& result);

// Adds the SYS positional argument (a model file, .mat or .json) to a subcommand.
CLI::Option* add_model_argument(CLI::App& command, std::string& path);

// A disk margin as `quell diskmargin --json` prints it (MATLAB diskmargin's field names).
nlohmann::json disk_json(const DiskMargin& d);

// A check the command ran and that failed (quell schedule's unstable frozen loops): thrown after
// the result is printed; main prints "quell: WHAT" on stderr and exits 1 (docs/cli.md).
struct CheckFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace quell::cli
