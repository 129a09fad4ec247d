// Host-in-the-loop: the same sampled-data loop (plant held by zoh, sensor chain, loop delay,
// actuators: quell::hardware::HardwareLoop) run once with the design controller in double
// precision and once with the generated float32 code, under the same disturbance; and the two
// controllers run open loop on the same measurements (the quantity the float32 bound bounds).
//
//   const HardwareLoop loop(plant, signals, Ts, setup);
//   StateSpaceController design(realization.controller);
//   CompiledController generated(dir, "k", Ts, 1, 2);
//   const HilComparison c = host_in_the_loop(loop, design, generated, d);
//   c.relative_to_peak       // max |tip_generated − tip_design| / max |tip_design|
#pragma once

#include "quell/hardware/hardware_loop.hpp"

namespace quell::codegen {

struct ControllerDeviation {
  double max_command_deviation = 0.0;  // max_k ‖u_a[k] − u_b[k]‖∞
  double max_measurement = 0.0;        // max_k ‖y[k]‖∞
};

// Both controllers reset, then stepped through the rows of y (samples × measurements). Throws
// InvalidArgument when their sizes differ from each other or from y's columns.
ControllerDeviation controller_deviation(SampledController& a, SampledController& b,
                                         const Matrix& y);

// The commands (samples × commands) of `controller`, reset, then stepped through the rows of y.
// Throws InvalidArgument when y's columns are not its measurements.
Matrix controller_commands(SampledController& controller, const Matrix& y);

// The deviation of two command records (samples × commands, e.g. a controller's and an emulated
// processor's) on the measurements y they were computed from. Throws InvalidArgument for records
// of different sizes or a y with another number of rows.
ControllerDeviation command_deviation(const Matrix& u_a, const Matrix& u_b, const Matrix& y);

struct HilComparison {
  hardware::HardwareLoopResult design, generated;  // the two runs
  double max_output_deviation = 0.0;     // max over samples of |z_gen − z_design|, performance 0
  double peak_output = 0.0;              // max |z_design|, performance 0 (the tip)
  double relative_to_peak = 0.0;         // max_output_deviation / peak_output
  double max_effort_deviation = 0.0;     // max over samples and controls of |u_gen − u_design|
  double peak_effort = 0.0;              // max |u_design|
  double effort_relative_to_peak = 0.0;  // max_effort_deviation / peak_effort
  // The controllers open loop on the design run's measurements: compare with the float32 bound.
  ControllerDeviation open_loop;
};

// Throws as HardwareLoop::run; InvalidArgument when a run diverged (its time is given) or the
// loop has no performance output.
HilComparison host_in_the_loop(const hardware::HardwareLoop& loop, SampledController& design,
                               SampledController& generated, const Matrix& d);

}  // namespace quell::codegen
