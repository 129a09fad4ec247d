// Tests of spectrum peak picking. Oracles: quadratic interpolation is exact on a sampled
// parabola (closed form vertex); a sine on a bin of a rectangular-window spectrum has symmetric
// (zero) neighbours, so the interpolated peak is the bin itself.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"
#include "quell/signal/fft.hpp"
#include "quell/signal/spectrum_peaks.hpp"

namespace quell {
namespace {

using Eigen::VectorXd;

TEST(SpectrumPeaks, ParabolicInterpolationIsExactOnAParabola) {
  // y = 5 − 3(f − 2.3)² on f = 0, 0.5, ..., 5: vertex (2.3, 5).
  const VectorXd f = VectorXd::LinSpaced(11, 0.0, 5.0);
  const VectorXd y = 5.0 - 3.0 * (f.array() - 2.3).square();
  const auto peaks = find_spectrum_peaks(f, y);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_NEAR(peaks[0].frequency, 2.3, 1e-14);
  EXPECT_NEAR(peaks[0].value, 5.0, 1e-14);
  EXPECT_EQ(peaks[0].index, 5);  // f = 2.5 is the largest sample
}

TEST(SpectrumPeaks, SortedLargestFirstWithThresholdAndCount) {
  VectorXd y(10);
  y << 4, 1, 0, 3, 0, 2, 0, 0.5, 0.2, 0.1;  // maxima at 3, 5, 7; the end sample 0 is no peak
  const VectorXd f = VectorXd::LinSpaced(10, 0.0, 9.0);
  auto peaks = find_spectrum_peaks(f, y);
  ASSERT_EQ(peaks.size(), 3u);
  EXPECT_EQ(peaks[0].index, 3);
  EXPECT_EQ(peaks[1].index, 5);
  EXPECT_EQ(peaks[2].index, 7);
  EXPECT_EQ(find_spectrum_peaks(f, y, {.threshold = 1.5}).size(), 2u);
  peaks = find_spectrum_peaks(f, y, {.max_peaks = 1});
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_EQ(peaks[0].index, 3);
}

TEST(SpectrumPeaks, FlatTopCountsOnceAndARisingShoulderNotAtAll) {
  VectorXd y(8);
  y << 0, 2, 2, 1, 1, 1.5, 1.5, 3;  // a top at 1–2; 5–6 is a shoulder of the rise to 3
  const auto peaks = find_spectrum_peaks(VectorXd::LinSpaced(8, 0.0, 7.0), y);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_EQ(peaks[0].index, 1);
  EXPECT_DOUBLE_EQ(peaks[0].frequency, 1.5);  // half a bin right: the top's centre
}

TEST(SpectrumPeaks, SineOnABinIsFoundAtItsFrequencyWithItsAmplitude) {
  const double fs = 128.0;
  Eigen::MatrixXd x(256, 1);
  for (Eigen::Index k = 0; k < 256; ++k)
    x(k, 0) = 1.5 * std::sin(2 * std::numbers::pi * 20.0 * static_cast<double>(k) / fs) +
              0.5 * std::cos(2 * std::numbers::pi * 41.5 * static_cast<double>(k) / fs);
  const AmplitudeSpectrum s = amplitude_spectrum(x, fs);
  const auto peaks = find_spectrum_peaks(s.f, s.amplitude.col(0), {.threshold = 0.1});
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0].frequency, 20.0, 1e-12);
  EXPECT_NEAR(peaks[0].value, 1.5, 1e-12);
  EXPECT_NEAR(peaks[1].frequency, 41.5, 1e-12);
}

TEST(SpectrumPeaks, BadInputsThrow) {
  EXPECT_THROW(find_spectrum_peaks(VectorXd::Zero(3), VectorXd::Zero(4)), InvalidArgument);
  EXPECT_THROW(find_spectrum_peaks(VectorXd::Zero(2), VectorXd::Zero(2)), InvalidArgument);
  EXPECT_THROW(find_spectrum_peaks(VectorXd::Zero(3), VectorXd::Zero(3)), InvalidArgument);
}

}  // namespace
}  // namespace quell
