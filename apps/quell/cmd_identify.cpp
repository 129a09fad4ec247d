// quell era RESPONSE --inputs M: a discrete state-space model from an impulse response record
// by the eigensystem realization algorithm (--orders A:B: the stabilization diagram of its
// realizations over those orders); quell n4sid INPUT OUTPUT: from input and output
// records by subspace identification; quell ident DATA --inputs ... --outputs ...: the same from
// named columns of one record (issue 22's contract). All print the singular values that show the
// order and the modal frequencies and damping of the identified model. quell modes DATA ...
// --orders A:B: the stabilization diagram over those orders and the modes it selects. Both take
// several records (experiments), check the samples for clipping and outliers (a warning), read
// ADC counts back through the sensor chain, and resample, detrend and decimate them on request.
// quell fitfrf FRF: a rational model fitted to a frequency response table (tfestimate's) by
// vector fitting.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>

#include "commands.hpp"
#include "quell/analysis/damp.hpp"
#include "quell/base/error.hpp"
#include "quell/hardware/sensor_file.hpp"
#include "quell/identification/era.hpp"
#include "quell/identification/frequency_response_table.hpp"
#include "quell/identification/measured_experiments.hpp"
#include "quell/identification/model_order_text.hpp"
#include "quell/identification/n4sid.hpp"
#include "quell/identification/stabilization_diagram.hpp"
#include "quell/identification/vector_fitting.hpp"
#include "quell/io/csv.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"
#include "quell/io/time_series_file.hpp"
#include "quell/report/identification_json.hpp"
#include "quell/signal/sample_checks.hpp"

