// quell mussv / quell robstab: robust analysis. `quell mussv M.json --blocks BLK` bounds the
// structured singular value of a constant complex matrix ({"re": [[...]], "im": [[...]]}) for a
// block structure in MATLAB's mussv notation, `quell mussv SYS.mat --blocks BLK [--w ...]` that
// of a model M(s) over frequency; `quell robstab SYS.mat --blocks BLK` the robust stability
// margin of the loop M–Δ, `quell robstab PLANT --controller K --param ...` that of an uncertain
// second-order plant under K; `quell wcgain PLANT --controller K --param ...` the worst-case
// gain of the loop's channel d → e over the parameters; `--delay TAU` adds a loop delay at K's
// commands to either (quell::add_loop_delay); `--samples N` adds robstab's Monte-Carlo check
// (quell::monte_carlo). Several plants make an uncertain model array (quell::UncertainModelArray:
// each file with the same --param, or plain plants without): one result per member and the
// worst.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/base/text.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/matrix_file.hpp"
#include "quell/io/model_file.hpp"
#include "quell/robust/monte_carlo.hpp"
#include "quell/robust/monte_carlo_array.hpp"
#include "quell/robust/mussv.hpp"
#include "quell/robust/mussv_frequency.hpp"
#include "quell/robust/robstab.hpp"
#include "quell/robust/robstab_array.hpp"
#include "quell/robust/uncertain_model_array.hpp"
#include "quell/robust/wcgain.hpp"
#include "quell/robust/wcgain_array.hpp"
#include "uncertain_plant_input.hpp"

