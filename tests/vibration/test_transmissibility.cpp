// Tests of the displacement transmissibility. Oracles: thesis eq. 2-6 (the closed form of the
// base-excited SDOF oscillator) and its peak r = √(√(1+8ζ²)−1)/(2ζ); the closed form
// T(s) = 1 − s² Σ φₖΓₖ/(s² + 2ζωₖs + ωₖ²) of a modal model (Chopra 13.1); a second method (the
// base-displacement model's own frequency response); and, for random excitation, eq. 2-6 against
// Welch's estimate from an lsim simulation, within the estimate's error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/vibration/excitation.hpp"
#include "quell/vibration/transmissibility.hpp"
#include "quell/vibration/transmissibility_peaks.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace transmissibility_test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Frequency responses from a Hessenberg solve against closed forms: a few ulps times the
// condition of jωI − A, at most ~1/ζ near a resonance (ζ = 5e-5 below).
constexpr double kHarmonic = 1e-9;
// The peak search's bracket shrinks to 1e-12 of 10|Re λ|; the flat top makes T accurate to the
// square of that, ω to about √ε relative.
constexpr double kPeakFrequency = 1e-7;
constexpr double kPeakMagnitude = 1e-10;

// m ë + c(ė − ḃ) + k(e − b) = 0 in quell's form: z = e − b, z̈ + 2ζωₙż + ωₙ²z = −a_b, base
// states ab_x, ab_v, output e = z + x_b (absolute displacement).
StateSpace sdof(double wn, double zeta) {
  Matrix A = Matrix::Zero(4, 4), B = Matrix::Zero(4, 1), C = Matrix::Zero(1, 4);
  A(0, 1) = 1.0;
  A(1, 0) = -wn * wn;
  A(1, 1) = -2.0 * zeta * wn;
  A(2, 3) = 1.0;
  B(1, 0) = -1.0;
  B(3, 0) = 1.0;
  C(0, 0) = 1.0;
  C(0, 2) = 1.0;
  return StateSpace(A, B, C).with_input_names({"ab"}).with_output_names({"e"}).with_state_names(
      {"z", "z_dot", "ab_x", "ab_v"});
}

constexpr double kZeta = 5e-5;  // the thesis's modal damping
const Eigen::Vector3d kOmega(2.0 * kTwoPi, 9.0 * kTwoPi, 31.0 * kTwoPi);
const Eigen::Vector3d kPhi(0.8, -0.5, 0.3);    // mode rows at tip:uy
const Eigen::Vector3d kGamma(0.6, 0.35, 0.2);  // participation factors in uy

ModalPlant three_modes(const char* output = "tip=tip:uy") {
  const ModalModel m =
      ModalModel(kOmega, {"tip:uy"}, kPhi.transpose()).with_participation("uy", kGamma.transpose());
  return modal_state_space(m, {parse_input_spec("ab=base(uy):disturbance")},
                           {parse_output_spec(output)}, ModalDamping::uniform(kZeta));
}

double closed_form(double w) {
  const std::complex<double> s(0.0, w);
  std::complex<double> sum = 0.0;
  for (int k = 0; k < 3; ++k)
    sum += kPhi(k) * kGamma(k) / (s * s + 2.0 * kZeta * kOmega(k) * s + kOmega(k) * kOmega(k));
  return std::abs(1.0 - s * s * sum);
}

template <class F>
std::string message(F f) {
  return testing::thrown_message<InvalidArgument>(f);
}

TEST(SdofTransmissibility, ClosedFormValues) {
  // Oracle: eq. 2-6 at r = 0 (T = 1), r = √2 (T = 1 for every ζ), r = 1 (√(1+4ζ²)/(2ζ)).
  EXPECT_DOUBLE_EQ(sdof_transmissibility(0.0, 0.1), 1.0);
  for (const double zeta : {0.0, 0.05, 0.7})
    EXPECT_NEAR(sdof_transmissibility(std::sqrt(2.0), zeta), 1.0, 1e-15);
  EXPECT_NEAR(sdof_transmissibility(1.0, 0.05), std::sqrt(1.01) / 0.1, 1e-13);
  EXPECT_THAT(message([] { (void)sdof_transmissibility(-1.0, 0.1); }), HasSubstr("r must be"));
}

TEST(SdofTransmissibility, PeakRatioSolvesTheStationarityCondition) {
  // Oracle: 2ζ²r⁴ + r² − 1 = 0, and T is lower on either side.
  for (const double zeta : {1e-4, 0.05, 0.3}) {
    const double r = sdof_transmissibility_peak_ratio(zeta);
    EXPECT_NEAR(2 * zeta * zeta * std::pow(r, 4) + r * r - 1.0, 0.0, 1e-15);
    EXPECT_GT(sdof_transmissibility(r, zeta), sdof_transmissibility(r * (1 + 1e-4), zeta));
    EXPECT_GT(sdof_transmissibility(r, zeta), sdof_transmissibility(r * (1 - 1e-4), zeta));
  }
}

