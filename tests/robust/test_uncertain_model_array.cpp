// Uncertain model arrays against closed forms: the chain ground–k₀–m₀–k₀₁–m₁–k₁₂–m₂ of
// series_spring_chain.hpp under positive position feedback u = g x₂ is stable iff
// k₀ > k₀* = 1/(1/g − 1/k₀₁ − 1/k₁₂), so with k₀ ∈ c ± h in the LFT and k₀₁ the array's
// non-affine variable each member's margin is (c − k₀*(k₀₁))/h; a member with k₀* above the
// nominal is unstable, its poles those of [0 I; −(K − g e₂e₂ᵀ) −C] (Eigen, not quell's loop). A
// one-member array is the single call; the pooled Monte-Carlo counts are the sums of the members'
// own runs.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <limits>
#include <vector>

#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/robust/monte_carlo_array.hpp"
#include "quell/robust/robstab_array.hpp"
#include "quell/robust/uncertain_model_array.hpp"
#include "quell/robust/wcgain_array.hpp"
#include "series_spring_chain.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

constexpr double kGain = 20.0;
constexpr double kMarginTolerance = 1e-6;  // the exact μ at ω = 0 (test_robstab.cpp)
constexpr double kPoleTolerance = 1e-9;    // two eigensolvers of one 6×6 matrix
const UncertainParameter kK0 = uncertain_range("k0", 100.0, 50.0, 150.0);
const StateSpace kPositiveFeedback = StateSpace::gain(Matrix::Constant(1, 1, -kGain));  // u = g y

// ω = 0, where the chain's margin is lost, and 40 points over its modes (test_robstab.cpp).
Vector chain_grid() {
  Vector w(41);
  w << 0.0, logspace_frequencies(0.1, 100.0, 40);
  return w;
}

// The array over k₀₁ of the chain with k₀ uncertain (with a channel d → e beside the loop).
UncertainModelArray chain_array(const std::vector<double>& k01, bool channel = false) {
  UncertainModelArray array{.variables = {"k01"}};
  for (const double k : k01) {
    const SecondOrderSystem s = channel ? testing::series_spring_chain_with_channel(kK0.nominal, k)
                                        : testing::series_spring_chain(kK0.nominal, k);
    array.members.push_back(uncertain_second_order(s, {spring(kK0, 0, -1, 3)}));
    array.values.push_back({k});
  }
  return array;
}

// The rightmost pole of the chain (k₀, k₀₁) under u = g x₂, from its first-order form.
Complex chain_rightmost_pole(double k0, double k01) {
  const SecondOrderSystem s = testing::series_spring_chain(k0, k01);
  Matrix Kcl = Matrix(s.K);
  Kcl(2, 2) -= kGain;
  Matrix A = Matrix::Zero(6, 6);
  A.topRightCorner(3, 3).setIdentity();
  A.bottomLeftCorner(3, 3) = -Kcl;
  A.bottomRightCorner(3, 3) = -Matrix(s.C);
  const ComplexVector p = Eigen::EigenSolver<Matrix>(A).eigenvalues();
  Eigen::Index k = 0;
  p.real().maxCoeff(&k);
  return p(k);
}

TEST(UncertainModelArray, OneMemberArrayIsTheSingleCall) {
  const UncertainModelArray array = chain_array({testing::kChainK01});
  const RobstabOptions options{.frequencies = chain_grid()};
  const PhysicalRobustStability single = robstab(array.members[0], kPositiveFeedback, options);
  const ArrayRobustStability r = robstab(array, kPositiveFeedback, options);
  ASSERT_EQ(r.members.size(), 1u);
  ASSERT_TRUE(r.members[0].robust);
  EXPECT_EQ(r.members[0].robust->margin.lower, single.margin.lower);
  EXPECT_EQ(r.members[0].robust->margin.upper, single.margin.upper);
  EXPECT_EQ(r.members[0].robust->destabilizing, single.destabilizing);
  EXPECT_EQ(r.lower, single.margin.lower);
  EXPECT_EQ(r.upper, single.margin.upper);
  EXPECT_EQ(r.worst, 0u);
}

