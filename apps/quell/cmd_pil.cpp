// quell pil K --target atmega2560|cortex-m7 --ts T: processor-in-the-loop (issue 23). The
// controller's generated C99 (as quell codegen generates it) cross-compiled for the board's
// processor and run in its emulator on quell's standard test sequence; the emulated commands
// against the design in double precision, the cost of the slowest step, the shortest sample
// period it allows and the flash and RAM the controller takes.
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "commands.hpp"
#include "fixed_point_cli.hpp"
#include "hardware_loop_cli.hpp"
#include "quell/base/error.hpp"
#include "quell/codegen/c99_emitter.hpp"
#include "quell/codegen/fixed_point_emitter.hpp"
#include "quell/codegen/fixed_point_scaling.hpp"
#include "quell/codegen/float32_error_bound.hpp"
#include "quell/codegen/host_in_the_loop.hpp"
#include "quell/codegen/pil_target.hpp"
#include "quell/codegen/processor_in_the_loop.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"

namespace quell::cli {
namespace {

struct PilCliOptions : HardwareLoopOptions {
  std::string controller, plant, target, method = "tustin", realization = "modal", compiler,
                                         emulator, fixed_point;
  std::optional<double> Ts;
  double headroom = 1.0;
  std::vector<double> input_range, disturbance_range;
  Eigen::Index samples = 200;
  std::uint64_t seed = default_excitation_seed;
  double timeout = 120.0;
  bool in_double = false, json = false;
};

codegen::ControllerRealization realization(const PilCliOptions& o, const StateSpace& K) {
  require(K.is_discrete() || o.Ts.has_value(),
          "pil: {} is continuous: give --ts (the loop's sample time)", o.controller);
  return codegen::realize_controller(K,
                                     {.Ts = o.Ts.value_or(0.0),
                                      .discretization = {.method = parse_discretization(o.method)},
                                      .form = codegen::parse_realization_form(o.realization)});
}

// The loop with PLANT on the host (quell hil's) and its disturbance, sampled every Ts.
struct HostLoop {
  hardware::HardwareLoop loop;
  Matrix disturbance;
};

HostLoop host_loop(const PilCliOptions& o, const StateSpace& K, double Ts) {
  require(!o.disturbance.empty(), "pil {}: give --disturbance d.csv for the loop", o.plant);
  const StateSpace plant = read_model(o.plant);
  const LoopSignalNames names = loop_signal_names("pil", o, o.plant, plant, K);
  const LoopSignals signals =
      loop_signals(plant, names.disturbances, names.controls, names.measured,
                   o.performance.empty() ? names.measured : o.performance);
  const TimeSeries d = read_csv(o.disturbance);
  require(d.samples() < 2 || (d.is_uniform() && std::abs(d.sample_time() - Ts) <= 1e-6 * Ts),
          "{}: the disturbance must be sampled every Ts = {} s", o.disturbance, Ts);
  return {hardware::HardwareLoop(plant, signals, Ts, hardware_setup(o, plant, names.controls, Ts)),
          d.values()};
}

// The fixed-point scaling: from the controller alone for the measurement range --input-range or
// without PLANT; else from the closed loop with PLANT (for --disturbance-range, default the
// disturbance file's peak per column).
codegen::FixedPointScaling scaling_of(const PilCliOptions& o,
                                      const codegen::ControllerRealization& r,
                                      const std::optional<HostLoop>& host) {
  require(o.input_range.empty() || o.disturbance_range.empty(),
          "pil: --input-range (the open-loop scaling) and --disturbance-range (the closed-loop "
          "one) exclude each other");
  require(host || o.disturbance_range.empty(), "pil: --disturbance-range needs the PLANT");
  const codegen::FixedPointOptions options{
      .format = codegen::parse_fixed_point_format(o.fixed_point),
      .headroom = o.headroom,
      .input_range =
          Eigen::Map<const Vector>(o.input_range.data(), Eigen::Index(o.input_range.size()))};
  if (!host || !o.input_range.empty()) return codegen::fixed_point_scaling(r, options);
  const Vector range =
      o.disturbance_range.empty()
          ? Vector(host->disturbance.cwiseAbs().colwise().maxCoeff().transpose())
          : Vector(Eigen::Map<const Vector>(o.disturbance_range.data(),
                                            Eigen::Index(o.disturbance_range.size())));
  return codegen::fixed_point_scaling(r, codegen::closed_loop_plant(host->loop, range),
                                      {.format = options.format, .headroom = o.headroom});
}

// {"loop": {...}} as quell hil reports it, with whether the emulated commands equal the host
// build's bit for bit (then the emulated loop is the host loop).
nlohmann::json closed_loop(const PilCliOptions& o, const HostLoop& host, const StateSpace& Kd,
                           const codegen::GeneratedCode& code, codegen::PilTarget target) {
  StateSpaceController design(Kd);
  const codegen::PilLoop c = codegen::processor_in_the_loop(
      host.loop, design, code, target, host.disturbance,
      {.compiler = o.compiler, .emulator = o.emulator, .timeout_s = o.timeout});
  return {{"max_output_deviation", json_number(c.hil.max_output_deviation)},
          {"peak_output", json_number(c.hil.peak_output)},
          {"relative_to_peak", json_number(c.hil.relative_to_peak)},
          {"max_effort_deviation", json_number(c.hil.max_effort_deviation)},
          {"peak_effort", json_number(c.hil.peak_effort)},
          {"effort_relative_to_peak", json_number(c.hil.effort_relative_to_peak)},
          {"emulated_equals_host", c.identical},
          {"max_command_difference_host", json_number(c.max_command_difference)},
          {"max_count", c.run.max_count},
          {"samples", c.hil.generated.t.size()}};
}

void run_pil(const PilCliOptions& o) {
  const codegen::PilTarget target = codegen::parse_pil_target(o.target);
  const codegen::TargetProfile board = codegen::target_profile(target);
  const StateSpace K = read_model(o.controller);
  const codegen::ControllerRealization r = realization(o, K);
  std::optional<HostLoop> host;
  if (!o.plant.empty()) host.emplace(host_loop(o, K, r.controller.Ts()));
  std::optional<codegen::FixedPointScaling> scaling;
  if (!o.fixed_point.empty()) {
    require(!o.in_double, "pil: --double and --fixed-point {} exclude each other", o.fixed_point);
    scaling = scaling_of(o, r, host);
  }
  const codegen::C99Options c99{
      .prefix = "quell_controller",
      .description = o.controller,
      .precision = o.in_double ? codegen::Precision::float64 : codegen::Precision::float32};
  const codegen::GeneratedCode code =
      scaling ? codegen::emit_fixed_point_c99(r, *scaling, c99) : codegen::emit_c99(r, c99);
  const Matrix y = codegen::pil_test_sequence(code.measurements, o.samples, o.seed);
  const codegen::PilRun run = codegen::processor_in_the_loop(
      code, target, y, {.compiler = o.compiler, .emulator = o.emulator, .timeout_s = o.timeout});
  StateSpaceController design(r.controller);
  const codegen::ControllerDeviation deviation =
      codegen::command_deviation(run.commands, codegen::controller_commands(design, y), y);
  const double bound = codegen::float32_error_bound(r, y.rows()).bound * deviation.max_measurement;
  const double min_ts = codegen::min_sample_time(board, double(run.max_count), code.measurements);
  if (const auto shortfall =
          codegen::sample_time_shortfall(board, double(run.max_count), code.measurements, code.Ts))
    throw InvalidArgument("pil: " + *shortfall);
  nlohmann::json report = {
      {target == codegen::PilTarget::atmega2560 ? "cycles_per_step" : "instructions_per_step",
       run.max_count},
      {"mean_per_step", json_number(run.mean_count)},
      {"min_ts_s", json_number(min_ts)},
      {"flash_bytes", run.flash_bytes},
      {"ram_bytes", run.ram_bytes},
      {"max_abs_deviation", json_number(deviation.max_command_deviation)},
      {"float32_error_bound", json_number(bound)},
      {"firmware_flash_bytes", run.firmware_flash_bytes},
      {"firmware_ram_bytes", run.firmware_ram_bytes},
      {"target", codegen::to_string(target)},
      {"precision", codegen::to_string(code.precision)},
      {"board", board.board},
      {"states", code.states},
      {"samples", y.rows()},
      {"Ts", json_number(code.Ts)}};
  if (scaling) report["fixed_point_error_bound"] = json_number(scaling->bound);
  if (scaling) report["fixed_point_scaled_in_loop"] = host && o.input_range.empty();
  if (host) report["loop"] = closed_loop(o, *host, design.model(), code, target);
  if (o.json) return print_json(report);
  fmt::print(stderr,
             "pil: {} on the {}: {} {} per step (mean {:.0f}), Ts >= {:.3g} s; flash {} B, RAM "
             "{} B; {} max deviation from the double design {:.3g} ({} bound {:.3g})\n",
             o.controller, board.board, run.max_count, board.count_unit, run.mean_count, min_ts,
             run.flash_bytes, run.ram_bytes, codegen::to_string(code.precision),
             deviation.max_command_deviation, scaling ? "fixed-point" : "float32",
             scaling ? scaling->bound : bound);
}

}  // namespace

void add_pil_command(CLI::App& app) {
  auto o = std::make_shared<PilCliOptions>();
  CLI::App* c = app.add_subcommand(
      "pil",
      "processor-in-the-loop: the generated controller on an emulated ATmega2560 or "
      "Cortex-M7");
  c->add_option("K", o->controller, "controller model file (.mat or .json)")->required();
  c->add_option(
      "PLANT", o->plant,
      "plant model file: also close the loop on the host (quell hil's) with --disturbance");
  add_hardware_loop_options(*c, *o,
                            {.disturbances = kControllerLoopDefaults.disturbances,
                             .controls = kControllerLoopDefaults.controls,
                             .measured = kControllerLoopDefaults.measured,
                             .performance = "the measured outputs"});
  c->add_option("--target", o->target, "atmega2560 (simavr) or cortex-m7 (qemu-system-arm)")
      ->required();
  c->add_option("--ts", o->Ts, "sample time, s (a continuous K is discretized)");
  c->add_option("--method", o->method, "tustin (default) or zoh");
  c->add_option("--realization", o->realization, "modal (default) or balanced");
  c->add_option("--samples", o->samples, "steps of the test sequence (default 200)");
  c->add_option("--seed", o->seed, "seed of the test sequence (default 5489)");
  c->add_option("--cc", o->compiler, "cross compiler (default avr-gcc / arm-none-eabi-gcc)");
  c->add_option("--emulator", o->emulator, "emulator (default simavr / qemu-system-arm)");
  c->add_option("--timeout", o->timeout, "s the emulator may run (default 120)");
  add_fixed_point_options(*c, *o);
  c->add_option("--disturbance-range", o->disturbance_range,
                "with PLANT: |d| limits of the closed-loop fixed-point scaling, one per "
                "disturbance or one for all (default: the disturbance file's peak per column)");
  c->add_flag("--double", o->in_double,
              "generate double-precision code (cortex-m7: the Teensy's FPU does double)");
  c->add_flag("--json", o->json,
              "print {\"cycles_per_step\" | \"instructions_per_step\", \"min_ts_s\", "
              "\"flash_bytes\", \"ram_bytes\", \"max_abs_deviation\", ...}");
  c->callback([o] { run_pil(*o); });
}

}  // namespace quell::cli
