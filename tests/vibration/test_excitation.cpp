// Tests of the excitation generators. Oracles: the C++ standard's fixed value of mt19937_64's
// 10000th output, the moments of the uniform and normal distributions (tolerances from the
// sampling distribution of the estimates), Parseval through Welch for the PSD level, and the
// number of zero crossings of a chirp, 2∫f dt, from the integral of its frequency law.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"
#include "quell/signal/welch.hpp"
#include "quell/vibration/excitation.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

// Deviations of a sample moment beyond this many standard errors are a bug, not chance (p < 1e-6).
constexpr double kSigmas = 5.0;

double mean(const Vector& x) { return x.mean(); }
double variance(const Vector& x) { return (x.array() - x.mean()).square().mean(); }

int zero_crossings(const Vector& x) {
  int count = 0;
  for (Eigen::Index k = 1; k < x.size(); ++k) count += (x(k - 1) < 0.0) != (x(k) < 0.0);
  return count;
}

template <class F>
std::string message(F f) {
  return testing::thrown_message<InvalidArgument>(f);
}

TEST(Excitation, GridIsMatlabsColonRange) {
  // Oracle: MATLAB t = 0:0.01:10 has 1001 samples ending at 10 (thesis Appendix F).
  const Vector t = sample_times({.fs = 100.0, .duration = 10.0});
  ASSERT_EQ(t.size(), 1001);
  EXPECT_EQ(t(0), 0.0);
  EXPECT_DOUBLE_EQ(t(1000), 10.0);
}

TEST(Excitation, UniformTransformOfTheStandardsMt19937_64) {
  // Oracle: [rand.predef] — the 10000th output of a default-constructed mt19937_64 is
  // 9981545732273789042; the transform is (w >> 11)·2⁻⁵³.
  std::mt19937_64 engine(default_excitation_seed);
  for (int k = 1; k < 10000; ++k) (void)uniform_01(engine);
  EXPECT_EQ(uniform_01(engine), static_cast<double>(9981545732273789042ULL >> 11) * 0x1.0p-53);
}

TEST(Excitation, UniformNoiseHasTheMomentsOfUMinusAA) {
  // Oracle: U(−a, a) has mean 0, variance a²/3, Var(x²) = a⁴/5 − a⁴/9 = 4a⁴/45.
  constexpr double a = 0.01;
  const TimeSeries x = uniform_noise(a, {.fs = 100.0, .duration = 1000.0});
  const Vector v = x.values().col(0);
  const double n = static_cast<double>(v.size());
  EXPECT_EQ(x.names().front(), "u");
  EXPECT_GE(v.minCoeff(), -a);
  EXPECT_LT(v.maxCoeff(), a);
  EXPECT_NEAR(mean(v), 0.0, kSigmas * a / std::sqrt(3.0 * n));
  EXPECT_NEAR(variance(v), a * a / 3.0, kSigmas * std::sqrt(4.0 / 45.0 / n) * a * a);
}

TEST(Excitation, SameSeedSameSeriesOtherSeedOtherSeries) {
  // Oracle: the contract (a seeded, platform-independent transform).
  const SampleGrid grid{.fs = 50.0, .duration = 2.0};
  const TimeSeries a = uniform_noise(1.0, grid, 7), b = uniform_noise(1.0, grid, 7);
  const TimeSeries c = uniform_noise(1.0, grid, 8);
  EXPECT_EQ(a.values(), b.values());
  EXPECT_NE(a.values(), c.values());
  EXPECT_EQ(gaussian_noise(1.0, grid, 3).values(), gaussian_noise(1.0, grid, 3).values());
}

TEST(Excitation, GaussianNoiseHasNormalMoments) {
  // Oracle: N(0, σ²) has mean 0, variance σ² (Var(x²) = 2σ⁴), kurtosis 3 (its standard error
  // √(24/n)).
  constexpr double sigma = 2.5;
  const Vector v = gaussian_noise(sigma, {.fs = 1000.0, .duration = 200.0}).values().col(0);
  const double n = static_cast<double>(v.size());
  EXPECT_NEAR(mean(v), 0.0, kSigmas * sigma / std::sqrt(n));
  EXPECT_NEAR(variance(v), sigma * sigma, kSigmas * std::sqrt(2.0 / n) * sigma * sigma);
  const double kurtosis = (v.array() - v.mean()).pow(4).mean() / std::pow(variance(v), 2);
  EXPECT_NEAR(kurtosis, 3.0, kSigmas * std::sqrt(24.0 / n));
}