TEST(HarmonicTransmissibility, SdofMatchesEquation2_6AtEveryFrequency) {
  // Oracle: thesis eq. 2-6, over the thesis's 0.1–100 Hz.
  for (const double zeta : {0.02, kZeta}) {
    const double fn = 5.0;
    const Vector f = logspace_hz(0.1, 100.0, 1000);
    const TransmissibilityCurve t =
        harmonic_transmissibility(sdof(kTwoPi * fn, zeta), "ab", "e", f);
    double worst = 0.0;
    for (Eigen::Index k = 0; k < f.size(); ++k) {
      const double expected = sdof_transmissibility(f(k) / fn, zeta);
      worst = std::max(worst, std::abs(t.magnitude(k) / expected - 1.0));
    }
    EXPECT_LT(worst, kHarmonic) << "zeta = " << zeta;
  }
}

TEST(HarmonicTransmissibility, ModalModelMatchesTheClosedForm) {
  // Oracle: T = |1 − s² Σ φₖΓₖ/(s² + 2ζωₖs + ωₖ²)|, the absolute response of a base-excited
  // modal model (quell's modal_state_space builds b = −Γ, and the base states).
  const ModalPlant plant = three_modes();
  const Vector f = logspace_hz(0.1, 100.0, 2000);
  const TransmissibilityCurve t = harmonic_transmissibility(plant.sys, "ab", "tip", f);
  for (Eigen::Index k = 0; k < f.size(); ++k)
    EXPECT_NEAR(t.magnitude(k) / closed_form(kTwoPi * f(k)), 1.0, kHarmonic) << f(k);
}

TEST(BaseDisplacementModel, FrequencyResponseIsTheHarmonicTransmissibility) {
  // Oracle: a second method — (A, b, cA², cAb) evaluated by freqresp against ω²|G(jω)|; its
  // poles are the modes' (the base states removed).
  const ModalPlant plant = three_modes();
  const StateSpace d = base_displacement_model(plant.sys, "ab", "tip");
  EXPECT_EQ(d.nx(), 6);
  EXPECT_EQ(d.input_names().front(), "ab_x");
  EXPECT_EQ(d.output_names().front(), "tip");
  const Vector f = logspace_hz(0.1, 100.0, 300);
  const FrequencyResponse g = freqresp(d, kTwoPi * f);
  const TransmissibilityCurve t = harmonic_transmissibility(plant.sys, "ab", "tip", f);
  for (Eigen::Index k = 0; k < f.size(); ++k)
    EXPECT_NEAR(std::abs(g.response[static_cast<std::size_t>(k)](0, 0)) / t.magnitude(k), 1.0,
                kHarmonic)
        << f(k);
  for (const Complex& p : poles(d)) EXPECT_GT(std::abs(p), kOmega(0) * 0.99);
}

TEST(HarmonicPeaks, SdofPeakIsTheClosedForm) {
  // Oracle: the peak of eq. 2-6 at r = √(√(1+8ζ²)−1)/(2ζ), of height T(r, ζ).
  for (const double zeta : {0.05, kZeta}) {
    const double fn = 5.0;
    const auto peaks = harmonic_peaks(sdof(kTwoPi * fn, zeta), "ab", "e", 0.1, 100.0);
    ASSERT_EQ(peaks.size(), 1u) << zeta;
    const double r = sdof_transmissibility_peak_ratio(zeta);
    EXPECT_NEAR(peaks[0].f_hz / (r * fn), 1.0, kPeakFrequency) << zeta;
    EXPECT_NEAR(peaks[0].magnitude / sdof_transmissibility(r, zeta), 1.0, kPeakMagnitude) << zeta;
    EXPECT_NEAR(peaks[0].db, 20.0 * std::log10(peaks[0].magnitude), 1e-12);
  }
}

TEST(HarmonicPeaks, OnePeakPerVisibleModeOfAModalModel) {
  // Oracle: the closed form's maxima near each ωₖ (ζ = 5e-5: within 2ζωₖ of it), heights from
  // the closed form; a dense grid never sees them (half-power width 2ζf = 1e-4·f).
  const auto peaks = harmonic_peaks(three_modes().sys, "ab", "tip", 0.1, 100.0);
  ASSERT_EQ(peaks.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const double wk = kOmega(k);
    EXPECT_NEAR(kTwoPi * peaks[static_cast<std::size_t>(k)].f_hz / wk, 1.0, 2.0 * kZeta);
    EXPECT_NEAR(peaks[static_cast<std::size_t>(k)].magnitude /
                    closed_form(kTwoPi * peaks[static_cast<std::size_t>(k)].f_hz),
                1.0, kHarmonic);
  }
  EXPECT_EQ(harmonic_peaks(three_modes().sys, "ab", "tip", 5.0, 100.0, {.max_peaks = 1}).size(),
            1u);
}

TEST(CurvePeaks, ProminentLocalMaxima) {
  // Oracle: hand-made curve — peaks at 2 (×10 over its saddles) and 5 (×1.1: 0.8 dB, dropped at
  // 3 dB, kept at 0.5 dB); the end points are never peaks.
  Vector f(8), m(8);
  f << 1, 2, 3, 4, 5, 6, 7, 8;
  m << 5, 10, 1, 1.0, 1.1, 1.0, 0.5, 20;
  const auto peaks = curve_peaks(f, m);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_EQ(peaks[0].f_hz, 2.0);
  EXPECT_EQ(peaks[0].db, 20.0);
  EXPECT_EQ(curve_peaks(f, m, {.min_prominence_db = 0.5}).size(), 2u);
}

