// resample_uniform. Oracles: closed forms — linear interpolation is exact for a line, and its
// error for a smooth signal is at most h²/8 · max|x″| (h the largest step; de Boor, A Practical
// Guide to Splines, 2001, ch. II, eq. (2.7)).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "quell/base/error.hpp"
#include "quell/lti/time_series.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Timestamps of a 148 Hz microcontroller loop with up to ±30 % jitter on each step (seeded).
Vector jittery_times(Eigen::Index samples) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> jitter(0.7, 1.3);
  Vector t(samples);
  t(0) = 0.25;
  for (Eigen::Index k = 1; k < samples; ++k) t(k) = t(k - 1) + jitter(rng) / 148.0;
  return t;
}

TEST(ResampleUniform, JitteryLinearSamplesBecomeExactUniformSamples) {
  const Vector t = jittery_times(1500);
  Matrix x(t.size(), 2);
  x << 3.0 - 2.0 * t.array(), 0.5 * t.array() + 1.0;
  const TimeSeries uniform = resample_uniform(TimeSeries(t, x, "y"), 100.0);
  EXPECT_TRUE(uniform.is_uniform(1e-9));
  EXPECT_NEAR(uniform.sample_time(), 0.01, 1e-15);
  EXPECT_EQ(uniform.t()(0), 0.25);
  EXPECT_LE(uniform.t()(uniform.samples() - 1), t(t.size() - 1));
  EXPECT_GT(uniform.t()(uniform.samples() - 1) + 0.01, t(t.size() - 1));
  for (Eigen::Index k = 0; k < uniform.samples(); ++k) {
    const double tk = uniform.t()(k);
    EXPECT_NEAR(uniform.values()(k, 0), 3.0 - 2.0 * tk, 1e-13);
    EXPECT_NEAR(uniform.values()(k, 1), 0.5 * tk + 1.0, 1e-13);
  }
  EXPECT_EQ(uniform.names(), (std::vector<std::string>{"y1", "y2"}));
}

TEST(ResampleUniform, ASmoothSignalIsWithinTheInterpolationBound) {
  const Vector t = jittery_times(1500);
  const double w = 2 * std::numbers::pi * 2.0;  // a 2 Hz sine
  const Matrix x = (w * t.array()).sin().matrix();
  const TimeSeries uniform = resample_uniform(TimeSeries(t, x, "y"), 148.0);
  double h = 0.0;
  for (Eigen::Index k = 1; k < t.size(); ++k) h = std::max(h, t(k) - t(k - 1));
  const double bound = h * h / 8 * w * w;
  for (Eigen::Index k = 0; k < uniform.samples(); ++k)
    EXPECT_LE(std::abs(uniform.values()(k, 0) - std::sin(w * uniform.t()(k))), bound) << k;
  EXPECT_THAT([&] { resample_uniform(TimeSeries(t, x, "y"), 0.0); },
              ThrowsMessage<InvalidArgument>(HasSubstr("fs must be positive, got 0")));
}

// Three samples whose last time jumps to 1e12 s (a corrupted timestamp): at 100 Hz the grid
// would be 1e14 samples, 800 TB; refused before anything is allocated, naming the limit.
TEST(ResampleUniform, AGridBeyondTheLimitIsRefusedBeforeAllocation) {
  const TimeSeries jump((Vector(3) << 0.0, 1.0, 1e12).finished(), Matrix::Ones(3, 1), "y");
  EXPECT_THAT([&] { resample_uniform(jump, 100.0); },
              ThrowsMessage<InvalidArgument>(HasSubstr("more than the limit of 10000000")));
  // A grid just below the limit is made: 0 … 99999 s at 100 Hz, 9999901 samples.
  const TimeSeries below((Vector(3) << 0.0, 1.0, 99999.0).finished(), Matrix::Ones(3, 1), "y");
  EXPECT_EQ(resample_uniform(below, 100.0).samples(), 9'999'901);
}

}  // namespace
}  // namespace quell
