// Tests of the RMS helpers. Oracles: closed forms (the RMS of a sampled sine over whole periods
// is A/√2 exactly, of a constant its magnitude) and the thesis's normalization rule.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"
#include "quell/signal/rms.hpp"

namespace quell {
namespace {

TEST(Rms, SineOverWholePeriodsIsAmplitudeOverRootTwo) {
  // Σ sin²(2πk/N) = N/2 for N > 2: exact up to rounding.
  const int N = 1000;
  Eigen::VectorXd x(N);
  for (int k = 0; k < N; ++k) x(k) = 3.0 * std::sin(2 * std::numbers::pi * 7 * k / N);
  EXPECT_NEAR(rms(x), 3.0 / std::sqrt(2.0), 1e-14);
}

TEST(Rms, IsScaleSafeForHugeAndTinySamples) {
  const Eigen::VectorXd big = Eigen::VectorXd::Constant(4, 1e300);
  const Eigen::VectorXd tiny = Eigen::VectorXd::Constant(4, -1e-300);
  EXPECT_DOUBLE_EQ(rms(big), 1e300);
  EXPECT_DOUBLE_EQ(rms(tiny), 1e-300);
  EXPECT_EQ(rms(Eigen::VectorXd::Zero(3)), 0.0);
}

TEST(Rms, DifferenceOfSignals) {
  Eigen::VectorXd a(4), b(4);
  a << 1, 2, 3, 4;
  b << 1, 0, 3, 0;  // difference 0, 2, 0, 4: RMS √(20/4)
  EXPECT_DOUBLE_EQ(rms_difference(a, b), std::sqrt(5.0));
}

TEST(Rms, NormalizedByTheWorstModel) {
  Eigen::VectorXd v(3);
  v << 0.5, 2.0, 1.0;
  const Eigen::VectorXd n = normalized_by_max(v);
  EXPECT_DOUBLE_EQ(n(0), 0.25);
  EXPECT_DOUBLE_EQ(n(1), 1.0);
  EXPECT_DOUBLE_EQ(n(2), 0.5);
}

TEST(Rms, BadInputsThrow) {
  EXPECT_THROW(rms(Eigen::VectorXd()), InvalidArgument);
  Eigen::VectorXd nan(2);
  nan << 1.0, std::nan("");
  EXPECT_THROW(rms(nan), InvalidArgument);
  EXPECT_THROW(rms_difference(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(3)), InvalidArgument);
  EXPECT_THROW(normalized_by_max(Eigen::VectorXd::Zero(2)), InvalidArgument);
  EXPECT_THROW(normalized_by_max(-Eigen::VectorXd::Ones(2)), InvalidArgument);
}

}  // namespace
}  // namespace quell
