// End-to-end tests of `quell lqr`, `quell lqe` and `quell lqg`: the double integrator's closed
// form through a matrix file, the output-weighted regulator on the thesis cantilever (40 states,
// ζ = 5e-5, the model Octave's lqr fails on), the LQG controller file and its closed loop, and
// bad input (exit 2, one line naming the failed condition).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_fixture.hpp"
#include "quell/io/model_file.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

// Oracle: the double integrator with Q = I, R = 1: K = [1, √3] (closed form).
TEST_F(CliTest, LqrOfTheDoubleIntegratorFromAMatrixFile) {
  file("di.json", R"({"A": [[0, 1], [0, 0]], "B": [[0], [1]], "Q": [[1, 0], [0, 1]], "R": 1})");
  const CliResult run = quell("lqr di.json --json -o gain.mat");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_NEAR(r["K"][0][0].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(r["K"][0][1].get<double>(), std::sqrt(3.0), 1e-12);
  EXPECT_EQ(r["poles"].size(), 2u);
  EXPECT_LE(r["residual"].get<double>(), 1e-14);
  EXPECT_TRUE(fs::exists(dir_ / "gain.mat"));
}

// Oracle: the closed-loop poles must all be stable and the residual at rounding level on the
// unscaled thesis model (ω up to 5e4 rad/s).
TEST_F(CliTest, OutputWeightedLqrOnTheCantilever) {
  const CliResult run = quell("lqr " + kCantilever + " --q-output 1e7 --r 1 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  ASSERT_EQ(r["poles"].size(), 40u);
  for (const auto& pole : r["poles"]) EXPECT_LT(pole[0].get<double>(), 0.0);
  EXPECT_LE(r["residual"].get<double>(), 1e-12);
}

// Oracle: the controller file has the plant's (40) states and swapped signal names; the closed
// loop the command reports is stable.
TEST_F(CliTest, LqgWritesTheControllerAndChecksTheLoop) {
  const CliResult run =
      quell("lqg " + kCantilever + " --q-output 1e7 --r 1 --qn 1 --rn 1e-10 -o K.mat --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["stable"], true);
  EXPECT_EQ(r["closed_loop_poles"].size(), 80u);
  const StateSpace plant = read_model(kSource + "/examples/cantilever/cantilever.json");
  const StateSpace controller = read_model(dir_ / "K.mat");
  EXPECT_EQ(controller.nx(), 40);
  EXPECT_EQ(controller.input_names(), plant.output_names());
  EXPECT_EQ(controller.output_names(), plant.input_names());
}

// Oracle: the Kalman gain has one column per output and the observer poles are stable.
TEST_F(CliTest, LqeOfTheCantilever) {
  const CliResult run = quell("lqe " + kCantilever + " --qn 1 --rn 1e-10 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["L"].size(), 40u);
  EXPECT_EQ(r["L"][0].size(), 1u);
  for (const auto& pole : r["poles"]) EXPECT_LT(pole[0].get<double>(), 0.0);
}

// Oracle: a rigid mode without input column is not stabilizable; R = 0 is not positive
// definite; a weight list of the wrong length.
TEST_F(CliTest, LqrBadInputSaysWhichConditionFailed) {
  file("rigid.json", R"({"A": [[0, 1], [0, 0]], "B": [[0], [0]], "Q": [[1, 0], [0, 1]], "R": 1})");
  const CliResult rigid = quell("lqr rigid.json");
  EXPECT_EQ(rigid.status, 2);
  EXPECT_THAT(rigid.err, HasSubstr("the mode at lambda = 0+0i (0 rad/s) is not stabilizable"));
  EXPECT_EQ(std::count(rigid.err.begin(), rigid.err.end(), '\n'), 1);
  file("r0.json", R"({"A": [[1]], "B": [[1]], "Q": [[1]], "R": 0})");
  const CliResult r0 = quell("lqr r0.json");
  EXPECT_EQ(r0.status, 2);
  EXPECT_THAT(r0.err, HasSubstr("R must be positive definite"));
  const CliResult length = quell("lqr " + kCantilever + " --q-output 1 2 --r 1");
  EXPECT_EQ(length.status, 2);
  EXPECT_THAT(length.err, HasSubstr("--q-output: expected 1 or 1 values (one per output), got 2"));
  const CliResult missing = quell("lqe " + kCantilever + " --qn 1");
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.err, HasSubstr("--qn and --rn are required"));
}

}  // namespace
}  // namespace quell