namespace quell::cli {
namespace {

struct MussvCliOptions {
  std::string input;
  // robstab and wcgain: the positional inputs; several plants make a model array.
  std::vector<std::string> inputs;
  std::vector<std::string> values;  // --values NAME=v1,v2,...: the members' labels
  std::string blocks;
  int restarts = MussvOptions{}.restarts;
  std::uint64_t seed = MussvOptions{}.seed;
  std::vector<double> w;      // frequencies of a model (rad/s); empty: the model's default grid
  Eigen::Index points = 200;  // of the default grid
  bool json = false;
  // An uncertain plant under a controller (robstab, wcgain): the controller file and --param.
  std::string controller;
  std::vector<std::string> params;
  std::optional<double> delay;  // --delay: a loop delay up to this (s) at K's commands
  // robstab's Monte-Carlo check: samples (0: none) in the ranges scaled by sample_scale.
  int samples = 0;
  double sample_scale = 1.0;
  bool certify = false;  // robstab: also the margin certified over every frequency
};

// M from "re" and the optional "im" of a .json or .mat file, of one size.
ComplexMatrix read_complex_matrix(const std::string& path) {
  const MatrixSet set = read_matrices(path);
  const Matrix& re = require_matrix(set, "re", path, "'re' (and 'im') of the matrix M").value;
  const auto im = set.find("im");
  if (im == set.end()) return re.cast<Complex>();
  require(im->second.value.rows() == re.rows() && im->second.value.cols() == re.cols(),
          "{}: 'im' is {}x{} but 're' is {}x{} (expected the same size)", path,
          im->second.value.rows(), im->second.value.cols(), re.rows(), re.cols());
  ComplexMatrix M(re.rows(), re.cols());
  M.real() = re;
  M.imag() = im->second.value;
  return M;
}

const char* method_name(MuUpperMethod method) {
  switch (method) {
    case MuUpperMethod::zero:
      return "zero";
    case MuUpperMethod::ab13md:
      return "ab13md";
    case MuUpperMethod::dg_scaling:
      return "dg_scaling";
  }
  return "";
}

nlohmann::json json_complex_matrix(const ComplexMatrix& M) {
  return {{"re", json_matrix(M.real())}, {"im", json_matrix(M.imag())}};
}

void run_matrix(const MussvCliOptions& options, const BlockStructure& blocks) {
  const ComplexMatrix M = read_complex_matrix(options.input);
  check_block_structure(blocks, M.rows(), M.cols(), options.input + ": M");
  const MussvResult r = mussv(M, blocks, {.restarts = options.restarts, .seed = options.seed});
  if (options.json)
    return print_json({{"upper", json_number(r.upper)},
                       {"lower", json_number(r.lower)},
                       {"method", method_name(r.method)},
                       {"blocks", to_string(blocks)},
                       {"delta", json_complex_matrix(r.Delta)}});
  fmt::print("mu upper = {:.10g}, lower = {:.10g} ({})\n", r.upper, r.lower, method_name(r.method));
}

// The frequencies of --w (empty: none given).
Vector model_frequencies(const MussvCliOptions& options) {
  return Eigen::Map<const Vector>(options.w.data(), Eigen::Index(options.w.size()));
}

void run_model(const MussvCliOptions& options, const BlockStructure& blocks) {
  const StateSpace M = read_model(options.input);
  check_block_structure(blocks, M.ny(), M.nu(), options.input + ": M (outputs x inputs)");
  const Vector w =
      options.w.empty() ? default_frequencies(M, options.points) : model_frequencies(options);
  const MussvFrequencyResult r = mussv_frequency(
      M, blocks, w, {.mussv = {.restarts = options.restarts, .seed = options.seed}});
  if (options.json)
    return print_json({{"upper", json_number(r.peak_upper)},
                       {"lower", json_number(r.peak_lower)},
                       {"peak_frequency", json_number(r.peak_upper_frequency)},
                       {"lower_frequency", json_number(r.peak_lower_frequency)},
                       {"gap", json_number(r.gap())},
                       {"blocks", to_string(blocks)},
                       {"w", json_vector(r.frequency)},
                       {"mu_upper", json_vector(r.upper)},
                       {"mu_lower", json_vector(r.lower)},
                       {"delta", json_complex_matrix(r.worst.Delta)}});
  fmt::print("peak mu upper = {:.10g} at {:.10g} rad/s, lower = {:.10g} at {:.10g} rad/s\n",
             r.peak_upper, r.peak_upper_frequency, r.peak_lower, r.peak_lower_frequency);
}

// {"NAME": value, ...} of the plant's parameters, then its delays (s).
nlohmann::json json_parameters(const UncertainModel& plant, const std::vector<double>& values) {
  nlohmann::json out = nlohmann::json::object();
  const std::vector<std::string> names = value_names(plant);
  for (std::size_t i = 0; i < values.size(); ++i) out[names[i]] = json_number(values[i]);
  return out;
}

// The values one per line, as NAME = value.
void print_values(const UncertainModel& plant, const std::vector<double>& values) {
  const std::vector<std::string> names = value_names(plant);
  for (std::size_t i = 0; i < values.size(); ++i)
    fmt::print("  {} = {:.10g}\n", names[i], values[i]);
}

// The plant of --param, with --delay's loop delay at K's commands (the plant's last inputs).
UncertainModel uncertain_plant(const MussvCliOptions& options, const StateSpace& K) {
  const UncertainModel plant =
      read_uncertain_plant(options.input, options.params, options.delay.has_value());
  return options.delay ? with_control_delay(plant, *options.delay, K.ny()) : plant;
}

RobstabOptions robstab_settings(const MussvCliOptions& options) {
  return {.mussv = {.mussv = {.restarts = options.restarts, .seed = options.seed}},
          .frequencies = model_frequencies(options),
          .certify = options.certify};
}

// A field of the certified margin (none if it was not computed).
std::optional<double> certified(const RobustStabilityMargin& m, double CertifiedMargin::*field) {
  if (!m.certified) return std::nullopt;
  return (*m.certified).*field;
}

// The margin as `quell robstab --json` prints it (without --controller), or printed as text.
nlohmann::json json_margin(const RobustStabilityMargin& m, const BlockStructure& blocks) {
  return {{"lower", json_number(m.lower)},
          {"upper", json_number(m.upper)},
          {"critical_frequency", json_number(m.critical_frequency)},
          {"peak_mu_upper", json_number(m.mu.peak_upper)},
          {"peak_mu_upper_frequency", json_number(m.mu.peak_upper_frequency)},
          {"blocks", to_string(blocks)},
          {"delta", json_matrix(m.Delta)},
          {"certified_lower", json_number(certified(m, &CertifiedMargin::lower))},
          {"certified_intervals",
           m.certified ? nlohmann::json(m.certified->intervals) : nlohmann::json(nullptr)},
          {"certified_frequency_covered",
           json_number(certified(m, &CertifiedMargin::frequency_covered))}};
}
void print_margin(const RobustStabilityMargin& m) {
  fmt::print("stability margin: {:.10g} <= k <= {:.10g}, destabilized at {:.10g} rad/s\n", m.lower,
             m.upper, m.critical_frequency);
  if (m.certified)
    fmt::print(
        "certified over all frequencies: k >= {:.10g} ({} intervals, covered to {:.6g} "
        "rad/s)\n",
        m.certified->lower, m.certified->intervals, m.certified->frequency_covered);
}

nlohmann::json json_distribution(const GainDistribution& d) {
  return {{"min", json_number(d.min)},
          {"median", json_number(d.median)},
          {"p95", json_number(d.p95)},
          {"max", json_number(d.max)},
          {"mean", json_number(d.mean)}};
}

// The Monte-Carlo check as `quell robstab --samples --json` prints it: the counts, the
// distributions of the channel's gains and the first unstable sample (null if none).
nlohmann::json json_monte_carlo(const UncertainModel& plant, const MonteCarloResult& r,
                                const MussvCliOptions& options) {
  nlohmann::json out = {{"samples", options.samples},
                        {"seed", options.seed},
                        {"scale", json_number(options.sample_scale)},
                        {"stable", r.stable_count},
                        {"stable_fraction", json_number(r.stable_fraction())},
                        {"first_unstable", nullptr}};
  if (r.hinf.size() > 0) {
    out["hinf"] = json_distribution(r.hinf_distribution);
    out["h2"] = json_distribution(r.h2_distribution);
  }
  const auto unstable = std::find(r.stable.begin(), r.stable.end(), false);
  if (unstable != r.stable.end())
    out["first_unstable"] = json_parameters(plant, r.values[unstable - r.stable.begin()]);
  return out;
}

MonteCarloResult run_monte_carlo(const UncertainModel& plant, const StateSpace& K,
                                 const MussvCliOptions& options) {
  return monte_carlo(
      plant, K, {.samples = options.samples, .seed = options.seed, .scale = options.sample_scale});
}

MonteCarloOptions monte_carlo_settings(const MussvCliOptions& options) {
  return {.samples = options.samples, .seed = options.seed, .scale = options.sample_scale};
}

// The robstab of an uncertain plant as `quell robstab --controller --json` prints it.
nlohmann::json json_physical(const UncertainModel& plant, const PhysicalRobustStability& r) {
  nlohmann::json out = json_margin(r.margin, plant.blocks());
  out["destabilizing"] = json_parameters(plant, r.destabilizing);
  out["critical_pole"] = json_complex(ComplexVector::Constant(1, r.critical_pole));
  out["axis_distance"] = json_number(r.axis_distance);
  if (!plant.delays.empty()) out["delay_delta"] = json_complex(r.delay_Delta);
  return out;
}

void run_physical_robstab(const MussvCliOptions& options) {
  const StateSpace K = read_model(options.controller);
  const UncertainModel plant = uncertain_plant(options, K);
  const PhysicalRobustStability r = robstab(plant, K, robstab_settings(options));
  const MonteCarloResult samples =
      options.samples > 0 ? run_monte_carlo(plant, K, options) : MonteCarloResult{};
  if (options.json) {
    nlohmann::json out = json_physical(plant, r);
    if (options.samples > 0) out["monte_carlo"] = json_monte_carlo(plant, samples, options);
    return print_json(out);
  }
  print_margin(r.margin);
  print_values(plant, r.destabilizing);
  if (options.samples > 0)
    fmt::print("monte carlo: {} of {} samples stable (ranges scaled by {:.6g})\n",
               samples.stable_count, options.samples, options.sample_scale);
}

// --values NAME=v1,v2,...: the variable's name and one value per plant.
std::pair<std::string, std::vector<double>> parse_member_values(const std::string& text,
                                                                std::size_t plants) {
  const std::size_t eq = text.find('=');
  require(eq != std::string::npos && eq > 0,
          "--values '{}': expected NAME=v1,v2,... (one value per plant)", text);
  std::pair<std::string, std::vector<double>> out{text.substr(0, eq), {}};
  for (const std::string_view item : text::split(std::string_view(text).substr(eq + 1), ',')) {
    double v = 0.0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), v);
    require(!item.empty() && error == std::errc{} && end == item.data() + item.size(),
            "--values '{}': '{}' is not a number", text, item);
    out.second.push_back(v);
  }
  require(out.second.size() == plants,
          "--values '{}': {} values for {} plants (expected one per plant)", text,
          out.second.size(), plants);
  return out;
}

