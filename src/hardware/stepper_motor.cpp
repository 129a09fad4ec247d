// Stepper-motor look-ups (thesis §5.2, Tables 5.1 and 5.2): bilinear interpolation in the
// dynamic-torque table, linear in the stall table, and the gear/tip kinematics of eqs. 5-2/5-3.
#include "quell/hardware/stepper_motor.hpp"

#include <cmath>
#include <numbers>

#include "hardware/interpolation.hpp"
#include "quell/base/error.hpp"

namespace quell::hardware {
namespace {

using detail::bracket;
using detail::interpolate;

void check_axis(const Eigen::VectorXd& axis, const char* field) {
  require(axis.size() >= 2, "motor: {}: expected at least 2 values, found {}", field, axis.size());
  for (Eigen::Index i = 0; i < axis.size(); ++i) {
    require(std::isfinite(axis[i]) && axis[i] > 0.0,
            "motor: {}[{}]: must be finite and > 0, found {}", field, i, axis[i]);
    require(i == 0 || axis[i] > axis[i - 1],
            "motor: {}[{}]: the axis must increase: expected > {}, found {}", field, i,
            axis[i == 0 ? 0 : i - 1], axis[i]);
  }
}

void check_values(const Eigen::VectorXd& values, Eigen::Index size, const char* field,
                  bool strictly_positive) {
  require(values.size() == size, "motor: {}: expected {} values (one per speed), found {}", field,
          size, values.size());
  for (Eigen::Index i = 0; i < values.size(); ++i)
    require(std::isfinite(values[i]) && (strictly_positive ? values[i] > 0.0 : values[i] >= 0.0),
            "motor: {}[{}]: must be finite and {} 0, found {}", field, i,
            strictly_positive ? ">" : ">=", values[i]);
}

void check_kinematics(double gear_ratio, double link_length_m) {
  require(std::isfinite(gear_ratio) && gear_ratio > 0.0,
          "tip speed: the gear ratio must be finite and > 0, found {}", gear_ratio);
  require(std::isfinite(link_length_m) && link_length_m > 0.0,
          "tip speed: the link length must be finite and > 0, found {} m", link_length_m);
}

}  // namespace

void validate(const StepperMotor& motor) {
  const TorqueTable& d = motor.dynamic;
  check_axis(d.speed_rev_s, "dynamic_torque.speed_rev_s");
  check_axis(d.accel_rev_s2, "dynamic_torque.accel_rev_s2");
  require(d.torque_nm.rows() == d.speed_rev_s.size() && d.torque_nm.cols() == d.accel_rev_s2.size(),
          "motor: dynamic_torque.torque_nm: expected {}×{} (speeds × accelerations), found {}×{}",
          d.speed_rev_s.size(), d.accel_rev_s2.size(), d.torque_nm.rows(), d.torque_nm.cols());
  for (Eigen::Index i = 0; i < d.torque_nm.rows(); ++i)
    for (Eigen::Index j = 0; j < d.torque_nm.cols(); ++j)
      require(std::isfinite(d.torque_nm(i, j)) && d.torque_nm(i, j) >= 0.0,
              "motor: dynamic_torque.torque_nm[{}][{}]: must be finite and >= 0, found {}", i, j,
              d.torque_nm(i, j));
  const StallTable& s = motor.stall;
  check_axis(s.speed_rev_s, "stall_torque.speed_rev_s");
  check_values(s.max_torque_nm, s.speed_rev_s.size(), "stall_torque.max_torque_nm", false);
  check_values(s.current_a, s.speed_rev_s.size(), "stall_torque.current_a", true);
  require(std::isfinite(motor.holding_torque_nm) && motor.holding_torque_nm >= 0.0,
          "motor: holding_torque_nm: must be finite and >= 0, found {}", motor.holding_torque_nm);
  require(std::isfinite(motor.gear_ratio) && motor.gear_ratio > 0.0,
          "motor: gear_ratio: must be finite and > 0, found {}", motor.gear_ratio);
}

TorqueLookup max_torque(const StepperMotor& motor, double speed_rev_s, double accel_rev_s2) {
  require(std::isfinite(speed_rev_s) && std::isfinite(accel_rev_s2),
          "max_torque: speed and acceleration must be finite, found {} rev/s and {} rev/s²",
          speed_rev_s, accel_rev_s2);
  const TorqueTable& d = motor.dynamic;
  const double speed = std::abs(speed_rev_s), accel = std::abs(accel_rev_s2);
  const Eigen::Index ns = d.speed_rev_s.size(), na = d.accel_rev_s2.size();
  TorqueLookup result;
  result.in_table = speed >= d.speed_rev_s[0] && speed <= d.speed_rev_s[ns - 1] &&
                    accel >= d.accel_rev_s2[0] && accel <= d.accel_rev_s2[na - 1];
  if (speed > d.speed_rev_s[ns - 1]) {
    result.beyond_speed_range = true;
    return result;
  }
  const detail::Bracket bs = bracket(d.speed_rev_s, speed), ba = bracket(d.accel_rev_s2, accel);
  const double low = (1.0 - ba.t) * d.torque_nm(bs.i, ba.i) + ba.t * d.torque_nm(bs.i, ba.i + 1);
  const double high =
      (1.0 - ba.t) * d.torque_nm(bs.i + 1, ba.i) + ba.t * d.torque_nm(bs.i + 1, ba.i + 1);
  result.motor_torque_nm = (1.0 - bs.t) * low + bs.t * high;
  result.joint_torque_nm = motor.gear_ratio * result.motor_torque_nm;
  return result;
}

StallRating stall_rating(const StepperMotor& motor, double speed_rev_s) {
  require(std::isfinite(speed_rev_s), "stall_rating: the speed must be finite, found {} rev/s",
          speed_rev_s);
  const StallTable& s = motor.stall;
  const double speed = std::abs(speed_rev_s);
  const detail::Bracket b = bracket(s.speed_rev_s, speed);
  StallRating r;
  r.max_torque_nm = interpolate(s.max_torque_nm, b);
  r.current_a = interpolate(s.current_a, b);
  r.torque_per_ampere = r.max_torque_nm / r.current_a;
  r.in_table = speed >= s.speed_rev_s[0] && speed <= s.speed_rev_s[s.speed_rev_s.size() - 1];
  return r;
}

double tip_speed(double motor_speed_rev_s, double gear_ratio, double link_length_m) {
  check_kinematics(gear_ratio, link_length_m);
  return 2.0 * std::numbers::pi * motor_speed_rev_s / gear_ratio * link_length_m;
}

double motor_speed_for_tip_speed(double tip_speed_m_s, double gear_ratio, double link_length_m) {
  check_kinematics(gear_ratio, link_length_m);
  return tip_speed_m_s / link_length_m * gear_ratio / (2.0 * std::numbers::pi);
}

}  // namespace quell::hardware
