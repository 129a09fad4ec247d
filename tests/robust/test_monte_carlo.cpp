// The Monte-Carlo check against closed forms: the chain of series_spring_chain.hpp under positive
// position feedback u = g x₂ is stable iff k₀ > k₀* = 1/(1/g − 1/k₀₁ − 1/k₁₂) (test_robstab.cpp),
// so each sample's verdict is known, the stable fraction of k₀ uniform in [c − s·h, c + s·h] is
// (c + s·h − k₀*)/(2 s h), and no sample inside robstab's margin destabilizes. The channel's
// gains against wcgain's bounds (H∞) and a quadrature of |T(jω)|² (H2).
#include <gtest/gtest.h>

#include <cmath>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/robust/monte_carlo.hpp"
#include "quell/robust/robstab.hpp"
#include "quell/robust/wcgain.hpp"
#include "robust/series_spring_chain.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

constexpr double kPpfGain = 20.0;
const UncertainParameter kK0 = uncertain_range("k0", 100.0, 50.0, 150.0);

UncertainModel chain_with_channel() {
  return uncertain_second_order(testing::series_spring_chain_with_channel(kK0.nominal),
                                {spring(kK0, 0, -1, 3)});
}

const StateSpace kPositiveFeedback = StateSpace::gain(Matrix::Constant(1, 1, -kPpfGain));

TEST(MonteCarlo, EachSampleIsStableIffTheSeriesSpringsAreStifferThanTheGain) {
  const UncertainModel plant = chain_with_channel();
  constexpr double kScale = 2.0;  // k₀ ∈ [0, 200]: some samples below k₀* = 26.087
  constexpr int kSamples = 2000;
  const MonteCarloResult r =
      monte_carlo(plant, kPositiveFeedback, {.samples = kSamples, .seed = 3, .scale = kScale});
  const double critical = testing::series_spring_critical_k0(kPpfGain);
  ASSERT_EQ(r.values.size(), std::size_t(kSamples));
  for (std::size_t k = 0; k < r.values.size(); ++k)
    EXPECT_EQ(r.stable[k], r.values[k][0] > critical) << r.values[k][0];
  // The fraction against its expectation, within 4 standard deviations of a binomial.
  const double p =
      (kK0.center() + kScale * kK0.half_range() - critical) / (2.0 * kScale * kK0.half_range());
  EXPECT_NEAR(r.stable_fraction(), p, 4.0 * std::sqrt(p * (1 - p) / kSamples));
  EXPECT_EQ(r.hinf.size(), kSamples);
}

TEST(MonteCarlo, NoSampleInsideTheRobstabMarginDestabilizes) {
  const UncertainModel plant = chain_with_channel();
  // robstab closes every input and output: the chain without the channel, the same parameter.
  const PhysicalRobustStability margin = robstab(
      uncertain_second_order(testing::series_spring_chain(kK0.nominal), {spring(kK0, 0, -1, 3)}),
      kPositiveFeedback);
  const MonteCarloResult inside =
      monte_carlo(plant, kPositiveFeedback, {.samples = 500, .scale = margin.margin.lower});
  EXPECT_EQ(inside.stable_count, 500);
  // Just beyond the margin the destabilizing end of the box is reached.
  const MonteCarloResult beyond =
      monte_carlo(plant, kPositiveFeedback, {.samples = 500, .scale = 1.1 * margin.margin.upper});
  EXPECT_LT(beyond.stable_count, 500);
}

TEST(MonteCarlo, ChannelGainsAgreeWithWcgainAndAQuadrature) {
  const UncertainModel plant = chain_with_channel();
  const MonteCarloResult r = monte_carlo(plant, kPositiveFeedback, {.samples = 300, .seed = 5});
  ASSERT_EQ(r.stable_count, 300);
  // H∞: the samples' largest gain lies below wcgain's upper bound and, one parameter sampled
  // 300 times, within 2 % of the worst value found.
  const WorstCaseGain worst = wcgain(plant, kPositiveFeedback);
  EXPECT_LE(r.hinf_distribution.max, worst.upper);
  EXPECT_GE(r.hinf_distribution.max, 0.98 * worst.lower);
  EXPECT_LE(r.hinf_distribution.min, r.hinf_distribution.median);
  EXPECT_LE(r.hinf_distribution.median, r.hinf_distribution.p95);
  EXPECT_LE(r.hinf_distribution.p95, r.hinf_distribution.max);
  // H2 of the first sample: ‖T‖₂² = (1/π) ∫₀^∞ |T(jω)|² dω by the trapezoid rule on a log grid.
  const StateSpace loop =
      lft(instantiate(plant, r.values[0]), StateSpace::gain(Matrix::Constant(1, 1, kPpfGain)));
  const Vector w = logspace_frequencies(1e-3, 1e4, 20000);
  const FrequencyResponse T = freqresp(loop, w);
  double integral = std::norm(T.response[0](0, 0)) * w(0);  // [0, w₀]: |T| flat there
  for (Eigen::Index k = 1; k < w.size(); ++k)
    integral += 0.5 * (std::norm(T.response[k](0, 0)) + std::norm(T.response[k - 1](0, 0))) *
                (w(k) - w(k - 1));
  constexpr double kQuadrature = 1e-4;  // 20000 points over 7 decades, the tails negligible
  EXPECT_NEAR(r.h2(0) / std::sqrt(integral / M_PI), 1.0, kQuadrature);
}

TEST(MonteCarlo, BadInputIsOneClearMessage) {
  const UncertainModel plant = chain_with_channel();
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { monte_carlo(plant, kPositiveFeedback, {.samples = 0}); }),
            "monte_carlo: samples is 0 (expected ≥ 1)");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { monte_carlo(plant, kPositiveFeedback, {.scale = -1.0}); }),
            "monte_carlo: scale is -1 (expected > 0)");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { monte_carlo(plant, StateSpace::gain(Matrix::Zero(3, 1))); }),
            "monte_carlo: K has 1 inputs and 3 outputs, the plant 2 outputs and 2 inputs "
            "(expected K: y -> u)");
}

}  // namespace
}  // namespace quell
