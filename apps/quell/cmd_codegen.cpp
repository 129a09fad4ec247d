// quell codegen K --ts T --target c99|teensy41|mega2560 -o DIR: the controller as portable C99
// (and a Teensy 4.1 or Arduino MEGA 2560 sketch around it), in a float32-friendly realization,
// with the float32 error bound and the cost of one step; cross-compiled for the Cortex-M7 when
// arm-none-eabi-gcc is installed (flash and RAM). quell hil K PLANT --generated DIR
// --disturbance d.csv: the generated code compiled on the host and run in the sampled-data loop
// with the plant, against the design controller in double precision (issue 8).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <random>

#include "commands.hpp"
#include "fixed_point_cli.hpp"
#include "hardware_loop_cli.hpp"
#include "quell/base/error.hpp"
#include "quell/codegen/c99_emitter.hpp"
#include "quell/codegen/c_compiler.hpp"
#include "quell/codegen/compiled_controller.hpp"
#include "quell/codegen/fixed_point_emitter.hpp"
#include "quell/codegen/fixed_point_scaling.hpp"
#include "quell/codegen/float32_error_bound.hpp"
#include "quell/codegen/host_in_the_loop.hpp"
#include "quell/codegen/pil_target.hpp"
#include "quell/codegen/processor_in_the_loop.hpp"
#include "quell/codegen/scheduled_c99_emitter.hpp"
#include "quell/codegen/scheduled_float32_bound.hpp"
#include "quell/codegen/teensy_sketch.hpp"
#include "quell/hardware/actuator_file.hpp"
#include "quell/hardware/motor_file.hpp"
#include "quell/hardware/sensor_file.hpp"
#include "quell/io/atomic_file.hpp"
#include "quell/io/csv.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"
#include "quell/schedule/schedule_file.hpp"

