// Tests of welch, csd and tfestimate. Oracles: scipy.signal.welch / csd on the same signals with
// the same window array and settings (stored by data/make_reference.py), Parseval's theorem
// (∫ PSD df is the window-weighted mean power of the segments, computed here directly), the
// closed-form power A²/2 of a sine, and the closed-form transfer function of a pure gain.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/signal/welch.hpp"
#include "reference_data.hpp"

namespace quell {
namespace {

using Eigen::Index;
using Eigen::VectorXd;

// Both sides sum the same periodogram terms in a different order with different FFTs
// (pocketfft vs FFTW): rounding of order 1e-15 relative per entry, amplified at bins far below
// the peak; the contract asks for 1e-12 relative.
constexpr double kScipyRelative = 1e-12;
// Parseval's identity holds up to rounding of the sums (10⁴ terms).
constexpr double kParseval = 1e-12;

// Largest |a − b| / |b| over the entries.
double worst_relative(const VectorXd& a, const VectorXd& b) {
  return ((a - b).array().abs() / b.array().abs()).maxCoeff();
}

WelchOptions case_options(const nlohmann::json& c, double fs) {
  WelchOptions o{.fs = fs,
                 .window = parse_window_type(c["window"]),
                 .symmetry = c["symmetric"] ? WindowSymmetry::symmetric : WindowSymmetry::periodic,
                 .nperseg = c["nperseg"],
                 .noverlap = c["noverlap"],
                 .nfft = c["nfft"],
                 .onesided = c["onesided"],
                 .detrend_mean = c["detrend"] == "constant",
                 .detrend_linear = c["detrend"] == "linear"};
  if (c["name"] == "matlab_defaults") o = {.fs = fs};  // the defaults must resolve to the same
  return o;
}

TEST(Welch, AgreesWithScipyForEveryOptionCombination) {
  const nlohmann::json ref = testing::read_signal_reference("welch_reference.json");
  const double fs = ref["fs"];
  Eigen::MatrixXd x(ref["x0"].size(), 2);
  x.col(0) = testing::json_to_vector(ref["x0"]);
  x.col(1) = testing::json_to_vector(ref["x1"]);
  for (const auto& c : ref["cases"]) {
    SCOPED_TRACE(c["name"].get<std::string>());
    const Spectrum s = welch(x, case_options(c, fs));
    ASSERT_EQ(s.f.size(), static_cast<Index>(c["f"].size()));
    EXPECT_TRUE(testing::matrices_near(s.f, testing::json_to_vector(c["f"]), 1e-13));
    EXPECT_LE(worst_relative(s.psd.col(0), testing::json_to_vector(c["psd0"])), kScipyRelative);
    EXPECT_LE(worst_relative(s.psd.col(1), testing::json_to_vector(c["psd1"])), kScipyRelative);
  }
}

TEST(Csd, AgreesWithScipy) {
  const nlohmann::json ref = testing::read_signal_reference("welch_reference.json");
  const VectorXd x = testing::json_to_vector(ref["x0"]);
  const VectorXd y = testing::json_to_vector(ref["y"]);
  for (const auto& c : ref["cases"]) {
    SCOPED_TRACE(c["name"].get<std::string>());
    const CrossSpectrum s = csd(x, y, case_options(c, ref["fs"]));
    const Eigen::VectorXcd expected =
        testing::json_to_vector(c["pxy_re"]) +
        std::complex<double>(0, 1) * testing::json_to_vector(c["pxy_im"]);
    EXPECT_LE(((s.pxy - expected).array().abs() / expected.array().abs()).maxCoeff(),
              kScipyRelative);
  }
}

TEST(Tfestimate, IsScipysCsdOverWelchAndCoherenceItsDefinition) {
  // Second oracle: H1 = Pxy/Pxx and γ² = |Pxy|²/(Pxx Pyy) from SciPy's spectra.
  const nlohmann::json ref = testing::read_signal_reference("welch_reference.json");
  const VectorXd x = testing::json_to_vector(ref["x0"]);
  const VectorXd y = testing::json_to_vector(ref["y"]);
  const auto& c = ref["cases"][0];
  const TransferEstimate t = tfestimate(x, y, case_options(c, ref["fs"]));
  const Eigen::VectorXcd pxy = testing::json_to_vector(c["pxy_re"]) +
                               std::complex<double>(0, 1) * testing::json_to_vector(c["pxy_im"]);
  const VectorXd pxx = testing::json_to_vector(c["psd0"]);
  const VectorXd pyy = testing::json_to_vector(c["psd_y"]);
  const Eigen::VectorXcd h = pxy.cwiseQuotient(pxx.cast<std::complex<double>>());
  EXPECT_LE(((t.h - h).array().abs() / h.array().abs()).maxCoeff(), kScipyRelative);
  const VectorXd coherence = pxy.cwiseAbs2().cwiseQuotient(pxx.cwiseProduct(pyy));
  EXPECT_LE(worst_relative(t.coherence, coherence), kScipyRelative);
  EXPECT_LE(t.coherence.maxCoeff(), 1.0 + 1e-12);
}

VectorXd seeded_noise(Index n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  VectorXd x(n);
  for (Index k = 0; k < n; ++k) x(k) = normal(rng);
  return x;
}

double integral(const Spectrum& s) { return s.psd.sum() * (s.f(1) - s.f(0)); }

TEST(Welch, ParsevalTheIntegralIsTheWeightedMeanPowerOfTheSegments) {
  // For each segment Σ_k |X(k)|² = nfft Σ_n (w x)²; the density scaling then makes
  // ∫ Pxx df = (1/K) Σ_s Σ_n (w x_s)² / Σ w², computed here without an FFT.
  const VectorXd x = seeded_noise(10000, 7);
  const WelchOptions o{.fs = 250.0, .nperseg = 1000, .noverlap = 300, .nfft = 1024};
  const VectorXd w = window(WindowType::hamming, 1000);
  double power = 0.0;
  const Index segments = (10000 - 300) / 700;
  for (Index s = 0; s < segments; ++s)
    power += x.segment(700 * s, 1000).cwiseProduct(w).squaredNorm() / w.squaredNorm();
  power /= static_cast<double>(segments);
  for (const bool onesided : {true, false}) {
    WelchOptions sided = o;
    sided.onesided = onesided;
    EXPECT_NEAR(integral(welch(x, sided)) / power, 1.0, kParseval);
  }
}

TEST(Welch, SineOfKnownPowerIntegratesToHalfItsAmplitudeSquared) {
  // A sine of amplitude A over whole periods per segment (rect window): ∫ Pxx df = A²/2 exactly;
  // with the default Hamming window the weighted mean of sin² is A²/2 up to the window's
  // leakage, O(1/periods per segment) — here 50 periods: below 1e-4.
  const double fs = 1000.0, f0 = 50.0, A = 2.0;
  VectorXd x(20000);
  for (Index k = 0; k < x.size(); ++k)
    x(k) = A * std::sin(2 * std::numbers::pi * f0 * static_cast<double>(k) / fs + 0.4);
  const Spectrum rect =
      welch(x, {.fs = fs, .window = WindowType::rectangular, .nperseg = 1000, .nfft = 1000});
  EXPECT_NEAR(integral(rect), A * A / 2, 1e-12);
  // The whole power sits in the bin of f0 = 50 Hz (bin spacing 1 Hz).
  Index peak = 0;
  rect.psd.col(0).maxCoeff(&peak);
  EXPECT_DOUBLE_EQ(rect.f(peak), f0);
  EXPECT_NEAR(integral(welch(x, {.fs = fs})), A * A / 2, 1e-4 * A * A);
}

TEST(Welch, MatlabDefaultsGiveEightSegmentsAndNfft) {
  // MATLAB pwelch: nperseg = ⌊N/4.5⌋ = 444 for N = 2000, nfft = max(256, 512) = 512: 257 bins.
  const Spectrum s = welch(seeded_noise(2000, 3), {.fs = 10.0});
  ASSERT_EQ(s.f.size(), 257);
  EXPECT_DOUBLE_EQ(s.f(256), 5.0);
  // With an explicit overlap: nperseg = ⌊(N + 7·noverlap)/8⌋ = 337 for noverlap = 100: nfft 512.
  EXPECT_EQ(welch(seeded_noise(2000, 3), {.noverlap = 100}).f.size(), 257);
}

TEST(Welch, LinearDetrendRemovesALineAndMeanDetrendAConstant) {
  // Closed form: a segment that is a line (or a constant) detrends to zero: PSD = 0 to rounding.
  const VectorXd line = VectorXd::LinSpaced(1000, -3.0, 7.0);
  const double scale = welch(line, {.nperseg = 100}).psd.maxCoeff();
  EXPECT_LE(welch(line, {.nperseg = 100, .detrend_linear = true}).psd.maxCoeff(), 1e-28 * scale);
  EXPECT_LE(
      welch(VectorXd::Constant(1000, 4.0), {.nperseg = 100, .detrend_mean = true}).psd.maxCoeff(),
      1e-28 * scale);
}

TEST(Welch, CsdOfASignalWithItselfIsItsPsd) {
  const VectorXd x = seeded_noise(3000, 11);
  const WelchOptions o{.fs = 2.0, .window = WindowType::hann, .nperseg = 256, .onesided = false};
  const CrossSpectrum c = csd(x, x, o);
  EXPECT_TRUE(testing::matrices_near(c.pxy.real(), welch(x, o).psd.col(0), 1e-14));
  EXPECT_LE(c.pxy.imag().cwiseAbs().maxCoeff(), 1e-15 * c.pxy.real().maxCoeff());
}

TEST(Tfestimate, PureGainIsRecoveredWithUnitCoherence) {
  // y = −3x: H1 = −3 at every frequency, γ² = 1 (closed form).
  const VectorXd x = seeded_noise(4096, 5);
  const TransferEstimate t = tfestimate(x, -3.0 * x, {.fs = 100.0, .nperseg = 512});
  EXPECT_LE((t.h.array() + 3.0).abs().maxCoeff(), 1e-13);
  EXPECT_LE((t.coherence.array() - 1.0).abs().maxCoeff(), 1e-13);
}

TEST(Tfestimate, UnexcitedFrequenciesGiveZeroNotNaN) {
  // A constant x with mean removal has Pxx = 0 everywhere.
  const VectorXd x = VectorXd::Constant(1000, 2.0);
  const TransferEstimate t = tfestimate(x, seeded_noise(1000, 1), {.detrend_mean = true});
  EXPECT_TRUE(t.h.allFinite());
  EXPECT_EQ(t.coherence.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Welch, BadInputsThrowNamingTheOption) {
  const VectorXd x = seeded_noise(100, 2);
  auto message = [&](const WelchOptions& o) {
    try {
      welch(x, o);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message({.fs = 0.0}).find("fs"), std::string::npos);
  EXPECT_NE(message({.fs = -1.0}).find("fs"), std::string::npos);
  EXPECT_NE(message({.nperseg = 101}).find("nperseg"), std::string::npos);
  EXPECT_NE(message({.nperseg = 1}).find("nperseg"), std::string::npos);
  EXPECT_NE(message({.nperseg = 50, .noverlap = 50}).find("noverlap"), std::string::npos);
  EXPECT_NE(message({.nperseg = 50, .nfft = 49}).find("nfft"), std::string::npos);
  EXPECT_NE(message({.nperseg = 50, .noverlap = -2}).find("noverlap"), std::string::npos);
  EXPECT_NE(message({.nperseg = -3}).find("nperseg"), std::string::npos);
  EXPECT_THROW(welch(VectorXd(), {}), InvalidArgument);
  VectorXd nan = x;
  nan(3) = std::nan("");
  EXPECT_THROW(welch(nan, {.nperseg = 50}), InvalidArgument);
  EXPECT_THROW(welch(VectorXd::Constant(100, 1e300), {.nperseg = 50}), NumericalError);
  EXPECT_THROW(csd(x, x.head(99), {.nperseg = 50}), InvalidArgument);
  EXPECT_THROW(tfestimate(x, x.head(99), {.nperseg = 50}), InvalidArgument);
}

}  // namespace
}  // namespace quell
