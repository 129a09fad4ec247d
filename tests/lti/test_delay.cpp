// Tests of pade, discrete_delay, delay_samples and delay_input/delay_output against closed forms:
// the low-order Padé fractions, the all-pass property, the truncation error of the (n, n)
// approximant, and the shift of a sampled signal.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <limits>
#include <random>

#include "discrete_response.hpp"
#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/delay.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

// The response of a small, well-conditioned realization, evaluated with an LU solve: a few ulps
// times the condition number of jωI − A (≤ 1e3 here).
constexpr double kResponseTol = 1e-12;

// G(jω) = C (jωI − A)⁻¹ B + D of a SISO model, by a dense solve (independent of freqresp).
Complex response(const StateSpace& sys, double w) {
  if (sys.nx() == 0) return sys.D()(0, 0);
  const ComplexMatrix M =
      Complex(0.0, w) * ComplexMatrix::Identity(sys.nx(), sys.nx()) - sys.A().cast<Complex>();
  const ComplexMatrix x = M.partialPivLu().solve(sys.B().cast<Complex>());
  return (sys.C().cast<Complex>() * x)(0, 0) + sys.D()(0, 0);
}

// (n!)² x^{2n+1} / ((2n)! (2n+1)!): the leading term of e^{−x} − R_nn(x).
double pade_error_bound(int n, double x) {
  double factor = 1.0;  // (n!)² / ((2n)! (2n+1)!)
  for (int k = 1; k <= n; ++k) factor *= double(k) / double(n + k);
  for (int k = 1; k <= 2 * n + 1; ++k) factor /= double(k);
  return factor * std::pow(x, 2 * n + 1);
}

// Oracle: the closed forms R₁ = (1 − x/2)/(1 + x/2) and R₂ = (1 − x/2 + x²/12)/(1 + x/2 + x²/12),
// x = jωT (MATLAB pade(T, 1) and pade(T, 2)).
TEST(Pade, FirstAndSecondOrderAreTheClosedFormFractions) {
  const double T = 0.3;
  for (const double w : {0.0, 0.7, 3.0, 40.0}) {
    const Complex x(0.0, w * T);
    const Complex r1 = (1.0 - x / 2.0) / (1.0 + x / 2.0);
    const Complex r2 = (1.0 - x / 2.0 + x * x / 12.0) / (1.0 + x / 2.0 + x * x / 12.0);
    EXPECT_LE(std::abs(response(pade(T, 1), w) - r1), kResponseTol) << "w = " << w;
    EXPECT_LE(std::abs(response(pade(T, 2), w) - r2), kResponseTol) << "w = " << w;
  }
}

// Oracle: N(−x)/N(x) is all-pass (|R(jω)| = 1), R(0) = 1 (the delay's DC gain) and
// R(∞) = D = (−1)^n (the step response starts at (−1)^n).
TEST(Pade, IsAllPassWithUnitDcGainForEveryOrder) {
  const double T = 0.05;
  for (int n = 1; n <= 10; ++n) {
    const StateSpace p = pade(T, n);
    ASSERT_EQ(p.nx(), n);
    EXPECT_EQ(p.D()(0, 0), n % 2 == 0 ? 1.0 : -1.0);
    EXPECT_NEAR(std::abs(response(p, 0.0) - 1.0), 0.0, kResponseTol) << "n = " << n;
    for (const double w : {1.0, 20.0, 100.0, 1e3, 1e4})
      EXPECT_NEAR(std::abs(response(p, w)), 1.0, kResponseTol) << "n = " << n << ", w = " << w;
  }
}

// Oracle: the truncation error of the (n, n) Padé approximant of e^{−x}, whose leading term is
// (n!)² x^{2n+1}/((2n)!(2n+1)!); for ωT ≤ 1 the error lies within [0.5, 1.5] times it (the next
// terms are smaller by a factor of order x/(4n)), wherever it stands above rounding.
TEST(Pade, MatchesTheDelayWithinThePadeTruncationBound) {
  constexpr double kRounding = 1e-12;
  const double T = 0.02;
  for (int n = 1; n <= 10; ++n)
    for (const double x : {0.05, 0.2, 0.5, 1.0}) {
      const double w = x / T;
      const double error = std::abs(std::exp(Complex(0.0, -x)) - response(pade(T, n), w));
      const double bound = pade_error_bound(n, x);
      EXPECT_LE(error, 1.5 * bound + kRounding) << "n = " << n << ", ωT = " << x;
      if (bound > 1e3 * kRounding) {
        EXPECT_GE(error, 0.5 * bound) << "n = " << n << ", ωT = " << x;
      }
    }
}