// The array of the input files, each with --param and --delay (no --param nor --delay: plain
// plants), members in the order of the files, labelled by --values.
UncertainModelArray plant_array_of(const MussvCliOptions& options, const StateSpace& K) {
  UncertainModelArray array;
  for (const std::string& path : options.inputs) {
    const bool plain = options.params.empty() && !options.delay;
    UncertainModel plant = plain ? uncertain_second_order(read_second_order_system(path), {})
                                 : read_uncertain_plant(path, options.params, bool(options.delay));
    if (options.delay) plant = with_control_delay(plant, *options.delay, K.ny());
    array.members.push_back(std::move(plant));
    array.values.emplace_back();
  }
  for (const std::string& text : options.values) {
    auto [name, values] = parse_member_values(text, options.inputs.size());
    array.variables.push_back(std::move(name));
    for (std::size_t i = 0; i < values.size(); ++i) array.values[i].push_back(values[i]);
  }
  check(array);
  return array;
}

// The members on the machine's cores (at most one each).
int member_threads(const UncertainModelArray& array) {
  return int(std::min<std::size_t>(array.members.size(),
                                   std::max(1u, std::thread::hardware_concurrency())));
}

// {"NAME": value} of the member's variables (--values).
nlohmann::json json_member_values(const UncertainModelArray& array, std::size_t i) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t k = 0; k < array.variables.size(); ++k)
    out[array.variables[k]] = json_number(array.values[i][k]);
  return out;
}

