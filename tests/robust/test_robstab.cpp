// Robust stability margin against a closed form: a chain ground–k₀–m₀–k₀₁–m₁–k₁₂–m₂ with
// positive position feedback u = g x₂ at m₂ is stable while the springs in series stay stiffer
// than g (Thomson–Tait: M, C > 0, so stable iff the closed-loop stiffness K − g e₂e₂ᵀ > 0), i.e.
// for k₀ > k₀* = 1/(1/g − 1/k₀₁ − 1/k₁₂); with k₀ ∈ c ± h the margin is (c − k₀*)/h, lost at
// ω = 0. Second oracle: seeded samples inside the ranges are all stable.
#include <gtest/gtest.h>

#include <iostream>
#include <limits>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/robust/robstab.hpp"
#include "quell/robust/uncertain_model.hpp"
#include "series_spring_chain.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

// The margin's upper bound comes from the exact μ at ω = 0 (a real 1×1 M(0)); AB13MD's bound
// there is exact too, to its threshold.
constexpr double kMarginTolerance = 1e-6;
constexpr double kOnAxis = 0.01;  // the task's "on the axis within 1 %"

constexpr double kGain = 20.0;

// ω = 0, where the chain's margin is lost, and 40 points over its modes (0.1–100 rad/s): the
// skewed-range tests' grid (each level of their search is one sweep).
Vector kSkewedGrid() {
  Vector w(41);
  w << 0.0, logspace_frequencies(0.1, 100.0, 40);
  return w;
}

TEST(Robstab, PositivePositionFeedbackMarginIsTheSeriesSpringClosedForm) {
  const UncertainParameter k0 = uncertain_range("k0", 100.0, 50.0, 150.0);
  const UncertainModel plant =
      uncertain_second_order(testing::series_spring_chain(k0.nominal), {spring(k0, 0, -1, 3)});
  const StateSpace K = StateSpace::gain(Matrix::Constant(1, 1, -kGain));  // u = −K y = g y
  const PhysicalRobustStability r = robstab(plant, K);
  const double critical = testing::series_spring_critical_k0(kGain);  // 26.087
  const double exact = (k0.center() - critical) / k0.half_range();    // 1.478
  EXPECT_LE(r.margin.lower, exact * (1 + kMarginTolerance));
  EXPECT_NEAR(r.margin.upper / exact, 1.0, kMarginTolerance);
  EXPECT_EQ(r.margin.critical_frequency, 0.0);
  ASSERT_EQ(r.destabilizing.size(), 1u);
  EXPECT_NEAR(r.destabilizing[0] / critical, 1.0, kMarginTolerance);
  EXPECT_LE(r.axis_distance, kOnAxis);
  // Second oracle: the family inside its ranges (margin > 1) is stable, sample by sample.
  for (const std::vector<double>& values : usample(plant, 30, 7)) {
    // u = g y closed directly (quell::lft is positive feedback).
    const StateSpace loop =
        lft(instantiate(plant, values), StateSpace::gain(Matrix::Constant(1, 1, kGain)));
    EXPECT_EQ(stability(loop), Stability::stable) << values[0];
  }
}

// The actuator's gain a on the force under u = g·x₂ (positive feedback): the loop is stable while
// a·g stays below the series stiffness of the three springs (Thomson–Tait), so the gain range
// [0.8, 1.2] can grow about its centre 1 until a* = k_s/g: margin (a* − 1)/0.2, unstable at a*
// (a real pole through 0); smaller gains never destabilize.
TEST(Robstab, ActuatorGainMarginIsTheSeriesStiffnessOverTheGain) {
  const UncertainParameter a = uncertain_range("a", 1.0, 0.8, 1.2);
  const UncertainModel plant =
      uncertain_second_order(testing::series_spring_chain(100.0), {actuator_gain(a, 0)});
  const StateSpace K = StateSpace::gain(Matrix::Constant(1, 1, -kGain));  // u = −K y = g y
  const PhysicalRobustStability r = robstab(plant, K);
  const double series = 1.0 / (1.0 / 100.0 + 1.0 / testing::kChainK01 + 1.0 / testing::kChainK12);
  const double critical = series / kGain;                         // 2.3077
  const double exact = (critical - a.center()) / a.half_range();  // 6.538
  EXPECT_LE(r.margin.lower, exact * (1 + kMarginTolerance));
  EXPECT_NEAR(r.margin.upper / exact, 1.0, kMarginTolerance);
  ASSERT_EQ(r.destabilizing.size(), 1u);
  EXPECT_NEAR(r.destabilizing[0] / critical, 1.0, kMarginTolerance);
  EXPECT_LE(r.axis_distance, kOnAxis);
}

