// The joint-side torque envelope of a geared stepper motor, for closed-loop simulation: the
// largest joint torque given the joint's current rate and acceleration (max_torque through the
// gear), saturation of a requested torque, and the rate limit (the table's last speed). No
// allocation per query: a simulation may call it every step.
//
//   const TorqueEnvelope envelope(motor);
//   const double tau = envelope.saturate(requested, joint_rate, joint_accel);
//   const double w = envelope.limit_rate(requested_rate);
#pragma once

#include "quell/hardware/stepper_motor.hpp"

namespace quell::hardware {

class TorqueEnvelope {
 public:
  // Throws InvalidArgument if the motor violates its invariants (validate).
  explicit TorqueEnvelope(StepperMotor motor);

  // N · max_torque(N·|ω|/2π, N·|α|/2π) in Nm, with ω in rad/s and α in rad/s² at the joint; 0
  // above the rate limit (the policy of max_torque).
  double max_joint_torque(double joint_rate_rad_s, double joint_accel_rad_s2) const;
  // The request clamped to ±max_joint_torque (NaN requests are rejected: InvalidArgument).
  double saturate(double joint_torque_nm, double joint_rate_rad_s, double joint_accel_rad_s2) const;
  // 2π · (last table speed) / N, rad/s.
  double max_joint_rate() const { return max_rate_; }
  // The request clamped to ±max_joint_rate (NaN rejected).
  double limit_rate(double joint_rate_rad_s) const;

  const StepperMotor& motor() const { return motor_; }

 private:
  StepperMotor motor_;
  double max_rate_ = 0.0;
};

}  // namespace quell::hardware