TEST(RandomTransmissibility, SdofUnderRandomBaseMotionMatchesEquation2_6) {
  // Oracle: eq. 2-6 times sinc²(f/fs). The estimate: uniform base noise (Appendix F, ±1 cm) at
  // 200 Hz through lsim with foh — the base moves linearly between samples, so the motion
  // actually applied has the samples' spectrum times the triangle hold's sinc²(f/fs), and the
  // sampled ratio is T(f)·sinc²(f/fs) — then Welch (Hann, K segments of 10 s). The random error
  // of a gain estimate is √(1 − γ²)/(|γ|√(2K)) (Bendat & Piersol, Random Data, eq. 9.90), checked
  // at 5 of those per bin, plus 0.5 % for the leakage at the resonance and the aliasing of the
  // response above fs/2 (both systematic). Checked up to 30 Hz.
  const double fn = 5.0, zeta = 0.05, fs = 200.0;
  const TimeSeries base = uniform_noise(0.01, {.fs = fs, .duration = 400.0, .name = "b"});
  const TimeSeries y = simulate_base_motion(sdof(kTwoPi * fn, zeta), "ab", "e", base);
  ASSERT_EQ(y.channels(), 2);
  EXPECT_EQ(y.names()[0], "b");
  EXPECT_EQ(y.names()[1], "e");
  const Eigen::Index nperseg = 2000;
  const RandomTransmissibility r =
      random_transmissibility(y.values().col(0), y.values().col(1),
                              {.fs = fs, .window = WindowType::hann, .nperseg = nperseg});
  const double segments = std::floor(static_cast<double>(base.samples() - nperseg / 2) /
                                     static_cast<double>(nperseg / 2));
  constexpr double kSystematic = 5e-3;
  for (Eigen::Index k = 0; k < r.f_hz.size(); ++k) {
    const double f = r.f_hz(k);
    if (f < 0.5 || f > 30.0) continue;
    const double x = std::numbers::pi * f / fs;
    const double expected = sdof_transmissibility(f / fn, zeta) * std::pow(std::sin(x) / x, 2);
    const double gamma2 = r.coherence(k);
    const double random_error = std::sqrt(1.0 - gamma2) / std::sqrt(gamma2 * 2.0 * segments);
    EXPECT_NEAR(r.td(k) / expected, 1.0, 5.0 * random_error + kSystematic) << f;
    EXPECT_NEAR(r.h1(k) / expected, 1.0, 5.0 * random_error + kSystematic) << f;
    EXPECT_GT(gamma2, 0.9) << f;  // noise-free: only leakage at the resonance lowers it (0.95)
  }
  // The peak of the estimate: at the closed-form peak within one bin.
  const auto peaks = curve_peaks(r.f_hz, r.td, {.max_peaks = 1});
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_NEAR(peaks[0].f_hz, sdof_transmissibility_peak_ratio(zeta) * fn, fs / 2048.0);
}

TEST(Transmissibility, BadModelsAndSignalsAreNamed) {
  const ModalPlant plant = three_modes();
  EXPECT_THAT(message([&] { (void)base_displacement_model(plant.sys, "nope", "tip"); }),
              AllOf(HasSubstr("nope"), HasSubstr("ab")));
  EXPECT_THAT(message([&] { (void)base_displacement_model(plant.sys, "ab", "nope"); }),
              HasSubstr("nope"));
  // A force input: no base states.
  const ModalModel m(kOmega, {"tip:uy"}, kPhi.transpose());
  const ModalPlant forced =
      modal_state_space(m, {parse_input_spec("f=tip:uy")}, {parse_output_spec("tip=tip:uy")},
                        ModalDamping::uniform(kZeta));
  EXPECT_THAT(
      message([&] { (void)harmonic_transmissibility(forced.sys, "f", "tip", Vector::Ones(1)); }),
      AllOf(HasSubstr("'f' is not a base input"), HasSubstr("f_x")));
  EXPECT_THAT(message([] {
                (void)harmonic_transmissibility(three_modes("v=tip:uy:vel").sys, "ab", "v",
                                                Vector::Ones(1));
              }),
              HasSubstr("'v' is not a displacement"));
  EXPECT_THAT(
      message([&] { (void)harmonic_transmissibility(plant.sys, "ab", "tip", Vector::Zero(1)); }),
      HasSubstr("expected > 0"));
  EXPECT_THAT(message([&] { (void)harmonic_peaks(plant.sys, "ab", "tip", 10.0, 1.0); }),
              HasSubstr("0 < fmin < fmax"));
  const Vector x = Vector::Ones(10), y = Vector::Ones(9);
  EXPECT_THAT(message([&] { (void)random_transmissibility(x, y, {.fs = 1.0}); }),
              HasSubstr("10 samples"));
}

}  // namespace
}  // namespace transmissibility_test
}  // namespace quell
