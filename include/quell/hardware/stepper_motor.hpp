// A stepper motor with its measured torque envelope and gearbox (thesis chapter 5.2): the
// dynamic-torque look-up table of Table 5.1 (maximum torque vs motor speed and acceleration),
// the stall test of Table 5.2 (maximum torque and current vs speed), the holding torque and the
// gear ratio; and the kinematics of eqs. 5-2/5-3 (joint rate = motor rate / N, tip speed =
// joint rate · link length).
//
//   const StepperMotor motor = read_stepper_motor("examples/motors/mst342c02.yaml");
//   const TorqueLookup t = max_torque(motor, 2.25, 12.5);   // rev/s, rev/s² at the motor
//   t.motor_torque_nm, t.joint_torque_nm (= N · motor), t.in_table
#pragma once

#include <Eigen/Core>
#include <string>

namespace quell::hardware {

// Table 5.1: torque_nm(i, j) is the largest torque measured at motor speed speed_rev_s(i) and
// acceleration accel_rev_s2(j) without stalling. Both axes strictly increasing and > 0, every
// cell finite and ≥ 0, at least 2 points per axis.
struct TorqueTable {
  Eigen::VectorXd speed_rev_s;
  Eigen::VectorXd accel_rev_s2;
  Eigen::MatrixXd torque_nm;  // speeds × accelerations
};

// Table 5.2: at constant speed_rev_s(i), the load at which the motor stalled (max_torque_nm) and
// the current then drawn (current_a > 0). Speeds strictly increasing and > 0, ≥ 2 points.
struct StallTable {
  Eigen::VectorXd speed_rev_s;
  Eigen::VectorXd max_torque_nm;
  Eigen::VectorXd current_a;
};

struct StepperMotor {
  std::string name;
  TorqueTable dynamic;             // Table 5.1
  StallTable stall;                // Table 5.2
  double holding_torque_nm = 0.0;  // at standstill, ≥ 0
  double gear_ratio = 1.0;         // N > 0: motor revolutions per joint revolution (100 for 100:1)
};

// Checks the invariants stated above; throws InvalidArgument naming the field and the entry
// (e.g. "dynamic_torque.speed_rev_s[3]: must be > the previous 1.5, found 1.5").
void validate(const StepperMotor& motor);

// The torque available at a motor speed and acceleration (signs ignored: the table was measured
// accelerating and decelerating by the same magnitude). Policy outside the table:
// - |speed| below the first speed, |accel| below the first acceleration: clamped to that edge.
//   This is conservative, the measured torque falling with speed and with acceleration;
// - |accel| above the last acceleration: clamped to that edge (optimistic: flagged);
// - |speed| above the last speed: 0 Nm, the motor is not known to run there (it stalls at high
//   speed under acceleration, thesis §5.2 note 3), and `beyond_speed_range` is set;
// in_table is false in all these cases. Bilinear interpolation inside: exact at the grid points.
struct TorqueLookup {
  double motor_torque_nm = 0.0;
  double joint_torque_nm = 0.0;  // gear_ratio · motor_torque_nm
  bool in_table = true;
  bool beyond_speed_range = false;
};
TorqueLookup max_torque(const StepperMotor& motor, double speed_rev_s, double accel_rev_s2);

// The stall test at a motor speed, linearly interpolated; |speed| outside the table is clamped
// to its edge and flagged. torque_per_ampere = max_torque_nm / current_a (Table 5.2's last row,
// printed there rounded to 0.1).
struct StallRating {
  double max_torque_nm = 0.0;
  double current_a = 0.0;
  double torque_per_ampere = 0.0;
  bool in_table = true;
};
StallRating stall_rating(const StepperMotor& motor, double speed_rev_s);

// Eq. 5-2/5-3 with the gear ratio N as motor turns per joint turn: ω_joint = 2π·speed/N (rad/s)
// and v_tip = ω_joint · L (m/s); and the inverse, the motor speed (rev/s) for a tip speed.
// Throw InvalidArgument unless N > 0 and L > 0 are finite.
double tip_speed(double motor_speed_rev_s, double gear_ratio, double link_length_m);
double motor_speed_for_tip_speed(double tip_speed_m_s, double gear_ratio, double link_length_m);

}  // namespace quell::hardware
