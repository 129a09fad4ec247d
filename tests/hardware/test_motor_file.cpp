// Tests of the motor file reader: a small valid file, and each kind of bad input (missing cell,
// empty cell, short row, non-monotonic axis, negative gear ratio, unknown field, bad YAML) must
// throw a FileError whose message names the file, the line and the field — the contract of
// motor_file.hpp, checked against the line numbers of the texts below.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "quell/base/error.hpp"
#include "quell/hardware/motor_file.hpp"

namespace quell::hardware {
namespace {

using ::testing::HasSubstr;

// Line numbers matter: the messages are checked for them.
const std::string kValid = R"(name: tiny
gear_ratio: 10
holding_torque_nm: 2
dynamic_torque:
  speed_rev_s: [1, 2]
  accel_rev_s2: [5, 10, 15]
  torque_nm:
    - [3.0, 2.5, 2.0]
    - [2.0, 1.5, 1.0]
stall_torque:
  speed_rev_s: [1, 2]
  max_torque_nm: [3.5, 2.5]
  current_a: [2.0, 2.5]
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The FileError message for `text`, or "" if it parsed.
std::string error_of(const std::string& text) {
  try {
    (void)parse_stepper_motor(text, "motor.yaml");
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

// Oracle: the values written in kValid.
TEST(MotorFile, ReadsAValidFile) {
  const StepperMotor m = parse_stepper_motor(kValid, "motor.yaml");
  EXPECT_EQ(m.name, "tiny");
  EXPECT_EQ(m.gear_ratio, 10.0);
  EXPECT_EQ(m.holding_torque_nm, 2.0);
  EXPECT_EQ(m.dynamic.torque_nm(1, 2), 1.0);
  EXPECT_EQ(m.stall.current_a[1], 2.5);
  EXPECT_EQ(max_torque(m, 1.5, 7.5).joint_torque_nm, 10.0 * (3.0 + 2.5 + 2.0 + 1.5) / 4.0);
}

TEST(MotorFile, ShortRowNamesTheRowAndLine) {
  const std::string e = error_of(replaced(kValid, "[2.0, 1.5, 1.0]", "[2.0, 1.5]"));
  EXPECT_THAT(e, HasSubstr("motor.yaml:9:"));
  EXPECT_THAT(e, HasSubstr("dynamic_torque.torque_nm[1] (speed 2 rev/s)"));
  EXPECT_THAT(e, HasSubstr("expected 3 cells (one per acceleration), found 2"));
}

TEST(MotorFile, EmptyCellNamesTheCell) {
  const std::string e = error_of(replaced(kValid, "[3.0, 2.5, 2.0]", "[3.0, ~, 2.0]"));
  EXPECT_THAT(e, HasSubstr("motor.yaml:8:"));
  EXPECT_THAT(e, HasSubstr("dynamic_torque.torque_nm[0] (speed 1 rev/s)[1]"));
  EXPECT_THAT(e, HasSubstr("missing value"));
}

TEST(MotorFile, MissingRowIsReported) {
  const std::string e = error_of(replaced(kValid, "    - [2.0, 1.5, 1.0]\n", ""));
  EXPECT_THAT(e, HasSubstr("dynamic_torque.torque_nm: expected 2 rows (one per speed), found 1"));
}

TEST(MotorFile, NonMonotonicAxisNamesTheEntry) {
  const std::string e =
      error_of(replaced(kValid, "accel_rev_s2: [5, 10, 15]", "accel_rev_s2: [5, 15, 10]"));
  EXPECT_THAT(e, HasSubstr("motor.yaml:6:"));
  EXPECT_THAT(e, HasSubstr("dynamic_torque.accel_rev_s2[2]: the axis must increase"));
}

TEST(MotorFile, NegativeGearRatioIsRejected) {
  const std::string e = error_of(replaced(kValid, "gear_ratio: 10", "gear_ratio: -10"));
  EXPECT_THAT(e, HasSubstr("motor.yaml:2:"));
  EXPECT_THAT(e, HasSubstr("gear_ratio: must be > 0, found -10"));
}

TEST(MotorFile, UnknownFieldIsRejected) {
  const std::string e = error_of(replaced(kValid, "holding_torque_nm: 2", "holding_torque: 2"));
  EXPECT_THAT(e, HasSubstr("motor.yaml:3:"));
  EXPECT_THAT(e, HasSubstr("holding_torque: unknown key"));
  const std::string nested = error_of(replaced(kValid, "  current_a:", "  amps:"));
  EXPECT_THAT(nested, HasSubstr("stall_torque.amps: unknown key"));
}

TEST(MotorFile, NonNumericAndNegativeCellsAreRejected) {
  EXPECT_THAT(error_of(replaced(kValid, "[3.5, 2.5]", "[3.5, lots]")),
              HasSubstr("stall_torque.max_torque_nm[1]: expected a finite number, found 'lots'"));
  EXPECT_THAT(error_of(replaced(kValid, "[2.0, 2.5]\n", "[2.0, 0]\n")),
              HasSubstr("stall_torque.current_a[1]: must be > 0"));
  EXPECT_THAT(error_of(replaced(kValid, "[3.0, 2.5, 2.0]", "[3.0, -2.5, 2.0]")),
              HasSubstr("must be >= 0, found -2.5"));
}

TEST(MotorFile, BadYamlAndMissingFileAreFileErrors) {
  EXPECT_THAT(error_of("name: [unclosed\n"), HasSubstr("motor.yaml:"));
  EXPECT_THAT(error_of(replaced(kValid, "name: tiny\n", "")), HasSubstr("missing key 'name'"));
  EXPECT_THROW((void)read_stepper_motor("/nonexistent/motor.yaml"), FileError);
}

}  // namespace
}  // namespace quell::hardware
