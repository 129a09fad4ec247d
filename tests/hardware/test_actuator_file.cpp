// Tests of the actuator-set file (actuator_file.hpp) on the shipped examples and on bad input:
// every message names the file, line, column and field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "quell/base/error.hpp"
#include "quell/hardware/actuator_file.hpp"
#include "thrown_message.hpp"

namespace quell::hardware {
namespace {

using ::testing::HasSubstr;
using testing::thrown_message;

const std::string kExamples = std::string(QUELL_SOURCE_DIR) + "/examples";

// Oracle: the files themselves (two ideal ±2 N·m; two MST342C02 with their rate outputs, the
// motor's 100:1 gear read through the relative path).
TEST(ActuatorFile, ReadsTheExamples) {
  const std::vector<ActuatorSpec> two = read_actuators(kExamples + "/two_link/actuators.yaml");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].control, "tau2");
  EXPECT_EQ(two[1].limit, 2.0);
  EXPECT_FALSE(two[1].motor);
  const std::vector<ActuatorSpec> five = read_actuators(kExamples + "/five_dof/actuators.yaml");
  ASSERT_EQ(five.size(), 2u);
  ASSERT_TRUE(five[0].motor);
  EXPECT_EQ(five[0].motor->motor().gear_ratio, 100.0);
  EXPECT_EQ(five[0].rate_output, "m2_rate");
  EXPECT_EQ(five[1].accel_output, "m3_acc");
  EXPECT_EQ(five[1].slew_limit, kUnlimited);
}

std::string actuator_error(const std::string& text) {
  return thrown_message<FileError>([&] { parse_actuators(text, "a.yaml", kExamples + "/motors"); });
}

TEST(ActuatorFile, BadInputNamesFileLineAndField) {
  EXPECT_THAT(actuator_error("actuators:\n  - {control: u, limit: 1, motor: mst342c02.yaml}\n"),
              HasSubstr("a.yaml:2:5: actuators[0]: expected exactly one of 'limit'"));
  EXPECT_THAT(actuator_error("actuators:\n  - {control: u}\n"),
              HasSubstr("expected exactly one of 'limit'"));
  EXPECT_THAT(actuator_error("actuators:\n  - {control: u, limit: -2}\n"),
              HasSubstr("a.yaml:2:25: actuators[0].limit: must be > 0, found -2"));
  EXPECT_THAT(actuator_error("actuators:\n  - {control: u, motor: mst342c02.yaml}\n"),
              HasSubstr("a.yaml:2:5: actuators[0]: missing key 'rate_output'"));
  EXPECT_THAT(actuator_error("actuators:\n  - {control: u, limit: 1, rate_output: r}\n"),
              HasSubstr("actuators[0].rate_output: only a motor reads the joint's motion"));
  EXPECT_THAT(
      actuator_error("actuators:\n  - {control: u, limit: 1}\n  - {control: u, limit: 2}\n"),
      HasSubstr("a.yaml:3:5: actuators[1].control: control 'u' has an actuator already"));
  EXPECT_THAT(actuator_error("actuators:\n  - {control: u, limits: 1}\n"),
              HasSubstr("actuators[0].limits"));
  EXPECT_THAT(actuator_error("actuators:\n  - {control: u, motor: nowhere.yaml, rate_output: r}\n"),
              HasSubstr("actuators[0].motor: "));
  EXPECT_THAT(actuator_error("actuators: []\n"), HasSubstr("actuators: expected a list"));
}

}  // namespace
}  // namespace quell::hardware