// k₀₁ = 200, 100, 60: k₀* = 26.087, 30, 37.5 and margins 1.478, 1.4, 1.25; k₀₁ = 25: k₀* = 300
// above the nominal 100, the member's loop unstable.
TEST(UncertainModelArray, MarginsPerMemberAreTheSeriesSpringClosedForms) {
  const std::vector<double> k01{200.0, 60.0, 100.0};
  const RobstabOptions options{.frequencies = chain_grid()};
  const ArrayRobustStability r = robstab(chain_array(k01), kPositiveFeedback, options, 2);
  ASSERT_EQ(r.members.size(), k01.size());
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < k01.size(); ++i) {
    const double critical = testing::series_spring_critical_k0(kGain, k01[i]);
    const double exact = (kK0.center() - critical) / kK0.half_range();
    ASSERT_TRUE(r.members[i].robust) << k01[i];
    const RobustStabilityMargin& m = r.members[i].robust->margin;
    EXPECT_NEAR(m.upper / exact, 1.0, kMarginTolerance) << k01[i];
    EXPECT_LE(m.lower, exact * (1 + kMarginTolerance)) << k01[i];
    ASSERT_EQ(r.members[i].robust->destabilizing.size(), 1u);
    EXPECT_NEAR(r.members[i].robust->destabilizing[0] / critical, 1.0, kMarginTolerance);
    EXPECT_NEAR(r.members[i].rightmost_pole.real(),
                chain_rightmost_pole(kK0.nominal, k01[i]).real(), kPoleTolerance);
    least = std::min(least, exact);
  }
  EXPECT_EQ(r.worst, 1u);  // k₀₁ = 60
  EXPECT_NEAR(r.upper / least, 1.0, kMarginTolerance);
  EXPECT_EQ(r.lower, r.members[1].robust->margin.lower);
  // The threads do not change the result.
  const ArrayRobustStability serial = robstab(chain_array(k01), kPositiveFeedback, options, 1);
  for (std::size_t i = 0; i < k01.size(); ++i)
    EXPECT_EQ(serial.members[i].robust->margin.upper, r.members[i].robust->margin.upper);

  // A member built unstable is a result: not stable, its rightmost pole that of the chain.
  const ArrayRobustStability with_unstable =
      robstab(chain_array({200.0, 25.0}), kPositiveFeedback, options);
  EXPECT_FALSE(with_unstable.members[1].robust);
  const Complex expected = chain_rightmost_pole(kK0.nominal, 25.0);
  ASSERT_GT(expected.real(), 0.0);
  EXPECT_NEAR(std::abs(with_unstable.members[1].rightmost_pole - expected), 0.0, kPoleTolerance);
  EXPECT_EQ(with_unstable.worst, 1u);
  EXPECT_EQ(with_unstable.lower, 0.0);
  EXPECT_EQ(with_unstable.upper, 0.0);
}

TEST(UncertainModelArray, MonteCarloPoolsTheMembersOwnRuns) {
  const UncertainModelArray array = chain_array({200.0, 60.0, 25.0}, true);
  const MonteCarloOptions options{.samples = 200, .seed = 3, .scale = 2.0};  // k₀ ∈ [0, 200]
  const ArrayMonteCarloResult r = monte_carlo(array, kPositiveFeedback, options, 2);
  int stable = 0;
  std::vector<double> hinf;
  for (std::size_t i = 0; i < array.members.size(); ++i) {
    const MonteCarloResult own = monte_carlo(array.members[i], kPositiveFeedback, options);
    EXPECT_EQ(r.members[i].values, own.values);
    EXPECT_EQ(r.members[i].stable, own.stable);
    EXPECT_EQ(r.members[i].stable_count, own.stable_count);
    stable += own.stable_count;
    const double critical = testing::series_spring_critical_k0(kGain, array.values[i][0]);
    for (std::size_t k = 0; k < own.values.size(); ++k) {
      EXPECT_EQ(r.members[i].stable[k], own.values[k][0] > critical) << own.values[k][0];
      if (own.stable[k]) hinf.push_back(own.hinf(Eigen::Index(k)));
    }
  }
  EXPECT_EQ(r.stable_count, stable);
  EXPECT_EQ(r.samples, 600);
  EXPECT_EQ(r.worst, 2u);  // k₀₁ = 25: stable only for k₀ > 300, none of [0, 200]
  EXPECT_EQ(r.members[2].stable_count, 0);
  const GainDistribution pooled = gain_distribution(hinf);
  EXPECT_EQ(r.hinf_distribution.max, pooled.max);
  EXPECT_EQ(r.hinf_distribution.median, pooled.median);
}

