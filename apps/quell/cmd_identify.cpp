// quell era RESPONSE --inputs M: a discrete state-space model from an impulse response record
// by the eigensystem realization algorithm; quell n4sid INPUT OUTPUT: from input and output
// records by subspace identification; quell ident DATA --inputs ... --outputs ...: the same from
// named columns of one record (issue 22's contract). All print the singular values that show the
// order and the modal frequencies and damping of the identified model. quell modes DATA ...
// --orders A:B: the stabilization diagram over those orders and the modes it selects.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <memory>
#include <numbers>

#include "commands.hpp"
#include "quell/analysis/damp.hpp"
#include "quell/base/error.hpp"
#include "quell/identification/era.hpp"
#include "quell/identification/n4sid.hpp"
#include "quell/identification/stabilization_diagram.hpp"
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

struct IdentCommandOptions {
  std::string data;
  std::vector<std::string> inputs, outputs;
  std::string order = "auto";
  std::string method = "n4sid";
  Eigen::Index block_rows = 0;
  std::string output;
  bool json = false;
};

struct ModesCommandOptions {
  std::string data;
  std::vector<std::string> inputs, outputs;
  std::string orders = "2:30";
  std::string method = "n4sid";
  Eigen::Index block_rows = 0;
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

SubspaceMethod method_of(const std::string& name) {
  return name == "moesp" ? SubspaceMethod::moesp : SubspaceMethod::n4sid;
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
  settings.method = method_of(options.method);
  const IdentifiedModel r = n4sid(u.values(), y.values(), Ts, settings);
  report(r.model, r.singular_values, r.order, options.output, options.json);
}

// The columns `names` of the record, side by side; a name the record lacks is refused with the
// flag that gave it and the record's columns.
Matrix columns_of(const TimeSeries& record, const std::vector<std::string>& names,
                  const std::string& flag, const std::string& path) {
  Matrix columns(record.samples(), Eigen::Index(names.size()));
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto& have = record.names();
    const auto it = std::find(have.begin(), have.end(), names[k]);
    require(it != have.end(), "{}: {} names '{}', which is not a column (the columns are: t, {})",
            path, flag, names[k], fmt::join(have, ", "));
    columns.col(Eigen::Index(k)) = record.values().col(it - have.begin());
  }
  return columns;
}

// The positive integer that is all of `text`, else 0.
Eigen::Index positive_integer(std::string_view text) {
  Eigen::Index value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && value >= 1 ? value : 0;
}

// --order: a positive number of states, or auto (0: the largest singular value gap).
Eigen::Index order_of(const std::string& text) {
  if (text == "auto") return 0;
  const Eigen::Index order = positive_integer(text);
  require(order >= 1, "--order: expected a positive number of states or auto, got '{}'", text);
  return order;
}

// --orders A:B, 1 <= A < B.
std::pair<Eigen::Index, Eigen::Index> orders_of(const std::string& text) {
  const std::size_t colon = std::min(text.find(':'), text.size());
  const Eigen::Index first = positive_integer(std::string_view(text).substr(0, colon));
  const Eigen::Index last =
      colon < text.size() ? positive_integer(std::string_view(text).substr(colon + 1)) : 0;
  require(first >= 1 && last > first, "--orders: expected MIN:MAX with 1 <= MIN < MAX, got '{}'",
          text);
  return {first, last};
}

void run_ident(const IdentCommandOptions& options) {
  const TimeSeries record = read_time_series(options.data);
  const Matrix u = columns_of(record, options.inputs, "--inputs", options.data);
  const Matrix y = columns_of(record, options.outputs, "--outputs", options.data);
  N4sidOptions settings;
  settings.method = method_of(options.method);
  settings.order = order_of(options.order);
  settings.block_rows = options.block_rows;
  const IdentifiedModel r = n4sid(u, y, sample_time(record, options.data), settings);
  report(r.model, r.singular_values, r.order, options.output, options.json);
}

nlohmann::json mode_json(const IdentifiedMode& mode) {
  return {{"frequency_hz", json_number(mode.frequency_hz)},
          {"frequency", json_number(mode.frequency)},
          {"damping", json_number(mode.damping)}};
}

