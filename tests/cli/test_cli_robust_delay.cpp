// End-to-end tests of `quell robstab --delay` and `quell wcgain --delay`: the lag loop
// 1/(s(s + 1)) under u = −y (a 1-DOF mass with a damper, no spring) has its delay margin in
// closed form (τ_max = (π/2 − atan ω_c)/ω_c, ω_c² = (√5 − 1)/2: 1.1506 s); the CLI's margin equals
// the library's on the same plant, the certified delay k·τ stays below τ_max, and bad input is
// one line with exit status 2.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "cli_fixture.hpp"
#include "one_line_errors.hpp"
#include "quell/io/model_file.hpp"
#include "quell/robust/robstab.hpp"
#include "quell/robust/uncertain_model.hpp"

namespace quell {
namespace {

double lag_delay_margin() {
  const double wc = std::sqrt(0.5 * (std::sqrt(5.0) - 1.0));
  return (0.5 * std::numbers::pi - std::atan(wc)) / wc;
}

// The same plant through the library: M q̈ + C q̇ = u, y = q, with the delay at its input.
PhysicalRobustStability library_margin(double tau) {
  Matrix A(2, 2), B(2, 1), C(1, 2);
  A << 0.0, 1.0, 0.0, -1.0;
  B << 0.0, 1.0;
  C << 1.0, 0.0;
  const UncertainModel plant =
      add_loop_delay(UncertainModel{.P = StateSpace(A, B, C, Matrix::Zero(1, 1))},
                     {.name = "delay", .max_delay = tau, .inputs = {0}});
  return robstab(plant, StateSpace::gain(Matrix::Ones(1, 1)));
}

class CliDelayTest : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    file("lag.json", R"({"M": [[1]], "C": [[1]], "K": [[0]], "F": [[1]], "Cd": [[1]]})");
    write_model(StateSpace::gain(Matrix::Ones(1, 1)), dir_ / "K.mat");
  }
};

TEST_F(CliDelayTest, RobstabDelayEqualsTheLibraryAndStaysBelowTheClosedForm) {
  const double tau_max = lag_delay_margin(), tau = 0.5 * tau_max;
  const CliResult run = quell(
      fmt::format("robstab lag.json --controller K.mat --delay {:.17g} --samples 50 --json", tau));
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  const PhysicalRobustStability direct = library_margin(tau);
  EXPECT_EQ(r["blocks"], "1,1");
  EXPECT_NEAR(r["lower"].get<double>(), direct.margin.lower, 1e-9 * direct.margin.lower);
  EXPECT_NEAR(r["upper"].get<double>(), direct.margin.upper, 1e-9 * direct.margin.upper);
  EXPECT_LE(r["lower"].get<double>() * tau, tau_max);
  EXPECT_GT(r["destabilizing"]["delay"].get<double>(), 0.0);
  EXPECT_EQ(r["delay_delta"].size(), 1u);
  // τ = τ_max/2: every sampled delay is inside the margin.
  EXPECT_EQ(r["monte_carlo"]["stable"], 50);
}

TEST_F(CliDelayTest, WcgainTakesTheDelayAndReportsTheWorst) {
  file("lag2.json", R"({"M": [[1]], "C": [[1]], "K": [[0]], "F": [[1, 1]], "Cd": [[1], [1]]})");
  const double tau = 0.3 * lag_delay_margin();
  const CliResult run =
      quell(fmt::format("wcgain lag2.json --controller K.mat --delay {:.17g} --json", tau));
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  const double worst = r["worst"]["delay"].get<double>();
  EXPECT_GE(worst, 0.0);
  EXPECT_LE(worst, tau);
  EXPECT_LE(r["lower"].get<double>(), r["upper"].get<double>());
  EXPECT_LE(r["nominal"].get<double>(), r["lower"].get<double>());
}

TEST_F(CliDelayTest, BadDelayIsOneLineAndExitTwo) {
  expect_one_line_errors(
      {
          {"robstab lag.json --controller K.mat --delay 0",
           "--delay is 0 s (expected a finite delay > 0)"},
          {"robstab lag.json --controller K.mat --delay -1e-3",
           "--delay is -0.001 s (expected a finite delay > 0)"},
          {"wcgain lag.json --controller K.mat --delay inf", "--delay"},
          {"robstab lag.json --controller K.mat",
           "no uncertain parameters (expected at least one --param"},
      },
      [this](const std::string& args) { return quell(args); });
}

}  // namespace
}  // namespace quell