namespace quell::cli {
namespace {

namespace fs = std::filesystem;
using Names = std::vector<std::string>;

constexpr const char* kManifest = "quell_codegen.json";  // what hil needs to rebuild the design
constexpr double kHilTarget = 0.01;                      // issue 8: ≤ 1% of the peak tip
constexpr double kDefaultHorizon = 1.0;                  // s of the float32 bound
constexpr Eigen::Index kBoardCheckSamples = 20;          // emulated steps of the board check

struct CodegenOptions {
  std::string controller, output, target = "c99", method = "tustin", realization = "modal";
  std::string prefix = "quell_controller", motor, sensor, delay_rounding = "exact", board;
  std::string fixed_point;  // empty: float32; q15 | q31
  std::optional<double> Ts, delay, horizon;
  double prewarp = 0.0, headroom = 1.0;
  std::vector<double> saturation, input_range;
  bool float32 = true, json = false;
  bool schedule = false;  // K is a schedule file (quell schedule -o; docs/schedule.md)
};

struct HilOptions : HardwareLoopOptions {
  std::string controller, plant, generated, output;
  std::string compiler = "cc";
  bool json = false;
};

codegen::RealizationOptions realization_options(const CodegenOptions& o, const StateSpace& K) {
  codegen::RealizationOptions r{.Ts = o.Ts.value_or(0.0),
                                .form = codegen::parse_realization_form(o.realization)};
  if (!K.is_discrete()) {
    require(o.Ts.has_value(), "codegen: {} is continuous: give --ts (the loop's sample time)",
            o.controller);
    r.discretization = {.method = parse_discretization(o.method), .prewarp_frequency = o.prewarp};
  }
  return r;
}

std::optional<Vector> saturation(const CodegenOptions& o, const StateSpace& K) {
  if (o.saturation.empty()) return std::nullopt;
  Vector s = Eigen::Map<const Vector>(o.saturation.data(), Eigen::Index(o.saturation.size()));
  if (s.size() == 1 && K.ny() > 1) s = Vector::Constant(K.ny(), s[0]);
  return s;
}

// The Arduino sketch of --target teensy41 | mega2560.
codegen::TeensySketch sketch(const CodegenOptions& o, const codegen::GeneratedCode& code) {
  require(!o.motor.empty() && !o.sensor.empty(),
          "codegen --target {}: give --motor M.yaml and --sensor S.yaml", o.target);
  const Eigen::Index delay = o.delay ? loop_delay_samples(*o.delay, code.Ts, o.delay_rounding) : 0;
  const auto make = o.target == "teensy41" ? codegen::teensy41_sketch : codegen::mega2560_sketch;
  return make(code, hardware::read_stepper_motor(o.motor), hardware::read_sensor_chain(o.sensor),
              {.delay_samples = delay});
}

// flash and RAM of the controller's object for the Cortex-M7, when the cross compiler is there.
void cross_compile(const fs::path& source, nlohmann::json& report) {
  report["cross_compiled"] = false;
  if (!codegen::program_available("arm-none-eabi-gcc")) {
    fmt::print(stderr,
               "codegen: arm-none-eabi-gcc not found: no flash/RAM figures (install "
               "gcc-arm-none-eabi)\n");
    return;
  }
  const fs::path object =
      fs::temp_directory_path() / fmt::format("quell-codegen-{}.o", std::random_device{}());
  const codegen::CrossBuild b = codegen::cross_compile_cortex_m7(source, object);
  fs::remove(object);
  require<FileError>(b.compile.ok, "codegen: the Cortex-M7 build failed ({}):\n{}",
                     b.compile.command, b.compile.output);
  report["cross_compiled"] = true;
  report["flash_bytes"] = b.size->flash();
  report["ram_bytes"] = b.size->ram();
}

// The emulated board of quell pil (--board, or the Cortex-M7 for teensy41 when arm-none-eabi-gcc
// and qemu-system-arm are installed, the ATmega2560 for mega2560 when avr-gcc and simavr are):
// {"board", "board_min_ts_s"} for the code, and the warning when Ts is shorter than that (empty
// without a board).
struct BoardCheck {
  nlohmann::json report = nlohmann::json::object();
  std::optional<std::string> warning;
};

BoardCheck check_board(const CodegenOptions& o, const codegen::GeneratedCode& code) {
  std::string board = o.board;
  if (board.empty() && o.target == "teensy41" && codegen::program_available("arm-none-eabi-gcc") &&
      codegen::program_available("qemu-system-arm"))
    board = "cortex-m7";
  if (board.empty() && o.target == "mega2560" && codegen::program_available("avr-gcc") &&
      codegen::program_available("simavr"))
    board = "atmega2560";
  if (board.empty()) return {};
  const codegen::PilTarget target = codegen::parse_pil_target(board);
  const codegen::TargetProfile profile = codegen::target_profile(target);
  const codegen::PilRun run = codegen::processor_in_the_loop(
      code, target, codegen::pil_test_sequence(code.measurements, kBoardCheckSamples));
  const double count = double(run.max_count);
  return {.report = {{"board", codegen::to_string(target)},
                     {"board_min_ts_s",
                      json_number(codegen::min_sample_time(profile, count, code.measurements))}},
          .warning = codegen::sample_time_shortfall(profile, count, code.measurements, code.Ts)};
}

// --schedule: the scheduled controller of a schedule file as C99 (tables and the multilinear
// interpolation; docs/codegen.md "A scheduled controller"), its frozen-time float32 bound on the
// grid refined by kScheduleBoundBetween values per interval, the Cortex-M7 object's size and,
// with --board, the emulated board's cost.
constexpr int kScheduleBoundBetween = 3;

void run_schedule_codegen(const CodegenOptions& o) {
  require(o.target == "c99",
          "codegen: --schedule generates --target c99 only (the sketches read no scheduling "
          "variables), found '{}'",
          o.target);
  require(o.Ts.has_value(), "codegen: {} is a continuous schedule: give --ts", o.controller);
  require(o.saturation.empty(), "codegen: --schedule takes no --saturation");
  require(o.fixed_point.empty(), "codegen: --schedule generates float32 only, not --fixed-point");
  const DiscreteSchedule d = discretize_schedule(read_schedule(o.controller), *o.Ts);
  const codegen::GeneratedCode code =
      codegen::emit_scheduled_c99(d, {.prefix = o.prefix, .description = o.controller});
  const auto horizon = Eigen::Index(std::lround(o.horizon.value_or(kDefaultHorizon) / code.Ts));
  const codegen::ScheduledFloat32Bound bound = codegen::scheduled_float32_error_bound(
      d, kScheduleBoundBetween, std::max<Eigen::Index>(horizon, 1));
  const BoardCheck board = check_board(o, code);
  fs::create_directories(o.output);
  Names written;
  for (const auto& [name, text] :
       {std::pair{code.header_name, code.header}, std::pair{code.source_name, code.source}}) {
    write_text_atomically(fs::path(o.output) / name, text);
    written.push_back((fs::path(o.output) / name).string());
  }
  if (board.warning) fmt::print(stderr, "codegen: warning: {}\n", *board.warning);
  nlohmann::json report = {
      {"files", written},
      {"variables", d.grid.variables},
      {"grid_points", d.controllers.size()},
      {"states", code.states},
      {"measurements", code.measurements - Eigen::Index(d.grid.variables.size())},
      {"commands", code.commands},
      {"Ts", json_number(code.Ts)},
      {"float32_error_bound", json_number(bound.bound)},
      {"float32_frozen_bound", json_number(bound.frozen)},
      {"float32_bound_inflation", json_number(bound.inflation)},
      {"float32_bound_poses", bound.poses},
      {"flops_per_step", code.flops},
      {"multiply_adds_per_step", code.multiply_adds},
      {"coefficients", code.coefficients}};
  cross_compile(fs::path(o.output) / code.source_name, report);
  report.update(board.report);
  if (o.json) return print_json(report);
  fmt::print(stderr,
             "codegen: {} (schedule {}, {} points, {} states), {} multiply-adds per step, float32 "
             "bound {:.3g} per unit of y\n",
             fmt::join(written, ", "), grid_name(d.grid), d.controllers.size(), code.states,
             code.multiply_adds, bound.bound);
}

// {"format", "error_bound", ...} of --fixed-point: the scaling chosen and its predicted error.
nlohmann::json fixed_point_report(const codegen::FixedPointScaling& s) {
  return {{"format", codegen::to_string(s.format)}, {"fraction_bits", s.fraction_bits},
          {"error_bound", json_number(s.bound)},    {"headroom_horizon_samples", s.horizon},
          {"input_exponents", s.input_exponent},    {"output_exponents", s.output_exponent},
          {"state_exponents", s.state_exponent},    {"output_shifts", s.output_shift},
          {"state_shifts", s.state_shift}};
}

struct Generated {
  codegen::GeneratedCode code;
  nlohmann::json fixed_point;  // null for float32
};

// The float32 code, or with --fixed-point the Q15 / Q31 code of its scaling.
Generated generate(const CodegenOptions& o, const StateSpace& K,
                   const codegen::ControllerRealization& r) {
  const codegen::C99Options c99{
      .prefix = o.prefix, .saturation = saturation(o, K), .description = o.controller};
  if (o.fixed_point.empty()) return {codegen::emit_c99(r, c99), nullptr};
  require(o.target == "c99",
          "codegen: --fixed-point writes C99 only: the {} sketch calls the float32 step (use "
          "--target c99)",
          o.target);
  const codegen::FixedPointScaling s = codegen::fixed_point_scaling(
      r, {.format = codegen::parse_fixed_point_format(o.fixed_point),
          .headroom = o.headroom,
          .input_range =
              Eigen::Map<const Vector>(o.input_range.data(), Eigen::Index(o.input_range.size()))});
  return {codegen::emit_fixed_point_c99(r, s, c99), fixed_point_report(s)};
}

void run_codegen(const CodegenOptions& o) {
  if (o.schedule) return run_schedule_codegen(o);
  require(o.target == "c99" || o.target == "teensy41" || o.target == "mega2560",
          "codegen: --target must be c99, teensy41 or mega2560, found '{}'", o.target);
  const StateSpace K = read_model(o.controller);
  const codegen::ControllerRealization r =
      codegen::realize_controller(K, realization_options(o, K));
  const Generated generated = generate(o, K, r);
  const codegen::GeneratedCode& code = generated.code;
  const auto horizon = Eigen::Index(std::lround(o.horizon.value_or(kDefaultHorizon) / code.Ts));
  const codegen::Float32ErrorBound bound =
      codegen::float32_error_bound(r, std::max<Eigen::Index>(horizon, 1));
  std::vector<std::pair<std::string, std::string>> files{{code.header_name, code.header},
                                                         {code.source_name, code.source}};
  if (o.target != "c99")
    for (auto& file : sketch(o, code).files) files.push_back(std::move(file));
  const nlohmann::json manifest = {{"controller", o.controller},
                                   {"prefix", code.prefix},
                                   {"Ts", json_number(code.Ts)},
                                   {"method", o.method},
                                   {"prewarp", json_number(o.prewarp)},
                                   {"realization", o.realization},
                                   {"precision", codegen::to_string(code.precision)}};
  std::vector<std::string> warnings = code.warnings;
  const BoardCheck board = check_board(o, code);
  if (board.warning) warnings.push_back(*board.warning);
  fs::create_directories(o.output);
  Names written;
  for (const auto& [name, text] : files) {
    write_text_atomically(fs::path(o.output) / name, text);
    written.push_back((fs::path(o.output) / name).string());
  }
  write_text_atomically(fs::path(o.output) / kManifest, manifest.dump(2) + "\n");
  for (const std::string& w : warnings) fmt::print(stderr, "codegen: warning: {}\n", w);
  nlohmann::json report = {{"files", written},
                           {"realization", to_string(r.form)},
                           {"states", code.states},
                           {"Ts", json_number(code.Ts)},
                           {"float32_error_bound", json_number(bound.bound)},
                           {"float32_error_bound_horizon_samples", bound.horizon},
                           {"flops_per_step", code.flops},
                           {"multiply_adds_per_step", code.multiply_adds},
                           {"multiply_adds_needed", code.multiply_adds_needed},
                           {"warnings", warnings}};
  if (!generated.fixed_point.is_null()) report["fixed_point"] = generated.fixed_point;
  cross_compile(fs::path(o.output) / code.source_name, report);
  report.update(board.report);
  if (o.json) return print_json(report);
  const bool fixed = !generated.fixed_point.is_null();
  fmt::print(stderr,
             "codegen: {} ({} states, {}, {}), {} multiply-adds per step (dense {}), {} bound "
             "{:.3g} per unit of y\n",
             fmt::join(written, ", "), code.states, to_string(r.form),
             codegen::to_string(code.precision), code.multiply_adds, code.multiply_adds_needed,
             codegen::to_string(code.precision),
             fixed ? generated.fixed_point["error_bound"].get<double>() : bound.bound);
}

nlohmann::json read_manifest(const fs::path& dir) {
  const fs::path path = dir / kManifest;
  std::ifstream in(path);
  require<FileError>(bool(in), "{}: cannot open (write it with quell codegen -o {})", path.string(),
                     dir.string());
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw FileError(fmt::format("{}: {}", path.string(), e.what()));
  }
}

// The design controller in double precision: K sampled as codegen sampled it.
StateSpace design_controller(const StateSpace& K, const nlohmann::json& m) {
  if (K.is_discrete()) return K;
  return c2d(K, m.at("Ts").get<double>(),
             {.method = parse_discretization(m.at("method").get<std::string>()),
              .prewarp_frequency = m.at("prewarp").get<double>()});
}

// The loop's signals as `quell loop` takes them; the compared outputs default to the measured
// ones (what the generated code sees).
LoopSignals hil_signals(const HilOptions& o, const StateSpace& plant, const StateSpace& K) {
  const LoopSignalNames names = loop_signal_names("hil", o, o.plant, plant, K);
  return loop_signals(plant, names.disturbances, names.controls, names.measured,
                      o.performance.empty() ? names.measured : o.performance);
}

void run_hil(const HilOptions& o) {
  const nlohmann::json m = read_manifest(o.generated);
  require(m.value("precision", "float32") == "float32",
          "hil: {} holds {} code; quell hil runs float32 code (quell pil --fixed-point runs "
          "fixed-point code in the loop)",
          o.generated, m.value("precision", "float32"));
  const StateSpace K = read_model(o.controller), plant = read_model(o.plant);
  const StateSpace Kd = design_controller(K, m);
  const LoopSignals signals = hil_signals(o, plant, K);
  const TimeSeries d = read_csv(o.disturbance);
  require(
      d.samples() < 2 || (d.is_uniform() && std::abs(d.sample_time() - Kd.Ts()) <= 1e-6 * Kd.Ts()),
      "{}: the disturbance must be sampled every Ts = {} s of the generated code", o.disturbance,
      Kd.Ts());
  Names controls;
  for (const Eigen::Index i : signals.controls)
    controls.push_back(plant.input_names()[std::size_t(i)]);
  const hardware::HardwareSetup setup = hardware_setup(o, plant, controls, Kd.Ts());
  const hardware::HardwareLoop loop(plant, signals, Kd.Ts(), setup);
  StateSpaceController design(Kd);
  codegen::CompiledController generated(o.generated, m.at("prefix").get<std::string>(), Kd.Ts(),
                                        Kd.nu(), Kd.ny(), {.compiler = o.compiler});
  const codegen::HilComparison c = codegen::host_in_the_loop(loop, design, generated, d.values());
  const codegen::ControllerRealization r = codegen::realize_controller(
      K, {.Ts = K.is_discrete() ? 0.0 : Kd.Ts(),
          .discretization = {.method = parse_discretization(m.at("method").get<std::string>()),
                             .prewarp_frequency = m.at("prewarp").get<double>()},
          .form = codegen::parse_realization_form(m.at("realization").get<std::string>())});
  const double bound =
      codegen::float32_error_bound(r, d.samples()).bound * c.open_loop.max_measurement;
  const nlohmann::json report = {
      {"max_output_deviation", json_number(c.max_output_deviation)},
      {"peak_output", json_number(c.peak_output)},
      {"relative_to_peak", json_number(c.relative_to_peak)},
      {"max_effort_deviation", json_number(c.max_effort_deviation)},
      {"peak_effort", json_number(c.peak_effort)},
      {"effort_relative_to_peak", json_number(c.effort_relative_to_peak)},
      {"open_loop_command_deviation", json_number(c.open_loop.max_command_deviation)},
      {"open_loop_float32_bound", json_number(bound)},
      {"within_target", c.relative_to_peak <= kHilTarget},
      {"samples", d.samples()},
      {"Ts", json_number(Kd.Ts())},
      {"delay_samples", setup.delay_samples}};
  if (!o.output.empty()) {
    fs::create_directories(o.output);
    Matrix both(c.design.t.size(), 2);
    both << c.design.performance.col(0), c.generated.performance.col(0);
    write_csv(fs::path(o.output) / "hil.csv",
              TimeSeries(c.design.t, both, Names{"design", "generated"}));
  }
  if (o.json) return print_json(report);
  fmt::print(stderr,
             "hil: max deviation {:.3g} ({:.3g}% of the peak {:.3g}), efforts {:.3g}% of "
             "their peak: {}\n",
             c.max_output_deviation, 100 * c.relative_to_peak, c.peak_output,
             100 * c.effort_relative_to_peak,
             c.relative_to_peak <= kHilTarget ? "within 1%" : "NOT within 1%");
}

void add_codegen(CLI::App& app) {
  auto o = std::make_shared<CodegenOptions>();
  CLI::App* c = app.add_subcommand(
      "codegen", "generate C99 (and a Teensy 4.1 sketch) for a controller, float32");
  c->add_option("K", o->controller, "controller model file (.mat or .json)")->required();
  c->add_option("--ts", o->Ts, "sample time, s (a continuous K is discretized)");
  c->add_option("--method", o->method, "tustin (default) or zoh");
  c->add_option("--prewarp", o->prewarp, "tustin prewarp frequency, rad/s");
  c->add_option("--realization", o->realization, "modal (default) or balanced");
  c->add_flag("--float32", o->float32, "float32 arithmetic (the default)");
  add_fixed_point_options(*c, *o);
  c->add_option("--saturation", o->saturation,
                "|u| limits, one per command (or one for all): clamp with conditional "
                "integration");
  c->add_option("--target", o->target, "c99 (default), teensy41 or mega2560 (Arduino sketches)")
      ->required();
  c->add_option("--motor", o->motor, "stepper motor file (.yaml), teensy41 / mega2560");
  c->add_option("--sensor", o->sensor, "sensor-chain file (.yaml), teensy41 / mega2560");
  c->add_option("--delay", o->delay, "loop delay in the sketch, s (a whole number of Ts)");
  c->add_option("--delay-rounding", o->delay_rounding, "exact (default) or up");
  c->add_option("--prefix", o->prefix, "C prefix of the files and names (quell_controller)");
  c->add_option("--horizon", o->horizon, "s over which the float32 bound holds (default 1)");
  c->add_option("--board", o->board,
                "atmega2560 or cortex-m7: warn when Ts is shorter than the emulated board "
                "supports (quell pil's cost model; teensy41: cortex-m7 when QEMU is installed)");
  c->add_flag("--schedule", o->schedule,
              "K is a schedule file (quell schedule -o): the scheduled controller's tables and "
              "interpolation, --target c99");
  c->add_option("-o,--output", o->output, "output directory")->required();
  c->add_flag("--json", o->json,
              "print {\"files\", \"float32_error_bound\", \"flops_per_step\", "
              "\"multiply_adds_needed\", \"flash_bytes\", \"ram_bytes\", ...}");
  c->callback([o] { run_codegen(*o); });
}

void add_hil(CLI::App& app) {
  auto o = std::make_shared<HilOptions>();
  CLI::App* c = app.add_subcommand(
      "hil", "host-in-the-loop: the generated code in the sampled loop vs the double design");
  c->add_option("K", o->controller, "the controller given to quell codegen")->required();
  c->add_option("PLANT", o->plant, "plant model file (continuous, full order)")->required();
  c->add_option("--generated", o->generated, "directory written by quell codegen")->required();
  add_hardware_loop_options(*c, *o,
                            {.disturbances = kControllerLoopDefaults.disturbances,
                             .controls = kControllerLoopDefaults.controls,
                             .measured = kControllerLoopDefaults.measured,
                             .performance = "the measured outputs"});
  c->get_option("--disturbance")->required();
  c->add_option("--cc", o->compiler, "host C compiler (default cc)");
  c->add_option("-o,--output", o->output, "directory for hil.csv (design and generated tip)");
  c->add_flag("--json", o->json,
              "print {\"max_output_deviation\", \"relative_to_peak\", \"max_effort_deviation\", "
              "...}");
  c->callback([o] { run_hil(*o); });
}

}  // namespace

void add_codegen_commands(CLI::App& app) {
  add_codegen(app);
  add_hil(app);
}

}  // namespace quell::cli
