// Tests of the data handling before identification: detrend, decimate, clipping and outliers.
// Oracles: closed forms (a line plus a zero-mean, zero-slope signal gives that signal back; a
// decimated in-band sine is the sine at the kept samples scaled by |H(e^{jω})|² of the filter's
// coefficients, phase 0), and seeded records with clipped runs and spikes placed by index.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "quell/base/error.hpp"
#include "quell/signal/decimate.hpp"
#include "quell/signal/detrend.hpp"
#include "quell/signal/fir1.hpp"
#include "quell/signal/sample_checks.hpp"

namespace quell {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Rounding in sums of 1000 samples of size ~10.
constexpr double kRounding = 1e-12;

// The parabola (k − k̄)² minus its mean has zero mean and, being even about k̄, zero slope: detrend
// of it plus a constant or a line gives it back.
TEST(Detrend, RemovesAMeanOrALineExactly) {
  const Index n = 1000;
  const VectorXd k = VectorXd::LinSpaced(n, 0.0, double(n - 1));
  // Zero mean and zero slope: an even function of k − (n−1)/2 with zero mean.
  const VectorXd centred = k.array() - double(n - 1) / 2;
  const VectorXd signal = (centred.array().square() - centred.squaredNorm() / double(n)).matrix();
  MatrixXd x(n, 2);
  x.col(0) = signal.array() + 3.5;                     // a mean
  x.col(1) = signal.array() + 2.0 - 0.01 * k.array();  // a line
  const MatrixXd mean_removed = detrend(x, Trend::mean);
  EXPECT_LT((mean_removed.col(0) - signal).cwiseAbs().maxCoeff(),
            kRounding * signal.cwiseAbs().maxCoeff());
  const MatrixXd line_removed = detrend(x, Trend::linear);
  EXPECT_LT((line_removed.col(0) - signal).cwiseAbs().maxCoeff(),
            kRounding * signal.cwiseAbs().maxCoeff());
  EXPECT_LT((line_removed.col(1) - signal).cwiseAbs().maxCoeff(),
            kRounding * signal.cwiseAbs().maxCoeff());
  EXPECT_THAT([&] { detrend(MatrixXd::Ones(1, 1), Trend::linear); },
              ThrowsMessage<InvalidArgument>(HasSubstr("at least 2 samples, got 1")));
  EXPECT_THAT([] { parse_trend("quadratic"); },
              ThrowsMessage<InvalidArgument>(HasSubstr("expected 'mean' or 'linear'")));
}

TEST(Decimate, AnInBandSineKeepsItsPhaseScaledByTheSquaredFilterGain) {
  const Index n = 4000, factor = 4, order = 30;
  const double omega = 2 * std::numbers::pi * 0.03, phase = 0.7;  // 0.24 of the new Nyquist
  const VectorXd k = VectorXd::LinSpaced(n, 0.0, double(n - 1));
  const VectorXd x = (omega * k.array() + phase).sin();
  const MatrixXd y = decimate(x, factor);
  ASSERT_EQ(y.rows(), n / factor);
  const VectorXd b = fir1(order, VectorXd::Constant(1, 1.0 / factor), FirType::lowpass);
  std::complex<double> h = 0.0;
  for (Index i = 0; i < b.size(); ++i) h += b(i) * std::polar(1.0, -omega * double(i));
  const double gain = std::norm(h);  // filtfilt: |H|², zero phase
  EXPECT_NEAR(gain, 1.0, 2e-2);      // fir1(30)'s passband ripple, squared: measured 1.0106
  // Away from the ends (3·order samples of reflection each side) the FIR outputs are exact.
  for (Index j = 3 * order / factor + 1; j < y.rows() - 3 * order / factor - 1; ++j)
    EXPECT_NEAR(y(j, 0), gain * std::sin(omega * double(j * factor) + phase), 1e-12) << j;
  EXPECT_EQ(decimate(x, 1), MatrixXd(x));
  EXPECT_THAT([&] { decimate(x, 0); },
              ThrowsMessage<InvalidArgument>(HasSubstr("factor must be >= 1, got 0")));
}

TEST(Decimate, AToneAboveTheNewNyquistIsSuppressed) {
  // 0.4 cycles/sample decimated by 4 (new Nyquist 0.125) would alias to 0.1: fir1(30, 0.25)'s
  // stopband (Hamming, ~−53 dB) squared by filtfilt leaves < 1e-4 of it.
  const VectorXd k = VectorXd::LinSpaced(4000, 0.0, 3999.0);
  const VectorXd x = (2 * std::numbers::pi * 0.4 * k.array()).sin();
  const MatrixXd y = decimate(x, 4);
  EXPECT_LT(y.middleRows(100, 800).cwiseAbs().maxCoeff(), 1e-4);
}

// A 10-bit ADC record (0..1023) of a sine driven past both rails.
TEST(FindClipping, ReportsTheClippedSamplesByIndex) {
  const Index n = 600;
  VectorXd x(n);
  for (Index k = 0; k < n; ++k)
    x(k) = std::clamp(std::round(511.5 + 700 * std::sin(2 * std::numbers::pi * k / 200.0)), 0.0,
                      1023.0);
  MatrixXd record(n, 2);
  record << x, VectorXd::LinSpaced(n, -1.0, 1.0);  // a ramp: its extremes are single samples
  const std::vector<ClippedSamples> clipped = find_clipping(record);
  ASSERT_EQ(clipped.size(), 2u);
  EXPECT_EQ(clipped[0].column, 0);
  EXPECT_EQ(clipped[0].level, 1023.0);
  EXPECT_EQ(clipped[1].level, 0.0);
  // Closed form: 511.5 + 700 sin θ ≥ 1022.5 for sin θ ≥ 0.73, θ ∈ [0.8183, 2.3233] rad,
  // k = 200θ/2π ∈ [26.05, 73.95]: samples 27..73 of every period of 200 (47 of them).
  std::vector<Index> expected;
  for (const Index start : {0, 200, 400})
    for (Index k = start + 27; k <= start + 73; ++k) expected.push_back(k);
  EXPECT_EQ(clipped[0].samples, expected);
  EXPECT_EQ(clipped[1].samples.size(), 3u * 47u);
  EXPECT_EQ(clipped[1].samples.front(), 127);
  EXPECT_THAT([&] { find_clipping(record, 1); },
              ThrowsMessage<InvalidArgument>(HasSubstr("run length must be >= 2, got 1")));
}

// A pseudo-random binary input (seeded, held for runs of 1..8 samples) has only its two levels:
// no sample lies between them, so nothing is held at a rail. The same signal with one sample
// between its levels is a signal that sits at its rails, and is reported.
TEST(FindClipping, ABinaryInputIsNotClipped) {
  std::mt19937 random(22);
  std::uniform_int_distribution<int> hold(1, 8);
  VectorXd x(1000);
  double level = 3.41;
  for (Index k = 0; k < x.size();) {
    for (int h = hold(random); h > 0 && k < x.size(); --h) x(k++) = level;
    level = level == 3.41 ? 6.41 : 3.41;
  }
  EXPECT_TRUE(find_clipping(x).empty());
  x(500) = 5.0;
  EXPECT_FALSE(find_clipping(x).empty());
}

TEST(FindClipping, AQuantizedSineWithinTheRailsIsNotClipped) {
  // 1 Hz at 148 Hz, amplitude 500 steps: at most ~3 samples at its peak code (kClippingRun's
  // estimate).
  VectorXd x(1480);
  for (Index k = 0; k < x.size(); ++k)
    x(k) = std::round(511.5 + 500 * std::sin(2 * std::numbers::pi * double(k) / 148.0 + 0.1));
  EXPECT_TRUE(find_clipping(x).empty());
}

TEST(FindOutliers, FindsSpikesInNoiseAndInQuantizedData) {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  MatrixXd x(5000, 2);
  for (Index k = 0; k < x.rows(); ++k) {
    x(k, 0) = std::sin(0.001 * double(k)) + 0.01 * normal(rng);
    x(k, 1) = std::round(200 * std::sin(0.003 * double(k)));  // quantized, flat windows
  }
  x(1234, 0) += 0.5;  // 50 noise deviations
  x(4000, 0) -= 0.3;
  x(2500, 1) += 100.0;  // 100 quantization steps
  const std::vector<Outliers> found = find_outliers(x);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].column, 0);
  EXPECT_THAT(found[0].samples, ElementsAre(1234, 4000));
  EXPECT_EQ(found[1].column, 1);
  EXPECT_THAT(found[1].samples, ElementsAre(2500));
  EXPECT_THAT([&] { find_outliers(x, {.half_window = 0}); },
              ThrowsMessage<InvalidArgument>(HasSubstr("half_window must be >= 1")));
}

}  // namespace
}  // namespace quell
