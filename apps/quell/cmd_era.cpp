// quell era RESPONSE --inputs M: a discrete state-space model from an impulse response record
// by the eigensystem realization algorithm, with the Hankel singular values (to choose the
// order) and the modal frequencies and damping of the identified model.
#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "commands.hpp"
#include "quell/analysis/damp.hpp"
#include "quell/base/error.hpp"
#include "quell/identification/era.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"
#include "quell/io/time_series_file.hpp"

namespace quell::cli {
namespace {

struct EraCommandOptions {
  std::string response;
  Eigen::Index inputs = 1;
  EraOptions era;
  std::string output;
  bool json = false;
};

// The record's samples as Markov parameters: row k is h_k, its columns the outputs for input 1,
// then for input 2, and so on.
std::vector<Matrix> markov_of(const TimeSeries& record, Eigen::Index inputs,
                              const std::string& path) {
  const Eigen::Index columns = record.values().cols();
  require(columns % inputs == 0,
          "{}: {} response columns do not split into --inputs {} equal groups (one per input)",
          path, columns, inputs);
  const Eigen::Index outputs = columns / inputs;
  std::vector<Matrix> markov;
  for (Eigen::Index k = 0; k < record.values().rows(); ++k)
    markov.push_back(record.values().row(k).reshaped(outputs, inputs));
  return markov;
}

double sample_time(const TimeSeries& record, const std::string& path) {
  const Vector& t = record.t();
  require(t.size() >= 2, "{}: expected at least 2 samples, got {}", path, t.size());
  const double Ts = (t(t.size() - 1) - t(0)) / double(t.size() - 1);
  constexpr double kUniformRtol = 1e-6;
  for (Eigen::Index k = 1; k < t.size(); ++k)
    require(std::abs(t(k) - t(k - 1) - Ts) <= kUniformRtol * Ts,
            "{}: the samples must be uniform (step {}), but t({}) - t({}) = {}", path, Ts, k + 1, k,
            t(k) - t(k - 1));
  return Ts;
}

void run_era(const EraCommandOptions& options) {
  const TimeSeries record = read_time_series(options.response);
  const EraResult r = era(markov_of(record, options.inputs, options.response),
                          sample_time(record, options.response), options.era);
  if (!options.output.empty()) write_model(r.model, options.output);
  nlohmann::json modes = nlohmann::json::array();
  for (const PoleDamping& p : damp(r.model))
    if (p.pole.imag() >= 0.0)
      modes.push_back({{"frequency_hz", json_number(p.natural_frequency / (2 * std::numbers::pi))},
                       {"damping", json_number(p.damping)}});
  if (options.json)
    return print_json({{"order", r.order},
                       {"Ts", r.model.Ts()},
                       {"singular_values", json_vector(r.singular_values)},
                       {"modes", modes}});
  fmt::print("order {} of {} Hankel singular values; Ts = {} s\n", r.order,
             r.singular_values.size(), r.model.Ts());
  for (const auto& mode : modes)
    fmt::print("{:>14.6g} Hz  damping {:.6g}\n", mode["frequency_hz"].get<double>(),
               mode["damping"].get<double>());
}

}  // namespace

void add_era_command(CLI::App& app) {
  auto options = std::make_shared<EraCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "era", "eigensystem realization: a discrete model from an impulse response record");
  command
      ->add_option("RESPONSE", options->response,
                   "impulse response time series (t, then the outputs for each input)")
      ->required();
  command->add_option("--inputs", options->inputs, "inputs the record's columns are grouped by")
      ->check(CLI::PositiveNumber);
  command->add_option("--order", options->era.order, "states (default: from --rtol)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--rtol", options->era.rtol,
                      "automatic order: the singular values above rtol * the largest");
  command
      ->add_option("--rows", options->era.rows,
                   "block rows of the Hankel matrix (default: half the samples)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("-o,--output", options->output, "identified model file (.mat or .json)");
  command->add_flag("--json", options->json,
                    "print {\"order\", \"Ts\", \"singular_values\", \"modes\": [{\"frequency_hz\", "
                    "\"damping\"}]}");
  command->callback([options] { run_era(*options); });
}

}  // namespace quell::cli
