// Brent's method against closed-form maxima: a parabola, the resonance peak of a lightly damped
// mode (the peak of |1/(ω₀² − ω² + 2jζω₀ω)| is at ω₀√(1 − 2ζ²) with value 1/(2ζ√(1 − ζ²)ω₀²)),
// a monotone function (maximum at an end), and golden-section search as the count to beat.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "quell/base/error.hpp"
#include "quell/linalg/brent_maximum.hpp"
#include "quell/linalg/golden_section.hpp"

namespace quell {
namespace {

// The value at a smooth maximum is exact to rounding: a location error δ costs (δ/h)² of the
// value for a peak of half-width h, and Brent locates it to ~1e-8 h.
constexpr double kValueTol = 1e-14;

TEST(BrentMaximum, FindsTheVertexOfAParabola) {
  int calls = 0;
  const auto f = [&](double x) {
    ++calls;
    return 3.0 - (x - 0.3) * (x - 0.3);
  };
  const BrentMaximum m = brent_maximum(f, -2.0, 5.0);
  EXPECT_NEAR(m.x, 0.3, 1e-7);
  EXPECT_NEAR(m.value, 3.0, kValueTol);
  EXPECT_LE(calls, 10);  // exact on a parabola after the first fit
}

TEST(BrentMaximum, FindsALightlyDampedResonanceFasterThanGoldenSection) {
  const double w0 = 5000.0, zeta = 5e-5, half = zeta * w0;
  int calls = 0;
  const auto gain = [&](double w) {
    ++calls;
    return 1.0 / std::abs(std::complex<double>(w0 * w0 - w * w, 2 * zeta * w0 * w));
  };
  const double peak_w = w0 * std::sqrt(1 - 2 * zeta * zeta);
  const double peak = 1.0 / (2 * zeta * std::sqrt(1 - zeta * zeta) * w0 * w0);
  const BrentMaximum m = brent_maximum(gain, peak_w - 2 * half, peak_w + 1.5 * half);
  EXPECT_NEAR(m.value / peak, 1.0, kValueTol);
  EXPECT_NEAR(m.x, peak_w, 1e-6 * half);
  const int brent_calls = calls;
  calls = 0;
  const GoldenSectionMaximum g =
      golden_section_maximum(gain, peak_w - 2 * half, peak_w + 1.5 * half, 1e-12);
  EXPECT_NEAR(g.value / peak, 1.0, kValueTol);
  EXPECT_LT(2 * brent_calls, calls) << "Brent " << brent_calls << ", golden " << calls;
}

TEST(BrentMaximum, MonotoneFunctionPeaksAtTheEnd) {
  const BrentMaximum m = brent_maximum([](double x) { return std::exp(x); }, 1.0, 2.0);
  EXPECT_NEAR(m.x, 2.0, 1e-7);
  EXPECT_LE(m.value, std::exp(2.0));  // a value the function takes, never above its maximum
  EXPECT_NEAR(m.value, std::exp(2.0), 1e-6);
}

TEST(BrentMaximum, DegenerateAndInvalidIntervals) {
  const BrentMaximum m = brent_maximum([](double x) { return x * x; }, 2.0, 2.0);
  EXPECT_EQ(m.x, 2.0);
  EXPECT_EQ(m.value, 4.0);
  EXPECT_THROW(brent_maximum([](double x) { return x; }, 1.0, 0.0), InvalidArgument);
  EXPECT_THROW(brent_maximum([](double x) { return x; }, 0.0, INFINITY), InvalidArgument);
}

}  // namespace
}  // namespace quell
