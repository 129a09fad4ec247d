// quell c2d SYS --ts T --method zoh|foh|tustin [--input-delay t[,t...] --output-delay t[,t...]]
// -o OUT: discretize a continuous model (delays exactly, zoh; one delay for every channel or one
// per channel); quell thiran TAU --ts T -o OUT: the Thiran
// all-pass approximation of a fractional delay.
#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "commands.hpp"
#include "quell/base/error.hpp"
#include "quell/io/model_file.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/lti/c2d_delay.hpp"

namespace quell::cli {
namespace {

struct C2dCommandOptions {
  std::string model;
  double Ts = 0.0;
  std::string method = "zoh";
  double prewarp = 0.0;
  std::vector<double> input_delay;   // one value: every input; else one per input
  std::vector<double> output_delay;  // one value: every output; else one per output
  std::string output;
};

struct ThiranOptions {
  double tau = 0.0;
  double Ts = 0.0;
  std::string output;
};

// --input-delay / --output-delay as SystemDelays: a single value is the common delay, a list
// the per-channel one (its length checked by c2d_delayed).
void set_delays(const std::vector<double>& values, double& common, std::vector<double>& each) {
  if (values.size() == 1)
    common = values.front();
  else
    each = values;
}

void run_c2d(const C2dCommandOptions& options) {
  const StateSpace sys = read_model(options.model);
  const auto delayed = [](const std::vector<double>& values) {
    return std::any_of(values.begin(), values.end(), [](double t) { return t != 0.0; });
  };
  if (delayed(options.input_delay) || delayed(options.output_delay)) {
    require(options.method == "zoh",
            "--input-delay/--output-delay: exact delays are discretized with zoh, got --method {}",
            options.method);
    SystemDelays delays;
    set_delays(options.input_delay, delays.input_delay, delays.input_delays);
    set_delays(options.output_delay, delays.output_delay, delays.output_delays);
    return write_model(c2d_delayed(sys, options.Ts, delays), options.output);
  }
  const StateSpace discrete =
      c2d(sys, options.Ts,
          {.method = parse_discretization(options.method), .prewarp_frequency = options.prewarp});
  write_model(discrete, options.output);
}

}  // namespace

void add_c2d_command(CLI::App& app) {
  auto options = std::make_shared<C2dCommandOptions>();
  CLI::App* command = app.add_subcommand("c2d", "discretize a continuous model");
  add_model_argument(*command, options->model);
  command->add_option("--ts", options->Ts, "sample time, s")
      ->required()
      ->check(CLI::PositiveNumber);
  command->add_option("--method", options->method, "zoh, foh or tustin")
      ->check(CLI::IsMember({"zoh", "foh", "tustin"}))
      ->capture_default_str();
  command->add_option("--prewarp", options->prewarp, "tustin prewarp frequency, rad/s (0: none)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("-o,--output", options->output, "discrete model file (.mat or .json)")
      ->required();
  command
      ->add_option("--input-delay", options->input_delay,
                   "delay on every input, or t1,t2,... one per input, s (exact: extra states hold "
                   "past inputs)")
      ->delimiter(',')
      ->check(CLI::NonNegativeNumber);
  command
      ->add_option("--output-delay", options->output_delay,
                   "delay on every output, or t1,t2,... one per output, s")
      ->delimiter(',')
      ->check(CLI::NonNegativeNumber);
  command->callback([options] { run_c2d(*options); });

  auto thiran_options = std::make_shared<ThiranOptions>();
  CLI::App* thiran_command =
      app.add_subcommand("thiran", "Thiran all-pass approximation of a fractional delay");
  thiran_command->add_option("TAU", thiran_options->tau, "delay, s")->required();
  thiran_command->add_option("--ts", thiran_options->Ts, "sample time, s")
      ->required()
      ->check(CLI::PositiveNumber);
  thiran_command->add_option("-o,--output", thiran_options->output, "filter model (.mat or .json)")
      ->required();
  thiran_command->callback([thiran_options] {
    write_model(thiran(thiran_options->tau, thiran_options->Ts), thiran_options->output);
  });
}

}  // namespace quell::cli
