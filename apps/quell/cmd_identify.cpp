// quell era RESPONSE --inputs M: a discrete state-space model from an impulse response record
// by the eigensystem realization algorithm; quell n4sid INPUT OUTPUT: from input and output
// records by subspace identification. Both print the singular values that show the order and
// the modal frequencies and damping of the identified model.
#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "commands.hpp"
#include "quell/analysis/damp.hpp"
#include "quell/base/error.hpp"
#include "quell/identification/era.hpp"
#include "quell/identification/n4sid.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"
#include "quell/io/time_series_file.hpp"

namespace quell::cli {
namespace {

struct N4sidCommandOptions {
  std::string input, output_record;
  N4sidOptions n4sid;
  std::string method = "n4sid";
  std::string output;
  bool json = false;
};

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

// The record's step; the identified models are discrete at it.
double sample_time(const TimeSeries& record, const std::string& path) {
  require(record.is_uniform(), "{}: expected uniform samples (at least 2)", path);
  return record.sample_time();
}

// The identified model written to `output` (if given) and reported: order, singular values and
// one mode per pole with Im ≥ 0.
void report(const StateSpace& model, const Vector& singular_values, Eigen::Index order,
            const std::string& output, bool json) {
  if (!output.empty()) write_model(model, output);
  nlohmann::json modes = nlohmann::json::array();
  for (const PoleDamping& p : damp(model))
    if (p.pole.imag() >= 0.0)
      modes.push_back({{"frequency_hz", json_number(p.natural_frequency / (2 * std::numbers::pi))},
                       {"damping", json_number(p.damping)}});
  if (json)
    return print_json({{"order", order},
                       {"Ts", model.Ts()},
                       {"singular_values", json_vector(singular_values)},
                       {"modes", modes}});
  fmt::print("order {} of {} singular values; Ts = {} s\n", order, singular_values.size(),
             model.Ts());
  for (const auto& mode : modes)
    fmt::print("{:>14.6g} Hz  damping {:.6g}\n", mode["frequency_hz"].get<double>(),
               mode["damping"].get<double>());
}

void run_era(const EraCommandOptions& options) {
  const TimeSeries record = read_time_series(options.response);
  const EraResult r = era(markov_of(record, options.inputs, options.response),
                          sample_time(record, options.response), options.era);
  report(r.model, r.singular_values, r.order, options.output, options.json);
}

void run_n4sid(const N4sidCommandOptions& options) {
  const TimeSeries u = read_time_series(options.input);
  const TimeSeries y = read_time_series(options.output_record);
  const double Ts = sample_time(y, options.output_record);
  require(u.t().size() == y.t().size() && (u.t() - y.t()).cwiseAbs().maxCoeff() <= 1e-6 * Ts,
          "{} and {}: the input and output records must have the same times", options.input,
          options.output_record);
  N4sidOptions settings = options.n4sid;
  settings.method = options.method == "moesp" ? SubspaceMethod::moesp : SubspaceMethod::n4sid;
  const IdentifiedModel r = n4sid(u.values(), y.values(), Ts, settings);
  report(r.model, r.singular_values, r.order, options.output, options.json);
}

constexpr const char* kReportJson =
    "print {\"order\", \"Ts\", \"singular_values\", \"modes\": [{\"frequency_hz\", "
    "\"damping\"}]}";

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
  command->add_flag("--json", options->json, kReportJson);
  command->callback([options] { run_era(*options); });
}

void add_n4sid_command(CLI::App& app) {
  auto options = std::make_shared<N4sidCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "n4sid", "subspace identification: a discrete model from input and output records");
  command->add_option("INPUT", options->input, "input time series (t, then one column per input)")
      ->required();
  command
      ->add_option("OUTPUT", options->output_record,
                   "output time series on the same times (one column per output)")
      ->required();
  command->add_option("--method", options->method, "n4sid (default) or moesp")
      ->check(CLI::IsMember({"n4sid", "moesp"}));
  command
      ->add_option("--order", options->n4sid.order,
                   "states (default: the largest gap of the singular values)")
      ->check(CLI::NonNegativeNumber);
  command
      ->add_option("--block-rows", options->n4sid.block_rows,
                   "block rows s of the Hankel matrices (default: 15, or max(2 order, 10))")
      ->check(CLI::NonNegativeNumber);
  command->add_option("-o,--output", options->output, "identified model file (.mat or .json)");
  command->add_flag("--json", options->json, kReportJson);
  command->callback([options] { run_n4sid(*options); });
}

}  // namespace quell::cli
