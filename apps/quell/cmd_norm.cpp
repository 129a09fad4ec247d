// quell norm SYS --hinf | --h2: system norms.
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"

namespace quell::cli {
namespace {

struct NormOptions {
  std::string model;
  bool hinf = false;
  bool h2 = false;
  double tol = 1e-10;
  bool json = false;
};

void run_norm(const NormOptions& options) {
  const StateSpace sys = read_model(options.model);
  if (options.hinf) {
    const HinfNorm norm = norm_hinf(sys, options.tol);
    if (options.json)
      return print_json({{"hinf", json_number(norm.value)},
                         {"peak_rad_s", json_number(norm.peak_frequency)},
                         {"upper_bound", json_number(norm.upper_bound)},
                         {"method", to_string(norm.method)}});
    return fmt::print("hinf = {:.12g} at {:.12g} rad/s\n", norm.value, norm.peak_frequency);
  }
  const double value = norm_h2(sys);
  if (options.json) return print_json({{"h2", json_number(value)}});
  fmt::print("h2 = {:.12g}\n", value);
}

}  // namespace

void add_norm_command(CLI::App& app) {
  auto options = std::make_shared<NormOptions>();
  CLI::App* command = app.add_subcommand("norm", "H-infinity or H2 norm of a model");
  add_model_argument(*command, options->model);
  auto* group = command->add_option_group("norm", "which norm");
  group->add_flag("--hinf", options->hinf, "H-infinity norm and its peak frequency");
  group->add_flag("--h2", options->h2, "H2 norm");
  group->require_option(1);
  command->add_option("--tol", options->tol, "relative accuracy of the H-infinity norm")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_flag("--json", options->json,
                    "print {\"hinf\": x, \"peak_rad_s\": w, \"upper_bound\": u, \"method\": "
                    "m} or {\"h2\": x}; infinity as \"inf\"");
  command->callback([options] { run_norm(*options); });
}

}  // namespace quell::cli
