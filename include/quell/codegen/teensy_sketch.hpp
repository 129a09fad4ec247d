// A Teensy 4.1 sketch around the generated controller (issue 8; thesis §5 and future work 1–2):
// an IntervalTimer interrupt at the controller's rate reads the accelerometer channel
// (analogRead), maps counts to tip displacement by the inverse sensor chain, delays it by a
// configurable number of samples (a ring buffer, as quell::hardware::HardwareLoop's measurement
// delay), steps the controller and hands the joint torques to loop(), which turns each into a
// stepper command through the motor's torque table (the same bilinear look-up and
// largest-acceleration inverse as quell::hardware::max_torque / actuator_command) and the
// AccelStepper calls setMaxSpeed / setAcceleration / moveTo, then run().
//
// Command policy (documented in docs/codegen.md): the requested joint torque τ sets the
// direction of motion (sign τ) and the acceleration: the largest table acceleration at which the
// motor still delivers |τ|/N at its present speed; a torque the motor cannot deliver, or a speed
// above the table, stops the motor (stop(): decelerate), as actuator_command reports it
// infeasible.
//
//   const TeensySketch s = teensy41_sketch(code, motor, sensor, {.delay_samples = 2});
//   s.files   // {"quell_loop.ino", code.prefix + "_hardware.h"}: beside PREFIX.h / PREFIX.c
//   mega2560_sketch(code, motor, sensor, {.delay_samples = 2})   // the MEGA 2560's
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "quell/codegen/c99_emitter.hpp"
#include "quell/hardware/sensor_chain.hpp"
#include "quell/hardware/stepper_motor.hpp"

namespace quell::codegen {

struct TeensySketchOptions {
  std::string sketch_name = "quell_loop";  // NAME.ino (a C identifier)
  Eigen::Index delay_samples = 0;          // loop delay d ≥ 0, in samples
  int analog_input = 0;                    // A0..A17 of the Teensy 4.1
  std::vector<int> step_pins{2, 4, 6, 8};  // per command (joint), STEP of the driver
  std::vector<int> dir_pins{3, 5, 7, 9};   // per command, DIR
  // Motor steps per revolution: 200 full steps × 10 microsteps (the SMD42C2 setting of §5.2).
  int steps_per_rev = 2000;
};

struct TeensySketch {
  std::vector<std::pair<std::string, std::string>> files;  // name, content
};

// The controller must have one measurement (the tip) and one command per joint, each driven by
// `motor`. Throws InvalidArgument for another number of measurements, more commands than pins,
// a negative delay, a sketch name that is not a C identifier, an analog input outside A0..A17,
// steps_per_rev < 1.
TeensySketch teensy41_sketch(const GeneratedCode& controller, const hardware::StepperMotor& motor,
                             const hardware::SensorChain& sensor,
                             const TeensySketchOptions& options = {});

// The same sketch for the lab's Arduino MEGA 2560 (thesis §5.1): Timer1 in CTC mode at 1/Ts
// (ISR(TIMER1_COMPA_vect); the first prescaler 1, 8, 64, 256, 1024 whose compare value fits 16
// bits) instead of the IntervalTimer, the 10-bit ADC as it is (no analogReadResolution), the same
// sensor inverse, delay line, controller step and command policy. Throws as teensy41_sketch
// (analog inputs A0..A15), and InvalidArgument for a sensor chain whose ADC is not 10-bit, a Ts
// that Timer1 cannot make within 1e-4 (or above 4.19 s).
TeensySketch mega2560_sketch(const GeneratedCode& controller, const hardware::StepperMotor& motor,
                             const hardware::SensorChain& sensor,
                             const TeensySketchOptions& options = {});

}  // namespace quell::codegen
