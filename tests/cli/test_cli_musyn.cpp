// End-to-end tests of `quell musyn` and of `quell robstab --samples` (the Monte-Carlo check):
// the D–K design of the robust-performance chain (tests/robust/robust_performance_chain.hpp)
// checked by `quell robstab` on the loop it returns, the sampled stable fraction of the
// series-spring chain against its closed form, and bad input as one line with exit status 2.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "one_line_errors.hpp"
#include "quell/io/model_file.hpp"
#include "quell/lti/interconnect.hpp"
#include "robust/robust_performance_chain.hpp"

namespace quell {
namespace {

// musyn's grid (100 points of P's) against robstab's (200 of the loop's, refined peaks).
constexpr double kOtherGrid = 0.05;

// The series-spring chain (robust/series_spring_chain.hpp) at k₀ = 100 as quell robstab reads it.
constexpr const char* kChainJson = R"({"M": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
    "K": [[300, -200, 0], [-200, 350, -150], [0, -150, 150]],
    "C": [[0.65, -0.4, 0], [-0.4, 0.75, -0.3], [0, -0.3, 0.35]],
    "F": [[0], [0], [1]], "Cd": [[0, 0, 1]]})";

TEST_F(CliTest, MusynControllerIsCheckedByRobstabOnItsLoop) {
  const StateSpace P = testing::robust_performance_chain();
  write_model(P, dir_ / "P.mat");
  const CliResult run =
      quell("musyn P.mat --blocks '-1,0;-1,0;2,2' --nmeas 1 --ncon 1 -o K.mat --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  const auto& history = r["history"];
  ASSERT_GE(history.size(), 2u);
  const std::size_t best = r["best"].get<std::size_t>();
  for (std::size_t k = 1; k <= best; ++k)
    EXPECT_LT(history[k]["peak_mu"].get<double>(), history[k - 1]["peak_mu"].get<double>());
  EXPECT_LE(r["peak_mu"].get<double>(), history[0]["peak_mu"].get<double>());
  EXPECT_EQ(r["w"].size(), r["mu_upper"].size());
  // The controller written, closed around P, analysed by quell robstab: the same peak μ.
  write_model(lft(P, read_model((dir_ / "K.mat").string())), dir_ / "N.mat");
  const CliResult check = quell("robstab N.mat --blocks '-1,0;-1,0;2,2' --json");
  ASSERT_EQ(check.status, 0) << check.err;
  const auto margin = nlohmann::json::parse(check.out);
  EXPECT_NEAR(margin["peak_mu_upper"].get<double>() / r["peak_mu"].get<double>(), 1.0, kOtherGrid);
}

// Oracle: the chain ground–k₀–m–200–m–150–m under u = 20·x₂ is stable iff k₀ > 26.087; with
// k₀ ∈ 100 ± 2·50 = [0, 200] the stable fraction is (200 − 26.087)/200.
TEST_F(CliTest, RobstabSamplesMatchTheSeriesSpringClosedForm) {
  file("chain.json", kChainJson);
  write_model(StateSpace::gain(Matrix::Constant(1, 1, -20.0)), dir_ / "K.mat");
  constexpr int kSamples = 1000;
  const CliResult run = quell(
      "robstab chain.json --controller K.mat --param spring,k0,100,50,150,0,-1 --samples 1000 "
      "--sample-scale 2 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto mc = nlohmann::json::parse(run.out)["monte_carlo"];
  const double critical = testing::series_spring_critical_k0(20.0);
  const double p = (200.0 - critical) / 200.0;
  EXPECT_EQ(mc["samples"], kSamples);
  EXPECT_NEAR(mc["stable_fraction"].get<double>(), p, 4.0 * std::sqrt(p * (1 - p) / kSamples));
  EXPECT_LT(mc["first_unstable"]["k0"].get<double>(), critical);
  EXPECT_FALSE(mc.contains("hinf"));  // K uses the only input and output: no channel
}

// Oracle: the actuator gain a on the chain's force (k₀ = 100) under u = 20·x₂ keeps the loop
// stable while 20·a < the series stiffness 1/(1/100 + 1/200 + 1/150) = 46.15 (a* = 2.3077): the
// range [0.8, 1.2] grows about 1 by (a* − 1)/0.2 = 6.538, and a 2-input plant's gain of input 5
// is refused.
TEST_F(CliTest, RobstabActuatorGainMarginIsTheSeriesStiffnessOverTheGain) {
  file("chain.json", kChainJson);
  write_model(StateSpace::gain(Matrix::Constant(1, 1, -20.0)), dir_ / "K.mat");
  const CliResult run =
      quell("robstab chain.json --controller K.mat --param gain,a,1,0.8,1.2,0 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  const double critical = 1.0 / (1.0 / 100.0 + 1.0 / 200.0 + 1.0 / 150.0) / 20.0;
  EXPECT_NEAR(r["upper"].get<double>(), (critical - 1.0) / 0.2, 1e-6 * critical);
  EXPECT_NEAR(r["destabilizing"]["a"].get<double>(), critical, 1e-6 * critical);
  const CliResult bad =
      quell("robstab chain.json --controller K.mat --param gain,a,1,0.8,1.2,5 --json");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("the actuator gain 'a' is of input 5 (expected 0..0)"), std::string::npos)
      << bad.err;
}

TEST_F(CliTest, MusynBadInputIsOneLineAndExitTwo) {
  write_model(testing::robust_performance_chain(), dir_ / "P.mat");
  file("chain.json", R"({"M": [[1]], "K": [[100]], "F": [[1]], "Cd": [[1]]})");
  write_model(StateSpace::gain(Matrix::Constant(1, 1, -20.0)), dir_ / "K.mat");
  expect_one_line_errors(
      {
          {"musyn P.mat --blocks '-1,0;2,2' --nmeas 1 --ncon 1",
           "musyn: P without its measurements and controls is 4x4 but the block structure "
           "'-1,0;2,2' needs 3x3"},
          {"musyn P.mat --blocks '-1,0;-1,0;2,x' --nmeas 1 --ncon 1", "2,x"},
          {"musyn P.mat --blocks '-1,0;-1,0;2,2' --nmeas 5 --ncon 1",
           "musyn: nmeas is 5 (expected 1..4 for P's 5 outputs)"},
          {"musyn P.mat --blocks '-1,0;-1,0;2,2' --nmeas 1 --ncon 1 --max-iterations 0",
           "musyn: max_iterations is 0 (expected ≥ 1)"},
          {"robstab chain.json --controller K.mat --param spring,k0,100,150,50,0,-1 --samples 10",
           "the range [150, 50] is inverted"},
          {"robstab chain.json --controller K.mat --param spring,k0,100,50,150,3,-1 --samples 10",
           "spring 'k0': DOFs 3 and -1 (expected two different DOFs in 0..0"},
          {"robstab P.mat --blocks '-1,0;-1,0;2,2' --samples 10",
           "robstab: --samples needs an uncertain plant"},
      },
      [this](const std::string& args) { return quell(args); });
}

}  // namespace
}  // namespace quell
