// The sampled-data loop with the hardware (include/quell/hardware/hardware_loop.hpp; Franklin,
// Powell & Workman, "Digital Control of Dynamic Systems", 3rd ed., §4.3 and §6.3): the actuator
// and sensor-chain files, HardwareLoop and its result, whose JSON is that of `quell loop
// --actuators ... --json` (include/quell/report/hardware_loop_json.hpp). python/quell/hardware.py
// re-exports it as quell.hardware.
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "bindings.hpp"
#include "quell/hardware/actuator_file.hpp"
#include "quell/hardware/hardware_loop.hpp"
#include "quell/hardware/sensor_file.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/report/hardware_loop_json.hpp"

namespace quell::python {

using namespace nb::literals;

namespace {

using Names = std::vector<std::string>;

// The loop's controller at its sample time: a discrete K as it is (its Ts must be the loop's),
// a continuous K sampled by tustin at Ts (as `quell loop --ts`).
StateSpaceController sampled_controller(const StateSpace& K, double Ts) {
  return StateSpaceController(K.is_discrete() ? K : c2d(K, Ts, {.method = Discretization::tustin}));
}

hardware::HardwareLoop make_loop(const StateSpace& plant, const Names& disturbances,
                                 const Names& controls, const Names& measured,
                                 const Names& performance, double Ts,
                                 std::vector<hardware::ActuatorSpec> actuators,
                                 std::optional<hardware::SensorChain> sensor,
                                 std::uint64_t sensor_seed, Eigen::Index delay_samples) {
  nb::gil_scoped_release released;
  const LoopSignals signals =
      loop_signals(plant, disturbances, controls, measured,
                   performance.empty() ? plant.output_names() : performance);
  return hardware::HardwareLoop(plant, signals, Ts,
                                {.actuators = std::move(actuators),
                                 .sensor = std::move(sensor),
                                 .sensor_seed = sensor_seed,
                                 .delay_samples = delay_samples});
}

hardware::HardwareLoopResult run_loop(const hardware::HardwareLoop& loop, const StateSpace& K,
                                      const Matrix& d, double divergence_limit) {
  nb::gil_scoped_release released;
  StateSpaceController controller = sampled_controller(K, loop.Ts());
  return loop.run(controller, d, {.divergence_limit = divergence_limit});
}

}  // namespace

void bind_hardware(nb::module_& m) {
  nb::class_<hardware::ActuatorSpec>(
      m, "ActuatorSpec",
      "The actuator behind one control input: an ideal saturation |u| <= limit, or a geared "
      "stepper motor (from an actuator file) whose limit follows its torque table at the rate "
      "and acceleration outputs; with an optional slew limit [units/s].")
      .def(
          "__init__",
          [](hardware::ActuatorSpec* self, std::string control, double limit, double slew_limit) {
            new (self) hardware::ActuatorSpec{
                .control = std::move(control), .limit = limit, .slew_limit = slew_limit};
          },
          "control"_a, "limit"_a = hardware::kUnlimited, "slew_limit"_a = hardware::kUnlimited,
          "An ideal actuator on the plant input `control`: |u| <= limit, |u[k] - u[k-1]| <= "
          "slew_limit Ts (inf: none). The values are checked by HardwareLoop.")
      .def_ro("control", &hardware::ActuatorSpec::control)
      .def_ro("limit", &hardware::ActuatorSpec::limit)
      .def_ro("rate_output", &hardware::ActuatorSpec::rate_output)
      .def_ro("accel_output", &hardware::ActuatorSpec::accel_output)
      .def_ro("slew_limit", &hardware::ActuatorSpec::slew_limit)
      .def_prop_ro(
          "has_motor", [](const hardware::ActuatorSpec& a) { return a.motor.has_value(); },
          "True for a stepper motor (its limit is its torque envelope, `limit` is unused).");
  m.def("read_actuators", &hardware::read_actuators, "path"_a,
        nb::call_guard<nb::gil_scoped_release>(),
        "The actuators of an actuator file (docs/hardware.md; motor paths relative to the "
        "file). Raises FileError 'FILE:LINE:COLUMN: FIELD: message' for a bad file or motor file.");

  nb::class_<hardware::SensorChain>(
      m, "SensorChain",
      "A displacement sensor chain: amplifier (sensitivity, clip, noise), resistor network and "
      "ADC (docs/hardware.md).")
      .def("quantization_step_m", &hardware::SensorChain::quantization_step_m,
           "One ADC count in metres of displacement.")
      .def("lowest_displacement_m", &hardware::SensorChain::lowest_displacement_m)
      .def("highest_displacement_m", &hardware::SensorChain::highest_displacement_m);
  m.def("read_sensor_chain", &hardware::read_sensor_chain, "path"_a,
        nb::call_guard<nb::gil_scoped_release>(),
        "The sensor chain of a sensor file. Raises FileError 'FILE:LINE:COLUMN: FIELD: message'.");

  nb::class_<hardware::SaturationInterval>(m, "SaturationInterval",
                                           "One stretch of consecutive saturated samples.")
      .def_ro("start", &hardware::SaturationInterval::start, "s, t of its first sample")
      .def_ro("end", &hardware::SaturationInterval::end, "s, t of the first sample after it")
      .def_ro("duration", &hardware::SaturationInterval::duration, "s")
      .def_ro("worst_ratio", &hardware::SaturationInterval::worst_ratio,
              "max |request| / limit over it (< 1: slew-limited)");
  nb::class_<hardware::ActuatorReport>(m, "ActuatorReport", "One control input over the run.")
      .def_ro("control", &hardware::ActuatorReport::control)
      .def_ro("saturation", &hardware::ActuatorReport::saturation)
      .def_ro("saturated_fraction", &hardware::ActuatorReport::saturated_fraction)
      .def_ro("peak_request", &hardware::ActuatorReport::peak_request)
      .def_ro("peak_applied", &hardware::ActuatorReport::peak_applied)
      .def_ro("worst_ratio", &hardware::ActuatorReport::worst_ratio,
              "max |request| / limit: > 1, the controller asked more than the actuator had")
      .def_ro("peak_rate", &hardware::ActuatorReport::peak_rate, "rad/s (motors)")
      .def_ro("peak_accel", &hardware::ActuatorReport::peak_accel, "rad/s^2 (motors)")
      .def_ro("max_rate", &hardware::ActuatorReport::max_rate, "rad/s, the motor table's limit")
      .def_ro("max_accel", &hardware::ActuatorReport::max_accel, "rad/s^2")
      .def_ro("feasible", &hardware::ActuatorReport::feasible,
              "the actuator could have delivered every request");

  nb::class_<hardware::HardwareLoopResult>(m, "HardwareLoopResult",
                                           "A run of the sampled loop (samples x signals arrays).")
      .def_ro("t", &hardware::HardwareLoopResult::t, "samples: t_k = k Ts")
      .def_ro("performance", &hardware::HardwareLoopResult::performance,
              "samples x performance outputs")
      .def_ro("measured", &hardware::HardwareLoopResult::measured,
              "samples x measured: what the controller received (sensor, delay)")
      .def_ro("requested", &hardware::HardwareLoopResult::requested, "samples x controls")
      .def_ro("applied", &hardware::HardwareLoopResult::applied, "samples x controls")
      .def_ro("limit", &hardware::HardwareLoopResult::limit,
              "samples x controls: the amplitude limit (inf: none)")
      .def_ro("joint_rate", &hardware::HardwareLoopResult::joint_rate)
      .def_ro("joint_accel", &hardware::HardwareLoopResult::joint_accel)
      .def_ro("performance_names", &hardware::HardwareLoopResult::performance_names)
      .def_ro("control_names", &hardware::HardwareLoopResult::control_names)
      .def_ro("actuators", &hardware::HardwareLoopResult::actuators, "one ActuatorReport a control")
      .def_ro("rms", &hardware::HardwareLoopResult::rms, "per performance output")
      .def_ro("peak", &hardware::HardwareLoopResult::peak, "per performance output")
      .def_ro("diverged", &hardware::HardwareLoopResult::diverged)
      .def_ro("diverged_at", &hardware::HardwareLoopResult::diverged_at, "s")
      .def(
          "to_dict",
          [](const hardware::HardwareLoopResult& r) {
            return nb::module_::import_("json").attr("loads")(report::hardware_loop_json(r).dump());
          },
          "The run as `quell loop --actuators ... --json` reports it (without its Ts and "
          "delay_samples keys): {'diverged', 'diverged_at', 'samples', 'rms': {output: value}, "
          "'peak': {...}, 'actuators': [...]}, non-finite numbers as the strings 'inf', '-inf', "
          "'nan'.");

  nb::class_<hardware::HardwareLoop>(
      m, "HardwareLoop",
      "The sampled-data loop with the hardware, discretized once (zoh at Ts); run() many times.")
      .def(
          "__init__",
          [](hardware::HardwareLoop* self, const StateSpace& plant, const Names& disturbances,
             const Names& controls, const Names& measured, double Ts, const Names& performance,
             std::vector<hardware::ActuatorSpec> actuators,
             std::optional<hardware::SensorChain> sensor, std::uint64_t sensor_seed,
             Eigen::Index delay_samples) {
            new (self) hardware::HardwareLoop(
                make_loop(plant, disturbances, controls, measured, performance, Ts,
                          std::move(actuators), std::move(sensor), sensor_seed, delay_samples));
          },
          "plant"_a, "disturbances"_a, "controls"_a, "measured"_a, "Ts"_a,
          "performance"_a = Names{}, "actuators"_a = std::vector<hardware::ActuatorSpec>{},
          "sensor"_a = nb::none(), "sensor_seed"_a = 1, "delay_samples"_a = 0,
          "The loop around `plant` (continuous, sampled here by zoh at Ts [s]; or discrete at "
          "Ts), its signals by name (performance: [] = every output), at most one actuator per "
          "control, an optional sensor chain on every measured output (noise seeded "
          "sensor_seed + channel), a loop delay of delay_samples >= 0 samples. Raises "
          "InvalidArgument naming the signal or field that does not fit (unknown names listing "
          "the plant's, D from the controls to the measured outputs, an actuator that is not on "
          "a control, a limit not > 0, ...).")
      .def("run", &run_loop, "K"_a, "d"_a, "divergence_limit"_a = hardware::kUnlimited,
           "Runs the loop with the controller K (measured -> controls; discrete at Ts, or "
           "continuous: sampled by tustin at Ts) over the rows of d (samples x disturbances on "
           "t_k = k Ts), from rest; stops as diverged when a performance output exceeds "
           "divergence_limit. Raises InvalidArgument for a K or d that does not fit.")
      .def_prop_ro("Ts", &hardware::HardwareLoop::Ts)
      .def_prop_ro("sampled_plant", &hardware::HardwareLoop::sampled_plant,
                   "c2d(plant, Ts, 'zoh')");
}

}  // namespace quell::python