// Multi-model verification: the chain without uncertain parameters at k₀ = 100, 20 (below
// k₀* = 26.087) and 60, each plain plant stable under u = g x₂ iff k₀ > k₀*, its poles those of
// the first-order form.
TEST(UncertainModelArray, PlainPlantsAreCheckedByTheirPoles) {
  const std::vector<double> k0{100.0, 20.0, 60.0};
  std::vector<StateSpace> plants;
  for (const double k : k0)
    plants.push_back(uncertain_second_order(testing::series_spring_chain(k), {}).P);
  const ArrayRobustStability r = robstab(plant_array(plants), kPositiveFeedback);
  const double critical = testing::series_spring_critical_k0(kGain);
  for (std::size_t i = 0; i < k0.size(); ++i) {
    EXPECT_EQ(bool(r.members[i].robust), k0[i] > critical) << k0[i];
    EXPECT_NEAR(
        std::abs(r.members[i].rightmost_pole - chain_rightmost_pole(k0[i], testing::kChainK01)),
        0.0, kPoleTolerance);
    if (r.members[i].robust) {
      EXPECT_EQ(r.members[i].robust->margin.lower, std::numeric_limits<double>::infinity());
      EXPECT_TRUE(r.members[i].robust->destabilizing.empty());
    }
  }
  EXPECT_EQ(r.worst, 1u);
  // A plain plant alone: the stability of its loop, an unstable one the single call's message.
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { robstab(UncertainModel{.P = plants[1]}, kPositiveFeedback); }),
            "robstab: the loop of the plant without uncertainty is unstable (expected stable)");
}

// The gain of plain plants: the chain with its channel d → e (both at m₂) under u = g x₂ has
// T(jω) = e₂ᵀ(K − g e₂e₂ᵀ + jωC − ω²M)⁻¹e₂, whose peak on a 0.001 rad/s grid over [0, 50]
// (the modes lie within 5–25 rad/s, half-power widths ≥ 0.1 rad/s) is the member's gain to 1e-4.
TEST(UncertainModelArray, WcgainOfPlainPlantsIsTheirClosedLoopPeak) {
  const std::vector<double> k0{100.0, 60.0, 20.0};
  std::vector<StateSpace> plants;
  for (const double k : k0)
    plants.push_back(uncertain_second_order(testing::series_spring_chain_with_channel(k), {}).P);
  const ArrayWorstCaseGain r = wcgain(plant_array(plants), kPositiveFeedback);
  for (std::size_t i = 0; i < 2; ++i) {
    const SecondOrderSystem s = testing::series_spring_chain(k0[i]);
    Matrix Kcl = Matrix(s.K);
    Kcl(2, 2) -= kGain;
    double peak = 0.0;
    for (int n = 0; n <= 50000; ++n) {
      const double w = 1e-3 * n;
      const ComplexMatrix D = Kcl.cast<Complex>() + Complex(0.0, w) * Matrix(s.C).cast<Complex>() -
                              w * w * Matrix(s.M).cast<Complex>();
      peak = std::max(peak, std::abs(D.partialPivLu().solve(ComplexVector::Unit(3, 2))(2)));
    }
    ASSERT_TRUE(r.members[i].gain) << r.members[i].error;
    EXPECT_NEAR(r.members[i].gain->lower / peak, 1.0, 1e-4) << k0[i];
    EXPECT_GE(r.members[i].gain->upper, r.members[i].gain->lower);
  }
  EXPECT_TRUE(r.members[2].centre_unstable);  // k₀ = 20 < k₀* = 26.087
  EXPECT_EQ(r.worst, 2u);
}

