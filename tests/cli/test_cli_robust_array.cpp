// End-to-end tests of `quell robstab` and `quell wcgain` with several plants (an uncertain model
// array): the series-spring chain of tests/robust/series_spring_chain.hpp at several k₀₁, each
// with k₀ ∈ [50, 150] from --param, under u = 20·x₂; each member's margin against the closed form
// (100 − k₀*(k₀₁))/50, k₀* = 1/(1/20 − 1/k₀₁ − 1/150), a member with k₀* above 100 reported
// unstable with its rightmost pole (Eigen on the first-order form), the pooled Monte-Carlo counts
// the sums of the single runs, and bad input as one line with exit status 2.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_fixture.hpp"
#include "one_line_errors.hpp"
#include "quell/io/json_value.hpp"
#include "quell/io/model_file.hpp"
#include "quell/linalg/types.hpp"
#include "robust/series_spring_chain.hpp"

namespace quell {
namespace {

constexpr double kGain = 20.0;
constexpr double kMargin = 1e-6;  // the exact μ at ω = 0 (a real 1×1 M(0))

// The chain at k₀ = 100 and k₀₁ as a second-order plant file (f at m₂, x₂ measured; with a
// channel: inputs [d; u], outputs [e; y]).
std::string chain_json(double k01, bool channel = false) {
  const SecondOrderSystem s = channel ? testing::series_spring_chain_with_channel(100.0, k01)
                                      : testing::series_spring_chain(100.0, k01);
  return nlohmann::json{{"M", json_matrix(Matrix(s.M))},
                        {"K", json_matrix(Matrix(s.K))},
                        {"C", json_matrix(Matrix(s.C))},
                        {"F", json_matrix(s.F)},
                        {"Cd", json_matrix(s.Cd)}}
      .dump();
}

// The largest real part of the chain's poles under u = g x₂.
double chain_rightmost(double k01) {
  const SecondOrderSystem s = testing::series_spring_chain(100.0, k01);
  Matrix A = Matrix::Zero(6, 6);
  A.topRightCorner(3, 3).setIdentity();
  A.bottomLeftCorner(3, 3) = -Matrix(s.K);
  A(5, 2) += kGain;
  A.bottomRightCorner(3, 3) = -Matrix(s.C);
  return Eigen::EigenSolver<Matrix>(A).eigenvalues().real().maxCoeff();
}

class CliRobustArrayTest : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    file("a.json", chain_json(200.0));
    file("b.json", chain_json(60.0));
    file("c.json", chain_json(25.0));
    write_model(StateSpace::gain(Matrix::Constant(1, 1, -kGain)), dir_ / "K.mat");
  }
};

