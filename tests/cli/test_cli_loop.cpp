// End-to-end tests of `quell loop`: a first-order loop against its closed form, the LQG loop of
// the thesis cantilever (controller file from `quell lqg`, signals found by name), the
// sampled-data loop with an actuator file against a hand simulation, and bad input (exit 2, one
// line naming what does not fit: sizes, names, a delay that is not a whole number of samples,
// an unknown control in the actuator file, a negative gear ratio in its motor file).
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_fixture.hpp"
#include "quell/io/csv.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

constexpr double kClosedForm = 1e-9;  // AB13DD tolerance 1e-10 on a 1-state loop

// x' = −x + d + u, y = x, and the controller u = −3 y.
const char* kPlant = R"({"A": [[-1]], "B": [[1, 1]], "C": [[1]], "D": [[0, 0]], "Ts": 0,
  "InputName": ["d", "u"], "OutputName": ["y"]})";
const char* kGain = R"({"A": [], "B": [], "C": [], "D": [[-3]], "Ts": 0,
  "InputName": ["y"], "OutputName": ["u"]})";

std::string unit_step(int samples, double dt) {
  std::string csv = "t,d\n";
  for (int k = 0; k < samples; ++k) csv += std::to_string(k * dt) + ",1\n";
  return csv;
}

// Oracle (closed form): d → y is 1/(s + 4), d → u is −3/(s + 4): H∞ −12.04 and −2.50 dB, the
// pole −4; the step response settles at 1/4 and −3/4 (peaks after 5 s).
TEST_F(CliTest, LoopOfAFirstOrderPlantMatchesTheClosedForm) {
  file("plant.json", kPlant);
  file("K.json", kGain);
  file("d.csv", unit_step(5001, 1e-3));
  const CliResult run = quell("loop plant.json K.json --disturbance d.csv --json -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["stable"], true);
  EXPECT_NEAR(r["worst_pole"][0].get<double>(), -4.0, kClosedForm);
  EXPECT_NEAR(r["hinf_db"]["y"].get<double>(), 20 * std::log10(0.25), kClosedForm);
  EXPECT_NEAR(r["hinf_db"]["u"].get<double>(), 20 * std::log10(0.75), kClosedForm);
  EXPECT_NEAR(r["peak_output"]["y"].get<double>(), 0.25, 1e-8);
  EXPECT_NEAR(r["peak_effort"]["u"].get<double>(), 0.75, 1e-8);
  const TimeSeries response = read_csv(dir_ / "out" / "response.csv");
  EXPECT_EQ(response.names(), (std::vector<std::string>{"y", "u"}));
  EXPECT_EQ(response.samples(), 5001);
}

// Oracle: the LQG controller that `quell lqg` reports as stabilizing is found stable by
// `quell loop` too (a second computation of the same loop: 80 poles, 40 + 40 states), and the
// tip's H∞ norm falls from the open loop's (a zero controller: +20.2 dB, the ζ = 5e-5
// resonances) to −59.5 dB (measured), i.e. by more than 70 dB.
TEST_F(CliTest, LoopOfTheCantileverLqgController) {
  ASSERT_EQ(quell("lqg " + kCantilever + " --q-output 1e7 --r 1 --qn 1 --rn 1e-10 -o K.mat").status,
            0);
  file("zero.json", R"({"A": [], "B": [], "C": [], "D": [[0]], "Ts": 0,
    "InputName": ["tip_disp"], "OutputName": ["moment_L6"]})");
  file("d.csv", unit_step(2001, 5e-4));
  const std::string args = " --disturbance d.csv --disturbances moment_L6 --json";
  const CliResult closed = quell("loop " + kCantilever + " K.mat" + args);
  const CliResult open = quell("loop " + kCantilever + " zero.json" + args);
  ASSERT_EQ(closed.status, 0) << closed.err;
  ASSERT_EQ(open.status, 0) << open.err;
  const auto r = nlohmann::json::parse(closed.out);
  const auto r0 = nlohmann::json::parse(open.out);
  EXPECT_EQ(r["stable"], true);
  EXPECT_EQ(r["poles"].size(), 80u);
  EXPECT_LT(r["worst_pole_margin"].get<double>(), 0.0);
  EXPECT_LT(r["hinf_db"]["tip_disp"].get<double>(), r0["hinf_db"]["tip_disp"].get<double>() - 70.0);
  EXPECT_LT(r["peak_output"]["tip_disp"].get<double>(),
            r0["peak_output"]["tip_disp"].get<double>());
  EXPECT_EQ(r0["peak_effort"]["moment_L6"].get<double>(), 0.0);
}

TEST_F(CliTest, LoopRejectsBadInput) {
  file("plant.json", kPlant);
  file("K.json", kGain);
  file("two.csv", "t,a,b\n0,1,1\n0.1,1,1\n");
  CliResult run = quell("loop plant.json K.json --disturbance two.csv");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("expected 1 disturbance columns"));
  file("d.csv", unit_step(3, 0.1));
  run = quell("loop plant.json K.json --disturbance d.csv --control-inputs torque");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("torque"));
  run = quell(
      "loop plant.json K.json --disturbance d.csv --disturbances d --measured y --control-inputs d "
      "u");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("control inputs given"));
}

