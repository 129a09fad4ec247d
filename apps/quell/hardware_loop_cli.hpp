// What `quell loop`, `quell hil` and `quell design-feasible` share: the loop's options (registered
// once, one spelling each), the default loop signals, the checks of the hardware options against
// the plant, and the results of a sampled-data loop run as JSON
// and as files: DIR/response.csv (t, the performance outputs, requested_C and applied_C per
// control), DIR/saturation.csv (one row per saturation interval) and DIR/report.json (the
// JSON), each written atomically.
#pragma once

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/hardware/actuator_check.hpp"
#include "quell/hardware/actuator_file.hpp"
#include "quell/hardware/hardware_loop.hpp"
#include "quell/hardware/sensor_file.hpp"
#include "quell/io/atomic_file.hpp"
#include "quell/io/csv.hpp"
#include "quell/io/json_value.hpp"
#include "quell/lti/delay.hpp"
#include "quell/report/hardware_loop_json.hpp"

namespace quell::cli {

// The signals and the hardware of a loop, as the three commands take them.
struct HardwareLoopOptions {
  std::string disturbance, actuators, sensor;
  std::vector<std::string> disturbances, controls, measured, performance;
  std::optional<double> delay;
  std::string delay_rounding = "exact";
  std::uint64_t sensor_seed = 1;
};

// Registers --disturbance, --disturbances, --control-inputs (also spelled --controls, the name
// design-feasible had, which its CLI test uses), --measured, --performance, --actuators,
// --sensor, --delay, --delay-rounding and --sensor-seed on `command`; `defaults` says, for the
// help, what the command takes when --control-inputs, --measured or --performance is not given.
struct HardwareLoopDefaults {
  std::string disturbances, controls, measured, performance;
};
inline void add_hardware_loop_options(CLI::App& command, HardwareLoopOptions& o,
                                      const HardwareLoopDefaults& defaults) {
  command.add_option("--disturbance", o.disturbance,
                     "CSV time series (t, one column per disturbance input)");
  command.add_option("--disturbances", o.disturbances,
                     "disturbance inputs (default: " + defaults.disturbances + ")");
  command.add_option("--control-inputs,--controls", o.controls,
                     "inputs driven by the controller (default: " + defaults.controls + ")");
  command.add_option("--measured", o.measured,
                     "outputs fed to the controller (default: " + defaults.measured + ")");
  command.add_option("--performance", o.performance,
                     "outputs to report (default: " + defaults.performance + ")");
  command.add_option("--actuators", o.actuators,
                     "actuator file (.yaml): a saturation, motor envelope or slew limit per "
                     "control");
  command.add_option("--sensor", o.sensor, "sensor-chain file (.yaml) on every measured output");
  command.add_option("--delay", o.delay, "loop delay, s: a whole number of samples Ts");
  command.add_option("--delay-rounding", o.delay_rounding,
                     "exact (default: a delay that is not a multiple of Ts is an error naming "
                     "the nearest multiples) or up (the next whole sample)");
  command.add_option("--sensor-seed", o.sensor_seed, "seed of the sensor noise (default 1)");
}

// The help of the defaults that loop_signal_names applies.
inline const HardwareLoopDefaults kControllerLoopDefaults{
    .disturbances = "the input group 'disturbance', else the inputs that are not controls",
    .controls =
        "the controller's output names when they are plant inputs, else the input "
        "group 'control'",
    .measured =
        "the controller's input names when they are plant outputs, else all plant "
        "outputs",
    .performance = "all plant outputs"};

struct LoopSignalNames {
  std::vector<std::string> disturbances, controls, measured;
};

// The loop's signals by name: each list given, else
//   controls: K's output names when they are all plant inputs, else the input group "control";
//   measured: K's input names when they are all plant outputs, else every plant output (when
//     there are as many as K's inputs);
//   disturbances: the input group "disturbance", else every input that is not a control.
// InvalidArgument "COMMAND: ... give --OPTION" when the default does not exist.
inline LoopSignalNames loop_signal_names(std::string_view command, const HardwareLoopOptions& o,
                                         const std::string& plant_file, const StateSpace& plant,
                                         const StateSpace& K) {
  using Names = std::vector<std::string>;
  const auto all_in = [](const Names& names, const Names& among) {
    return std::all_of(names.begin(), names.end(), [&](const std::string& name) {
      return std::find(among.begin(), among.end(), name) != among.end();
    });
  };
  const auto group = [&](const std::string& name) {
    Names names;
    for (const Eigen::Index i : plant.input_group(name))
      names.push_back(plant.input_names()[static_cast<std::size_t>(i)]);
    return names;
  };
  LoopSignalNames s{o.disturbances, o.controls, o.measured};
  if (s.controls.empty() && all_in(K.output_names(), plant.input_names()))
    s.controls = K.output_names();
  if (s.controls.empty()) {
    require(plant.input_groups().contains("control"),
            "{}: {} has no input group 'control' and the controller's outputs ({}) are not "
            "plant inputs: give --control-inputs",
            command, plant_file, fmt::join(K.output_names(), ", "));
    s.controls = group("control");
  }
  if (s.measured.empty() && all_in(K.input_names(), plant.output_names()))
    s.measured = K.input_names();
  if (s.measured.empty()) {
    require(plant.ny() == K.nu(),
            "{}: the controller has {} inputs ({}), not plant outputs of {}, which has {}: give "
            "--measured",
            command, K.nu(), fmt::join(K.input_names(), ", "), plant_file, plant.ny());
    s.measured = plant.output_names();
  }
  if (s.disturbances.empty() && plant.input_groups().contains("disturbance"))
    s.disturbances = group("disturbance");
  if (s.disturbances.empty()) {
    for (const auto& name : plant.input_names())
      if (!all_in({name}, s.controls)) s.disturbances.push_back(name);
    require(!s.disturbances.empty(),
            "{}: {} has no input group 'disturbance' and every input is a control: give "
            "--disturbances",
            command, plant_file);
  }
  return s;
}

// --delay T (s) in samples of Ts by --delay-rounding (exact: an error naming the nearest
// multiples when T/Ts is not whole; up: the next whole sample).
inline Eigen::Index loop_delay_samples(double T, double Ts, const std::string& rounding) {
  require(rounding == "exact" || rounding == "up",
          "--delay-rounding must be 'exact' or 'up', found '{}'", rounding);
  try {
    return delay_samples(T, Ts, rounding == "up" ? DelayRounding::up : DelayRounding::exact);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(fmt::format("--delay {}: {}", T, e.what()));
  }
}

// The loop's hardware from the options: the actuator file (its controls checked against
// `controls`), the sensor chain, the delay in samples of Ts, the sensor seed.
inline hardware::HardwareSetup hardware_setup(const HardwareLoopOptions& o, const StateSpace& plant,
                                              const std::vector<std::string>& controls, double Ts) {
  hardware::HardwareSetup setup{.sensor_seed = o.sensor_seed};
  if (!o.actuators.empty()) {
    setup.actuators = hardware::read_actuators(o.actuators);
    hardware::check_actuator_names(o.actuators, setup.actuators, plant, controls);
  }
  if (!o.sensor.empty()) setup.sensor = hardware::read_sensor_chain(o.sensor);
  if (o.delay) setup.delay_samples = loop_delay_samples(*o.delay, Ts, o.delay_rounding);
  return setup;
}

// check_actuator_names (quell/hardware/actuator_check.hpp) and the loop's JSON
// (quell/report/hardware_loop_json.hpp).
using hardware::check_actuator_names;
using report::actuator_json;
using report::hardware_loop_json;

inline void write_saturation_csv(const std::filesystem::path& path,
                                 const hardware::HardwareLoopResult& r) {
  write_atomically(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary);
    out << "control,start,end,duration,worst_ratio\n";
    for (const hardware::ActuatorReport& a : r.actuators)
      for (const hardware::SaturationInterval& s : a.saturation)
        out << fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g}\n", a.control, s.start, s.end,
                           s.duration, s.worst_ratio);
  });
}

// response.csv, saturation.csv and report.json (`report`) in `directory`, created if missing.
inline void write_hardware_loop(const std::filesystem::path& directory,
                                const hardware::HardwareLoopResult& r,
                                const nlohmann::json& report) {
  std::filesystem::create_directories(directory);
  std::vector<std::string> names = r.performance_names;
  for (const std::string& c : r.control_names) names.push_back("requested_" + c);
  for (const std::string& c : r.control_names) names.push_back("applied_" + c);
  Matrix values(r.t.size(), Eigen::Index(names.size()));
  values << r.performance, r.requested, r.applied;
  write_csv(directory / "response.csv", TimeSeries(r.t, values, names));
  write_saturation_csv(directory / "saturation.csv", r);
  write_text_atomically(directory / "report.json", report.dump(2) + "\n");
}

}  // namespace quell::cli
