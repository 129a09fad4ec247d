// The joint-side torque envelope of a geared stepper motor (thesis §5.2, Table 5.1 through the
// gear: τ_joint = N·τ_motor, motor speed = N·ω_joint/2π) and its rate limit.
#include "quell/hardware/torque_envelope.hpp"

#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/base/numbers.hpp"

namespace quell::hardware {
TorqueEnvelope::TorqueEnvelope(StepperMotor motor) : motor_(std::move(motor)) {
  validate(motor_);
  max_rate_ = two_pi * motor_.dynamic.speed_rev_s.maxCoeff() / motor_.gear_ratio;
}

double TorqueEnvelope::max_joint_torque(double joint_rate_rad_s, double joint_accel_rad_s2) const {
  const double N = motor_.gear_ratio;
  return max_torque(motor_, N * joint_rate_rad_s / two_pi, N * joint_accel_rad_s2 / two_pi)
      .joint_torque_nm;
}

double TorqueEnvelope::saturate(double joint_torque_nm, double joint_rate_rad_s,
                                double joint_accel_rad_s2) const {
  require(!std::isnan(joint_torque_nm), "torque envelope: the requested torque is NaN");
  const double limit = max_joint_torque(joint_rate_rad_s, joint_accel_rad_s2);
  return std::clamp(joint_torque_nm, -limit, limit);
}

double TorqueEnvelope::limit_rate(double joint_rate_rad_s) const {
  require(!std::isnan(joint_rate_rad_s), "torque envelope: the requested rate is NaN");
  return std::clamp(joint_rate_rad_s, -max_rate_, max_rate_);
}

}  // namespace quell::hardware
