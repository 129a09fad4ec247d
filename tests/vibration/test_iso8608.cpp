// Tests of the ISO 8608 road profiles. Oracles: the class table of ISO 8608 (geometric means
// 16·4^k ×10⁻⁶ m³), the closed-form band integral against a quadrature, Parseval (the mean square
// of the sum of cosines is Σ A²/2), Welch's estimate of the generated PSD against Gd within its
// sampling error, and central differences for the derivatives.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"
#include "quell/signal/welch.hpp"
#include "quell/vibration/iso8608.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace iso8608_test {
namespace {

using ::testing::HasSubstr;

constexpr double kSigmas = 5.0;  // a sampling deviation beyond 5 standard errors is a bug
// Parseval on the DFT grid is exact; what remains is the rounding of N-term sums.
constexpr double kParseval = 1e-12;

template <class F>
std::string message(F f) {
  return testing::thrown_message<InvalidArgument>(f);
}

TEST(Iso8608, ClassTableQuadruplesFromA) {
  // Oracle: ISO 8608 Table 1, geometric means: A 16e-6 m³, ×4 per class, H 262144e-6 m³.
  EXPECT_DOUBLE_EQ(iso8608_gd0(RoadClass::A), 16e-6);
  EXPECT_DOUBLE_EQ(iso8608_gd0(RoadClass::C), 256e-6);
  EXPECT_DOUBLE_EQ(iso8608_gd0(RoadClass::H), 262144e-6);
  for (int k = 1; k < 8; ++k)
    EXPECT_DOUBLE_EQ(iso8608_gd0(static_cast<RoadClass>(k)),
                     4.0 * iso8608_gd0(static_cast<RoadClass>(k - 1)));
  EXPECT_EQ(parse_road_class("c"), RoadClass::C);
  EXPECT_EQ(to_char(parse_road_class("H")), 'H');
  EXPECT_THAT(message([] { (void)parse_road_class("I"); }),
              HasSubstr("unknown road class 'I' (valid: A, B, C, D, E, F, G, H)"));
}

TEST(Iso8608, VarianceIsTheBandIntegralOfGd) {
  // Oracle: composite Simpson rule in log n (the integrand Gd(n)·n is smooth there), 2000 panels.
  for (const double w : {2.0, 1.0, 2.5}) {
    const Iso8608Options o{.road_class = RoadClass::D, .waviness = w};
    const int panels = 2000;
    const double a = std::log(o.n_min), b = std::log(o.n_max), h = (b - a) / panels;
    double sum = 0.0;
    for (int k = 0; k <= panels; ++k) {
      const double n = std::exp(a + h * k);
      sum += (k == 0 || k == panels ? 1 : (k % 2 ? 4 : 2)) * iso8608_psd(o, n) * n;
    }
    EXPECT_NEAR(iso8608_variance(o) / (sum * h / 3.0), 1.0, 1e-10) << "w = " << w;
  }
  // ISO 8608 class C over 0.011…2.83 cycles/m: σ² = 256e-6·0.01·(1/0.011 − 1/2.83).
  EXPECT_NEAR(iso8608_variance({}), 256e-6 * 0.01 * (1.0 / 0.011 - 1.0 / 2.83), 1e-18);
}

TEST(Iso8608, ProfileMeanSquareIsTheVarianceExactly) {
  // Oracle: Parseval — the bins partition the band, so Σ A_k²/2 = ∫ Gd dn, and the mean square
  // of a sum of cosines on the DFT grid is Σ A_k²/2 exactly.
  const Iso8608Options o{.road_class = RoadClass::C, .speed = 5.0};
  for (const double duration : {60.0, 60.005}) {  // even and odd N
    const Vector z = iso8608_profile(o, {.fs = 100.0, .duration = duration}).values().col(0);
    EXPECT_NEAR(z.squaredNorm() / static_cast<double>(z.size()) / iso8608_variance(o), 1.0,
                kParseval)
        << duration;
    EXPECT_NEAR(z.mean(), 0.0, 1e-15);
  }
}

TEST(Iso8608, WelchPsdMatchesTheClassWithinItsSamplingError) {
  // Oracle: Gd(f) = Gd(n)/v at n = f/v. Welch (Hann, 50 % overlap, K segments) has relative
  // standard error ≈ √(1.06/K) per bin; each bin away from the band edges is checked against
  // 5 of those, and their mean against 5/√M. Hann rather than Hamming: its sidelobes fall fast
  // enough that the 48 dB slope of the band does not leak into the upper bins.
  const Iso8608Options o{.road_class = RoadClass::C, .speed = 10.0};  // 0.11 … 28.3 Hz
  const double fs = 100.0;
  const Vector z = iso8608_profile(o, {.fs = fs, .duration = 600.0}).values().col(0);
  const Eigen::Index nperseg = 1000;
  const Spectrum p =
      welch(z, {.fs = fs, .window = WindowType::hann, .nperseg = nperseg, .noverlap = nperseg / 2});
  const double segments =
      std::floor(static_cast<double>(z.size() - nperseg / 2) / static_cast<double>(nperseg / 2));
  const double per_bin = std::sqrt(1.06 / segments);
  double sum = 0.0;
  int bins = 0;
  for (Eigen::Index k = 0; k < p.f.size(); ++k) {
    const double f = p.f(k);
    if (f < 1.0 || f > 25.0) continue;
    const double ratio = p.psd(k, 0) / (iso8608_psd(o, f / o.speed) / o.speed);
    EXPECT_NEAR(ratio, 1.0, kSigmas * per_bin) << "f = " << f;
    sum += ratio;
    ++bins;
  }
  EXPECT_NEAR(sum / bins, 1.0, kSigmas * per_bin / std::sqrt(bins));
  // Above the band (35 … 50 Hz) only leakage: far below the band's top level.
  const double top = iso8608_psd(o, o.n_max) / o.speed;
  for (Eigen::Index k = 0; k < p.f.size(); ++k)
    if (p.f(k) > 35.0) {
      EXPECT_LT(p.psd(k, 0), 1e-3 * top) << "f = " << p.f(k);
    }
}

TEST(Iso8608, DerivativesAreTheProfilesRates) {
  // Oracle: central differences, whose relative error for a component of frequency f is
  // (2πf/fs)²/6 ≤ 1.3e-3 at the band's top (28.3 Hz) and fs = 2000 Hz.
  const Iso8608Options o{.speed = 10.0, .derivatives = true};
  const double fs = 2000.0;
  const TimeSeries s = iso8608_profile(o, {.fs = fs, .duration = 20.0, .name = "zb"});
  ASSERT_EQ(s.channels(), 3);
  EXPECT_EQ(s.names()[1], "zb_vel");
  EXPECT_EQ(s.names()[2], "zb_acc");
  const double bound = std::pow(2.0 * std::numbers::pi * 28.3 / fs, 2) / 6.0;
  for (int p = 1; p <= 2; ++p) {
    const Vector x = s.values().col(p - 1), dx = s.values().col(p);
    const Eigen::Index n = x.size();
    const Vector central = (x.tail(n - 2) - x.head(n - 2)) * (fs / 2.0);
    const Vector exact = dx.segment(1, n - 2);
    EXPECT_LT((central - exact).norm() / exact.norm(), bound) << "derivative " << p;
  }
}

TEST(Iso8608, SeedChoosesThePhasesOnly) {
  // Oracle: the contract — same seed same profile, another seed another profile of the same
  // variance (Parseval).
  const SampleGrid grid{.fs = 100.0, .duration = 30.0};
  const Iso8608Options o{};
  const Vector a = iso8608_profile(o, grid, 1).values().col(0);
  const Vector b = iso8608_profile(o, grid, 2).values().col(0);
  EXPECT_EQ(a, iso8608_profile(o, grid, 1).values().col(0));
  EXPECT_GT((a - b).norm(), 0.1 * a.norm());
  EXPECT_NEAR(a.squaredNorm() / b.squaredNorm(), 1.0, kParseval);
}

TEST(Iso8608, BadInputsNameTheOption) {
  const SampleGrid grid{.fs = 100.0, .duration = 10.0};
  EXPECT_THAT(message([&] { (void)iso8608_profile({.speed = 0.0}, grid); }),
              HasSubstr("speed must be > 0"));
  EXPECT_THAT(message([&] { (void)iso8608_profile({.speed = -3.0}, grid); }), HasSubstr("-3"));
  EXPECT_THAT(message([&] { (void)iso8608_profile({.n_min = 3.0}, grid); }),
              HasSubstr("0 < n_min < n_max"));
  EXPECT_THAT(message([&] { (void)iso8608_profile({.speed = 20.0}, grid); }),
              HasSubstr("exceeds the Nyquist frequency"));
  EXPECT_THAT(message([&] { (void)iso8608_profile({.speed = 1.0}, grid); }),
              HasSubstr("lengthen the duration"));
  EXPECT_THAT(message([&] { (void)iso8608_profile({}, {.fs = 0.0}); }), HasSubstr("fs"));
}

}  // namespace
}  // namespace iso8608_test
}  // namespace quell
