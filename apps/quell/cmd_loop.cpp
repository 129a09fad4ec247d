// quell loop PLANT K --disturbance d.csv: a controller closed around a plant (u = K y at the
// control inputs), analysed (stability, worst pole, H∞ norm in dB per output) and simulated
// under a disturbance time series; the responses (performance outputs and control efforts)
// are written as CSV. With --actuators, --sensor, --delay or --ts (or a discrete K on a
// continuous plant) the loop is the sampled-data loop with the hardware
// (quell/hardware/hardware_loop.hpp): saturation intervals, feasibility per actuator, RMS and
// peak of the outputs.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "hardware_loop_cli.hpp"
#include "quell/base/error.hpp"
#include "quell/control/loop_analysis.hpp"
#include "quell/hardware/actuator_file.hpp"
#include "quell/hardware/sensor_file.hpp"
#include "quell/io/csv.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"
#include "quell/lti/delay.hpp"

namespace quell::cli {
namespace {

using Names = std::vector<std::string>;

struct LoopOptions : HardwareLoopOptions {
  std::string plant, controller, output;
  bool json = false;
  std::optional<double> Ts;  // the sampled loop's sample time

  // The sampled-data loop: hardware options, or a discrete K on a continuous plant.
  bool sampled(const StateSpace& plant_model, const StateSpace& K) const {
    return (K.is_discrete() && !plant_model.is_discrete()) || !actuators.empty() ||
           !sensor.empty() || delay || Ts;
  }
};

nlohmann::json by_name(const std::vector<std::string>& names, std::size_t first, std::size_t count,
                       const auto& value) {
  nlohmann::json result = nlohmann::json::object();
  for (std::size_t k = first; k < first + count; ++k) result[names[k]] = json_number(value(k));
  return result;
}

nlohmann::json report(const LoopAnalysis& a, const LoopResponse& r, std::size_t performance) {
  const Names& names = a.disturbance_loop.output_names();
  const std::size_t efforts = names.size() - performance;
  const auto hinf = [&](std::size_t k) { return a.hinf_db[k]; };
  const auto peak = [&](std::size_t k) { return r.peak(static_cast<Eigen::Index>(k)); };
  return {{"stable", a.stable},
          {"worst_pole", {json_number(a.worst_pole.real()), json_number(a.worst_pole.imag())}},
          {"worst_pole_margin", json_number(a.worst_pole_margin)},
          {"poles", json_complex(a.poles)},
          {"hinf_db", by_name(names, 0, names.size(), hinf)},
          {"hinf_db_total", json_number(a.hinf_db_total)},
          {"peak_output", by_name(names, 0, performance, peak)},
          {"peak_effort", by_name(names, performance, efforts, peak)}};
}

// K discrete: its own Ts (--ts, when given, must agree); continuous: tustin at --ts.
StateSpace sampled_controller(const LoopOptions& o, const StateSpace& K) {
  if (!K.is_discrete()) {
    require(o.Ts.has_value(), "loop: {} is continuous: give --ts to sample it (tustin)",
            o.controller);
    return c2d(K, *o.Ts, {.method = Discretization::tustin});
  }
  require(!o.Ts || std::abs(*o.Ts - K.Ts()) <= 1e-9 * K.Ts(),
          "loop: --ts {} s differs from the sample time of {}, {} s", o.Ts.value_or(0.0),
          o.controller, K.Ts());
  return K;
}

void run_sampled_loop(const LoopOptions& o, const StateSpace& plant, const StateSpace& K,
                      const Names& controls, const LoopSignals& signals, const TimeSeries& d) {
  const StateSpace Kd = sampled_controller(o, K);
  const double Ts = Kd.Ts();
  require(d.samples() < 2 || (d.is_uniform() && std::abs(d.sample_time() - Ts) <= 1e-6 * Ts),
          "{}: the disturbance must be sampled every Ts = {} s of the controller, found {} s{}",
          o.disturbance, Ts, d.samples() > 1 ? d.t()(1) - d.t()(0) : 0.0,
          d.is_uniform() ? "" : " (not uniform)");
  const hardware::HardwareLoop loop(plant, signals, Ts, hardware_setup(o, plant, controls, Ts));
  StateSpaceController k(Kd);
  const hardware::HardwareLoopResult r = loop.run(k, d.values());
  nlohmann::json report = hardware_loop_json(r);
  report["Ts"] = json_number(Ts);
  report["delay_samples"] = loop.setup().delay_samples;
  if (!o.output.empty()) write_hardware_loop(o.output, r, report);
  if (o.json) return print_json(report);
  fmt::print(stderr, "loop: sampled at {} s{}, {} actuator(s) {}\n", Ts,
             r.diverged ? fmt::format(", DIVERGED at {} s", r.diverged_at) : "", r.actuators.size(),
             std::all_of(r.actuators.begin(), r.actuators.end(),
                         [](const hardware::ActuatorReport& a) { return a.feasible; })
                 ? "feasible"
                 : "NOT all feasible");
}

void run_loop(const LoopOptions& o) {
  const StateSpace plant = read_model(o.plant);
  const StateSpace K = read_model(o.controller);
  const LoopSignalNames names = loop_signal_names("loop", o, o.plant, plant, K);
  const Names& controls = names.controls;
  const Names performance = o.performance.empty() ? plant.output_names() : o.performance;
  const LoopSignals signals =
      loop_signals(plant, names.disturbances, controls, names.measured, performance);
  const TimeSeries d = read_csv(o.disturbance);
  require(d.channels() == static_cast<Eigen::Index>(signals.disturbances.size()),
          "{}: expected {} disturbance columns (one per disturbance input), got {}", o.disturbance,
          signals.disturbances.size(), d.channels());
  if (o.sampled(plant, K)) return run_sampled_loop(o, plant, K, controls, signals, d);
  const LoopAnalysis a = analyze_loop(plant, K, signals);
  const LoopResponse r = simulate_loop(a.disturbance_loop, d.values(), d.t());
  if (!o.output.empty()) {
    std::filesystem::create_directories(o.output);
    write_csv(std::filesystem::path(o.output) / "response.csv",
              TimeSeries(r.response.t, r.response.y, a.disturbance_loop.output_names()));
  }
  if (o.json) return print_json(report(a, r, performance.size()));
  fmt::print(stderr, "loop: {}, worst pole {:.6g}{:+.6g}i, H-infinity {:.4g} dB\n",
             a.stable ? "stable" : "NOT stable", a.worst_pole.real(), a.worst_pole.imag(),
             a.hinf_db_total);
}

}  // namespace

void add_loop_command(CLI::App& app) {
  auto o = std::make_shared<LoopOptions>();
  CLI::App* command = app.add_subcommand(
      "loop",
      "close a controller around a plant (u = K y, MATLAB hinfsyn's sign): stability, "
      "H-infinity norms from the disturbances to the outputs and efforts, and the response to "
      "a disturbance time series");
  command->add_option("PLANT", o->plant, "plant model file (.mat or .json)")->required();
  command->add_option("K", o->controller, "controller model file (measurements -> controls)")
      ->required();
  add_hardware_loop_options(*command, *o, kControllerLoopDefaults);
  command->get_option("--disturbance")->required();
  command->add_option("-o,--output", o->output,
                      "directory for response.csv (sampled loop: also saturation.csv, "
                      "report.json)");
  command->add_option("--ts", o->Ts,
                      "sample time, s: a continuous K is sampled by tustin (the sampled loop)");
  command->add_flag("--json", o->json,
                    "print {\"stable\", \"worst_pole\", \"poles\", \"hinf_db\", \"peak_output\", "
                    "\"peak_effort\"}; the sampled loop: {\"rms\", \"peak\", \"actuators\", "
                    "\"diverged\", ...}");
  command->callback([o] { run_loop(*o); });
}

}  // namespace quell::cli