// "member i (NAME = v, ...)" for the text output.
std::string member_label(const UncertainModelArray& array, std::size_t i) {
  std::string label = fmt::format("member {}", i);
  for (std::size_t k = 0; k < array.variables.size(); ++k)
    label +=
        fmt::format("{}{} = {:.10g}", k == 0 ? " (" : ", ", array.variables[k], array.values[i][k]);
  return array.variables.empty() ? label : label + ")";
}

// The pooled Monte-Carlo check of an array as `quell robstab --samples --json` prints it.
nlohmann::json json_pooled_monte_carlo(const ArrayMonteCarloResult& r,
                                       const MussvCliOptions& options) {
  return {{"samples", r.samples},
          {"samples_per_member", options.samples},
          {"seed", options.seed},
          {"scale", json_number(options.sample_scale)},
          {"stable", r.stable_count},
          {"stable_fraction", json_number(r.stable_fraction())},
          {"worst", r.worst},
          {"hinf", json_distribution(r.hinf_distribution)},
          {"h2", json_distribution(r.h2_distribution)}};
}

void run_robstab_array(const MussvCliOptions& options) {
  const StateSpace K = read_model(options.controller);
  const UncertainModelArray array = plant_array_of(options, K);
  const int threads = member_threads(array);
  const ArrayRobustStability r = robstab(array, K, robstab_settings(options), threads);
  const std::optional<ArrayMonteCarloResult> samples =
      options.samples > 0
          ? std::optional(monte_carlo(array, K, monte_carlo_settings(options), threads))
          : std::nullopt;
  if (options.json) {
    nlohmann::json members = nlohmann::json::array();
    for (std::size_t i = 0; i < r.members.size(); ++i) {
      const MemberRobustStability& m = r.members[i];
      nlohmann::json member =
          m.robust ? json_physical(array.members[i], *m.robust) : nlohmann::json::object();
      member["nominal_stable"] = m.robust.has_value();
      member["rightmost_pole"] = json_complex(ComplexVector::Constant(1, m.rightmost_pole)).at(0);
      if (!array.variables.empty()) member["values"] = json_member_values(array, i);
      if (samples)
        member["monte_carlo"] = json_monte_carlo(array.members[i], samples->members[i], options);
      members.push_back(std::move(member));
    }
    nlohmann::json out = {{"members", std::move(members)},
                          {"worst", r.worst},
                          {"lower", json_number(r.lower)},
                          {"upper", json_number(r.upper)}};
    if (samples) out["monte_carlo"] = json_pooled_monte_carlo(*samples, options);
    return print_json(out);
  }
  for (std::size_t i = 0; i < r.members.size(); ++i) {
    const MemberRobustStability& m = r.members[i];
    fmt::print("{}: ", member_label(array, i));
    if (!m.robust) {
      fmt::print("nominal loop unstable, rightmost pole {:.10g}{:+.10g}j\n",
                 m.rightmost_pole.real(), m.rightmost_pole.imag());
      continue;
    }
    if (array.members[i].perturbation_size() == 0) {
      fmt::print("loop stable (a plant without uncertainty), rightmost pole {:.10g}{:+.10g}j\n",
                 m.rightmost_pole.real(), m.rightmost_pole.imag());
      continue;
    }
    print_margin(m.robust->margin);
    print_values(array.members[i], m.robust->destabilizing);
  }
  fmt::print("worst: {}, margin {:.10g} <= k <= {:.10g}\n", member_label(array, r.worst), r.lower,
             r.upper);
  if (samples)
    fmt::print("monte carlo: {} of {} samples stable over {} members (ranges scaled by {:.6g})\n",
               samples->stable_count, samples->samples, array.members.size(), options.sample_scale);
}

