// End-to-end tests of `quell actuator` and `quell sensor` on the thesis's example files: the
// Table 5.1 look-up (hand-computed bilinear value), the inverse command and its feasibility,
// the sensor chain both ways (hand calculation of the Fig. 5.2 network), and bad input
// (exit 2, one line naming file, line and field); `quell design-feasible` on the 2L2JM with its
// ±2 N·m actuator file, its controller checked by `quell loop` (a second run).
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "cli_fixture.hpp"
#include "quell/io/csv.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

const std::string kMotor = "'" + kSource + "/examples/motors/mst342c02.yaml'";
const std::string kSensor = "'" + kSource + "/examples/sensors/bk4370_arduino.yaml'";
// Sums of two-decimal table cells, printed to round-trip: a few ulps.
constexpr double kHandTol = 1e-12;

// Oracle: bilinear by hand in Table 5.1: (5.98 + 5.81 + 5.69 + 5.52)/4 = 5.75 Nm, ×100 at the
// joint.
TEST_F(CliTest, ActuatorLookUpIsTheBilinearTableValue) {
  const CliResult run = quell("actuator " + kMotor + " --speed 2.25 --accel 12.5 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_NEAR(r["motor_torque_nm"].get<double>(), 5.75, kHandTol);
  EXPECT_NEAR(r["joint_torque_nm"].get<double>(), 575.0, 100 * kHandTol);
  EXPECT_TRUE(r["in_table"].get<bool>());
  const auto out =
      nlohmann::json::parse(quell("actuator " + kMotor + " --speed 12 --accel 5 --json").out);
  EXPECT_EQ(out["joint_torque_nm"].get<double>(), 0.0);
  EXPECT_FALSE(out["in_table"].get<bool>());
}

// Oracle: the inverse of the same point: 575 Nm at 2π·2.25/100 rad/s needs 5.75 Nm at
// 2.25 rev/s, available up to 12.5 rev/s²; 800 Nm exceeds the 7 Nm × 100 of Table 5.1.
TEST_F(CliTest, ActuatorCommandAndFeasibility) {
  const double rate = 2 * std::numbers::pi * 2.25 / 100;
  const CliResult run = quell("actuator " + kMotor + " --torque 575 --rate " +
                              fmt::format("{:.17g}", rate) + " --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_TRUE(r["feasible"].get<bool>());
  EXPECT_NEAR(r["motor_speed_rev_s"].get<double>(), 2.25, kHandTol);
  EXPECT_NEAR(r["max_accel_rev_s2"].get<double>(), 12.5, 1e-10);
  const auto no = nlohmann::json::parse(quell("actuator " + kMotor + " --torque 800 --json").out);
  EXPECT_FALSE(no["feasible"].get<bool>());
  EXPECT_THAT(no["reason"].get<std::string>(), HasSubstr("exceeds"));
}

// Oracle: 2 mm → 2 V → 60/121·2 + 300/121 = 420/121 V at the ADC → ⌊420/121·1024/5⌋ = 710
// counts; 710 counts → the middle of its bin, within half a step (9.847 µm) of 2 mm.
TEST_F(CliTest, SensorChainBothWays) {
  const CliResult run = quell("sensor " + kSensor + " --displacement 0.002 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_NEAR(r["amplifier_v"].get<double>(), 2.0, kHandTol);
  EXPECT_NEAR(r["adc_v"].get<double>(), 420.0 / 121.0, kHandTol);
  EXPECT_EQ(r["counts"].get<int>(), 710);
  const auto back = nlohmann::json::parse(quell("sensor " + kSensor + " --counts 710 --json").out);
  const double step = back["quantization_step_m"].get<double>();
  EXPECT_NEAR(step, 5.0 / 1024 / (60.0 / 121) / 1000, 1e-18);
  EXPECT_LE(std::abs(back["displacement_m"].get<double>() - 0.002), step / 2);
}

// Oracle: the contract: exit 2 and one line naming file, line and field.
TEST_F(CliTest, HardwareBadInputExitsTwoNamingFileLineAndField) {
  file("motor.yaml", "name: m\ngear_ratio: -100\nholding_torque_nm: 1\n");
  const CliResult bad_gear = quell("actuator motor.yaml --speed 1 --accel 5");
  EXPECT_EQ(bad_gear.status, 2);
  EXPECT_THAT(bad_gear.err, HasSubstr("motor.yaml:2:13: gear_ratio: must be > 0, found -100"));
  EXPECT_EQ(std::count(bad_gear.err.begin(), bad_gear.err.end(), '\n'), 1);
  file("axis.yaml",
       "name: m\ngear_ratio: 1\nholding_torque_nm: 1\ndynamic_torque:\n"
       "  speed_rev_s: [1, 3, 2]\n  accel_rev_s2: [1, 2]\n  torque_nm: [[1, 1], [1, 1], [1, 1]]\n");
  const CliResult bad_axis = quell("actuator axis.yaml --speed 1 --accel 1");
  EXPECT_EQ(bad_axis.status, 2);
  EXPECT_THAT(bad_axis.err, HasSubstr("axis.yaml:5:"));
  EXPECT_THAT(bad_axis.err, HasSubstr("dynamic_torque.speed_rev_s[2]: the axis must increase"));
  EXPECT_EQ(quell("sensor " + kSensor + " --counts 1024").status, 2);
  EXPECT_EQ(quell("sensor " + kSensor + " --counts 1 --displacement 0").status, 2);
  EXPECT_EQ(quell("actuator " + kMotor + " --speed 1").status, 2);
}

const std::string kTwoLinkModes = "'" + kSource + "/examples/two_link/twolink_modes.csv'";
const std::string kTwoLinkActuators = "'" + kSource + "/examples/two_link/actuators.yaml'";

// Oracle: the actuator-aware design's own verification (every actuator inside ±2 N·m) and the
// same controller file run again by `quell loop` with the same hardware: the same tip RMS.
TEST_F(CliTest, DesignFeasibleKeepsTheTwoLinkInsideTwoNewtonMetres) {
  // The 2L2JM plant by `quell ss` and class-D terrain at 20 km/h (`quell excite`) as the force
  // on link 1 at L/6, m₁·a_b with m₁ = 0.785 kg (docs/hardware.md), 2 s at Ts = 0.5 ms.
  ASSERT_EQ(quell("ss " + kTwoLinkModes +
                  " --inputs tau1=hinge_rot d=L6_disp:disturbance tau2=middle_rot --outputs "
                  "tip=tip_disp -o plant.json")
                .status,
            0);
  ASSERT_EQ(quell("excite iso8608 --class D --speed 5.5556 --nmin 0.3 --fs 2000 --duration 2 "
                  "--derivatives --seed 2026 --name zb -o terrain.csv")
                .status,
            0);
  const TimeSeries terrain = read_csv(dir_ / "terrain.csv");
  write_csv(dir_ / "force.csv",
            TimeSeries(terrain.t(), 0.785 * terrain.values().col(terrain.channel("zb_acc")),
                       std::vector<std::string>{"d"}));
  const std::string hardware = " --actuators " + kTwoLinkActuators + " --sensor " + kSensor +
                               " --delay 5e-4 --disturbance force.csv";
  const CliResult run = quell(
      "design-feasible plant.json --ts 5e-4 --measured tip --reduce 8 "
      "--disturbance-scale 10 --ws 250 --wn 1e-5,400,1 --effort 300,1e4,2 "
      "--rho-max 10 -o K.json --report verification --json" +
      hardware);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  ASSERT_EQ(r["found"], true);
  EXPECT_EQ(r["torque_limits"]["tau1"], 2.0);
  EXPECT_EQ(r["delay_samples"], 1);
  for (const auto& a : r["verification"]["actuators"]) {
    EXPECT_EQ(a["feasible"], true);
    EXPECT_LE(a["peak_applied"].get<double>(), 2.0);
  }
  EXPECT_TRUE(fs::exists(dir_ / "verification" / "saturation.csv"));
  const CliResult again = quell("loop plant.json K.json --performance tip --json" + hardware);
  ASSERT_EQ(again.status, 0) << again.err;
  const auto loop = nlohmann::json::parse(again.out);
  EXPECT_DOUBLE_EQ(loop["rms"]["tip"].get<double>(), r["verification"]["rms"]["tip"].get<double>());
  // A control without an actuator has no torque limit to weigh.
  const CliResult unactuated = quell(
      "design-feasible plant.json --ts 5e-4 --measured tip --reduce 8 --controls tau1 tau2 "
      "--actuators one.yaml --disturbance force.csv");
  EXPECT_EQ(unactuated.status, 2);
  file("one.yaml", "actuators:\n  - {control: tau1, limit: 2}\n");
  EXPECT_THAT(quell("design-feasible plant.json --ts 5e-4 --measured tip --reduce 8 --controls "
                    "tau1 tau2 --actuators one.yaml --disturbance force.csv")
                  .err,
              HasSubstr("control 'tau2' has no actuator"));
}

}  // namespace
}  // namespace quell
