// The stepper-motor file (docs/hardware.md): YAML with the name, gear ratio, holding torque and
// the two measured tables, e.g. examples/motors/mst342c02.yaml (thesis Tables 5.1 and 5.2).
#pragma once

#include <string>

#include "quell/hardware/stepper_motor.hpp"

namespace quell::hardware {

// Reads and validates a motor file. Throws FileError "FILE:LINE:COLUMN: FIELD: message" for an
// unreadable file, invalid YAML, an unknown or missing key, a missing or non-numeric cell, a row
// of the wrong length, an axis that is not strictly increasing, a gear ratio ≤ 0 or any value
// outside the invariants of StepperMotor.
StepperMotor read_stepper_motor(const std::string& path);

// The same from the text of a file; `file` names it in messages.
StepperMotor parse_stepper_motor(const std::string& text, const std::string& file);

}  // namespace quell::hardware
