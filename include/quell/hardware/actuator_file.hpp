// The actuator-set file (docs/hardware.md): YAML naming, for each control input of a loop, its
// actuator: an ideal ±limit, or a stepper-motor file with the plant outputs that give the
// joint's rate and acceleration, and an optional slew limit; e.g. examples/five_dof/actuators.yaml
// (the two MST342C02 motors) and examples/two_link/actuators.yaml (±2 N·m).
//
//   actuators:
//     - {control: m2, motor: ../motors/mst342c02.yaml, rate_output: m2_rate,
//        accel_output: m2_acc}
//     - {control: tau1, limit: 2, slew_limit: 1000}
#pragma once

#include <string>
#include <vector>

#include "quell/hardware/hardware_loop.hpp"

namespace quell::hardware {

// Reads and validates an actuator file; a motor path is relative to the file's directory.
// Throws FileError "FILE:LINE:COLUMN: FIELD: message" for an unreadable file, invalid YAML, an
// unknown or missing key, an entry with both or neither of limit and motor, rate_output or
// accel_output without a motor, a motor without rate_output, a limit or slew_limit that is not
// > 0, a control named twice, and for what read_stepper_motor rejects in the motor file (a
// negative gear ratio, a table with a missing cell, ...), naming both files.
std::vector<ActuatorSpec> read_actuators(const std::string& path);

// The same from the text of a file: `file` names it in messages, motor paths are relative to
// `directory`.
std::vector<ActuatorSpec> parse_actuators(const std::string& text, const std::string& file,
                                          const std::string& directory);

}  // namespace quell::hardware
