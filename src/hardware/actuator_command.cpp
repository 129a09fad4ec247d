// The motor command for a joint torque and rate (thesis §5.2, "the library"): through the gear,
// the speed row of Table 5.1 interpolated at the motor speed, then the largest acceleration
// whose torque still covers the request (linear inverse on the row's segment), and the current
// from Table 5.2's torque per ampere.
#include "quell/hardware/actuator_command.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"

namespace quell::hardware {
namespace {

// The largest acceleration a on the table's axis with T(speed, a) ≥ torque, scanning the row
// from the highest acceleration down (T at speed is piecewise linear in a); −1 if none.
double largest_acceleration(const StepperMotor& motor, double speed, double torque) {
  const Eigen::VectorXd& a = motor.dynamic.accel_rev_s2;
  const auto row = [&](Eigen::Index j) { return max_torque(motor, speed, a[j]).motor_torque_nm; };
  const Eigen::Index last = a.size() - 1;
  if (row(last) >= torque) return a[last];
  for (Eigen::Index j = last - 1; j >= 0; --j) {
    const double here = row(j), next = row(j + 1);
    if (here >= torque) return a[j] + (a[j + 1] - a[j]) * (here - torque) / (here - next);
  }
  return -1.0;
}

}  // namespace

ActuatorCommand actuator_command(const StepperMotor& motor, double joint_torque_nm,
                                 double joint_rate_rad_s) {
  require(std::isfinite(joint_torque_nm) && std::isfinite(joint_rate_rad_s),
          "actuator_command: the joint torque and rate must be finite, found {} Nm and {} rad/s",
          joint_torque_nm, joint_rate_rad_s);
  ActuatorCommand c;
  c.motor_torque_nm = std::abs(joint_torque_nm) / motor.gear_ratio;
  c.motor_speed_rev_s = motor.gear_ratio * std::abs(joint_rate_rad_s) / (2.0 * std::numbers::pi);
  const TorqueLookup available =
      max_torque(motor, c.motor_speed_rev_s, motor.dynamic.accel_rev_s2[0]);
  c.available_torque_nm = available.motor_torque_nm;
  c.current_a = c.motor_torque_nm / stall_rating(motor, c.motor_speed_rev_s).torque_per_ampere;
  if (available.beyond_speed_range) {
    c.reason = fmt::format("motor speed {:.4g} rev/s is above the table's {:.4g} rev/s",
                           c.motor_speed_rev_s, motor.dynamic.speed_rev_s.maxCoeff());
    return c;
  }
  const double accel = largest_acceleration(motor, c.motor_speed_rev_s, c.motor_torque_nm);
  if (accel < 0.0) {
    c.reason = fmt::format(
        "motor torque {:.4g} Nm (joint {:.4g} Nm) exceeds the {:.4g} Nm available at {:.4g} rev/s",
        c.motor_torque_nm, std::abs(joint_torque_nm), c.available_torque_nm, c.motor_speed_rev_s);
    return c;
  }
  c.max_accel_rev_s2 = accel;
  c.feasible = true;
  return c;
}

}  // namespace quell::hardware
