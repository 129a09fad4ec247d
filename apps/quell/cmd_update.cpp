// quell update STRUCTURE --targets T.yaml --parameters PATH[LO:HI],... [-o UPDATED.yaml]: FE model
// updating (Friswell and Mottershead 1995, ch. 7) — the parameters fitted to the target
// frequencies, the fit per target, the identifiability (singular values of the scaled
// sensitivity matrix), and the structure file with the fitted values written.
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "quell/base/error.hpp"
#include "quell/base/text.hpp"
#include "quell/fem/structure.hpp"
#include "quell/fem/structure_parameter.hpp"
#include "quell/io/atomic_file.hpp"
#include "quell/io/json_value.hpp"
#include "quell/updating/model_updating.hpp"
#include "quell/updating/parameter_bounds_text.hpp"
#include "quell/updating/update_targets.hpp"

namespace quell::cli {
namespace {

struct UpdateCommandOptions {
  std::string structure, targets, output;
  std::vector<std::string> parameters;
  UpdateOptions update;
  bool json = false;
};

nlohmann::json result_json(const UpdateResult& r, const std::string& output) {
  nlohmann::json parameters = nlohmann::json::array(), targets = nlohmann::json::array();
  for (const ParameterFit& p : r.parameters)
    parameters.push_back({{"path", p.path},
                          {"initial", p.initial},
                          {"fitted", p.fitted},
                          {"lower", p.lower},
                          {"upper", p.upper},
                          {"scaling", p.log_scaled ? "log" : "linear"},
                          {"at_bound", p.at_bound}});
  for (const TargetFit& t : r.targets)
    targets.push_back({{"target_hz", t.target},
                       {"weight", t.weight},
                       {"mode", t.mode},
                       {"initial_hz", t.initial},
                       {"fitted_hz", t.fitted},
                       {"error", t.error()},
                       {"mac", json_number(t.mac)}});
  return {{"parameters", parameters},
          {"targets", targets},
          {"singular_values", json_vector(r.singular_values)},
          {"directions", json_matrix(r.directions)},
          {"sensitivity", json_matrix(r.sensitivity)},
          {"iterations", r.iterations},
          {"converged", r.converged},
          {"stop_reason", r.stop_reason},
          {"initial_cost", r.initial_cost},
          {"final_cost", r.final_cost},
          {"output", output.empty() ? nlohmann::json() : nlohmann::json(output)}};
}

void print_table(const UpdateResult& r, const std::string& output) {
  fmt::print("update: {} parameters, {} targets; {} iterations, {}: {}\n", r.parameters.size(),
             r.targets.size(), r.iterations, r.converged ? "converged" : "not converged",
             r.stop_reason);
  fmt::print("cost (1/2 sum of squared weighted relative errors): {:.6g} -> {:.6g}\n\n",
             r.initial_cost, r.final_cost);
  fmt::print("{:<32} {:>14} {:>14} {:>12} {:>12}  scaling\n", "parameter", "initial", "fitted",
             "lower", "upper");
  for (const ParameterFit& p : r.parameters)
    fmt::print("{:<32} {:>14.8g} {:>14.8g} {:>12.6g} {:>12.6g}  {}{}\n", p.path, p.initial,
               p.fitted, p.lower, p.upper, p.log_scaled ? "log" : "linear",
               p.at_bound ? "  (at a bound)" : "");
  fmt::print("\n{:>6} {:>5} {:>12} {:>12} {:>12} {:>10} {:>7} {:>6}\n", "target", "mode",
             "f target", "f initial", "f fitted", "error [%]", "weight", "MAC");
  for (std::size_t i = 0; i < r.targets.size(); ++i) {
    const TargetFit& t = r.targets[i];
    fmt::print("{:>6} {:>5} {:>12.6g} {:>12.6g} {:>12.6g} {:>10.4f} {:>7.3g} {:>6}\n", i + 1,
               t.mode, t.target, t.initial, t.fitted, 100.0 * t.error(), t.weight,
               t.mac ? fmt::format("{:.4f}", *t.mac) : "-");
  }
  fmt::print("\nidentifiability: singular values of the scaled sensitivity d(residual)/d(x)\n");
  for (Eigen::Index k = 0; k < r.singular_values.size(); ++k) {
    fmt::print("  sigma {} = {:.4g}  direction", k + 1, r.singular_values(k));
    for (std::size_t j = 0; j < r.parameters.size(); ++j)
      fmt::print(" {:+.3f} {}", r.directions(Eigen::Index(j), k), r.parameters[j].path);
    fmt::print("\n");
  }
  if (!output.empty()) fmt::print("\nupdated structure written to {}\n", output);
}

void run_update(const UpdateCommandOptions& options) {
  const fem::Structure s = fem::read_structure(options.structure);
  require(!options.parameters.empty(), "--parameters: give at least one PATH[LOWER:UPPER]");
  std::vector<ParameterBounds> bounds;
  for (const std::string& item : options.parameters)
    bounds.push_back(parse_parameter_bounds(s, item));
  const UpdateTargets targets = read_update_targets(options.targets);
  const UpdateResult r = update_structure(s, bounds, targets, options.update);
  if (!options.output.empty()) {
    std::vector<fem::StructureParameter> fitted;
    for (const ParameterBounds& b : bounds) fitted.push_back(b.parameter);
    write_text_atomically(
        options.output,
        fem::structure_text_with_values(read_text_file(options.structure), r.structure, fitted));
  }
  if (options.json) return print_json(result_json(r, options.output));
  print_table(r, options.output);
}

}  // namespace

void add_update_command(CLI::App& app) {
  auto options = std::make_shared<UpdateCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "update", "model updating: structure parameters fitted to target frequencies");
  command->add_option("STRUCTURE", options->structure, "structure file (.yaml)")->required();
  command
      ->add_option("--targets", options->targets,
                   "targets file (.yaml, docs/update-targets.md): frequencies, weights, pairing")
      ->required();
  command
      ->add_option("--parameters", options->parameters,
                   "PATH[LOWER:UPPER],...: e.g. materials.steel.E[1e11:3e11],masses[0].mass[0:2]")
      ->delimiter(',')
      ->required();
  command->add_option("-o,--output", options->output,
                      "the structure file with the fitted values (written atomically)");
  command
      ->add_option("--modes", options->update.modes,
                   "modes computed per evaluation, rigid included (default: from the targets)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--max-iterations", options->update.max_iterations, "solver iterations")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_flag("--json", options->json,
                    "print {\"parameters\", \"targets\", \"singular_values\", \"directions\", "
                    "\"sensitivity\", \"iterations\", \"converged\", \"stop_reason\", ...}");
  command->callback([options] { run_update(*options); });
}

}  // namespace quell::cli