// Oracle: z^{−d} is the shift y[k] = u[k − d] (zero for k < d), on each channel.
TEST(DiscreteDelay, ShiftsASampledSignalOnEachChannel) {
  std::mt19937 generator(7);
  std::normal_distribution<double> normal;
  Matrix u(50, 2);
  for (Eigen::Index i = 0; i < u.size(); ++i) u.data()[i] = normal(generator);
  for (const Eigen::Index d : {0, 1, 4}) {
    const StateSpace z = discrete_delay(d, 0.01, 2);
    EXPECT_EQ(z.nx(), 2 * d);
    Matrix shifted = Matrix::Zero(u.rows(), 2);
    shifted.bottomRows(u.rows() - d) = u.topRows(u.rows() - d);
    EXPECT_TRUE(testing::matrices_near(testing::discrete_response(z, u), shifted, 0.0))
        << "d = " << d;
  }
}

// Oracle: the rounding rule of the header (exact: whole T/Ts only; up: ⌈T/Ts⌉), with T/Ts
// carrying a few ulps of decimal error (0.3/0.1 = 2.9999999999999996).
TEST(DelaySamples, RoundsAsDocumented) {
  EXPECT_EQ(delay_samples(0.3, 0.1), 3);
  EXPECT_EQ(delay_samples(1.0, 1.0 / 148.0), 148);
  EXPECT_EQ(delay_samples(0.0, 0.1), 0);
  EXPECT_EQ(delay_samples(0.25, 0.1, DelayRounding::up), 3);
  EXPECT_EQ(delay_samples(0.3, 0.1, DelayRounding::up), 3);
  try {
    (void)delay_samples(0.25, 0.1);
    FAIL() << "a delay of 2.5 samples was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("not a multiple of the sample time 0.1"));
    EXPECT_THAT(e.what(), HasSubstr("use 0.2 or 0.30000000000000004 s"));
  }
  EXPECT_THROW((void)delay_samples(-0.1, 0.1), InvalidArgument);
  EXPECT_THROW((void)delay_samples(0.1, 0.0), InvalidArgument);
  EXPECT_THROW((void)delay_samples(std::numeric_limits<double>::quiet_NaN(), 0.1), InvalidArgument);
}

// Oracle: a delayed discrete model's response is the undelayed one shifted (here a gain 2
// model: y[k] = 2 u[k − 3]); signal names and groups are kept.
TEST(DelayModel, DiscreteInputAndOutputDelaysShiftTheResponse) {
  const StateSpace gain = StateSpace::gain(Matrix::Constant(1, 1, 2.0), 0.1)
                              .with_input_names({"torque"})
                              .with_output_names({"tip"})
                              .with_input_groups({{"control", {0}}});
  Matrix u = Matrix::Zero(10, 1);
  u(0, 0) = 1.0;
  u(4, 0) = -0.5;
  Matrix expected = Matrix::Zero(10, 1);
  expected(3, 0) = 2.0;
  expected(7, 0) = -1.0;
  for (const StateSpace& delayed : {delay_input(gain, 0.3), delay_output(gain, 0.3)}) {
    EXPECT_EQ(delayed.nx(), 3);
    EXPECT_TRUE(testing::matrices_near(testing::discrete_response(delayed, u), expected, 0.0));
    EXPECT_EQ(delayed.input_names(), gain.input_names());
    EXPECT_EQ(delayed.output_names(), gain.output_names());
    EXPECT_EQ(delayed.input_groups(), gain.input_groups());
  }
  EXPECT_THROW((void)delay_input(gain, 0.25), InvalidArgument);
  EXPECT_EQ(delay_input(gain, 0.25, {.rounding = DelayRounding::up}).nx(), 3);
}

// Oracle: a continuous model with a Padé delay responds as G(jω)·R(jω) (series connection).
TEST(DelayModel, ContinuousDelayMultipliesByThePadeFactor) {
  const StateSpace lag(Matrix::Constant(1, 1, -2.0), Matrix::Constant(1, 1, 1.0),
                       Matrix::Constant(1, 1, 3.0));
  const double T = 0.1;
  const StateSpace delayed = delay_output(lag, T, {.pade_order = 3});
  EXPECT_EQ(delayed.nx(), 4);
  for (const double w : {0.1, 1.0, 10.0}) {
    const Complex expected = response(lag, w) * response(pade(T, 3), w);
    EXPECT_LE(std::abs(response(delayed, w) - expected), kResponseTol) << "w = " << w;
  }
}

// Oracle: the contract (order 1..10, T ≥ 0 finite; d ≥ 0, channels ≥ 1).
TEST(Delay, RejectsBadArguments) {
  EXPECT_THROW((void)pade(0.1, 0), InvalidArgument);
  EXPECT_THROW((void)pade(0.1, 11), InvalidArgument);
  EXPECT_THROW((void)pade(-0.1, 2), InvalidArgument);
  EXPECT_THROW((void)pade(std::numeric_limits<double>::infinity(), 2), InvalidArgument);
  EXPECT_EQ(pade(0.0, 3).nx(), 0);
  EXPECT_THROW((void)discrete_delay(-1, 0.1), InvalidArgument);
  EXPECT_THROW((void)discrete_delay(2, 0.1, 0), InvalidArgument);
  EXPECT_THROW((void)discrete_delay(2, 0.0), InvalidArgument);
}

}  // namespace
}  // namespace quell