// The diagram as JSON: per order its poles and their stability, then the selected modes with
// their shapes at the outputs.
nlohmann::json diagram_json(const StabilizationDiagram& diagram) {
  nlohmann::json orders = nlohmann::json::array(), selected = nlohmann::json::array();
  for (const StabilizationOrder& order : diagram.orders) {
    nlohmann::json poles = nlohmann::json::array();
    for (const StabilizationPole& pole : order.poles) {
      nlohmann::json entry = mode_json(pole.mode);
      entry["stable_frequency"] = pole.stable_frequency;
      entry["stable_damping"] = pole.stable_damping;
      entry["stable_shape"] = pole.stable_shape;
      entry["stable"] = pole.stable();
      poles.push_back(entry);
    }
    orders.push_back({{"order", order.order}, {"poles", poles}});
  }
  for (const SelectedMode& mode : diagram.selected) {
    nlohmann::json entry = mode_json(mode.mode);
    entry["stable_orders"] = mode.stable_orders;
    entry["shape"] = json_complex(mode.mode.shape);
    selected.push_back(entry);
  }
  return {{"block_rows", diagram.block_rows}, {"orders", orders}, {"selected", selected}};
}

void run_modes(const ModesCommandOptions& options) {
  const auto [first, last] = orders_of(options.orders);
  const TimeSeries record = read_time_series(options.data);
  const Matrix u = columns_of(record, options.inputs, "--inputs", options.data);
  const Matrix y = columns_of(record, options.outputs, "--outputs", options.data);
  const StabilizationDiagram diagram = stabilization_diagram(
      u, y, sample_time(record, options.data), first, last,
      {.method = method_of(options.method), .block_rows = options.block_rows});
  if (options.json) return print_json(diagram_json(diagram));
  fmt::print(
      "stabilization over orders {}..{} ({} block rows); f d s: stable in frequency, "
      "damping, shape\n",
      first, last, diagram.block_rows);
  for (const StabilizationOrder& order : diagram.orders) {
    fmt::print("{:>4}", order.order);
    for (const StabilizationPole& pole : order.poles)
      fmt::print("  {:.5g} Hz {}{}{}", pole.mode.frequency_hz, pole.stable_frequency ? 'f' : '.',
                 pole.stable_damping ? 'd' : '.', pole.stable_shape ? 's' : '.');
    fmt::print("\n");
  }
  fmt::print("selected modes:\n");
  for (const SelectedMode& mode : diagram.selected)
    fmt::print("{:>14.6g} Hz  damping {:.6g}  stable at {} orders\n", mode.mode.frequency_hz,
               mode.mode.damping, mode.stable_orders);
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

void add_ident_commands(CLI::App& app) {
  auto options = std::make_shared<IdentCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "ident", "subspace identification: a discrete model from named columns of one record");
  command->add_option("DATA", options->data, "time series: t, then named input and output columns")
      ->required();
  command->add_option("--inputs", options->inputs, "input columns, comma-separated")
      ->delimiter(',')
      ->required();
  command->add_option("--outputs", options->outputs, "output columns, comma-separated")
      ->delimiter(',')
      ->required();
  command->add_option("--order", options->order,
                      "states, or auto (default: the largest gap of the singular values)");
  command->add_option("--method", options->method, "n4sid (default) or moesp")
      ->check(CLI::IsMember({"n4sid", "moesp"}));
  command
      ->add_option("--block-rows", options->block_rows,
                   "block rows s of the Hankel matrices (default: 15, or max(2 order, 10))")
      ->check(CLI::NonNegativeNumber);
  command->add_option("-o,--output", options->output, "identified model file (.mat or .json)");
  command->add_flag("--json", options->json, kReportJson);
  command->callback([options] { run_ident(*options); });

  auto modes = std::make_shared<ModesCommandOptions>();
  CLI::App* diagram = app.add_subcommand(
      "modes", "modal parameters: a stabilization diagram over model orders and its stable modes");
  diagram->add_option("DATA", modes->data, "time series: t, then named input and output columns")
      ->required();
  diagram->add_option("--inputs", modes->inputs, "input columns, comma-separated")
      ->delimiter(',')
      ->required();
  diagram->add_option("--outputs", modes->outputs, "output columns, comma-separated")
      ->delimiter(',')
      ->required();
  diagram->add_option("--orders", modes->orders, "model orders MIN:MAX (default 2:30)");
  diagram->add_option("--method", modes->method, "n4sid (default) or moesp")
      ->check(CLI::IsMember({"n4sid", "moesp"}));
  diagram
      ->add_option("--block-rows", modes->block_rows,
                   "block rows s of the Hankel matrices (default: those of order MAX)")
      ->check(CLI::NonNegativeNumber);
  diagram->add_flag(
      "--json", modes->json,
      "print {\"block_rows\", \"orders\": [{\"order\", \"poles\": [{\"frequency_hz\", "
      "\"frequency\", \"damping\", \"stable_frequency\", \"stable_damping\", "
      "\"stable_shape\", \"stable\"}]}], \"selected\": [{..., \"stable_orders\", "
      "\"shape\"}]}");
  diagram->callback([modes] { run_modes(*modes); });
}

}  // namespace quell::cli