// Oracle: K on the last output and input only (y → u of the chain with a channel d → e beside
// it) is the zero-padded K on every output and input [e; y] → [d; u]: the loops are the same, so
// the margins, the destabilizing value and the critical frequency agree (to rounding).
TEST(Robstab, ControllerOnASubsetEqualsTheZeroPaddedController) {
  const UncertainParameter k0 = uncertain_range("k0", 100.0, 50.0, 150.0);
  const UncertainModel plant = uncertain_second_order(
      testing::series_spring_chain_with_channel(k0.nominal), {spring(k0, 0, -1, 3)});
  // Positive position feedback through a lag, u = 20·50/(s + 50) y (u = −K y).
  const StateSpace K(Matrix::Constant(1, 1, -50.0), Matrix::Constant(1, 1, 1.0),
                     Matrix::Constant(1, 1, -kGain * 50.0), Matrix::Zero(1, 1));
  Matrix B = Matrix::Zero(1, 2), C = Matrix::Zero(2, 1);
  B(0, 1) = K.B()(0, 0);
  C(1, 0) = K.C()(0, 0);
  const StateSpace padded(K.A(), B, C, Matrix::Zero(2, 2));  // [e; y] → [d; u]
  const PhysicalRobustStability subset = robstab(plant, K), full = robstab(plant, padded);
  EXPECT_NEAR(subset.margin.lower, full.margin.lower, 1e-12 * full.margin.lower);
  EXPECT_NEAR(subset.margin.upper, full.margin.upper, 1e-12 * full.margin.upper);
  EXPECT_EQ(subset.margin.critical_frequency, full.margin.critical_frequency);
  ASSERT_EQ(subset.destabilizing.size(), 1u);
  ASSERT_EQ(full.destabilizing.size(), 1u);
  EXPECT_NEAR(subset.destabilizing[0], full.destabilizing[0], 1e-12 * k0.nominal);
  // The plant at that value, closed with K on the subset, has its pole on the axis.
  EXPECT_LE(subset.axis_distance, kOnAxis);
}

// The ranges grow about the nominal: k₀ ∈ [−50, 100] with the nominal at its upper end, the
// centre 25 below k₀* = 26.087 (unstable). Level k is k₀ ∈ [100 − 150k, 100], so the margin is
// (n − k₀*)/(n − l) = 0.49275, lost at ω = 0; the destabilizing k₀ is k₀*. With the nominal at
// the lower end, k₀ ∈ [30, 60] only grows upward, away from k₀*: no level destabilizes (next
// test).
TEST(Robstab, RangesGrowAboutANominalAtTheEndOfTheRange) {
  const UncertainParameter k0 = uncertain_range("k0", 100.0, -50.0, 100.0);
  const UncertainModel plant =
      uncertain_second_order(testing::series_spring_chain(k0.nominal), {spring(k0, 0, -1, 3)});
  const StateSpace K = StateSpace::gain(Matrix::Constant(1, 1, -kGain));  // u = g y
  const double critical = testing::series_spring_critical_k0(kGain);
  const double exact = (k0.nominal - critical) / (k0.nominal - k0.lower);  // 0.49275
  const PhysicalRobustStability r = robstab(plant, K, {.frequencies = kSkewedGrid()});
  std::cout << "k0 in [-50, 100], nominal 100: margin [" << r.margin.lower << ", " << r.margin.upper
            << "], closed form " << exact << "\n";
  EXPECT_NEAR(r.margin.lower / exact, 1.0, 1e-3);
  EXPECT_LE(r.margin.lower, exact * (1 + kMarginTolerance));
  EXPECT_NEAR(r.margin.upper / exact, 1.0, 1e-3);
  EXPECT_EQ(r.margin.critical_frequency, 0.0);
  ASSERT_EQ(r.destabilizing.size(), 1u);
  EXPECT_NEAR(r.destabilizing[0] / critical, 1.0, 1e-3);
  EXPECT_LE(r.axis_distance, kOnAxis);
  // The peak of μ at that level is 1/margin (the loop re-centred at the box's centre).
  EXPECT_NEAR(r.margin.mu.peak_upper * r.margin.lower, 1.0, 1e-3);
}

