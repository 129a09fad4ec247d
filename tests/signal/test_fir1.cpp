// Tests of fir1. Oracles: Octave signal 1.4.3's fir1 (frequency-sampling method, stored by
// data/make_fir1_reference.m) and scipy.signal.firwin (the window method of MATLAB's fir1, stored
// by data/make_reference.py) for every band type; invariants independent of the implementation:
// linear phase (b symmetric), unit gain at the scaling frequency, the −6 dB point of a windowed
// ideal response at the cutoff.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/signal/fir1.hpp"
#include "reference_data.hpp"

namespace quell {
namespace {

using Eigen::VectorXd;

// Octave and SciPy write the same sums with other roundings (and FFTs); the contract: 1e-12.
constexpr double kReference = 1e-12;

// |H(e^{iπw})| = |Σ b(k) e^{−iπwk}|, evaluated directly.
double gain(const VectorXd& b, double w) {
  std::complex<double> h = 0.0;
  for (Eigen::Index k = 0; k < b.size(); ++k)
    h += b(k) * std::polar(1.0, -std::numbers::pi * w * static_cast<double>(k));
  return std::abs(h);
}

WindowType reference_window(const std::string& name) {
  if (name.empty()) return WindowType::hamming;  // fir1's default hamming(n + 1)
  if (name == "boxcar") return WindowType::rectangular;
  return parse_window_type(name);
}

void expect_reference(const std::string& file, FirMethod method) {
  const nlohmann::json ref = testing::read_signal_reference(file);
  for (const auto& c : ref["fir1"]) {
    SCOPED_TRACE(c["name"].get<std::string>());
    const VectorXd b =
        fir1(c["order"].get<Eigen::Index>(), testing::json_to_vector(c["cutoff"]),
             parse_fir_type(c["type"]),
             {.window = reference_window(c["window"]), .scale = c["scale"], .method = method});
    EXPECT_TRUE(testing::matrices_near(b, testing::json_to_vector(c["b"]), kReference));
  }
}

TEST(Fir1, FrequencySamplingAgreesWithOctaveForEveryBandType) {
  expect_reference("fir1_octave_reference.json", FirMethod::octave_frequency_sampling);
}

TEST(Fir1, WindowMethodAgreesWithScipyFirwinForEveryBandType) {
  expect_reference("fir1_scipy_reference.json", FirMethod::window);
}

TEST(Fir1, IsLinearPhaseWithUnitGainAtTheScalingFrequency) {
  struct Case {
    FirType type;
    VectorXd cutoff;
    double w0;  // DC, Nyquist or the first passband's centre
  };
  const Case cases[] = {{FirType::lowpass, VectorXd::Constant(1, 0.3), 0.0},
                        {FirType::highpass, VectorXd::Constant(1, 0.3), 1.0},
                        {FirType::bandpass, (VectorXd(2) << 0.2, 0.6).finished(), 0.4},
                        {FirType::bandstop, (VectorXd(2) << 0.2, 0.6).finished(), 0.0},
                        {FirType::dc0, (VectorXd(3) << 0.1, 0.3, 0.7).finished(), 0.2}};
  for (const FirMethod method : {FirMethod::window, FirMethod::octave_frequency_sampling})
    for (const Case& c : cases) {
      const VectorXd b = fir1(60, c.cutoff, c.type, {.method = method});
      EXPECT_TRUE(testing::matrices_near(b, b.reverse().eval(), 1e-15));
      EXPECT_NEAR(gain(b, c.w0), 1.0, 1e-13);
    }
}

TEST(Fir1, WindowedIdealResponseIsHalfAmplitudeAtTheCutoff) {
  // The windowed ideal lowpass of high order is antisymmetric about the cutoff: |H(wc)| → 1/2.
  const VectorXd b = fir1(200, VectorXd::Constant(1, 0.35), FirType::lowpass);
  EXPECT_NEAR(gain(b, 0.35), 0.5, 1e-3);
  EXPECT_LT(gain(b, 0.45), 1e-3);  // Hamming stopband: below −53 dB past the transition
}

TEST(Fir1, OddOrderWithAPassbandAtNyquistIsIncremented) {
  EXPECT_EQ(fir1(21, VectorXd::Constant(1, 0.4), FirType::highpass).size(), 23);
  EXPECT_EQ(fir1(21, (VectorXd(2) << 0.2, 0.4).finished(), FirType::bandstop).size(), 23);
  EXPECT_EQ(fir1(21, VectorXd::Constant(1, 0.4), FirType::lowpass).size(), 22);
  EXPECT_EQ(fir1(21, (VectorXd(2) << 0.2, 0.4).finished(), FirType::dc1).size(), 23);
}

TEST(Fir1, BadInputsThrow) {
  const VectorXd one = VectorXd::Constant(1, 0.5);
  EXPECT_THROW(fir1(0, one, FirType::lowpass), InvalidArgument);
  EXPECT_THROW(fir1(10, VectorXd::Constant(1, 1.0), FirType::lowpass), InvalidArgument);
  EXPECT_THROW(fir1(10, VectorXd::Constant(1, 0.0), FirType::lowpass), InvalidArgument);
  EXPECT_THROW(fir1(10, (VectorXd(2) << 0.5, 0.3).finished(), FirType::bandpass), InvalidArgument);
  EXPECT_THROW(fir1(10, one, FirType::bandpass), InvalidArgument);
  EXPECT_THROW(fir1(10, (VectorXd(2) << 0.2, 0.3).finished(), FirType::lowpass), InvalidArgument);
  EXPECT_THROW(fir1(10, VectorXd(), FirType::dc0), InvalidArgument);
  EXPECT_THROW(parse_fir_type("notch"), InvalidArgument);
}

}  // namespace
}  // namespace quell
