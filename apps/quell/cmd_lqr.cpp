// quell lqr FILE: the linear-quadratic regulator from a matrix file holding A, B, Q, R and
// optionally N and Ts; quell lqr SYS --q-output ... --r ...: the output-weighted regulator
// (MATLAB lqry) of a model file. quell lqe SYS: the Kalman filter gain with noise on the inputs.
// quell lqg SYS: the observer-based output-feedback controller, written as a model file.
#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "quell/base/error.hpp"
#include "quell/control/lqg.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/matrix_file.hpp"
#include "quell/io/model_file.hpp"
#include "quell/lti/interconnect.hpp"

namespace quell::cli {
namespace {

struct LqrOptions {
  std::string file;
  std::vector<double> q_output, q_state, r;
  std::string output;
  bool json = false;
};

struct LqgOptions {
  std::string model;
  std::vector<double> q_output, r, qn, rn;
  std::vector<std::string> controls, measurements;
  std::string output;
  bool json = false;
};

// A diagonal weight from a list: one value for every channel, or one per channel.
Matrix diagonal_weight(const char* option, const std::vector<double>& values, Eigen::Index size,
                       const char* channels) {
  require(values.size() == 1 || static_cast<Eigen::Index>(values.size()) == size,
          "{}: expected 1 or {} values (one per {}), got {}", option, size, channels,
          values.size());
  const Vector diagonal = values.size() == 1
                              ? Vector(Vector::Constant(size, values[0]))
                              : Vector(Eigen::Map<const Vector>(values.data(), size));
  return diagonal.asDiagonal();
}

// A matrix file's (A, B, Q, R [, N] [, Ts]) as a model (C empty) and its weights.
LqrResult lqr_from_matrices(const std::string& file) {
  const MatrixSet set = read_matrices(file);
  const auto get = [&](const char* name) -> const Matrix& {
    return require_matrix(set, name, file, "an LQR problem needs A, B, Q, R; N and Ts are optional")
        .value;
  };
  const Matrix N = set.contains("N") ? set.at("N").value : Matrix();
  const Matrix Ts = set.contains("Ts") ? set.at("Ts").value : Matrix::Zero(1, 1);
  require<FileError>(Ts.size() == 1, "{}: Ts must be a scalar, got {}x{}", file, Ts.rows(),
                     Ts.cols());
  const Matrix& A = get("A");
  const StateSpace sys(A, get("B"), Matrix(0, A.cols()), Matrix(0, get("B").cols()), Ts(0, 0));
  return lqr(sys, get("Q"), get("R"), N);
}

LqrResult lqr_from_model(const LqrOptions& options) {
  const StateSpace sys = read_model(options.file);
  require(!options.r.empty(), "lqr: --r is required with a model file");
  const Matrix R = diagonal_weight("--r", options.r, sys.nu(), "input");
  if (!options.q_output.empty())
    return lqry(sys, diagonal_weight("--q-output", options.q_output, sys.ny(), "output"), R);
  return lqr(sys, diagonal_weight("--q-state", options.q_state, sys.nx(), "state"), R);
}

void run_lqr(const LqrOptions& options) {
  require(options.q_output.empty() || options.q_state.empty(),
          "lqr: give --q-output or --q-state, not both");
  const bool model = !options.q_output.empty() || !options.q_state.empty();
  const LqrResult result = model ? lqr_from_model(options) : lqr_from_matrices(options.file);
  if (!options.output.empty()) write_matrices(options.output, {{"K", result.K}, {"X", result.X}});
  if (options.json)
    return print_json({{"K", json_matrix(result.K)},
                       {"X", json_matrix(result.X)},
                       {"poles", json_complex(result.poles)},
                       {"residual", json_number(result.residual)}});
  fmt::print(stderr, "lqr: relative residual {:.3g}, slowest closed-loop pole real part {:.6g}\n",
             result.residual, result.poles.real().maxCoeff());
}

// The positions of named signals, or all of them when none are named.
std::vector<Eigen::Index> positions(const std::vector<std::string>& names,
                                    const std::vector<std::string>& all, bool inputs,
                                    const StateSpace& sys) {
  std::vector<Eigen::Index> indices;
  if (names.empty())
    for (std::size_t k = 0; k < all.size(); ++k) indices.push_back(static_cast<Eigen::Index>(k));
  for (const auto& name : names)
    indices.push_back(inputs ? sys.input_index(name) : sys.output_index(name));
  return indices;
}

// The controls: --controls, else the input group "control" when the model has one, else all.
std::vector<Eigen::Index> control_inputs(const LqgOptions& options, const StateSpace& sys) {
  if (options.controls.empty() && sys.input_groups().contains("control"))
    return sys.input_group("control");
  return positions(options.controls, sys.input_names(), true, sys);
}

void run_lqe(const LqgOptions& options) {
  const StateSpace sys = read_model(options.model);
  require(!options.qn.empty() && !options.rn.empty(), "lqe: --qn and --rn are required");
  const Matrix Qn = diagonal_weight("--qn", options.qn, sys.nu(), "input");
  const Matrix Rn = diagonal_weight("--rn", options.rn, sys.ny(), "output");
  const LqeResult result = lqe(sys, sys.B(), Qn, Rn);
  if (!options.output.empty()) write_matrices(options.output, {{"L", result.L}, {"P", result.P}});
  if (options.json)
    return print_json({{"L", json_matrix(result.L)},
                       {"P", json_matrix(result.P)},
                       {"poles", json_complex(result.poles)},
                       {"residual", json_number(result.residual)}});
  fmt::print(stderr, "lqe: relative residual {:.3g}, slowest observer pole real part {:.6g}\n",
             result.residual, result.poles.real().maxCoeff());
}

void run_lqg(const LqgOptions& options) {
  const StateSpace sys = read_model(options.model);
  require(
      !options.q_output.empty() && !options.r.empty() && !options.qn.empty() && !options.rn.empty(),
      "lqg: --q-output, --r, --qn and --rn are required");
  const std::vector<Eigen::Index> controls = control_inputs(options, sys);
  const std::vector<Eigen::Index> measured =
      positions(options.measurements, sys.output_names(), false, sys);
  const StateSpace plant = subsystem(sys, measured, controls);
  const Eigen::Index m = plant.nu(), p = plant.ny();
  const QuadraticWeights w =
      output_weights(plant, diagonal_weight("--q-output", options.q_output, p, "measurement"),
                     diagonal_weight("--r", options.r, m, "control"));
  const LqgDesign design =
      lqg(plant, {.Q = w.Q,
                  .R = w.R,
                  .N = w.N,
                  .Qn = diagonal_weight("--qn", options.qn, m, "control"),
                  .Rn = diagonal_weight("--rn", options.rn, p, "measurement")});
  const ClosedLoop loop = close_loop(sys, design.controller, controls, measured);
  require<NumericalError>(loop.stable, "lqg: the closed loop with {} is not stable", options.model);
  if (!options.output.empty()) write_model(design.controller, options.output);
  if (options.json)
    return print_json({{"controller_states", design.controller.nx()},
                       {"regulator_poles", json_complex(design.regulator.poles)},
                       {"estimator_poles", json_complex(design.estimator.poles)},
                       {"closed_loop_poles", json_complex(loop.poles)},
                       {"stable", loop.stable}});
  fmt::print(stderr,
             "lqg: {}-state controller, closed loop stable (slowest pole real part {:.6g})\n",
             design.controller.nx(), loop.worst_pole_margin);
}

void add_lqr_command(CLI::App& app) {
  auto options = std::make_shared<LqrOptions>();
  CLI::App* command = app.add_subcommand(
      "lqr",
      "linear-quadratic regulator u = -K x: from A, B, Q, R [, N, Ts] in a matrix file, "
      "or with --q-output/--q-state and --r on a model file (MATLAB lqr/dlqr/lqry)");
  command->add_option("FILE", options->file, "matrix file (A, B, Q, R, N, Ts) or model file")
      ->required();
  command->add_option("--q-output", options->q_output,
                      "output weights (diagonal of Qy; one value for all outputs)");
  command->add_option("--q-state", options->q_state, "state weights (diagonal of Q)");
  command->add_option("--r", options->r, "input weights (diagonal of R; one value for all)");
  command->add_option("-o,--output", options->output, "write K and X (.mat or .json)");
  command->add_flag("--json", options->json,
                    "print {\"K\": [[...]], \"X\": [[...]], \"poles\": [...], \"residual\": r}");
  command->callback([options] { run_lqr(*options); });
}

void add_estimator_options(CLI::App& command, LqgOptions& options) {
  add_model_argument(command, options.model);
  command.add_option("--qn", options.qn,
                     "process-noise intensities on the (control) inputs, diagonal of Qn");
  command.add_option("--rn", options.rn, "measurement-noise intensities, diagonal of Rn");
  command.add_flag("--json", options.json, "print the result as JSON");
}

void add_lqe_command(CLI::App& app) {
  auto options = std::make_shared<LqgOptions>();
  CLI::App* command = app.add_subcommand(
      "lqe",
      "Kalman filter gain L for x' = Ax + B(u + w), y = Cx + Du + v (MATLAB lqe with G = B)");
  add_estimator_options(*command, *options);
  command->add_option("-o,--output", options->output, "write L and P (.mat or .json)");
  command->callback([options] { run_lqe(*options); });
}

void add_lqg_command(CLI::App& app) {
  auto options = std::make_shared<LqgOptions>();
  CLI::App* command = app.add_subcommand(
      "lqg", "LQG output-feedback controller (measurements -> controls, MATLAB lqgreg form)");
  add_estimator_options(*command, *options);
  command->add_option("--q-output", options->q_output, "weights on the measured outputs");
  command->add_option("--r", options->r, "weights on the controls");
  command->add_option("--controls", options->controls,
                      "control inputs by name (default: the input group 'control', else all)");
  command->add_option("--measurements", options->measurements,
                      "measured outputs by name (default: all)");
  command->add_option("-o,--output", options->output, "write the controller model (.mat or .json)");
  command->callback([options] { run_lqg(*options); });
}

}  // namespace

void add_lqr_commands(CLI::App& app) {
  add_lqr_command(app);
  add_lqe_command(app);
  add_lqg_command(app);
}

}  // namespace quell::cli