TEST(Robstab, RangesGrowingAwayFromTheCriticalValueNeverDestabilize) {
  const StateSpace K = StateSpace::gain(Matrix::Constant(1, 1, -kGain));  // u = g y
  const UncertainParameter up = uncertain_range("k0", 30.0, 30.0, 60.0);
  const PhysicalRobustStability away = robstab(
      uncertain_second_order(testing::series_spring_chain(up.nominal), {spring(up, 0, -1, 3)}), K);
  EXPECT_GE(away.margin.lower, 1.0);  // the whole range certified
  EXPECT_EQ(away.margin.upper, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(away.destabilizing.empty());
}

// A nominal at its range's centre to rounding (uncertain_percent's ends) is the centred case:
// the same single sweep as the exact range, the same numbers.
TEST(Robstab, PercentRangeIsTheCentredRange) {
  const UncertainParameter exact = uncertain_range("k0", 100.0, 50.0, 150.0);
  const UncertainParameter percent = uncertain_percent("k0", 100.0, 50.0);
  const StateSpace K = StateSpace::gain(Matrix::Constant(1, 1, -kGain));
  const auto margin = [&](const UncertainParameter& k0) {
    return robstab(
        uncertain_second_order(testing::series_spring_chain(k0.nominal), {spring(k0, 0, -1, 3)}), K,
        {.frequencies = kSkewedGrid()});
  };
  const PhysicalRobustStability a = margin(exact), b = margin(percent);
  EXPECT_NEAR(a.margin.lower, b.margin.lower, 1e-12 * a.margin.lower);
  EXPECT_NEAR(a.margin.upper, b.margin.upper, 1e-12 * a.margin.upper);
  EXPECT_EQ(a.margin.mu.frequency.size(), b.margin.mu.frequency.size());
}

TEST(Robstab, BadInputIsOneClearMessage) {
  const UncertainModel plant =
      uncertain_second_order(testing::series_spring_chain(100.0),
                             {spring(uncertain_range("k0", 100.0, 50.0, 150.0), 0, -1, 3)});
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { robstab(plant, StateSpace::gain(Matrix::Zero(2, 1))); }),
            "robstab: K has 1 inputs and 2 outputs, the plant 1 outputs and 1 inputs (expected "
            "K: y -> u, at most as many and at least one of each)");
  // Gain 1000 > the series stiffness 46: the loop at the centres is already unstable.
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { robstab(plant, StateSpace::gain(Matrix::Constant(1, 1, -1000.0))); }),
            "robstab: the nominal loop M is unstable (expected stable: Δ = 0 must be stable)");
  // A nominal below k₀* = 26.087 is unstable, whatever the range's centre.
  const UncertainParameter k0 = uncertain_range("k0", 20.0, -50.0, 100.0);
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] {
              robstab(uncertain_second_order(testing::series_spring_chain(k0.nominal),
                                             {spring(k0, 0, -1, 3)}),
                      StateSpace::gain(Matrix::Constant(1, 1, -kGain)));
            }),
            "robstab: the loop at the nominal values is unstable (expected stable: the ranges "
            "grow about it)");
}

}  // namespace
}  // namespace quell
