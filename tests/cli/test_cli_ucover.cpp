// End-to-end tests of `quell ucover` (issue 19): the additive and input multiplicative covers of
// first-order plants 1/(s + a) about 1/(s + 2) against their closed-form errors, the weight
// written with -o against the |W| printed, and bad input as one line with exit status 2.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "one_line_errors.hpp"
#include "quell/analysis/freqresp.hpp"
#include "quell/io/model_file.hpp"

namespace quell {
namespace {

// The closed form and freqresp agree to rounding; the JSON prints 17 digits.
constexpr double kRounding = 1e-12;

StateSpace first_order(double a) {
  return StateSpace(Matrix::Constant(1, 1, -a), Matrix::Constant(1, 1, 1.0),
                    Matrix::Constant(1, 1, 1.0), Matrix::Zero(1, 1));
}

class UcoverCli : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    write_model(first_order(2.0), dir_ / "G0.mat");
    write_model(first_order(1.0), dir_ / "G1.mat");
    write_model(first_order(4.0), dir_ / "G2.mat");
  }
};

TEST_F(UcoverCli, AdditiveCoverOfFirstOrderPlantsIsTheirClosedFormError) {
  const CliResult run = quell("ucover G0.mat G1.mat G2.mat --order 2 -o W.mat --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["kind"], "additive");
  EXPECT_LE(r["order"].get<int>(), 2);
  const std::vector<double> w = r["w"], envelope = r["envelope"], weight = r["weight"];
  ASSERT_EQ(w.size(), envelope.size());
  ASSERT_EQ(w.size(), weight.size());
  // |1/(jω + a) − 1/(jω + 2)| = |a − 2| / (|jω + a| |jω + 2|), a = 1 and 4.
  const Vector grid = Eigen::Map<const Vector>(w.data(), Eigen::Index(w.size()));
  const FrequencyResponse W = freqresp(read_model((dir_ / "W.mat").string()), grid);
  for (std::size_t k = 0; k < w.size(); ++k) {
    const double s2 = w[k] * w[k];
    const double expected = std::max(1.0 / std::sqrt((s2 + 1.0) * (s2 + 4.0)),
                                     2.0 / std::sqrt((s2 + 16.0) * (s2 + 4.0)));
    EXPECT_NEAR(envelope[k] / expected, 1.0, kRounding) << w[k];
    EXPECT_GE(weight[k], envelope[k] * (1.0 - kRounding)) << w[k];
    EXPECT_NEAR(std::abs(W.response[k](0, 0)) / weight[k], 1.0, kRounding) << w[k];
  }
  EXPECT_NEAR(r["min_ratio"].get<double>(), 1.0, kRounding);
  const int worst = r["worst_member"].get<int>();
  EXPECT_TRUE(worst == 0 || worst == 1);
}

TEST_F(UcoverCli, InputCoverAtGivenFrequencies) {
  const CliResult run =
      quell("ucover G0.mat G1.mat G2.mat --kind input --order 1 --w 0,1,10 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["kind"], "input");
  // |(jω + 2)/(jω + a) − 1| = |2 − a| / |jω + a|: at ω = 0 the larger is a = 1's, 1.
  const std::vector<double> envelope = r["envelope"];
  ASSERT_EQ(envelope.size(), 3u);
  EXPECT_NEAR(envelope[0], 1.0, kRounding);
  EXPECT_NEAR(envelope[1], std::max(1.0 / std::sqrt(2.0), 2.0 / std::sqrt(17.0)), kRounding);
  EXPECT_NEAR(envelope[2], std::max(1.0 / std::sqrt(101.0), 2.0 / std::sqrt(116.0)), kRounding);
}

TEST_F(UcoverCli, BadInputIsOneLineAndExitTwo) {
  write_model(StateSpace(-Matrix::Identity(2, 2), Matrix::Identity(2, 2), Matrix::Identity(2, 2),
                         Matrix::Zero(2, 2)),
              dir_ / "G22.mat");
  // s/(s + 2): zero at s = 0.
  write_model(StateSpace(Matrix::Constant(1, 1, -2.0), Matrix::Constant(1, 1, 1.0),
                         Matrix::Constant(1, 1, -2.0), Matrix::Constant(1, 1, 1.0)),
              dir_ / "Gz.mat");
  expect_one_line_errors(
      {
          {"ucover G0.mat G1.mat G22.mat",
           "ucover: member 1 has 2 inputs and 2 outputs but the nominal 1 and 1 (expected the "
           "same)"},
          {"ucover G0.mat G1.mat --order -1", "ucover: order is -1 (expected ≥ 0)"},
          {"ucover Gz.mat G1.mat --kind output --w 0,1,10",
           "ucover: the nominal is not invertible at 0 rad/s"},
          {"ucover G0.mat G1.mat --kind relative",
           "ucover: kind 'relative' (expected additive, input or output)"},
      },
      [this](const std::string& args) { return quell(args); });
}

}  // namespace
}  // namespace quell
