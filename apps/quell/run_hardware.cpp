// The hardware stage of `quell run`: the sampled-data loop of quell::hardware::HardwareLoop
// (Franklin, Powell & Workman, "Digital Control of Dynamic Systems", 3rd ed., §4.3 and §6.3:
// zoh plant, sampled controller), with saturating actuators or stepper-motor torque envelopes
// (thesis chapter 5), the sensor chain and the loop delay.
#include "run_hardware.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "hardware_loop_cli.hpp"
#include "quell/hardware/actuator_file.hpp"
#include "quell/hardware/hardware_loop.hpp"
#include "quell/hardware/sensor_file.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/lti/delay.hpp"

namespace quell::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Index = Eigen::Index;

hardware::HardwareSetup case_hardware_setup(const HardwareCase& h, double Ts) {
  hardware::HardwareSetup setup;
  if (!h.actuators.empty()) setup.actuators = hardware::read_actuators(h.actuators);
  if (!h.sensor.empty()) setup.sensor = hardware::read_sensor_chain(h.sensor);
  setup.delay_samples = delay_samples(h.delay, Ts, DelayRounding::exact);
  return setup;
}

// A limit as a curve: NaN (not drawn) where there is none.
Vector drawn_limit(const Vector& limit, double sign) {
  return limit.unaryExpr([sign](double v) {
    return std::isfinite(v) ? sign * v : std::numeric_limits<double>::quiet_NaN();
  });
}

void effort_figure(const hardware::HardwareLoopResult& r, const fs::path& dir, Figures& figures) {
  std::vector<Curve> curves;
  for (std::size_t j = 0; j < r.control_names.size(); ++j) {
    const Index c = Index(j);
    const std::string& name = r.control_names[j];
    curves.push_back({"requested " + name, r.requested.col(c)});
    curves.push_back({"applied " + name, r.applied.col(c)});
    curves.push_back({"+limit " + name, drawn_limit(r.limit.col(c), 1.0)});
    curves.push_back({"-limit " + name, drawn_limit(r.limit.col(c), -1.0)});
  }
  // The y range is ±3× the largest limit, so that the envelope stays readable when the
  // requests run far beyond it (their peaks are in the table).
  const double largest =
      r.limit.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; }).maxCoeff();
  const std::string range =
      largest > 0.0 ? fmt::format("set yrange [{}:{}]\n", -3.0 * largest, 3.0 * largest) : "";
  line_figure(r.t, curves, {.x = "t [s]", .y = "control effort", .settings = range},
              dir / "hardware_effort.csv", dir / "hardware_effort.svg");
  figures.push_back({"hardware_effort.svg",
                     fmt::format("controller effort against the actuator envelope: requested, "
                                 "applied and the limit at each sample (sampled loop with the "
                                 "hardware){}",
                                 largest > 0.0 ? "; y axis clipped at 3x the largest limit" : ""),
                     "hardware"});
}

void output_figure(const hardware::HardwareLoopResult& r, const ControlLoops& l,
                   const fs::path& dir, Figures& figures) {
  const Matrix& ideal = l.loops.full_closed.response.response.y;
  Vector continuous = Vector::Constant(r.t.size(), std::numeric_limits<double>::quiet_NaN());
  if (ideal.rows() >= r.t.size()) continuous = ideal.col(0).head(r.t.size());
  line_figure(r.t,
              {{"continuous loop (FCL)", continuous},
               {"sampled loop with the hardware", r.performance.col(0)}},
              {.x = "t [s]", .y = l.output}, dir / "hardware_output.csv",
              dir / "hardware_output.svg");
  figures.push_back({"hardware_output.svg",
                     fmt::format("{}: the ideal continuous loop and the sampled loop with the "
                                 "actuators, sensor and delay",
                                 l.output),
                     "hardware"});
}

}  // namespace

json hardware_stage(const Case& c, const ModalModel& modes, const PlantSpecs& specs,
                    const StateSpace& full, const ControlLoops& l, const TimeSeries& d,
                    const fs::path& dir, Figures& figures) {
  const HardwareCase& h = *c.hardware;
  std::vector<OutputSpec> extra;
  for (const std::string& text : h.outputs) extra.push_back(parse_output_spec(text));
  const StateSpace plant = control_plant(c, modes, specs, full, extra);
  std::vector<std::string> controls;
  for (const Index i : l.signals.controls) controls.push_back(l.full.input_names()[std::size_t(i)]);
  const LoopSignals signals = loop_signals(plant, {l.input}, controls, {plant.output_names()[0]},
                                           {plant.output_names()[0]});
  const double Ts = d.sample_time();
  const hardware::HardwareSetup setup = case_hardware_setup(h, Ts);
  check_actuator_names(h.actuators, setup.actuators, plant, controls);
  const C2dOptions method{.method = c.controller->discretize ? c.controller->discretize->method
                                                             : Discretization::tustin};
  StateSpaceController controller(c2d(l.K, Ts, method));
  const hardware::HardwareLoop loop(plant, signals, Ts, setup);
  const hardware::HardwareLoopResult r = loop.run(controller, d.values());
  json result = hardware_loop_json(r);
  result["sample_time"] = json_number(Ts);
  result["delay_samples"] = setup.delay_samples;
  result["plant_states"] = plant.nx();
  result["continuous_peak"] = json_number(l.loops.full_closed.response.peak(0));
  effort_figure(r, dir, figures);
  output_figure(r, l, dir, figures);
  return result;
}

}  // namespace quell::cli
