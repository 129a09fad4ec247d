// The inverse of the torque envelope: for a torque and rate a controller asks of a joint, the
// motor command (speed, the largest acceleration at which the torque is still available, the
// current by Table 5.2) and whether the motor can deliver it — the "library" of thesis §5.2.
//
//   const ActuatorCommand c = actuator_command(motor, 350.0, 0.05);  // Nm, rad/s at the joint
//   if (!c.feasible) fmt::print("{}\n", c.reason);
#pragma once

#include <string>

#include "quell/hardware/stepper_motor.hpp"

namespace quell::hardware {

struct ActuatorCommand {
  double motor_torque_nm = 0.0;      // |joint torque| / N
  double motor_speed_rev_s = 0.0;    // N·|joint rate| / 2π
  double available_torque_nm = 0.0;  // max_torque at this speed and the lowest acceleration
  double max_accel_rev_s2 = 0.0;     // largest acceleration with torque ≥ motor_torque (0 if
                                     // infeasible); the last table acceleration if all do
  double current_a = 0.0;            // motor_torque / torque_per_ampere(speed), Table 5.2
  bool feasible = false;
  std::string reason;  // why not, when infeasible ("" otherwise)
};

// Throws InvalidArgument unless joint_torque_nm and joint_rate_rad_s are finite. The speed
// policy is max_torque's: below the table clamped, above it infeasible.
ActuatorCommand actuator_command(const StepperMotor& motor, double joint_torque_nm,
                                 double joint_rate_rad_s = 0.0);

}  // namespace quell::hardware