// --values labels the members of several plants only.
void check_values_option(const MussvCliOptions& options, const char* command) {
  require(options.values.empty() || options.inputs.size() > 1,
          "{}: --values labels the members of several plants (got one plant)", command);
}

void run_robstab(const MussvCliOptions& options) {
  check_values_option(options, "robstab");
  const bool several = options.inputs.size() > 1;
  if (!options.controller.empty()) {
    require(
        options.blocks.empty(),
        "robstab: --blocks is for a loop M; with --controller the structure comes from --param");
    return several ? run_robstab_array(options) : run_physical_robstab(options);
  }
  require(!several,
          "robstab: several models need --controller K (one controller checked against a set of "
          "plants), not --blocks");
  require(options.samples == 0,
          "robstab: --samples needs an uncertain plant (--controller K --param ...), not a loop M");
  require(!options.blocks.empty(),
          "robstab: --blocks is required for a loop M (or --controller K --param ... for an "
          "uncertain plant)");
  const BlockStructure blocks = parse_block_structure(options.blocks);
  const StateSpace M = read_model(options.input);
  check_block_structure(blocks, M.ny(), M.nu(), options.input + ": M (outputs x inputs)");
  const RobustStabilityMargin r = robstab(M, blocks, robstab_settings(options));
  if (options.json) return print_json(json_margin(r, blocks));
  print_margin(r);
}

WcgainOptions wcgain_settings(const MussvCliOptions& options) {
  return {.mussv = {.restarts = options.restarts, .seed = options.seed},
          .frequencies = model_frequencies(options)};
}

// The worst-case gain as `quell wcgain --json` prints it.
nlohmann::json json_gain(const UncertainModel& plant, const WorstCaseGain& r) {
  return {{"lower", json_number(r.lower)},
          {"upper", json_number(r.upper)},
          {"gap", json_number(r.gap())},
          {"lower_frequency", json_number(r.lower_frequency)},
          {"upper_frequency", json_number(r.upper_frequency)},
          {"nominal", json_number(r.nominal)},
          {"nominal_frequency", json_number(r.nominal_frequency)},
          {"worst", json_parameters(plant, r.worst)},
          {"w", json_vector(r.frequency)},
          {"nominal_sigma", json_vector(r.nominal_sigma)},
          {"worst_sigma", json_vector(r.worst_sigma)},
          {"upper_sigma", json_vector(r.upper_sigma)}};
}

void run_wcgain_array(const MussvCliOptions& options) {
  const StateSpace K = read_model(options.controller);
  const UncertainModelArray array = plant_array_of(options, K);
  const ArrayWorstCaseGain r = wcgain(array, K, wcgain_settings(options), member_threads(array));
  if (options.json) {
    nlohmann::json members = nlohmann::json::array();
    for (std::size_t i = 0; i < r.members.size(); ++i) {
      const MemberWorstCaseGain& m = r.members[i];
      nlohmann::json member =
          m.gain ? json_gain(array.members[i], *m.gain) : nlohmann::json{{"error", m.error}};
      member["centre_stable"] = !m.centre_unstable;
      if (!array.variables.empty()) member["values"] = json_member_values(array, i);
      members.push_back(std::move(member));
    }
    return print_json({{"members", std::move(members)},
                       {"worst", r.worst},
                       {"lower", json_number(r.lower)},
                       {"upper", json_number(r.upper)}});
  }
  for (std::size_t i = 0; i < r.members.size(); ++i) {
    const MemberWorstCaseGain& m = r.members[i];
    if (!m.gain) {
      fmt::print("{}: not computed: {}\n", member_label(array, i), m.error);
      continue;
    }
    fmt::print("{}: worst-case gain {:.10g} <= g <= {:.10g} (nominal {:.10g})\n",
               member_label(array, i), m.gain->lower, m.gain->upper, m.gain->nominal);
    print_values(array.members[i], m.gain->worst);
  }
  fmt::print("worst: {}, gain {:.10g} <= g <= {:.10g}\n", member_label(array, r.worst), r.lower,
             r.upper);
}

