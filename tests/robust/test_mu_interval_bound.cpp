// The frequency-interval μ certificate against independent values: the ε-ball lemma against
// σ̄(M(jω) − M(jω₀)) from freqresp on a dense grid of each interval; one real parameter on a
// lightly damped mode, M(s) = g s / (s² + 2ζω s + ω²), which loses stability when g δ = 2ζω
// (the damping of s² + (2ζω − g δ) s + ω² vanishes, crossing at s = jω), so the margin is 2ζω / g
// while μ is zero at every frequency but ω: a grid misses it, the certificate must not; one full
// complex block, whose μ is |M(jω)| with its peak in closed form.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <iostream>
#include <random>

#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/robust/mu_interval_bound.hpp"
#include "quell/robust/robstab.hpp"
#include "quell_test/modal_models.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

// The task's bracket for the certified margin: within [0.98, 1] of the true one.
constexpr double kCertifiedShare = 0.98;
// The crossing (TOMS 748 on Im M(jω)) gives μ exactly, to rounding.
constexpr double kCrossingTolerance = 1e-9;
// A full block's certified margin within 1 % of the grid's (μ is continuous there).
constexpr double kContinuousShare = 0.99;
constexpr int kLemmaPoints = 1000;
constexpr int kLemmaIntervals = 40;

// σ̄(M(jω) − M(jω₀)) ≤ ε at 1000 points of random intervals (centres log-uniform over the
// modes' band, half-widths from 1e-4 to 0.3 of the centre) of a lightly damped, non-modal
// realization; the bound is also not vacuous: within 20× of the largest deviation seen on the
// narrow intervals (ε is first order in r there).
TEST(MuIntervalBound, EpsilonBallBoundsTheChangeOverTheInterval) {
  const StateSpace M =
      testing::similarity_transformed(testing::random_modal_model(4, 0.005, 1.0, 10.0, 2, 3, 7), 5);
  std::mt19937_64 generator(19);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < kLemmaIntervals; ++i) {
    const double w0 = std::pow(10.0, 1.5 * unit(generator) - 0.25);
    const double r = w0 * std::pow(10.0, -4.0 + 3.5 * unit(generator));
    const double epsilon = frequency_interval_radius(M, w0, r);
    const ComplexMatrix centre = freqresp(M, Vector::Constant(1, w0)).response[0];
    const FrequencyResponse f =
        freqresp(M, Vector::LinSpaced(kLemmaPoints, std::max(0.0, w0 - r), w0 + r));
    double largest = 0.0;
    for (const ComplexMatrix& m : f.response)
      largest = std::max(largest, Eigen::JacobiSVD<ComplexMatrix>(m - centre).singularValues()(0));
    EXPECT_LE(largest, epsilon) << "w0 " << w0 << ", r " << r;
    if (r < 1e-3 * w0) {
      EXPECT_GE(20.0 * largest, epsilon) << "w0 " << w0 << ", r " << r;
    }
  }
}

TEST(MuIntervalBound, OneRealParameterOnALightlyDampedModeIsCertifiedAtItsCrossing) {
  const double omega = 10.0, zeta = 0.002, g = 0.1;
  const double margin = 2.0 * zeta * omega / g;  // 0.4
  // M(s) = g s / (s² + 2ζω s + ω²): x = [q, q̇], output g q̇.
  Matrix A(2, 2), B(2, 1), C(1, 2);
  A << 0.0, 1.0, -omega * omega, -2.0 * zeta * omega;
  B << 0.0, 1.0;
  C << 0.0, g;
  const StateSpace M(A, B, C, Matrix::Zero(1, 1));
  const RobustStabilityMargin r = robstab(M, parse_block_structure("-1,0"), {.certify = true});
  ASSERT_TRUE(r.certified.has_value());
  const CertifiedMargin& c = *r.certified;
  std::cout << "one real parameter, true margin " << margin << ": certified " << c.lower
            << " (grid " << r.lower << "), upper " << r.upper << " at " << r.critical_frequency
            << " rad/s, " << c.intervals << " intervals\n";
  ASSERT_TRUE(std::isinf(c.frequency_covered));
  EXPECT_LE(c.lower, margin);
  EXPECT_GE(c.lower, kCertifiedShare * margin);
  // The grid alone steps over the spike (the bug the certificate is beside); with the certificate
  // the crossing found caps the grid's bound (lower ≤ upper).
  EXPECT_GT(robstab(M, parse_block_structure("-1,0")).lower, margin / kCertifiedShare);
  EXPECT_EQ(r.lower, r.upper);
  // The upper margin from the crossing: δ = 1/M(jω) at ω = ω_n, exactly the margin.
  EXPECT_NEAR(r.upper / margin, 1.0, kCrossingTolerance);
  EXPECT_NEAR(r.critical_frequency / omega, 1.0, kCrossingTolerance);
  ASSERT_EQ(r.Delta.size(), 1);
  EXPECT_NEAR(r.Delta(0, 0) / margin, 1.0, kCrossingTolerance);
}

// One full complex block: μ = |M(jω)| is continuous; the certificate is below the grid's margin
// and within 1 % of it, and below the closed-form 1 / peak, k / (2ζ√(1 − ζ²) ω²).
TEST(MuIntervalBound, OneFullBlockIsCertifiedWithinOnePercentOfTheGrid) {
  const double omega = 20.0, zeta = 0.01, k = 3.0;
  const double peak = k / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta) * omega * omega);
  const StateSpace M = testing::single_mode(omega, zeta, k, 1.0);
  const RobustStabilityMargin r = robstab(M, parse_block_structure("1,1"), {.certify = true});
  ASSERT_TRUE(r.certified.has_value());
  const CertifiedMargin& c = *r.certified;
  std::cout << "one full block, 1 / peak " << 1.0 / peak << ": certified " << c.lower << ", grid "
            << r.lower << ", " << c.intervals << " intervals\n";
  ASSERT_TRUE(std::isinf(c.frequency_covered));
  EXPECT_LE(c.lower, r.lower);
  EXPECT_GE(c.lower, kContinuousShare * r.lower);
  EXPECT_LE(c.lower, 1.0 / peak);
}

TEST(MuIntervalBound, BadInputIsOneClearMessage) {
  const StateSpace M = testing::single_mode(20.0, 0.01, 3.0, 1.0);
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { mu_interval_bound(M, parse_block_structure("1,1"), {.tolerance = 0.0}); }),
            "mu_interval_bound: tolerance is 0 (expected in (0, 1))");
  EXPECT_EQ(
      testing::thrown_message<InvalidArgument>([&] { frequency_interval_radius(M, -1.0, 0.5); }),
      "frequency_interval_radius: w0 = -1 and r = 0.5 (expected finite, >= 0)");
}

}  // namespace
}  // namespace quell
