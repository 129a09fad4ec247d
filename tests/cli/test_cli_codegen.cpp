// End-to-end tests of `quell codegen` and `quell hil` (issue 8) on a one-mode plant with a
// damping controller: the files and the JSON report, the host-in-the-loop match, the Teensy
// target, and the bad input of the issue (exit 2: Nyquist with the maximum Ts, a non-finite
// matrix; a warning for an unstable controller without anti-windup).
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_fixture.hpp"
#include "hardware_loop_inputs.hpp"
#include "quell/io/matrix_file.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

const std::string kCodegenSource = QUELL_SOURCE_DIR;

constexpr double kCodegenTs = 1e-3;  // s

// Oracle: the report's own invariants: the files exist, the step's multiply-adds are at most the
// dense count n² + n(p+m) + pm = 1 + 2 + 1 for n = p = m = 1, flops = 2·multiply-adds + n, and
// the float32 bound is positive and small.
TEST_F(CliTest, CodegenWritesTheFilesAndReportsTheCost) {
  file("K.json", testing::kDampingController);
  const CliResult run = quell("codegen K.json --ts 0.001 --target c99 --prefix damp -o gen --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  ASSERT_EQ(r["files"].size(), 2u);
  for (const auto& f : r["files"]) EXPECT_TRUE(fs::exists(dir_ / f.get<std::string>())) << f;
  EXPECT_EQ(r["multiply_adds_needed"].get<int>(), 1 + 2 + 1);
  EXPECT_LE(r["multiply_adds_per_step"].get<int>(), r["multiply_adds_needed"].get<int>());
  EXPECT_EQ(r["flops_per_step"].get<int>(), 2 * r["multiply_adds_per_step"].get<int>() + 1);
  EXPECT_GT(r["float32_error_bound"].get<double>(), 0.0);
  EXPECT_LT(r["float32_error_bound"].get<double>(), 1.0);
  if (r["cross_compiled"].get<bool>()) {
    EXPECT_GT(r["flash_bytes"].get<int>(), 0);
    EXPECT_EQ(r["ram_bytes"].get<int>(), 0);
  }
}

// Oracle: the double-precision design loop (the same plant, disturbance and delay): the
// generated float32 code is within the issue's 1% of the peak tip, and its open-loop deviation
// within the float32 bound.
TEST_F(CliTest, HilMatchesTheDesignLoop) {
  file("K.json", testing::kDampingController);
  file("plant.json", testing::kOneModePlant);
  file("d.csv", testing::held_force_csv(2001, kCodegenTs));
  ASSERT_EQ(quell("codegen K.json --ts 0.001 --target c99 -o gen").status, 0);
  const CliResult run =
      quell("hil K.json plant.json --generated gen --disturbance d.csv --delay 0.001 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_LE(r["relative_to_peak"].get<double>(), 0.01);
  EXPECT_TRUE(r["within_target"].get<bool>());
  EXPECT_GT(r["peak_output"].get<double>(), 0.0);
  EXPECT_LE(r["open_loop_command_deviation"].get<double>(),
            r["open_loop_float32_bound"].get<double>());
  EXPECT_EQ(r["delay_samples"].get<int>(), 1);
}

// Oracle: the files of the Teensy target (the sketch compiles against the host mocks in
// test_codegen).
TEST_F(CliTest, CodegenTeensyTargetWritesTheSketch) {
  file("K.json", testing::kDampingController);
  const CliResult run = quell(
      "codegen K.json --ts 0.001 --target teensy41 --delay 0.002 --saturation 200 -o gen --json "
      "--motor '" +
      kCodegenSource + "/examples/motors/mst342c02.yaml' --sensor '" + kCodegenSource +
      "/examples/sensors/bk4370_arduino.yaml'");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  ASSERT_EQ(r["files"].size(), 4u);
  std::ifstream ino(dir_ / "gen" / "quell_loop.ino");
  const std::string text{std::istreambuf_iterator<char>(ino), {}};
  EXPECT_THAT(text, HasSubstr("#define LOOP_DELAY_SAMPLES 2"));
  EXPECT_THAT(text, HasSubstr("control_timer.begin(control_tick, 1000)"));
}

// Oracle: the Nyquist rule of docs/codegen.md, Ts < π/|λ|max = π/100 s.
TEST_F(CliTest, CodegenRejectsATsAboveNyquistWithTheMaximum) {
  file("K.json", testing::kDampingController);
  const CliResult run = quell("codegen K.json --ts 0.05 --target c99 -o gen");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr(fmt::format("Ts must be < pi/|lambda| = {:.6g} s",
                                             std::acos(-1.0) / 100.0)));
  EXPECT_FALSE(fs::exists(dir_ / "gen" / "quell_controller.c"));
}

// Oracle: the model's contract (every entry finite), checked when the file is read.
TEST_F(CliTest, CodegenRejectsANonFiniteMatrix) {
  const Matrix one = Matrix::Ones(1, 1);
  write_matrices(dir_ / "K.mat", {{"A", Matrix::Constant(1, 1, std::nan(""))},
                                  {"B", one},
                                  {"C", one},
                                  {"D", Matrix::Zero(1, 1)}});
  const CliResult run = quell("codegen K.mat --ts 0.001 --target c99 -o gen");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("K.mat"));
  EXPECT_THAT(run.err, HasSubstr("finite"));
}

// Oracle: the contract: a pole at +1 rad/s without --saturation warns (and still generates).
TEST_F(CliTest, CodegenWarnsForAnUnstableControllerWithoutAntiWindup) {
  file("K.json", R"({"A": 1, "B": 1, "C": 1, "D": 0})");
  const CliResult run = quell("codegen K.json --ts 0.001 --target c99 -o gen");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.err, HasSubstr("warning"));
  EXPECT_THAT(run.err, HasSubstr("anti-windup"));
  const CliResult saturated = quell(
      "codegen K.json --ts 0.001 --target c99 -o gen2 "
      "--saturation 1");
  EXPECT_EQ(saturated.status, 0);
  EXPECT_THAT(saturated.err, ::testing::Not(HasSubstr("warning")));
}

}  // namespace
}  // namespace quell