TEST(UncertainModelArray, WcgainPerMemberIsTheSingleCallAndTheWorstTheLargest) {
  // ω = 0 and 20 points over the chain's modes, one peak refined: a member's wcgain ~0.1 s.
  Vector w(21);
  w << 0.0, logspace_frequencies(0.1, 100.0, 20);
  const WcgainOptions options{.frequencies = w, .peaks = 1};
  const ArrayWorstCaseGain r =
      wcgain(chain_array({200.0, 60.0, 25.0}, true), kPositiveFeedback, options, 2);
  const ArrayWorstCaseGain stable =
      wcgain(chain_array({200.0, 60.0}, true), kPositiveFeedback, options);
  const WorstCaseGain own =
      wcgain(chain_array({60.0}, true).members[0], kPositiveFeedback, options);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(r.members[i].gain) << r.members[i].error;
    ASSERT_TRUE(stable.members[i].gain) << stable.members[i].error;
    EXPECT_EQ(r.members[i].gain->lower, stable.members[i].gain->lower);
    EXPECT_EQ(r.members[i].gain->upper, stable.members[i].gain->upper);
  }
  EXPECT_EQ(r.members[1].gain->lower, own.lower);
  EXPECT_EQ(r.members[1].gain->upper, own.upper);
  EXPECT_EQ(r.members[1].gain->worst, own.worst);
  // k₀₁ = 25: the loop at k₀ = 100 is unstable, its gain inf.
  EXPECT_FALSE(r.members[2].gain);
  EXPECT_TRUE(r.members[2].centre_unstable);
  EXPECT_EQ(r.worst, 2u);
  EXPECT_EQ(r.lower, std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.upper, std::numeric_limits<double>::infinity());
  // Without it: the worst is the member of the largest lower bound, the bounds the largest.
  const std::size_t larger = r.members[1].gain->lower > r.members[0].gain->lower ? 1 : 0;
  EXPECT_EQ(stable.worst, larger);
  EXPECT_EQ(stable.lower, r.members[larger].gain->lower);
  EXPECT_EQ(stable.upper, std::max(r.members[0].gain->upper, r.members[1].gain->upper));
}

TEST(UncertainModelArray, BadInputIsOneClearMessage) {
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([] { check(UncertainModelArray{}); }),
            "model array: no members (expected at least one)");
  UncertainModelArray sizes = chain_array({200.0});
  sizes.members.push_back(chain_array({60.0}, true).members[0]);
  sizes.values.push_back({60.0});
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { check(sizes); }),
            "model array: member 1 has 3 inputs and 3 outputs, member 0 2 and 2 (expected the "
            "same)");
  UncertainModelArray ranges = chain_array({200.0});
  ranges.members.push_back(
      uncertain_second_order(testing::series_spring_chain(100.0, 60.0),
                             {spring(uncertain_range("k0", 100.0, 40.0, 150.0), 0, -1, 3)}));
  ranges.values.push_back({60.0});
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { check(ranges); }),
            "model array: member 1 has another uncertainty than member 0: its 'k0' is 100 in "
            "[40, 150], member 0's 100 in [50, 150] (expected one family of Δ)");
  UncertainModelArray names = chain_array({200.0});
  names.members.push_back(
      uncertain_second_order(testing::series_spring_chain(100.0, 60.0),
                             {spring(uncertain_range("k1", 100.0, 50.0, 150.0), 0, -1, 3)}));
  names.values.push_back({60.0});
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { check(names); }),
            "model array: member 1 has another uncertainty than member 0: its values are [k1], "
            "member 0's [k0] (expected one family of Δ)");
  UncertainModelArray values = chain_array({200.0, 60.0});
  values.values[1].push_back(1.0);
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { check(values); }),
            "model array: member 1 has 2 values for 1 variables [k01]");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [] { robstab(chain_array({200.0}), StateSpace::gain(Matrix::Zero(2, 1))); }),
            "robstab: K has 1 inputs and 2 outputs, the array's members 1 outputs and 1 inputs "
            "(expected K: y -> u)");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [] { robstab(chain_array({200.0}), kPositiveFeedback, {}, 0); }),
            "robstab: threads is 0 (expected ≥ 1)");
}

}  // namespace
}  // namespace quell