// x' = −2x + u + d, y = x; the discrete controller u = −5 y at Ts = 0.01 s; an ideal ±0.3.
const char* kSampledPlant = R"({"A": [[-2]], "B": [[1, 1]], "C": [[1]], "D": [[0, 0]], "Ts": 0,
  "InputName": ["u", "d"], "OutputName": ["x"]})";
const char* kSampledGain = R"({"A": [], "B": [], "C": [], "D": [[-5]], "Ts": 0.01,
  "InputName": ["x"], "OutputName": ["u"]})";
const char* kIdealActuator = "actuators:\n  - {control: u, limit: 0.3}\n";
// The hand simulation and the CSV both carry 17 digits: rounding only.
constexpr double kSampledHandTol = 1e-12;

// d = +1 for 150 samples, then −1 (Ts = 0.01 s).
std::string sampled_square_step() {
  std::string csv = "t,d\n";
  for (int k = 0; k < 300; ++k) csv += fmt::format("{:.17g},{}\n", 0.01 * k, k < 150 ? 1 : -1);
  return csv;
}

// Oracle: a hand simulation of x[k+1] = Φx + Γ(u + d), Φ = e^{−2Ts}, Γ = (1 − Φ)/2, with
// u = clamp(−5x, ±0.3); its saturated stretches are the rows of saturation.csv.
TEST_F(CliTest, SampledLoopWithAnActuatorFileMatchesAHandSimulation) {
  file("plant.json", kSampledPlant);
  file("K.json", kSampledGain);
  file("actuators.yaml", kIdealActuator);
  file("d.csv", sampled_square_step());
  const CliResult run =
      quell("loop plant.json K.json --disturbance d.csv --actuators actuators.yaml -o out --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  const TimeSeries response = read_csv(dir_ / "out" / "response.csv");
  ASSERT_EQ(response.names(), (std::vector<std::string>{"x", "requested_u", "applied_u"}));
  const double Phi = std::exp(-0.02), Gamma = (1.0 - Phi) / 2.0;
  double x = 0.0;
  int saturated = 0, intervals = 0;
  bool before = false;
  for (Eigen::Index k = 0; k < 300; ++k) {
    const double request = -5.0 * x, u = std::clamp(request, -0.3, 0.3);
    EXPECT_NEAR(response.values()(k, 0), x, kSampledHandTol);
    EXPECT_NEAR(response.values()(k, 2), u, kSampledHandTol);
    saturated += u != request;
    intervals += u != request && !before;
    before = u != request;
    x = Phi * x + Gamma * (u + (k < 150 ? 1.0 : -1.0));
  }
  const auto& a = r["actuators"][0];
  EXPECT_EQ(a["control"], "u");
  EXPECT_EQ(a["feasible"], false);
  EXPECT_NEAR(a["saturated_fraction"].get<double>(), saturated / 300.0, kSampledHandTol);
  EXPECT_EQ(a["saturation"].size(), std::size_t(intervals));
  std::ifstream rows(dir_ / "out" / "saturation.csv");
  const auto lines = std::count(std::istreambuf_iterator<char>(rows), {}, '\n');
  EXPECT_EQ(lines, intervals + 1);  // the header
  EXPECT_TRUE(fs::exists(dir_ / "out" / "report.json"));
  EXPECT_EQ(r["delay_samples"], 0);
}

TEST_F(CliTest, SampledLoopBadInputNamesTheFileAndTheField) {
  file("plant.json", kSampledPlant);
  file("K.json", kSampledGain);
  file("d.csv", sampled_square_step());
  CliResult run = quell("loop plant.json K.json --disturbance d.csv --delay 0.025");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("--delay 0.025"));
  EXPECT_THAT(run.err, HasSubstr("use 0.02 or 0.03 s"));
  EXPECT_EQ(quell("loop plant.json K.json --disturbance d.csv --delay 0.025 --delay-rounding up "
                  "--json")
                .status,
            0);
  file("unknown.yaml", "actuators:\n  - {control: tau9, limit: 1}\n");
  run = quell("loop plant.json K.json --disturbance d.csv --actuators unknown.yaml");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("unknown.yaml: actuators[0].control: 'tau9' is not one of the "
                                 "loop's control inputs (u)"));
  std::ifstream motor(kSource + "/examples/motors/mst342c02.yaml");
  std::string text(std::istreambuf_iterator<char>(motor), {});
  text.replace(text.find("gear_ratio: 100"), 15, "gear_ratio: -100");
  file("negative.yaml", text);
  file("geared.yaml", "actuators:\n  - {control: u, motor: negative.yaml, rate_output: x}\n");
  run = quell("loop plant.json K.json --disturbance d.csv --actuators geared.yaml");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("geared.yaml:2:"));
  EXPECT_THAT(run.err, HasSubstr("actuators[0].motor: "));
  EXPECT_THAT(run.err, HasSubstr("gear_ratio: must be > 0, found -100"));
  file("both.yaml", "actuators:\n  - {control: u, limit: 1, motor: negative.yaml}\n");
  run = quell("loop plant.json K.json --disturbance d.csv --actuators both.yaml");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("expected exactly one of 'limit'"));
  file("Kc.json", kGain);
  run = quell(
      "loop plant.json Kc.json --disturbance d.csv --sensor x.yaml --measured x "
      "--control-inputs u");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("give --ts"));
}

}  // namespace
}  // namespace quell
