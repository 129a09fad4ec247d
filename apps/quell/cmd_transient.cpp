// quell transient: the Newmark reference response of a structure (its full FE model) or of a
// modal table (mode superposition), the thesis's "FEA transient"; quell compare: the
// normalized-RMS comparison of models against such a reference (thesis eq. 3-47, Tables 3.4–3.6).
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "commands.hpp"
#include "plant_source.hpp"
#include "quell/base/error.hpp"
#include "quell/fem/structure.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"
#include "quell/io/time_series_file.hpp"
#include "quell/modal/second_order_model.hpp"
#include "quell/simulation/compare_models.hpp"
#include "quell/simulation/newmark.hpp"

namespace quell::cli {
namespace {

struct TransientOptions {
  PlantSource plant;
  std::string input;
  double gamma = 0.005;  // ANSYS TINTP, thesis section 2.3
  std::string output;
  bool json = false;
};

SecondOrderSystem structural_model(const TransientOptions& options, const PlantSpecs& specs) {
  const PlantSource& plant = options.plant;
  if (!is_structure(plant))
    return second_order_model(imported_modes(plant), specs.inputs, specs.outputs,
                              modal_damping(plant));
  require(plant.zeta_option->count() == 0 && plant.zeta_per_mode.empty(),
          "transient: {}: a structure is damped by its joint dampers plus Rayleigh damping "
          "αM + βK: give --rayleigh ALPHA,BETA (--zeta and --zeta-per-mode are for modal tables)",
          plant.source);
  return second_order_model(fem::assemble(model_structure(plant)), specs.inputs, specs.outputs,
                            rayleigh_damping(plant));
}

// Progress of a long integration on stderr: a bar redrawn in place on a terminal, a line per 10%
// otherwise.
std::function<void(double)> progress_printer() {
  const bool terminal = isatty(STDERR_FILENO) != 0;
  return [terminal, next = 0.1](double fraction) mutable {
    if (terminal) {
      const int width = 40, done = static_cast<int>(fraction * width);
      fmt::print(stderr, "\rtransient [{:<{}}] {:3.0f}%{}", std::string(std::size_t(done), '#'),
                 width, 100 * fraction, fraction >= 1.0 ? "\n" : "");
    } else if (fraction >= next - 1e-12) {
      fmt::print(stderr, "transient: {:.0f}%\n", 100 * fraction);
      next += 0.1;
    }
  };
}

void run_transient(const TransientOptions& options) {
  const PlantSpecs specs = plant_specs(options.plant);
  const SecondOrderSystem system = structural_model(options, specs);
  const TimeSeries u = channels_as(read_time_series(options.input), system.input_names);
  // Worth a progress report beyond ~10^8 multiply-adds.
  const bool long_run =
      double(u.samples()) * double(system.M.nonZeros() + system.K.nonZeros()) > 1e8;
  const TimeSeries y = newmark(
      system, u, {.gamma = options.gamma, .progress = long_run ? progress_printer() : nullptr});
  if (!options.output.empty()) write_time_series(options.output, y);
  if (options.json) {
    nlohmann::json result{{"t", json_vector(y.t())}};
    for (Eigen::Index k = 0; k < y.channels(); ++k)
      result[y.names()[std::size_t(k)]] = json_vector(y.values().col(k));
    print_json(result);
  }
}

struct CompareOptions {
  std::string reference;
  std::vector<std::string> models;
  std::string input;
  std::string output;  // the compared channel; default: the reference's only or first shared one
  std::string method = "foh";
  bool json = false;
};

// The channel to compare: --output, else the first reference channel every model outputs.
std::string compared_output(const CompareOptions& options, const TimeSeries& reference,
                            const std::vector<StateSpace>& models) {
  if (!options.output.empty()) return options.output;
  for (const std::string& name : reference.names()) {
    const bool shared = std::all_of(models.begin(), models.end(), [&](const StateSpace& sys) {
      const auto& outputs = sys.output_names();
      return std::find(outputs.begin(), outputs.end(), name) != outputs.end();
    });
    if (shared) return name;
  }
  throw InvalidArgument(fmt::format(
      "{}: none of its channels ({}) is an output of every model; name one with --output",
      options.reference, fmt::join(reference.names(), ", ")));
}

void run_compare(const CompareOptions& options) {
  const TimeSeries reference = read_time_series(options.reference);
  const TimeSeries input = read_time_series(options.input);
  std::vector<StateSpace> models;
  for (const std::string& path : options.models) models.push_back(read_model(path));
  const std::string output = compared_output(options, reference, models);
  ModelComparison c;
  try {
    c = compare_models(reference, models, input, output,
                       options.method == "zoh" ? InputHold::zoh : InputHold::foh);
  } catch (const InvalidArgument& e) {
    // "compare: model K: ..." → name the file instead of the position.
    std::string message = e.what();
    for (std::size_t k = options.models.size(); k >= 1; --k) {
      const std::string tag = fmt::format("compare: model {}: ", k);
      if (message.rfind(tag, 0) == 0)
        message = options.models[k - 1] + ": " + message.substr(tag.size());
    }
    throw InvalidArgument(message);
  }
  if (options.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (std::size_t k = 0; k < models.size(); ++k)
      rows.push_back({{"model", options.models[k]},
                      {"rms", json_number(c.rms(Eigen::Index(k)))},
                      {"normalized_rms", json_number(c.normalized_rms(Eigen::Index(k)))}});
    print_json({{"reference", options.reference}, {"output", output}, {"models", rows}});
    return;
  }
  fmt::print("normalized RMS of (model − reference) at '{}' (thesis eq. 3-47)\n", output);
  fmt::print("{:<40} {:>14} {:>12}\n", "model", "RMS", "normalized");
  for (std::size_t k = 0; k < models.size(); ++k)
    fmt::print("{:<40} {:>14.6g} {:>12.4f}\n", options.models[k], c.rms(Eigen::Index(k)),
               c.normalized_rms(Eigen::Index(k)));
}

}  // namespace

void add_transient_commands(CLI::App& app) {
  auto transient = std::make_shared<TransientOptions>();
  CLI::App* newmark_command = app.add_subcommand(
      "transient", "Newmark response of a structure or modal table to an input time series");
  add_plant_source_options(*newmark_command, transient->plant);
  newmark_command
      ->add_option("--input", transient->input,
                   "input time series (.csv, .npy or .mat): t, one column per --inputs signal")
      ->required();
  newmark_command
      ->add_option("--gamma", transient->gamma,
                   "Newmark γ: β = (1+γ)²/4, δ = 1/2+γ (ANSYS TINTP; 0 = trapezoidal rule)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  newmark_command->add_option(
      "-o,--output", transient->output,
      "output time series (.csv, .npy or .mat): t, one column per --outputs signal");
  newmark_command->add_flag("--json", transient->json, "print {\"t\": [...], NAME: [...], ...}");
  newmark_command->callback([transient] { run_transient(*transient); });

  auto compare = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand(
      "compare", "normalized RMS of models against a reference response (thesis Tables 3.4-3.6)");
  command
      ->add_option("REF", compare->reference, "reference response (.csv, .npy or .mat: t, outputs)")
      ->required();
  command->add_option("MODELS", compare->models, "model files (.mat or .json)")->required();
  command
      ->add_option("--input", compare->input,
                   "input time series (.csv, .npy or .mat): t, one column per model input")
      ->required();
  command->add_option("--output", compare->output, "the output channel to compare");
  command->add_option("--method", compare->method, "input hold between samples: foh or zoh")
      ->check(CLI::IsMember({"foh", "zoh"}))
      ->capture_default_str();
  command->add_flag("--json", compare->json,
                    "print {\"output\", \"models\": [{\"model\", \"rms\", \"normalized_rms\"}]}");
  command->callback([compare] { run_compare(*compare); });
}

}  // namespace quell::cli
