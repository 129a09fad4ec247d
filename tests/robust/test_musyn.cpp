// μ-synthesis by D–K iteration. Oracles: with one full complex block μ = σ̄ and D is a scalar
// that cancels, so D–K is the H∞ design (γ unchanged) and its peak μ is σ̄ of the loop computed
// by an SVD; on the chain with two uncertain real parameters and a performance block
// (robust_performance_chain.hpp) the returned controller's μ, computed independently by robstab
// on its loop, is below that of the nominal H∞ controller, and the history falls.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <iostream>

#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/control/hinfsyn.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/robust/musyn.hpp"
#include "quell/robust/robstab.hpp"
#include "robust/robust_performance_chain.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

// hinfsyn is deterministic: the same plant gives the same γ to rounding.
constexpr double kSameDesign = 1e-12;
// AB13MD's bound of a single full block is σ̄ to its accuracy (~1e-6, mu_bounds.hpp).
constexpr double kAb13md = 1e-6;
// robstab's grid (200 points of the loop's default grid, refined at the peaks) is not musyn's
// (100 points of P's): the peaks of the two agree to a few per cent.
constexpr double kOtherGrid = 0.05;

TEST(Musyn, OneFullComplexBlockIsTheHinfDesign) {
  const StateSpace P = testing::robust_performance_chain();
  const BlockStructure blocks = parse_block_structure("4,4");
  const MusynResult r = musyn(P, blocks, 1, 1);
  const HinfResult hinf = hinfsyn(P, 1, 1);
  EXPECT_EQ(r.stop, MusynStop::no_scales);
  ASSERT_EQ(r.history.size(), 1u);
  EXPECT_NEAR(r.gamma / hinf.gamma, 1.0, kSameDesign);
  // μ of one full block is σ̄: the peak over the grid from an SVD of the loop's response.
  const FrequencyResponse loop = freqresp(lft(P, r.K), r.frequency);
  double peak = 0.0;
  for (const ComplexMatrix& N : loop.response)
    peak = std::max(peak, Eigen::JacobiSVD<ComplexMatrix>(N).singularValues()(0));
  EXPECT_NEAR(r.peak_mu / peak, 1.0, kAb13md);
  ASSERT_TRUE(hinf.closed_loop_hinf.has_value());
  EXPECT_LE(r.peak_mu, *hinf.closed_loop_hinf * (1 + kAb13md));
}

TEST(Musyn, RealParametersDkLowersPeakMuConfirmedByRobstab) {
  const StateSpace P = testing::robust_performance_chain();
  const BlockStructure blocks = parse_block_structure(testing::kRobustPerformanceBlocks);
  const MusynResult r = musyn(P, blocks, 1, 1);
  for (const MusynIteration& it : r.history)
    std::cout << "D-K chain: gamma " << it.gamma << ", peak mu " << it.peak_mu << " at "
              << it.peak_frequency << " rad/s, " << it.controller_states << " states\n";
  ASSERT_GE(r.history.size(), 2u);
  for (std::size_t k = 1; k <= r.best; ++k)
    EXPECT_LT(r.history[k].peak_mu, r.history[k - 1].peak_mu) << k;
  for (const MusynIteration& it : r.history) EXPECT_GE(it.peak_mu, r.peak_mu);
  EXPECT_LE(r.peak_mu, r.history[0].peak_mu);
  // Independently: robstab's μ (refined peaks, its own grid) of the nominal H∞ loop and of the
  // D–K loop.
  const RobustStabilityMargin nominal = robstab(lft(P, hinfsyn(P, 1, 1).K), blocks);
  const RobustStabilityMargin dk = robstab(lft(P, r.K), blocks);
  EXPECT_NEAR(nominal.mu.peak_upper / r.history[0].peak_mu, 1.0, kOtherGrid);
  EXPECT_NEAR(dk.mu.peak_upper / r.peak_mu, 1.0, kOtherGrid);
  EXPECT_LT(dk.mu.peak_upper, nominal.mu.peak_upper);
  EXPECT_GT(dk.lower, nominal.lower);  // the robust-performance margin grows
}

// The default grid from the poles, placed by hand: a rigid mode (a double pole at 0), a mode at
// 2 rad/s and a weight's pole at 300 rad/s give a decade below 2 to a decade above 300.
TEST(Musyn, DefaultGridSpansTheFlexibleModesAndTheWeights) {
  Matrix A = Matrix::Zero(5, 5);
  A(0, 1) = 1.0;  // rigid: q̈ = u
  A(2, 3) = 1.0;  // ω = 2 rad/s, ζ = 0.01
  A(3, 2) = -4.0;
  A(3, 3) = -0.04;
  A(4, 4) = -300.0;  // the weight
  const StateSpace P(A, Matrix::Ones(5, 2), Matrix::Ones(2, 5));
  const Vector w = musyn_frequencies(P, 50);
  ASSERT_EQ(w.size(), 50);
  EXPECT_NEAR(w(0), 0.2, 1e-12);
  EXPECT_NEAR(w(49), 3000.0, 1e-9);
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { musyn_frequencies(P, 1); }),
            "musyn_frequencies: points is 1 (expected ≥ 2)");
}

TEST(Musyn, BadInputIsOneClearMessage) {
  const StateSpace P = testing::robust_performance_chain();
  const BlockStructure blocks = parse_block_structure(testing::kRobustPerformanceBlocks);
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { musyn(P, parse_block_structure("-1,0;2,2"), 1, 1); }),
            "musyn: P without its measurements and controls is 4x4 but the block structure "
            "'-1,0;2,2' needs 3x3 (the sum of the blocks' columns × the sum of their rows)");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { musyn(P, blocks, 0, 1); }),
            "musyn: nmeas is 0 (expected 1..4 for P's 5 outputs)");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { musyn(P, blocks, 1, 5); }),
            "musyn: ncon is 5 (expected 1..4 for P's 5 inputs)");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { musyn(P, blocks, 1, 1, {.max_iterations = 0}); }),
            "musyn: max_iterations is 0 (expected ≥ 1)");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] {
              musyn(P, blocks, 1, 1, {.frequencies = Vector::LinSpaced(2, 1.0, 2.0), .order = 2});
            }),
            "musyn: 2 frequencies for D scales of order 2 (expected at least 3)");
  const StateSpace discrete(P.A(), P.B(), P.C(), P.D(), 0.01);
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { musyn(discrete, blocks, 1, 1); }),
            "musyn: P is discrete (Ts = 0.01), expected a continuous plant");
}

}  // namespace
}  // namespace quell