void run_wcgain(const MussvCliOptions& options) {
  check_values_option(options, "wcgain");
  if (options.inputs.size() > 1) return run_wcgain_array(options);
  const StateSpace K = read_model(options.controller);
  const UncertainModel plant = uncertain_plant(options, K);
  const WorstCaseGain r = wcgain(plant, K, wcgain_settings(options));
  if (options.json) return print_json(json_gain(plant, r));
  fmt::print("worst-case gain: {:.10g} <= g <= {:.10g} (nominal {:.10g})\n", r.lower, r.upper,
             r.nominal);
  fmt::print("worst plant peaks at {:.10g} rad/s with\n", r.lower_frequency);
  print_values(plant, r.worst);
}

void add_plant_options(CLI::App& command, MussvCliOptions& options, bool required) {
  CLI::Option* controller =
      command.add_option("--controller", options.controller,
                         "the controller K (model file): u = -K y around the plant's last "
                         "inputs and outputs");
  command.add_option(
      "--param", options.params,
      "an uncertain parameter (repeatable): spring,NAME,NOMINAL,LOWER,UPPER,A,B (B = -1: "
      "ground) or mass,NAME,NOMINAL,LOWER,UPPER,DOF[,DOF...]; DOFs 0-based");
  command.add_option("--delay", options.delay,
                     "a loop delay of at most TAU s at the controller's commands (the plant's "
                     "last inputs), named 'delay': multiplicative input uncertainty, one 1,1 "
                     "complex block per command");
  command.add_option("--values", options.values,
                     "with several plants: NAME=v1,v2,... one value per plant, the members' "
                     "labels (repeatable)");
  if (required) controller->required();
}

// A file with a variable "re" is a constant matrix, anything else a model.
void run_mussv(const MussvCliOptions& options) {
  const BlockStructure blocks = parse_block_structure(options.blocks);
  if (read_matrices(options.input).count("re") > 0) return run_matrix(options, blocks);
  run_model(options, blocks);
}

void add_blocks_option(CLI::App& command, MussvCliOptions& options) {
  command.add_option("--blocks", options.blocks,
                     "block structure, MATLAB mussv rows 'n,m' (full n×m), 'n,0' (repeated "
                     "complex), '-n,0' (repeated real) separated by ';'");
}

void add_common_options(CLI::App& command, MussvCliOptions& options) {
  command.add_option("--restarts", options.restarts, "random restarts of the lower bound")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command.add_option("--seed", options.seed, "seed of the restarts")->capture_default_str();
  command.add_option("--w", options.w, "a model's frequencies, rad/s, ascending (W1,W2,...)")
      ->delimiter(',');
}

using Run = void (*)(const MussvCliOptions&);

// What a robust subcommand is: its name, its input and what --json prints.
struct RobustCommand {
  const char* name;
  const char* description;
  const char* input;
  const char* input_description;
  const char* json;
  Run run;
  bool several = false;  // one input or more (robstab, wcgain: a model array)
};

// The subcommand with its positional input, --json and its callback; the caller adds the rest.
CLI::App* add_robust_command(CLI::App& app, const std::shared_ptr<MussvCliOptions>& options,
                             const RobustCommand& c) {
  CLI::App* command = app.add_subcommand(c.name, c.description);
  if (c.several)
    command->add_option(c.input, options->inputs, c.input_description)->required();
  else
    command->add_option(c.input, options->input, c.input_description)->required();
  command->add_flag("--json", options->json, c.json);
  command->callback([options, run = c.run] {
    if (!options->inputs.empty()) options->input = options->inputs.front();
    run(*options);
  });
  return command;
}

}  // namespace