TEST(Excitation, GaussianNoiseOfAPsdLevelHasThatLevel) {
  // Oracle: the one-sided PSD of white noise of variance σ² sampled at fs is 2σ²/fs; Welch's
  // average of K segments (Hann, 50 % overlap) has relative standard error ≈ √(1.06/K) per bin;
  // over the M bins the mean level is checked (error / √M).
  constexpr double level = 1e-4, fs = 200.0;
  const Vector v =
      gaussian_noise(white_noise_sigma(level, fs), {.fs = fs, .duration = 500.0}).values().col(0);
  const Spectrum p =
      welch(v, {.fs = fs, .window = WindowType::hann, .nperseg = 1000, .noverlap = 500});
  const Eigen::Index bins = p.f.size() - 2;  // DC and Nyquist carry half the density
  const double segments = std::floor((static_cast<double>(v.size()) - 500.0) / 500.0);
  const double level_estimate = p.psd.col(0).segment(1, bins).mean();
  EXPECT_NEAR(level_estimate / level, 1.0,
              kSigmas * std::sqrt(1.06 / segments / static_cast<double>(bins)));
}

TEST(Excitation, SineIsTheClosedForm) {
  // Oracle: closed form at a quarter period.
  const TimeSeries s = sine(0.01, 2.0, {.fs = 8.0, .duration = 1.0, .name = "b"});
  EXPECT_EQ(s.names().front(), "b");
  EXPECT_NEAR(s.values()(1, 0), 0.01, 1e-17);  // t = 1/8: sin(π/2)
  EXPECT_NEAR(s.values()(2, 0), 0.0, 1e-17);   // t = 1/4: sin(π)
}

TEST(Excitation, ChirpsCrossZeroTwiceTheIntegralOfTheirFrequency) {
  // Oracle: sin θ crosses zero once per θ = π, so a chirp of frequency law f(t) crosses
  // 2∫₀ᵀ f dt times (± 1): linear (f0 + f1)T, logarithmic 2(f1 − f0)T/ln(f1/f0).
  const SampleGrid grid{.fs = 2000.0, .duration = 20.0};
  const Vector lin = swept_sine(1.0, 1.0, 50.0, SweepLaw::linear, grid).values().col(0);
  EXPECT_NEAR(zero_crossings(lin), (1.0 + 50.0) * 20.0, 1.0);
  const Vector lg = swept_sine(1.0, 1.0, 50.0, SweepLaw::logarithmic, grid).values().col(0);
  EXPECT_NEAR(zero_crossings(lg), 2.0 * 49.0 * 20.0 / std::log(50.0), 1.0);
}

TEST(Excitation, SteppedSineDwellsAtEachFrequencyWithContinuousPhase) {
  // Oracle: 2 f dwell zero crossings per step; continuity: no jump larger than one step of the
  // fastest sine, 2π f_max/fs·amplitude.
  const TimeSeries s = stepped_sine(1.0, {2.0, 5.0, 10.0}, 2.0, {.fs = 1000.0});
  const Vector v = s.values().col(0);
  ASSERT_EQ(v.size(), 6001);  // duration = 3 dwells
  EXPECT_NEAR(zero_crossings(v.segment(0, 2000)), 8, 1);
  EXPECT_NEAR(zero_crossings(v.segment(2000, 2000)), 20, 1);
  EXPECT_NEAR(zero_crossings(v.segment(4000, 2000)), 40, 1);
  const double largest_jump = (v.tail(6000) - v.head(6000)).cwiseAbs().maxCoeff();
  EXPECT_LE(largest_jump, 2.0 * std::numbers::pi * 10.0 / 1000.0);
}

TEST(Excitation, BadInputsNameTheArgument) {
  EXPECT_THAT(message([] { (void)uniform_noise(1.0, {.fs = 0.0}); }), HasSubstr("fs must be > 0"));
  EXPECT_THAT(message([] { (void)uniform_noise(1.0, {.fs = -5.0}); }), HasSubstr("got -5"));
  EXPECT_THAT(message([] { (void)uniform_noise(-1.0, {}); }), HasSubstr("amplitude"));
  EXPECT_THAT(message([] { (void)gaussian_noise(1.0, {.duration = -1.0}); }),
              HasSubstr("duration"));
  EXPECT_THAT(message([] { (void)swept_sine(1.0, 0.0, 10.0, SweepLaw::logarithmic, {}); }),
              HasSubstr("logarithmic sweep needs f0, f1 > 0"));
  EXPECT_THAT(message([] { (void)stepped_sine(1.0, {}, 1.0, {}); }), HasSubstr("empty"));
  EXPECT_THAT(message([] { (void)parse_sweep_law("cubic"); }), HasSubstr("valid: linear"));
}

}  // namespace
}  // namespace quell
