// End-to-end tests of `quell wcgain` and `quell robstab --controller`: an uncertain second-order
// plant in a JSON file with `--param`, against closed forms (the two-resonator coincidence of
// tests/robust/test_wcgain.cpp, the series-spring margin of test_robstab.cpp), and bad input as
// one line on stderr with exit status 2.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "one_line_errors.hpp"
#include "quell/io/model_file.hpp"
#include "quell/linalg/types.hpp"
#include "robust/series_spring_chain.hpp"

namespace quell {
namespace {

// The library tests' tolerances: the worst value found to the line search's 1e-6 in δ, its
// gain quadratic around it; the upper bound a mixed-μ D/G bound within 5 % of it here.
constexpr double kWorstGain = 1e-8;
constexpr double kWorstValue = 1e-4;
constexpr double kUpperSlack = 0.05;

// Two unit masses on springs 100 (fixed) and k2 ∈ [60, 160], c = 0.1 each, one force on both
// (inputs d and u), e = y = v₁ + v₂; under u = −0.2 y the worst case is k2 = 100 with gain
// 2/(c + 2g) = 4 at 10 rad/s.
constexpr const char* kResonators = R"({
  "M": [[1, 0], [0, 1]], "C": [[0.1, 0], [0, 0.1]], "K": [[100, 0], [0, 80]],
  "F": [[1, 1], [1, 1]], "Cd": [[0, 0], [0, 0]], "Cv": [[1, 1], [1, 1]]})";

TEST_F(CliTest, WcgainOfTwoResonatorsIsTheirCoincidence) {
  file("plant.json", kResonators);
  write_model(StateSpace::gain(Matrix::Constant(1, 1, 0.2)), dir_ / "K.mat");
  const CliResult run =
      quell("wcgain plant.json --controller K.mat --param spring,k2,80,60,160,1,-1 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_NEAR(r["lower"].get<double>() / 4.0, 1.0, kWorstGain);
  EXPECT_NEAR(r["worst"]["k2"].get<double>() / 100.0, 1.0, kWorstValue);
  EXPECT_NEAR(r["lower_frequency"].get<double>(), 10.0, 1e-3);
  EXPECT_GE(r["upper"].get<double>(), r["lower"].get<double>());
  EXPECT_LE(r["upper"].get<double>(), r["lower"].get<double>() * (1 + kUpperSlack));
  EXPECT_LT(r["nominal"].get<double>(), r["lower"].get<double>());
  EXPECT_EQ(r["w"].size(), r["worst_sigma"].size());
  EXPECT_EQ(r["w"].size(), r["nominal_sigma"].size());
  EXPECT_EQ(r["w"].size(), r["upper_sigma"].size());
}

// Oracle: the chain ground–k₀–m–200–m–150–m under u = 20·x₂ (K = −20) is stable for
// k₀ > 1/(1/20 − 1/200 − 1/150) = 26.087: margin (100 − 26.087)/50, lost at k₀ = 26.087.
TEST_F(CliTest, RobstabOfAnUncertainPlantUnderAController) {
  file("chain.json", R"({"M": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
    "K": [[300, -200, 0], [-200, 350, -150], [0, -150, 150]],
    "C": [[0.65, -0.4, 0], [-0.4, 0.75, -0.3], [0, -0.3, 0.35]],
    "F": [[0], [0], [1]], "Cd": [[0, 0, 1]]})");
  write_model(StateSpace::gain(Matrix::Constant(1, 1, -20.0)), dir_ / "K.mat");
  const CliResult run =
      quell("robstab chain.json --controller K.mat --param spring,k0,100,50,150,0,-1 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  const double critical = testing::series_spring_critical_k0(20.0);
  constexpr double kMargin = 1e-6;  // the exact μ at ω = 0 (a real 1×1 M(0))
  EXPECT_NEAR(r["upper"].get<double>() / ((100.0 - critical) / 50.0), 1.0, kMargin);
  EXPECT_NEAR(r["destabilizing"]["k0"].get<double>() / critical, 1.0, kMargin);
  EXPECT_LE(r["axis_distance"].get<double>(), 0.01);
  EXPECT_EQ(r["blocks"], "-1,0");
}

TEST_F(CliTest, WcgainBadInputIsOneLineAndExitTwo) {
  file("plant.json", kResonators);
  file("N.json", R"({"M": [[1]]})");
  write_model(StateSpace::gain(Matrix::Constant(1, 1, 0.2)), dir_ / "K.mat");
  expect_one_line_errors(
      {
          {"wcgain plant.json --controller K.mat --param spring,k2,80,160,60,1,-1",
           "uncertain parameter 'k2': the range [160, 60] is inverted (expected lower < upper)"},
          {"wcgain plant.json --controller K.mat --param spring,k2,80,80,80,1,-1",
           "the range [80, 80] is empty"},
          {"wcgain plant.json --controller K.mat --param spring,k2,80,60,160,5,-1",
           "spring 'k2': DOFs 5 and -1 (expected two different DOFs in 0..1"},
          {"wcgain plant.json --controller K.mat --param damper,k2,80,60,160,1,-1",
           "--param 'damper,k2,80,60,160,1,-1': expected 'spring,NAME,NOMINAL,LOWER,UPPER,A,B'"},
          {"wcgain plant.json --controller K.mat --param spring,k2,x,60,160,1,-1",
           "the nominal is 'x' (expected a number)"},
          {"wcgain N.json --controller K.mat --param mass,m,1,0.5,2,0",
           "N.json: missing variable 'K'"},
          {"robstab plant.json --blocks -1,0 --controller K.mat --param spring,k2,80,60,160,1,-1",
           "robstab: --blocks is for a loop M"},
      },
      [this](const std::string& args) { return quell(args); });
}

}  // namespace
}  // namespace quell