// Registers mussv, robstab and wcgain.
void add_robust_commands(CLI::App& app) {
  auto options = std::make_shared<MussvCliOptions>();
  CLI::App* mussv = add_robust_command(
      app, options,
      {.name = "mussv",
       .description = "structured singular value bounds of a complex matrix or a model's response",
       .input = "M",
       .input_description =
           "the matrix ({\"re\": [[...]], \"im\": [[...]]}) or a model file (.mat or .json)",
       .json = "print {\"upper\": u, \"lower\": l, \"method\": m, \"blocks\": b, \"delta\": "
               "{\"re\", \"im\"}}; for a model the peaks and \"peak_frequency\", "
               "\"lower_frequency\", \"gap\", \"w\", \"mu_upper\", \"mu_lower\"",
       .run = run_mussv});
  add_blocks_option(*mussv, *options);
  mussv->get_option("--blocks")->required();
  add_common_options(*mussv, *options);
  mussv->add_option("--points", options->points, "points of a model's default grid")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();

  auto robstab_options = std::make_shared<MussvCliOptions>();
  CLI::App* robstab = add_robust_command(
      app, robstab_options,
      {.name = "robstab",
       .description = "robust stability margin of the loop M–Δ (M: Δ's outputs to its inputs) or "
                      "of an uncertain plant under a controller",
       .input = "SYS",
       .input_description = "the loop M (a model file) with --blocks, or a second-order plant (M, "
                            "C, K, F, Cd, Cv, Ca) with --controller and --param; several plants: "
                            "a model array (members numbered from 0 in this order)",
       .json = "print {\"lower\": k1, \"upper\": k2, \"critical_frequency\": w, "
               "\"peak_mu_upper\", \"peak_mu_upper_frequency\", \"blocks\", \"delta\", "
               "\"certified_lower\" (null without --certify), ...}; with "
               "--controller also \"destabilizing\" (with --delay the equivalent delay), "
               "\"critical_pole\", \"axis_distance\", with --delay \"delay_delta\"; "
               "with --samples \"monte_carlo\": {\"samples\", \"seed\", \"scale\", "
               "\"stable\", \"stable_fraction\", \"first_unstable\", \"hinf\", \"h2\"}; several "
               "plants: {\"members\": [that object, or {\"nominal_stable\": false, "
               "\"rightmost_pole\"}], \"worst\", \"lower\", \"upper\", \"monte_carlo\": "
               "pooled}",
       .run = run_robstab,
       .several = true});
  add_blocks_option(*robstab, *robstab_options);
  add_plant_options(*robstab, *robstab_options, false);
  add_common_options(*robstab, *robstab_options);
  robstab
      ->add_option("--samples", robstab_options->samples,
                   "Monte-Carlo check: this many plants drawn (seeded by --seed) uniformly in "
                   "the ranges, each loop's stability and its channel's H-inf and H2 norms")
      ->check(CLI::NonNegativeNumber);
  robstab
      ->add_option(
          "--sample-scale", robstab_options->sample_scale,
          "draw the samples in the ranges grown by scale about the nominals (default 1: the "
          "ranges)")
      ->check(CLI::PositiveNumber);
  robstab->add_flag("--certify", robstab_options->certify,
                    "also the lower margin certified over every frequency, not only the grid "
                    "(\"certified_lower\", \"certified_intervals\", "
                    "\"certified_frequency_covered\")");

  auto wcgain_options = std::make_shared<MussvCliOptions>();
  CLI::App* wcgain = add_robust_command(
      app, wcgain_options,
      {.name = "wcgain",
       .description = "worst-case gain of a loop channel over uncertain masses and stiffnesses "
                      "(and --delay's loop delay)",
       .input = "PLANT",
       .input_description = "a second-order plant (M, C, K, F, Cd, Cv, Ca in a .json or .mat "
                            "file); inputs [d; u], outputs [e; y]; several plants: a model array",
       .json = "print {\"lower\", \"upper\", \"gap\", \"lower_frequency\", \"upper_frequency\", "
               "\"nominal\", \"nominal_frequency\", \"worst\": {NAME: value} (with --delay also "
               "\"delay\": s), \"w\", "
               "\"nominal_sigma\", \"worst_sigma\", \"upper_sigma\"}; several plants: "
               "{\"members\": [that object, or {\"error\"}], \"worst\", \"lower\", \"upper\"}",
       .run = run_wcgain,
       .several = true});
  add_plant_options(*wcgain, *wcgain_options, true);
  add_common_options(*wcgain, *wcgain_options);
}

}  // namespace quell::cli
