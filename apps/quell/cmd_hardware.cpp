// quell actuator MOTOR.yaml --speed s --accel a: the stepper motor's torque envelope at a motor
// speed (rev/s) and acceleration (rev/s²), at the motor and through the gear at the joint;
// quell actuator MOTOR.yaml --torque T [--rate r]: the motor command for a joint torque (Nm)
// and rate (rad/s) and whether it is feasible. quell sensor SENSOR.yaml --displacement d |
// --counts c: the sensor chain displacement (m) → volts → ADC counts, or counts → displacement.
#include <fmt/format.h>

#include <memory>
#include <optional>

#include "commands.hpp"
#include "quell/base/error.hpp"
#include "quell/hardware/actuator_command.hpp"
#include "quell/hardware/motor_file.hpp"
#include "quell/hardware/sensor_file.hpp"
#include "quell/io/json_value.hpp"

namespace quell::cli {
namespace {

using namespace quell::hardware;

struct ActuatorOptions {
  std::string file;
  std::optional<double> speed, accel, torque;
  double rate = 0.0;
  bool json = false;
};

struct SensorOptions {
  std::string file;
  std::optional<double> displacement;
  std::optional<std::int64_t> counts;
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

void run_sensor(const SensorOptions& o) {
  const SensorChain chain = read_sensor_chain(o.file);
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
  command->add_flag("--json", o->json, "print the result as JSON");
  command->callback([o] { run_sensor(*o); });
}

}  // namespace

void add_hardware_commands(CLI::App& app) {
  add_actuator_command(app);
  add_sensor_command(app);
}

}  // namespace quell::cli
