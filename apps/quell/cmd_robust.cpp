// quell mussv / quell robstab: robust analysis. `quell mussv M.json --blocks BLK` bounds the
// structured singular value of a constant complex matrix ({"re": [[...]], "im": [[...]]}) for a
// block structure in MATLAB's mussv notation, `quell mussv SYS.mat --blocks BLK [--w ...]` that
// of a model M(s) over frequency; `quell robstab SYS.mat --blocks BLK` the robust stability
// margin of the loop M–Δ.
#include <fmt/format.h>

#include <memory>
#include <vector>

#include "commands.hpp"
#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/matrix_file.hpp"
#include "quell/io/model_file.hpp"
#include "quell/robust/mussv.hpp"
#include "quell/robust/mussv_frequency.hpp"
#include "quell/robust/robstab.hpp"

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

void run_robstab(const MussvCliOptions& options) {
  const BlockStructure blocks = parse_block_structure(options.blocks);
  const StateSpace M = read_model(options.input);
  check_block_structure(blocks, M.ny(), M.nu(), options.input + ": M (outputs x inputs)");
  const RobustStabilityMargin r =
      robstab(M, blocks,
              {.mussv = {.mussv = {.restarts = options.restarts, .seed = options.seed}},
               .frequencies = model_frequencies(options)});
  if (options.json)
    return print_json({{"lower", json_number(r.lower)},
                       {"upper", json_number(r.upper)},
                       {"critical_frequency", json_number(r.critical_frequency)},
                       {"peak_mu_upper", json_number(r.mu.peak_upper)},
                       {"peak_mu_upper_frequency", json_number(r.mu.peak_upper_frequency)},
                       {"blocks", to_string(blocks)},
                       {"delta", json_matrix(r.Delta)}});
  fmt::print("stability margin: {:.10g} <= k <= {:.10g}, destabilized at {:.10g} rad/s\n", r.lower,
             r.upper, r.critical_frequency);
}

// A file with a variable "re" is a constant matrix, anything else a model.
void run_mussv(const MussvCliOptions& options) {
  const BlockStructure blocks = parse_block_structure(options.blocks);
  if (read_matrices(options.input).count("re") > 0) return run_matrix(options, blocks);
  run_model(options, blocks);
}

void add_common_options(CLI::App& command, MussvCliOptions& options) {
  command
      .add_option("--blocks", options.blocks,
                  "block structure, MATLAB mussv rows 'n,m' (full n×m), 'n,0' (repeated "
                  "complex), '-n,0' (repeated real) separated by ';'")
      ->required();
  command.add_option("--restarts", options.restarts, "random restarts of the lower bound")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command.add_option("--seed", options.seed, "seed of the restarts")->capture_default_str();
  command.add_option("--w", options.w, "a model's frequencies, rad/s, ascending (W1,W2,...)")
      ->delimiter(',');
}

}  // namespace

// Registers mussv and robstab.
void add_robust_commands(CLI::App& app) {
  auto options = std::make_shared<MussvCliOptions>();
  CLI::App* mussv = app.add_subcommand(
      "mussv", "structured singular value bounds of a complex matrix or a model's response");
  mussv
      ->add_option("M", options->input,
                   "the matrix ({\"re\": [[...]], \"im\": [[...]]}) or a model file (.mat or "
                   ".json)")
      ->required();
  add_common_options(*mussv, *options);
  mussv->add_option("--points", options->points, "points of a model's default grid")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  mussv->add_flag("--json", options->json,
                  "print {\"upper\": u, \"lower\": l, \"method\": m, \"blocks\": b, "
                  "\"delta\": {\"re\", \"im\"}}; for a model the peaks and \"peak_frequency\", "
                  "\"lower_frequency\", \"gap\", \"w\", \"mu_upper\", \"mu_lower\"");
  mussv->callback([options] { run_mussv(*options); });

  auto robstab_options = std::make_shared<MussvCliOptions>();
  CLI::App* robstab = app.add_subcommand(
      "robstab", "robust stability margin of the loop M–Δ (M: Δ's outputs to its inputs)");
  add_model_argument(*robstab, robstab_options->input);
  add_common_options(*robstab, *robstab_options);
  robstab->add_flag("--json", robstab_options->json,
                    "print {\"lower\": k1, \"upper\": k2, \"critical_frequency\": w, "
                    "\"peak_mu_upper\", \"peak_mu_upper_frequency\", \"blocks\", \"delta\"}");
  robstab->callback([robstab_options] { run_robstab(*robstab_options); });
}

}  // namespace quell::cli
