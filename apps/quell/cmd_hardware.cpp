// quell actuator MOTOR.yaml --speed s --accel a: the stepper motor's torque envelope at a motor
// speed (rev/s) and acceleration (rev/s²), at the motor and through the gear at the joint;
// quell actuator MOTOR.yaml --torque T [--rate r]: the motor command for a joint torque (Nm)
// and rate (rad/s) and whether it is feasible. quell sensor SENSOR.yaml --displacement d |
// --counts c: the sensor chain displacement (m) → volts → ADC counts, or counts → displacement.
// quell design-feasible PLANT --actuators A.yaml --disturbance d.csv --ts Ts ...: the H∞ design
// whose effort weights come from the actuators' limits, bisected on their scale ρ until the
// sampled loop with saturation, sensor and delay on PLANT keeps every actuator inside its
// envelope (quell/hardware/feasible_design.hpp).
#include <fmt/format.h>

#include <memory>
#include <optional>

#include "commands.hpp"
#include "hardware_loop_cli.hpp"
#include "quell/base/error.hpp"
#include "quell/control/makeweight.hpp"
#include "quell/hardware/actuator_command.hpp"
#include "quell/hardware/actuator_file.hpp"
#include "quell/hardware/feasible_design.hpp"
#include "quell/hardware/motor_file.hpp"
#include "quell/hardware/sensor_file.hpp"
#include "quell/io/csv.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"
#include "quell/io/time_series_file.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/reduction/reduce.hpp"
#include "quell/vibration/excitation.hpp"