TEST_F(CliRobustArrayTest, RobstabOfSeveralPlantsIsOneMarginPerMemberAndTheWorst) {
  const CliResult run = quell(
      "robstab a.json b.json c.json --controller K.mat --param spring,k0,100,50,150,0,-1 "
      "--values k01=200,60,25 --samples 100 --w 0,0.1,1,10,100 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  ASSERT_EQ(r["members"].size(), 3u);
  for (int i = 0; i < 2; ++i) {
    const auto& m = r["members"][i];
    const double k01 = m["values"]["k01"].get<double>();
    const double critical = testing::series_spring_critical_k0(kGain, k01);
    EXPECT_TRUE(m["nominal_stable"].get<bool>());
    EXPECT_NEAR(m["upper"].get<double>() / ((100.0 - critical) / 50.0), 1.0, kMargin) << k01;
    EXPECT_NEAR(m["destabilizing"]["k0"].get<double>() / critical, 1.0, kMargin) << k01;
    // Each member's samples: stable iff k₀ > k₀*, with k₀ uniform in [50, 150].
    EXPECT_EQ(m["monte_carlo"]["stable"], 100);
  }
  const auto& unstable = r["members"][2];
  EXPECT_FALSE(unstable["nominal_stable"].get<bool>());
  EXPECT_EQ(unstable["values"]["k01"], 25.0);
  EXPECT_NEAR(unstable["rightmost_pole"][0].get<double>(), chain_rightmost(25.0), 1e-9);
  EXPECT_EQ(unstable["monte_carlo"]["stable"], 0);  // k₀* = 300
  EXPECT_EQ(r["worst"], 2);
  EXPECT_EQ(r["lower"], 0.0);
  EXPECT_EQ(r["upper"], 0.0);
  EXPECT_EQ(r["monte_carlo"]["stable"], 200);
  EXPECT_EQ(r["monte_carlo"]["samples"], 300);
  EXPECT_EQ(r["monte_carlo"]["worst"], 2);

  // The single plant's own run: the same JSON as its member's.
  const CliResult single = quell(
      "robstab b.json --controller K.mat --param spring,k0,100,50,150,0,-1 --samples 100 "
      "--w 0,0.1,1,10,100 --json");
  ASSERT_EQ(single.status, 0) << single.err;
  const auto one = nlohmann::json::parse(single.out);
  EXPECT_EQ(one["upper"], r["members"][1]["upper"]);
  EXPECT_EQ(one["lower"], r["members"][1]["lower"]);
  EXPECT_EQ(one["destabilizing"], r["members"][1]["destabilizing"]);
  EXPECT_EQ(one["monte_carlo"], r["members"][1]["monte_carlo"]);
  EXPECT_FALSE(one.contains("members"));
}

// Multi-model verification: the plain plants (no --param), each stable iff k₀ = 100 > k₀*.
TEST_F(CliRobustArrayTest, PlainPlantsUnderOneController) {
  const CliResult run = quell("robstab a.json b.json c.json --controller K.mat --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  const double k01[] = {200.0, 60.0, 25.0};
  for (int i = 0; i < 3; ++i) {
    const bool stable = 100.0 > testing::series_spring_critical_k0(kGain, k01[i]);
    EXPECT_EQ(r["members"][i]["nominal_stable"].get<bool>(), stable) << k01[i];
    EXPECT_NEAR(r["members"][i]["rightmost_pole"][0].get<double>(), chain_rightmost(k01[i]), 1e-9);
    EXPECT_EQ(r["members"][i].contains("lower"), stable);
    if (stable) {
      EXPECT_EQ(r["members"][i]["lower"], "inf");
    }
  }
  EXPECT_EQ(r["worst"], 2);
}

TEST_F(CliRobustArrayTest, WcgainOfSeveralPlantsIsTheSingleRunsAndTheUnstableCentre) {
  file("a2.json", chain_json(200.0, true));
  file("c2.json", chain_json(25.0, true));
  const char* param = " --controller K.mat --param spring,k0,100,50,150,0,-1 --w 0,1,10,100 --json";
  const CliResult run = quell(std::string("wcgain a2.json c2.json") + param);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  const CliResult single = quell(std::string("wcgain a2.json") + param);
  ASSERT_EQ(single.status, 0) << single.err;
  const auto one = nlohmann::json::parse(single.out);
  EXPECT_EQ(r["members"][0]["lower"], one["lower"]);
  EXPECT_EQ(r["members"][0]["upper"], one["upper"]);
  EXPECT_EQ(r["members"][0]["worst"], one["worst"]);
  EXPECT_TRUE(r["members"][0]["centre_stable"].get<bool>());
  // k₀₁ = 25: k₀* = 300, the loop at k₀ = 100 unstable: its gain inf, the array's too.
  EXPECT_FALSE(r["members"][1]["centre_stable"].get<bool>());
  EXPECT_NE(r["members"][1]["error"].get<std::string>().find("unstable"), std::string::npos);
  EXPECT_EQ(r["worst"], 1);
  EXPECT_EQ(r["lower"], "inf");
  EXPECT_EQ(r["upper"], "inf");
}

TEST_F(CliRobustArrayTest, BadInputIsOneLineAndExitTwo) {
  file("one.json", R"({"M": [[1]], "K": [[100]], "F": [[1, 1]], "Cd": [[1]]})");
  expect_one_line_errors(
      {
          {"robstab a.json one.json --controller K.mat --param spring,k0,100,50,150,0,-1",
           "model array: member 1 has 3 inputs and 2 outputs, member 0 2 and 2 (expected the "
           "same)"},
          {"robstab a.json one.json --controller K.mat",
           "model array: member 1 has 2 inputs and 1 outputs, member 0 1 and 1 (expected the "
           "same)"},
          {"robstab a.json b.json --controller K.mat --values k01=200",
           "--values 'k01=200': 1 values for 2 plants (expected one per plant)"},
          {"robstab a.json b.json --controller K.mat --values k01=200,x",
           "--values 'k01=200,x': 'x' is not a number"},
          {"robstab a.json --controller K.mat --param spring,k0,100,50,150,0,-1 --values k01=1",
           "robstab: --values labels the members of several plants (got one plant)"},
          {"robstab a.json b.json --blocks -1,0", "robstab: several models need --controller K"},
      },
      [this](const std::string& args) { return quell(args); });
}

}  // namespace
}  // namespace quell