namespace quell::cli {
namespace {

struct N4sidCommandOptions {
  std::string input, output_record;
  N4sidOptions n4sid;
  std::string method = "n4sid";
  std::string output;
  bool json = false;
};

// The records of ident and modes and their handling, applied in this order: the checks of the
// raw samples, --resample, --detrend, --decimate.
struct RecordOptions {
  std::vector<std::string> data;  // one file per experiment
  std::vector<std::string> inputs, outputs;
  double resample = 0.0;  // Hz; 0: the samples must be uniform
  std::string detrend;    // "", mean or linear
  Eigen::Index decimate = 1;
  std::string sensor_chain;  // a sensor-chain file: the outputs are its ADC counts
};

struct IdentCommandOptions {
  RecordOptions records;
  std::string order = "auto";
  std::string method = "n4sid";
  Eigen::Index block_rows = 0;
  std::string output;
  bool json = false;
};

struct ModesCommandOptions {
  RecordOptions records;
  std::string orders = "2:30";
  std::string method = "n4sid";
  Eigen::Index block_rows = 0;
  bool json = false;
};

struct FitFrfCommandOptions {
  std::string frf;
  std::vector<std::string> outputs;
  VectorFittingOptions fit;
  double fs = 0.0;
  double fmin = 0.0, fmax = std::numeric_limits<double>::infinity();  // Hz
  std::string weight = "uniform";
  std::string output;
  bool json = false;
};

struct EraCommandOptions {
  std::string response;
  Eigen::Index inputs = 1;
  bool free_decay = false;  // row k is y_k = C A^k x0 (h_{k+1} with B = x0), not h_k
  EraOptions era;
  std::string orders;  // MIN:MAX: the stabilization diagram instead of one model
  std::string output;
  bool json = false;
};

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

// "sample 28" or "samples 28, 29, 30, ... (47 in all)": 1-based rows of the record.
std::string sample_list(const std::vector<Eigen::Index>& samples) {
  constexpr std::size_t kShown = 5;
  std::vector<Eigen::Index> shown;
  for (std::size_t k = 0; k < std::min(samples.size(), kShown); ++k)
    shown.push_back(samples[k] + 1);
  if (samples.size() == 1) return fmt::format("sample {}", shown[0]);
  return fmt::format(
      "samples {}{}", fmt::join(shown, ", "),
      samples.size() > kShown ? fmt::format(", ... ({} in all)", samples.size()) : std::string());
}

// Warnings on stderr for clipped samples of the used columns and outliers of the outputs (an
// input may be a hammer's impulse, an outlier by design).
void warn_about_samples(const TimeSeries& record, const RecordOptions& options,
                        const std::string& path) {
  for (const auto& [names, flag] :
       {std::pair{&options.inputs, "--inputs"}, std::pair{&options.outputs, "--outputs"}})
    for (const ClippedSamples& c : find_clipping(named_columns(record, *names, flag, path)))
      fmt::print(stderr,
                 "quell: warning: {}: column '{}' sits at its extreme value {} for {} in runs of "
                 "{} or more: clipped? a model identified from it may be wrong\n",
                 path, (*names)[std::size_t(c.column)], c.level, sample_list(c.samples),
                 kClippingRun);
  const Matrix outputs = named_columns(record, options.outputs, "--outputs", path);
  const HampelOptions hampel;
  for (const Outliers& o : find_outliers(outputs, hampel))
    fmt::print(stderr,
               "quell: warning: {}: column '{}' has {} outlier(s), more than {} scales (1.4826 "
               "MAD) from the median of its block of {} samples: {}\n",
               path, options.outputs[std::size_t(o.column)], o.samples.size(), hampel.threshold,
               2 * hampel.half_window + 1, sample_list(o.samples));
}

// The record's output columns, ADC counts of the chain, as displacements (m).
TimeSeries counts_to_displacement(const hardware::SensorChain& chain, const TimeSeries& record,
                                  const RecordOptions& options, const std::string& path) {
  try {
    return hardware::displacement_of_counts(chain, record, options.outputs);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(
        fmt::format("{}: --sensor-chain {}: {}", path, options.sensor_chain, e.what()));
  }
}

// Each record read, checked (warnings), its counts made displacements and handled; the experiments
// must share their sample time.
MeasuredExperiments experiments_of(const RecordOptions& options) {
  std::optional<hardware::SensorChain> chain;
  if (!options.sensor_chain.empty()) chain = hardware::read_sensor_chain(options.sensor_chain);
  std::vector<TimeSeries> records;
  for (const std::string& path : options.data) {
    records.push_back(read_time_series(path));
    warn_about_samples(records.back(), options, path);
    if (chain) records.back() = counts_to_displacement(*chain, records.back(), options, path);
  }
  RecordHandling handling{.resample = options.resample, .decimate = options.decimate};
  if (!options.detrend.empty()) handling.detrend = parse_trend(options.detrend);
  return measured_experiments(records, options.data,
                              {.inputs = options.inputs,
                               .outputs = options.outputs,
                               .inputs_field = "--inputs",
                               .outputs_field = "--outputs"},
                              handling);
}

void run_ident(const IdentCommandOptions& options) {
  const MeasuredExperiments data = experiments_of(options.records);
  N4sidOptions settings;
  settings.method = method_of(options.method);
  settings.order = parse_model_order(options.order);
  settings.block_rows = options.block_rows;
  const IdentifiedModel r = n4sid(data.u, data.y, data.Ts, settings);
  report(r.model, r.singular_values, r.order, options.output, options.json);
}

// The frequency response table: f (Hz), then NAME_re, NAME_im (and tfestimate's NAME_coherence)
// per output; `outputs` picks names (default: every NAME with both parts).
void run_fitfrf(const FitFrfCommandOptions& options) {
  require(options.fmin < options.fmax, "--fmin {} Hz must be below --fmax {} Hz", options.fmin,
          options.fmax);
  const MeasuredFrequencyResponse frf =
      frequency_response_table(read_csv(options.frf, "f"), options.outputs, options.fmin,
                               options.fmax, "--outputs", options.frf);
  VectorFittingOptions fit = options.fit;
  fit.Ts = options.fs > 0.0 ? 1.0 / options.fs : 0.0;
  fit.weight = options.weight == "relative" ? VectorFittingWeight::inverse_magnitude
                                            : VectorFittingWeight::uniform;
  const VectorFittingResult r = vector_fitting(frf.w, frf.response, fit);
  if (!options.output.empty()) write_model(r.model, options.output);
  nlohmann::json modes = nlohmann::json::array();
  for (const PoleDamping& p : damp(r.model))
    if (p.pole.imag() >= 0.0)
      modes.push_back({{"frequency_hz", json_number(p.natural_frequency / (2 * std::numbers::pi))},
                       {"damping", json_number(p.damping)}});
  if (options.json)
    return print_json({{"order", fit.order},
                       {"Ts", fit.Ts},
                       {"iterations", r.iterations},
                       {"converged", r.converged},
                       {"rms_error", json_number(r.rms_error)},
                       {"relative_error", json_number(r.relative_error)},
                       {"modes", modes}});
  fmt::print("vector fitting: {} poles, {} iterations ({}), relative error {:.3g}\n", fit.order,
             r.iterations, r.converged ? "converged" : "NOT converged", r.relative_error);
  for (const auto& mode : modes)
    fmt::print("{:>14.6g} Hz  damping {:.6g}\n", mode["frequency_hz"].get<double>(),
               mode["damping"].get<double>());
}

// The diagram as JSON (report::stabilization_diagram_json) or as one line per order and the
// selected modes.
void print_diagram(const StabilizationDiagram& diagram, Eigen::Index first, Eigen::Index last,
                   bool json) {
  if (json) return print_json(report::stabilization_diagram_json(diagram));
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

void run_modes(const ModesCommandOptions& options) {
  const auto [first, last] = parse_model_order_range(options.orders);
  const MeasuredExperiments data = experiments_of(options.records);
  print_diagram(stabilization_diagram(
                    data.u, data.y, data.Ts, first, last,
                    {.method = method_of(options.method), .block_rows = options.block_rows}),
                first, last, options.json);
}

void run_era(const EraCommandOptions& options) {
  const TimeSeries record = read_time_series(options.response);
  require(record.values().cols() % options.inputs == 0,
          "{}: {} response columns do not split into --inputs {} equal groups (one per input)",
          options.response, record.values().cols(), options.inputs);
  const std::vector<Matrix> markov =
      markov_parameters(record.values(), options.inputs, options.free_decay);
  const double Ts = sample_time(record, options.response);
  if (!options.orders.empty()) {
    const auto [first, last] = parse_model_order_range(options.orders);
    return print_diagram(era_stabilization_diagram(markov, Ts, first, last, options.era.rows),
                         first, last, options.json);
  }
  const EraResult r = era(markov, Ts, options.era);
  report(r.model, r.singular_values, r.order, options.output, options.json);
}

constexpr const char* kReportJson =
    "print {\"order\", \"Ts\", \"singular_values\", \"modes\": [{\"frequency_hz\", "
    "\"damping\"}]}";

// DATA... and the data handling options of ident and modes.
void add_record_options(CLI::App& command, RecordOptions& records) {
  command
      .add_option("DATA", records.data,
                  "time series: t, then named input and output columns; several files are "
                  "experiments of one model")
      ->required();
  command.add_option("--inputs", records.inputs, "input columns, comma-separated")
      ->delimiter(',')
      ->required();
  command.add_option("--outputs", records.outputs, "output columns, comma-separated")
      ->delimiter(',')
      ->required();
  command
      .add_option("--resample", records.resample,
                  "resample uneven samples onto a uniform grid at this rate, Hz (linear "
                  "interpolation)")
      ->check(CLI::PositiveNumber);
  command.add_option("--detrend", records.detrend, "remove each column's mean or linear trend")
      ->check(CLI::IsMember({"mean", "linear"}));
  command
      .add_option("--decimate", records.decimate,
                  "keep every R-th sample after a zero-phase anti-alias FIR (fir1(30, 1/R))")
      ->check(CLI::PositiveNumber);
  command.add_option("--sensor-chain", records.sensor_chain,
                     "sensor-chain file (docs/hardware.md): the output columns are its ADC "
                     "counts, read back as displacements (m) before the other handling");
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
  command->add_flag("--free-decay", options->free_decay,
                    "the record is a free decay y_k = C A^k x0 (one column group per initial "
                    "state), not an impulse response: B is x0, D is 0");
  CLI::Option* order =
      command->add_option("--order", options->era.order, "states (default: from --rtol)")
          ->check(CLI::NonNegativeNumber);
  command->add_option("--rtol", options->era.rtol,
                      "automatic order: the singular values above rtol * the largest");
  command
      ->add_option("--rows", options->era.rows,
                   "block rows of the Hankel matrix (default: half the samples)")
      ->check(CLI::NonNegativeNumber);
  CLI::Option* output =
      command->add_option("-o,--output", options->output, "identified model file (.mat or .json)");
  command
      ->add_option("--orders", options->orders,
                   "model orders MIN:MAX: print the stabilization diagram (as quell modes) "
                   "instead of one model")
      ->excludes(output)
      ->excludes(order);
  command->add_flag("--json", options->json,
                    std::string(kReportJson) + "; with --orders, quell modes --json's diagram");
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
      "ident", "subspace identification: a discrete model from named columns of records");
  add_record_options(*command, options->records);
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
  add_record_options(*diagram, modes->records);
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

  auto fit = std::make_shared<FitFrfCommandOptions>();
  CLI::App* frf = app.add_subcommand(
      "fitfrf", "vector fitting: a rational state-space model of a frequency response table");
  frf->add_option("FRF", fit->frf,
                  "CSV: f (Hz), then NAME_re, NAME_im per output (quell tfestimate -o)")
      ->required();
  frf->add_option("--order", fit->fit.order, "poles of the model (the states per input)")
      ->required()
      ->check(CLI::PositiveNumber);
  frf->add_option("--outputs", fit->outputs,
                  "output names (NAME for NAME_re, NAME_im), comma-separated (default: all)")
      ->delimiter(',');
  frf->add_option("--fs", fit->fs,
                  "sample rate of the measured data, Hz: a discrete model at Ts = 1/fs "
                  "(default: continuous)")
      ->check(CLI::PositiveNumber);
  frf->add_option("--fmin", fit->fmin, "fit the frequencies from this one, Hz (default: all)");
  frf->add_option("--fmax", fit->fmax, "fit the frequencies up to this one, Hz (default: all)");
  frf->add_option("--weight", fit->weight,
                  "uniform (absolute error, default) or relative (1/|H|: low peaks count alike)")
      ->check(CLI::IsMember({"uniform", "relative"}));
  frf->add_option("--iterations", fit->fit.max_iterations, "pole relocations at most (50)")
      ->check(CLI::PositiveNumber);
  frf->add_flag(
      "--no-feedthrough", [fit](std::int64_t) { fit->fit.feedthrough = false; },
      "fit a strictly proper model (D = 0)");
  frf->add_option("-o,--output", fit->output, "fitted model file (.mat or .json)");
  frf->add_flag("--json", fit->json,
                "print {\"order\", \"Ts\", \"iterations\", \"converged\", \"rms_error\", "
                "\"relative_error\", \"modes\": [{\"frequency_hz\", \"damping\"}]}");
  frf->callback([fit] { run_fitfrf(*fit); });
}

}  // namespace quell::cli