namespace quell::cli {
namespace {

using namespace quell::hardware;

struct ActuatorOptions {
  std::string file;
  std::optional<double> speed, accel, torque;
  double rate = 0.0;
  bool json = false;
};

struct DesignOptions : HardwareLoopOptions {
  std::string plant, design_model, output, report;
  std::optional<Eigen::Index> reduce;
  double disturbance_scale = 1.0, Ws = 1.0, Ts = 0.0;
  std::vector<double> Wn = {1e-5, 100.0, 1.0}, effort = {100.0, 1e4, 2.0};
  FeasibleDesignOptions bisection;
  bool json = false;
};

struct SensorOptions {
  std::string file;
  std::optional<double> displacement;
  std::optional<std::int64_t> counts;
  std::string record, column, output;  // --record: a displacement column through the chain
  std::uint64_t seed = default_excitation_seed;
  bool json = false;
};

void print_lookup(const StepperMotor& motor, double speed, double accel, bool json) {
  const TorqueLookup t = max_torque(motor, speed, accel);
  if (json)
    return print_json({{"motor", motor.name},
                       {"speed_rev_s", json_number(speed)},
                       {"accel_rev_s2", json_number(accel)},
                       {"motor_torque_nm", json_number(t.motor_torque_nm)},
                       {"joint_torque_nm", json_number(t.joint_torque_nm)},
                       {"gear_ratio", json_number(motor.gear_ratio)},
                       {"in_table", t.in_table},
                       {"beyond_speed_range", t.beyond_speed_range}});
  fmt::print("{} at {} rev/s, {} rev/s²: {:.4g} Nm at the motor, {:.4g} Nm at the joint{}\n",
             motor.name, speed, accel, t.motor_torque_nm, t.joint_torque_nm,
             t.in_table ? "" : " (outside the table)");
}

void print_command(const StepperMotor& motor, double torque, double rate, bool json) {
  const ActuatorCommand c = actuator_command(motor, torque, rate);
  if (json)
    return print_json(
        {{"motor", motor.name},
         {"joint_torque_nm", json_number(torque)},
         {"joint_rate_rad_s", json_number(rate)},
         {"motor_torque_nm", json_number(c.motor_torque_nm)},
         {"motor_speed_rev_s", json_number(c.motor_speed_rev_s)},
         {"max_accel_rev_s2", json_number(c.max_accel_rev_s2)},
         {"available_torque_nm", json_number(c.available_torque_nm)},
         {"available_joint_torque_nm", json_number(motor.gear_ratio * c.available_torque_nm)},
         {"current_a", json_number(c.current_a)},
         {"feasible", c.feasible},
         {"reason", c.reason}});
  if (!c.feasible) return fmt::print("{}: not feasible: {}\n", motor.name, c.reason);
  fmt::print("{}: {:.4g} Nm at {:.4g} rev/s, accelerating up to {:.4g} rev/s², {:.3g} A\n",
             motor.name, c.motor_torque_nm, c.motor_speed_rev_s, c.max_accel_rev_s2, c.current_a);
}

void run_actuator(const ActuatorOptions& o) {
  const StepperMotor motor = read_stepper_motor(o.file);
  if (o.torque) return print_command(motor, *o.torque, o.rate, o.json);
  require(o.speed && o.accel, "actuator: give --speed and --accel (a look-up) or --torque");
  print_lookup(motor, *o.speed, *o.accel, o.json);
}

// The record as the chain's ADC sees it: sampled at the chain's rate (measure, with its seeded
// noise), the column `o.column` (m) as ADC counts, the other columns interpolated onto the same
// times (unchanged where the record is sampled at the chain's rate).
void run_sensor_record(const SensorChain& chain, const SensorOptions& o) {
  require(
      !o.output.empty() && !o.column.empty(),
      "sensor --record: give --column NAME (the displacement) and -o FILE (the sampled record)");
  const TimeSeries record = read_time_series(o.record);
  const Eigen::Index j = record.channel(o.column);
  const SampledMeasurement m = measure(
      chain, TimeSeries(record.t(), record.values().col(j), std::vector<std::string>{o.column}),
      o.seed);
  TimeSeries sampled = resample(record, m.counts.t());
  Matrix values = sampled.values();
  values.col(j) = m.counts.values().col(0);
  write_csv(o.output, TimeSeries(m.counts.t(), values, record.names()));
}

void run_sensor(const SensorOptions& o) {
  const SensorChain chain = read_sensor_chain(o.file);
  if (!o.record.empty()) return run_sensor_record(chain, o);
  require(o.displacement.has_value() != o.counts.has_value(),
          "sensor: give exactly one of --displacement and --counts");
  const double step = chain.quantization_step_m();
  if (o.displacement) {
    const SensorReading r = chain.read(*o.displacement);
    if (o.json)
      return print_json({{"displacement_m", json_number(*o.displacement)},
                         {"amplifier_v", json_number(r.amplifier_v)},
                         {"adc_v", json_number(r.adc_v)},
                         {"counts", r.counts},
                         {"clipped", r.clipped},
                         {"reconstructed_m", json_number(chain.displacement(r.counts))},
                         {"quantization_step_m", json_number(step)}});
    return fmt::print("{} m → {:.6g} V → {:.6g} V at the ADC → {} counts{}\n", *o.displacement,
                      r.amplifier_v, r.adc_v, r.counts, r.clipped ? " (clipped)" : "");
  }
  const double d = chain.displacement(*o.counts);
  const double amplifier_v = d * chain.spec().sensitivity_v_per_m;
  const double adc_v = chain.network().gain * amplifier_v + chain.network().offset;
  if (o.json)
    return print_json({{"counts", *o.counts},
                       {"adc_v", json_number(adc_v)},
                       {"amplifier_v", json_number(amplifier_v)},
                       {"displacement_m", json_number(d)},
                       {"quantization_step_m", json_number(step)}});
  fmt::print("{} counts → {:.6g} V at the ADC → {:.6g} V → {:.6g} m (± {:.3g} m)\n", *o.counts,
             adc_v, amplifier_v, d, step / 2);
}

// --design-model, or PLANT's measured outputs from the design inputs reduced by BMDC (--reduce),
// or PLANT itself.
StateSpace design_model(const DesignOptions& o, const StateSpace& plant,
                        const std::vector<std::string>& inputs) {
  if (!o.design_model.empty()) return read_model(o.design_model);
  if (!o.reduce) return plant;
  ReductionOptions reduction{.method = ReductionMethod::match_dc, .order = *o.reduce};
  reduction.compute_hinf_error = false;
  return reduce(subsystem(plant, o.measured, inputs), reduction).sys;
}

std::vector<std::string> group_names(const StateSpace& plant, const std::string& group) {
  require(plant.input_groups().contains(group),
          "design-feasible: the plant has no input group '{}': give --{}s", group, group);
  std::vector<std::string> names;
  for (const Eigen::Index i : plant.input_group(group))
    names.push_back(plant.input_names()[std::size_t(i)]);
  return names;
}

FeasibleDesignProblem design_problem(const DesignOptions& o, const StateSpace& plant) {
  FeasibleDesignProblem p{.design_plant = plant,
                          .verification_plant = plant,
                          .Ws = weight_gain(o.Ws),
                          .Wn = makeweight_geometric_mean(o.Wn[0], o.Wn[1], o.Wn[2])};
  p.hardware.actuators = read_actuators(o.actuators);
  p.disturbances = o.disturbances.empty() ? group_names(plant, "disturbance") : o.disturbances;
  for (const ActuatorSpec& a : p.hardware.actuators) p.controls.push_back(a.control);
  if (!o.controls.empty()) p.controls = o.controls;
  check_actuator_names(o.actuators, p.hardware.actuators, plant, p.controls);
  p.measured = o.measured;
  p.performance = o.performance.empty() ? o.measured : o.performance;
  std::vector<std::string> inputs = p.disturbances;
  inputs.insert(inputs.end(), p.controls.begin(), p.controls.end());
  p.design_plant = design_model(o, plant, inputs);
  p.disturbance_scale = o.disturbance_scale;
  p.effort = {.frequency = o.effort[0], .hf = o.effort[1], .order = int(std::lround(o.effort[2]))};
  p.Ts = o.Ts;
  if (!o.sensor.empty()) p.hardware.sensor = read_sensor_chain(o.sensor);
  p.hardware.sensor_seed = o.sensor_seed;
  if (o.delay) p.hardware.delay_samples = loop_delay_samples(*o.delay, o.Ts, o.delay_rounding);
  const TimeSeries d = read_csv(o.disturbance);
  require(d.channels() == Eigen::Index(p.disturbances.size()),
          "{}: expected {} disturbance columns (one per disturbance input), got {}", o.disturbance,
          p.disturbances.size(), d.channels());
  require(d.samples() < 2 || (d.is_uniform() && std::abs(d.sample_time() - o.Ts) <= 1e-6 * o.Ts),
          "{}: the disturbance must be sampled every --ts {} s", o.disturbance, o.Ts);
  p.disturbance = d.values();
  return p;
}

nlohmann::json design_json(const FeasibleDesign& f, const FeasibleDesignProblem& p) {
  nlohmann::json steps = nlohmann::json::array(), limits = nlohmann::json::object();
  for (const DesignStep& s : f.steps)
    steps.push_back({{"rho", json_number(s.rho)},
                     {"feasible", s.feasible},
                     {"worst_ratio", json_number(s.worst_ratio)},
                     {"gamma", json_number(s.gamma)},
                     {"reason", s.reason}});
  for (std::size_t j = 0; j < p.controls.size(); ++j)
    limits[p.controls[j]] = json_number(f.torque_limits[j]);
  nlohmann::json result = {{"found", f.found},
                           {"rho", json_number(f.rho)},
                           {"torque_limits", limits},
                           {"Ts", json_number(p.Ts)},
                           {"delay_samples", p.hardware.delay_samples},
                           {"steps", steps}};
  if (!f.found) return result;
  result["gamma"] = json_number(f.hinf->gamma);
  result["controller_states"] = f.controller->nx();
  result["verification"] = hardware_loop_json(f.verification);
  return result;
}

void run_design(const DesignOptions& o) {
  require(o.Ts > 0.0, "design-feasible: --ts must be > 0, found {}", o.Ts);
  const FeasibleDesignProblem p = design_problem(o, read_model(o.plant));
  const FeasibleDesign f = design_feasible(p, o.bisection);
  const nlohmann::json result = design_json(f, p);
  if (f.found && !o.output.empty())
    write_model(f.controller->with_input_names(p.measured).with_output_names(p.controls), o.output);
  if (f.found && !o.report.empty()) write_hardware_loop(o.report, f.verification, result);
  if (o.json) return print_json(result);
  if (!f.found)
    return fmt::print(stderr, "design-feasible: no rho in [{}, {}] keeps the actuators inside\n",
                      o.bisection.rho_min, o.bisection.rho_max);
  fmt::print(stderr, "design-feasible: rho {:.4g} after {} solves, gamma {:.4g}\n", f.rho,
             f.steps.size(), f.hinf->gamma);
}

void add_design_command(CLI::App& app) {
  auto o = std::make_shared<DesignOptions>();
  CLI::App* command = app.add_subcommand(
      "design-feasible",
      "H-infinity design with effort weights Wu_j = (rho/tau_j) S(s) from the actuator limits, "
      "bisected on rho until the sampled loop with saturation, sensor and delay on PLANT keeps "
      "every actuator inside its envelope");
  command->add_option("PLANT", o->plant, "verification plant (.mat or .json), continuous")
      ->required();
  add_hardware_loop_options(*command, *o,
                            {.disturbances = "the input group 'disturbance'",
                             .controls = "the actuators' controls, in file order",
                             .measured = "none, required",
                             .performance = "the measured outputs"});
  for (const char* name : {"--actuators", "--disturbance", "--measured"})
    command->get_option(name)->required();
  command->add_option("--ts", o->Ts, "controller sample time, s")->required();
  auto* model = command->add_option("--design-model", o->design_model,
                                    "reduced design model (default: PLANT, or --reduce)");
  command->add_option("--reduce", o->reduce, "design on PLANT's BMDC model of this order")
      ->excludes(model);
  command->add_option("--disturbance-scale", o->disturbance_scale,
                      "units of each disturbance per unit of w (default 1)");
  command->add_option("--ws", o->Ws, "flat performance weight on the measured outputs");
  command->add_option("--wn", o->Wn, "sensor-noise weight DC,FREQ,HF (makeweight, order 1)")
      ->delimiter(',')
      ->expected(3);
  command->add_option("--effort", o->effort, "effort shape S: FREQ,HF,ORDER (1 at DC to HF)")
      ->delimiter(',')
      ->expected(3);
  command->add_option("--rho-min", o->bisection.rho_min, "bracket of rho (default 0.01)");
  command->add_option("--rho-max", o->bisection.rho_max, "bracket of rho (default 1e4)");
  command->add_option("--rho-tol", o->bisection.rho_tol,
                      "stop when rho_high/rho_low <= 1 + this (default 0.1)");
  command->add_option("--max-ratio", o->bisection.max_ratio,
                      "largest |request|/limit accepted (default 1)");
  command->add_option("-o,--output", o->output, "write the discrete controller (.mat or .json)");
  command->add_option("--report", o->report,
                      "directory for the verification run: response.csv, saturation.csv, "
                      "report.json");
  command->add_flag("--json", o->json,
                    "print {\"found\", \"rho\", \"gamma\", \"steps\", \"verification\", ...}");
  command->callback([o] { run_design(*o); });
}

void add_actuator_command(CLI::App& app) {
  auto o = std::make_shared<ActuatorOptions>();
  CLI::App* command = app.add_subcommand("actuator", "stepper-motor torque envelope and command");
  command->add_option("MOTOR", o->file, "motor file (.yaml)")->required();
  auto* speed = command->add_option("--speed", o->speed, "motor speed, rev/s");
  auto* accel = command->add_option("--accel", o->accel, "motor acceleration, rev/s²");
  auto* torque = command->add_option("--torque", o->torque, "required joint torque, Nm");
  auto* rate = command->add_option("--rate", o->rate, "joint rate with --torque, rad/s");
  torque->excludes(speed)->excludes(accel);
  rate->needs(torque);
  command->add_flag("--json", o->json, "print the result as JSON");
  command->callback([o] { run_actuator(*o); });
}

void add_sensor_command(CLI::App& app) {
  auto o = std::make_shared<SensorOptions>();
  CLI::App* command = app.add_subcommand("sensor", "sensor chain: displacement ↔ volts ↔ counts");
  command->add_option("SENSOR", o->file, "sensor-chain file (.yaml)")->required();
  auto* d = command->add_option("--displacement", o->displacement, "tip displacement, m");
  auto* c = command->add_option("--counts", o->counts, "ADC counts");
  d->excludes(c);
  auto* record =
      command->add_option("--record", o->record,
                          "a time series whose --column is a displacement (m): sampled by the "
                          "chain (its rate, seeded noise, ADC counts) and written to -o");
  record->excludes(d)->excludes(c);
  command->add_option("--column", o->column, "the displacement column of --record")->needs(record);
  command->add_option("--seed", o->seed, "seed of the chain's noise (--record)")->needs(record);
  command->add_option("-o,--output", o->output, "the sampled record (.csv)")->needs(record);
  command->add_flag("--json", o->json, "print the result as JSON");
  command->callback([o] { run_sensor(*o); });
}

}  // namespace

void add_hardware_commands(CLI::App& app) {
  add_actuator_command(app);
  add_sensor_command(app);
  add_design_command(app);
}

}  // namespace quell::cli
