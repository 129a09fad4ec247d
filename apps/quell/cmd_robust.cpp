// quell mussv / quell robstab: robust analysis. `quell mussv M.json --blocks BLK` bounds the
// structured singular value of a constant complex matrix ({"re": [[...]], "im": [[...]]}) for a
// block structure in MATLAB's mussv notation, `quell mussv SYS.mat --blocks BLK [--w ...]` that
// of a model M(s) over frequency; `quell robstab SYS.mat --blocks BLK` the robust stability
// margin of the loop M–Δ, `quell robstab PLANT --controller K --param ...` that of an uncertain
// second-order plant under K; `quell wcgain PLANT --controller K --param ...` the worst-case
// gain of the loop's channel d → e over the parameters; `--delay TAU` adds a loop delay at K's
// commands to either (quell::add_loop_delay); `--samples N` adds robstab's Monte-Carlo check
// (quell::monte_carlo).
#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <vector>

#include "commands.hpp"
#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/matrix_file.hpp"
#include "quell/io/model_file.hpp"
#include "quell/robust/monte_carlo.hpp"
#include "quell/robust/mussv.hpp"
#include "quell/robust/mussv_frequency.hpp"
#include "quell/robust/robstab.hpp"
#include "quell/robust/wcgain.hpp"
#include "uncertain_plant_input.hpp"

namespace quell::cli {
namespace {

struct MussvCliOptions {
  std::string input;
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

void run_physical_robstab(const MussvCliOptions& options) {
  require(options.blocks.empty(),
          "robstab: --blocks is for a loop M; with --controller the structure comes from --param");
  const StateSpace K = read_model(options.controller);
  const UncertainModel plant = uncertain_plant(options, K);
  const PhysicalRobustStability r = robstab(plant, K, robstab_settings(options));
  const MonteCarloResult samples =
      options.samples > 0 ? run_monte_carlo(plant, K, options) : MonteCarloResult{};
  if (options.json) {
    nlohmann::json out = json_margin(r.margin, plant.blocks());
    out["destabilizing"] = json_parameters(plant, r.destabilizing);
    out["critical_pole"] = json_complex(ComplexVector::Constant(1, r.critical_pole));
    out["axis_distance"] = json_number(r.axis_distance);
    if (!plant.delays.empty()) out["delay_delta"] = json_complex(r.delay_Delta);
    if (options.samples > 0) out["monte_carlo"] = json_monte_carlo(plant, samples, options);
    return print_json(out);
  }
  print_margin(r.margin);
  print_values(plant, r.destabilizing);
  if (options.samples > 0)
    fmt::print("monte carlo: {} of {} samples stable (ranges scaled by {:.6g})\n",
               samples.stable_count, options.samples, options.sample_scale);
}

void run_robstab(const MussvCliOptions& options) {
  if (!options.controller.empty()) return run_physical_robstab(options);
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

void run_wcgain(const MussvCliOptions& options) {
  const StateSpace K = read_model(options.controller);
  const UncertainModel plant = uncertain_plant(options, K);
  const WorstCaseGain r = wcgain(plant, K,
                                 {.mussv = {.restarts = options.restarts, .seed = options.seed},
                                  .frequencies = model_frequencies(options)});
  if (options.json)
    return print_json({{"lower", json_number(r.lower)},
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
                       {"upper_sigma", json_vector(r.upper_sigma)}});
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
};

// The subcommand with its positional input, --json and its callback; the caller adds the rest.
CLI::App* add_robust_command(CLI::App& app, const std::shared_ptr<MussvCliOptions>& options,
                             const RobustCommand& c) {
  CLI::App* command = app.add_subcommand(c.name, c.description);
  command->add_option(c.input, options->input, c.input_description)->required();
  command->add_flag("--json", options->json, c.json);
  command->callback([options, run = c.run] { run(*options); });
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
                            "C, K, F, Cd, Cv, Ca) with --controller and --param",
       .json = "print {\"lower\": k1, \"upper\": k2, \"critical_frequency\": w, "
               "\"peak_mu_upper\", \"peak_mu_upper_frequency\", \"blocks\", \"delta\", "
               "\"certified_lower\" (null without --certify), ...}; with "
               "--controller also \"destabilizing\" (with --delay the equivalent delay), "
               "\"critical_pole\", \"axis_distance\", with --delay \"delay_delta\"; "
               "with --samples \"monte_carlo\": {\"samples\", \"seed\", \"scale\", "
               "\"stable\", \"stable_fraction\", \"first_unstable\", \"hinf\", \"h2\"}",
       .run = run_robstab});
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
                            "file); inputs [d; u], outputs [e; y]",
       .json = "print {\"lower\", \"upper\", \"gap\", \"lower_frequency\", \"upper_frequency\", "
               "\"nominal\", \"nominal_frequency\", \"worst\": {NAME: value} (with --delay also "
               "\"delay\": s), \"w\", "
               "\"nominal_sigma\", \"worst_sigma\", \"upper_sigma\"}",
       .run = run_wcgain});
  add_plant_options(*wcgain, *wcgain_options, true);
  add_common_options(*wcgain, *wcgain_options);
}

}  // namespace quell::cli
