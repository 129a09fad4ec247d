// Tests of the stepper-motor model on the thesis's MST342C02 file: Table 5.1 at its grid
// points (published values) and between them (hand-computed bilinear values), the documented
// policy outside the table, Table 5.2's torque per ampere (published row), the gear and tip
// kinematics of eqs. 5-2/5-3 (the thesis's worked example), the inverse "library" and the
// joint-side envelope.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"
#include "quell/hardware/actuator_command.hpp"
#include "quell/hardware/motor_file.hpp"
#include "quell/hardware/torque_envelope.hpp"

namespace quell::hardware {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Hand-computed values of sums of two-decimal cells: a few ulps of 10.
constexpr double kHandTol = 1e-12;

const StepperMotor& motor() {
  static const StepperMotor m =
      read_stepper_motor(std::string(QUELL_SOURCE_DIR) + "/examples/motors/mst342c02.yaml");
  return m;
}

// Oracle: published values, thesis Table 5.1 (corners and inner cells read off the thesis).
TEST(StepperMotor, GridPointsReproduceTable51Exactly) {
  EXPECT_EQ(max_torque(motor(), 0.5, 5).motor_torque_nm, 7.00);
  EXPECT_EQ(max_torque(motor(), 0.5, 35).motor_torque_nm, 6.00);
  EXPECT_EQ(max_torque(motor(), 10.0, 5).motor_torque_nm, 2.00);
  EXPECT_EQ(max_torque(motor(), 10.0, 35).motor_torque_nm, 1.00);
  EXPECT_EQ(max_torque(motor(), 3.0, 10).motor_torque_nm, 5.40);
  EXPECT_EQ(max_torque(motor(), 7.0, 15).motor_torque_nm, 2.92);
  // Every cell, exactly (the interpolation weights are 0 and 1 there), in the table.
  const TorqueTable& t = motor().dynamic;
  for (Eigen::Index i = 0; i < t.speed_rev_s.size(); ++i)
    for (Eigen::Index j = 0; j < t.accel_rev_s2.size(); ++j) {
      const TorqueLookup q = max_torque(motor(), t.speed_rev_s[i], t.accel_rev_s2[j]);
      EXPECT_EQ(q.motor_torque_nm, t.torque_nm(i, j)) << i << ", " << j;
      EXPECT_EQ(q.joint_torque_nm, 100.0 * t.torque_nm(i, j));
      EXPECT_TRUE(q.in_table);
    }
}

// Oracle: the transcription against the table's own structure: along every row the torque
// falls by 1/6 Nm per 5 rev/s², so some x has round(x − j/6, 2) = cell j for all j (the
// intervals [cell_j − 0.005 + j/6, cell_j + 0.005 + j/6] intersect). A mistyped cell breaks it.
TEST(StepperMotor, Table51RowsFollowTheirLinearPattern) {
  constexpr double kHalfCent = 0.005 + 1e-12;
  const Eigen::MatrixXd& T = motor().dynamic.torque_nm;
  for (Eigen::Index i = 0; i < T.rows(); ++i) {
    double low = -1e9, high = 1e9;
    for (Eigen::Index j = 0; j < T.cols(); ++j) {
      low = std::max(low, T(i, j) + double(j) / 6.0 - kHalfCent);
      high = std::min(high, T(i, j) + double(j) / 6.0 + kHalfCent);
    }
    EXPECT_LE(low, high) << "row " << i;
  }
}

// Oracle: bilinear values by hand from Table 5.1's cells:
// (2.25, 12.5): the mean of 5.98, 5.81, 5.69, 5.52 = 23.00/4 = 5.75;
// (6.2, 5): 0.6·4.00 + 0.4·3.50 = 3.80;  (1.0, 7): 0.6·6.71 + 0.4·6.55 = 6.646.
TEST(StepperMotor, BilinearBetweenGridPoints) {
  EXPECT_NEAR(max_torque(motor(), 2.25, 12.5).motor_torque_nm, 5.75, kHandTol);
  EXPECT_NEAR(max_torque(motor(), 2.25, 12.5).joint_torque_nm, 575.0, 100 * kHandTol);
  EXPECT_NEAR(max_torque(motor(), 6.2, 5.0).motor_torque_nm, 3.80, kHandTol);
  EXPECT_NEAR(max_torque(motor(), 1.0, 7.0).motor_torque_nm, 6.646, kHandTol);
  // Signs are ignored (decelerating, reversing).
  EXPECT_NEAR(max_torque(motor(), -2.25, -12.5).motor_torque_nm, 5.75, kHandTol);
  EXPECT_TRUE(max_torque(motor(), -2.25, -12.5).in_table);
}

// Oracle: the documented policy (stepper_motor.hpp): below the axes clamp to the edge, above the
// acceleration axis clamp, above the speed axis 0 Nm; all flagged.
TEST(StepperMotor, OutsideTheTableFollowsTheDocumentedPolicy) {
  const TorqueLookup slow = max_torque(motor(), 0.2, 20.0);
  EXPECT_EQ(slow.motor_torque_nm, 6.50);
  EXPECT_FALSE(slow.in_table);
  EXPECT_FALSE(slow.beyond_speed_range);
  EXPECT_EQ(max_torque(motor(), 0.0, 0.0).motor_torque_nm, 7.00);
  EXPECT_FALSE(max_torque(motor(), 0.0, 0.0).in_table);
  const TorqueLookup hard = max_torque(motor(), 4.0, 50.0);
  EXPECT_EQ(hard.motor_torque_nm, 4.00);
  EXPECT_FALSE(hard.in_table);
  const TorqueLookup fast = max_torque(motor(), 10.5, 5.0);
  EXPECT_EQ(fast.motor_torque_nm, 0.0);
  EXPECT_EQ(fast.joint_torque_nm, 0.0);
  EXPECT_FALSE(fast.in_table);
  EXPECT_TRUE(fast.beyond_speed_range);
  EXPECT_THROW((void)max_torque(motor(), std::nan(""), 5.0), InvalidArgument);
}

// Oracle: the published torque/current row of Table 5.2 (rounded to 0.1 there) against
// max torque / current; and a hand-interpolated point (0.75 rev/s: 8.0 Nm / 2.85 A).
TEST(StepperMotor, StallRatingMatchesTable52) {
  const double printed[] = {3.2, 2.5, 2.1, 1.7, 1.5, 1.4, 1.3, 1.2, 1.2, 1.0,
                            1.0, 0.9, 0.8, 0.8, 0.7, 0.7, 0.7, 0.6, 0.6, 0.6};
  for (int i = 0; i < 20; ++i) {
    const double speed = 0.5 * (i + 1);
    // 0.05 + rounding: the printed row is rounded to 0.1 (6.0 rev/s: 0.95 printed as 0.9).
    EXPECT_NEAR(stall_rating(motor(), speed).torque_per_ampere, printed[i], 0.05 + 1e-12)
        << speed << " rev/s";
  }
  const StallRating r = stall_rating(motor(), 0.75);
  EXPECT_NEAR(r.max_torque_nm, 8.0, kHandTol);
  EXPECT_NEAR(r.current_a, 2.85, kHandTol);
  EXPECT_NEAR(r.torque_per_ampere, 8.0 / 2.85, kHandTol);
  EXPECT_TRUE(r.in_table);
  EXPECT_FALSE(stall_rating(motor(), 12.0).in_table);
}

// Oracle: thesis §5.2: the 9 Nm holding torque through the 100:1 gear holds the 900 Nm of the
// extended 70 kg arm; eqs. 5-2/5-3 with N = 100 and L = 3 m: a 1 m/s tip needs the motor at
// 100/3 rad/s ("33 rad/s or around 300 RPM": 318.3 RPM).
TEST(StepperMotor, GearAndTipSpeedFollowTheThesis) {
  EXPECT_EQ(motor().gear_ratio * motor().holding_torque_nm, 900.0);
  const double speed = motor_speed_for_tip_speed(1.0, 100.0, 3.0);
  EXPECT_NEAR(speed * kTwoPi, 100.0 / 3.0, kHandTol);
  EXPECT_NEAR(speed * 60.0, 318.3, 0.05);
  EXPECT_NEAR(tip_speed(speed, 100.0, 3.0), 1.0, kHandTol);
  EXPECT_THROW((void)tip_speed(1.0, -100.0, 3.0), InvalidArgument);
  EXPECT_THROW((void)tip_speed(1.0, 100.0, 0.0), InvalidArgument);
}

// Oracle: the inverse of the hand-computed bilinear point: at 2.25 rev/s the row is the mean
// of rows 2.0 and 2.5 (6.00, 5.835, 5.665, ...), so 5.75 Nm is available up to
// 10 + 5·(5.835 − 5.75)/0.17 = 12.5 rev/s²; the current is 5.75/(8.0/4.95) A (Table 5.2).
TEST(ActuatorCommand, InvertsTheTableAtTheJoint) {
  const double rate = kTwoPi * 2.25 / 100.0;  // rad/s at the joint
  const ActuatorCommand c = actuator_command(motor(), -575.0, rate);
  EXPECT_TRUE(c.feasible) << c.reason;
  EXPECT_NEAR(c.motor_torque_nm, 5.75, kHandTol);
  EXPECT_NEAR(c.motor_speed_rev_s, 2.25, kHandTol);
  EXPECT_NEAR(c.max_accel_rev_s2, 12.5, 1e-10);
  EXPECT_NEAR(c.available_torque_nm, 6.00, kHandTol);
  EXPECT_NEAR(c.current_a, 5.75 * 4.95 / 8.0, kHandTol);
  EXPECT_EQ(c.reason, "");
  // A small torque is available at every tabulated acceleration.
  EXPECT_EQ(actuator_command(motor(), 100.0, rate).max_accel_rev_s2, 35.0);
}

// Oracle: the limits of Table 5.1 through the gear: 7.00 Nm · 100 at standstill, no data above
// 10 rev/s; the thesis's H∞ controller asked ~5·10⁵ Nm (issue 7).
TEST(ActuatorCommand, ReportsInfeasibleRequests) {
  const ActuatorCommand too_much = actuator_command(motor(), 800.0, 0.0);
  EXPECT_FALSE(too_much.feasible);
  EXPECT_EQ(too_much.max_accel_rev_s2, 0.0);
  EXPECT_NE(too_much.reason.find("exceeds the 7 Nm available"), std::string::npos)
      << too_much.reason;
  EXPECT_TRUE(actuator_command(motor(), 700.0, 0.0).feasible);
  EXPECT_FALSE(actuator_command(motor(), 5e5, 0.0).feasible);
  const ActuatorCommand too_fast = actuator_command(motor(), 10.0, kTwoPi * 12.0 / 100.0);
  EXPECT_FALSE(too_fast.feasible);
  EXPECT_NE(too_fast.reason.find("above the table's 10 rev/s"), std::string::npos)
      << too_fast.reason;
  EXPECT_THROW((void)actuator_command(motor(), std::nan(""), 0.0), InvalidArgument);
}

// Oracle: the envelope is max_torque through the gear (motor speed = N·ω/2π), the hand value
// 575 Nm at (2.25 rev/s, 12.5 rev/s²); the rate limit 2π·10/100 rad/s.
TEST(TorqueEnvelope, SaturatesAtTheGearedTableTorque) {
  const TorqueEnvelope envelope(motor());
  const double w = kTwoPi * 2.25 / 100.0, a = kTwoPi * 12.5 / 100.0;
  EXPECT_NEAR(envelope.max_joint_torque(w, a), 575.0, 1e-10);
  EXPECT_NEAR(envelope.saturate(1000.0, w, a), 575.0, 1e-10);
  EXPECT_NEAR(envelope.saturate(-1000.0, -w, a), -575.0, 1e-10);
  EXPECT_EQ(envelope.saturate(100.0, w, a), 100.0);
  EXPECT_NEAR(envelope.max_joint_rate(), kTwoPi * 0.1, kHandTol);
  EXPECT_NEAR(envelope.limit_rate(-1.0), -kTwoPi * 0.1, kHandTol);
  EXPECT_EQ(envelope.limit_rate(0.1), 0.1);
  EXPECT_EQ(envelope.max_joint_torque(1.0, 0.0), 0.0);  // above the rate limit
  EXPECT_THROW((void)envelope.saturate(std::nan(""), w, a), InvalidArgument);
}

}  // namespace
}  // namespace quell::hardware
