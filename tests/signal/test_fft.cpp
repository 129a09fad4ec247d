// Tests of fft, ifft and the amplitude spectrum. Oracles: a closed-form 4-point DFT, the DFT sum
// evaluated directly (a second method, O(N²)), the inverse relation, the amplitude A of a sine
// on a bin.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/signal/fft.hpp"

namespace quell {
namespace {

using Eigen::Index;
using Eigen::VectorXcd;
using Eigen::VectorXd;

// FFT rounding grows like ε log N; the direct sum like ε N: 1e-12 for N < 100.
constexpr double kDft = 1e-12;

VectorXcd direct_dft(const VectorXcd& x) {
  const Index n = x.size();
  VectorXcd X = VectorXcd::Zero(n);
  for (Index k = 0; k < n; ++k)
    for (Index j = 0; j < n; ++j)
      X(k) += x(j) * std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(j * k % n) /
                                         static_cast<double>(n));
  return X;
}

VectorXd seeded(Index n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VectorXd x(n);
  for (Index k = 0; k < n; ++k) x(k) = u(rng);
  return x;
}

TEST(Fft, FourPointTransformInClosedForm) {
  VectorXd x(4);
  x << 1, 2, 3, 4;
  VectorXcd expected(4);
  expected << 10.0, std::complex<double>(-2, 2), -2.0, std::complex<double>(-2, -2);
  EXPECT_TRUE(testing::matrices_near(fft(x), expected, 1e-15));
}

TEST(Fft, RealAndComplexTransformsEqualTheDirectSumForOddAndEvenLengths) {
  for (const Index n : {37, 64}) {
    const VectorXd x = seeded(n, static_cast<unsigned>(n));
    EXPECT_TRUE(testing::matrices_near(fft(x), direct_dft(x.cast<std::complex<double>>()), kDft));
    const VectorXcd z = x + std::complex<double>(0, 1) * seeded(n, 99);
    EXPECT_TRUE(testing::matrices_near(fft_complex(z), direct_dft(z), kDft));
    EXPECT_TRUE(testing::matrices_near(ifft(fft_complex(z)), z, 1e-15));
  }
}

TEST(Fft, LengthArgumentZeroPadsOrTruncatesAsMatlab) {
  const VectorXd x = seeded(10, 4);
  VectorXd padded = VectorXd::Zero(16);
  padded.head(10) = x;
  EXPECT_TRUE(testing::matrices_near(fft(x, 16), fft(padded), 1e-15));
  EXPECT_TRUE(testing::matrices_near(fft(x, 6), fft(x.head(6).eval()), 1e-15));
}

// Oracle: the inverse of the DFT (second method: fft): ifft_symmetric of the half spectrum of a
// real signal gives the signal back, for odd and even lengths.
TEST(Fft, SymmetricInverseOfTheHalfSpectrumReturnsTheSignal) {
  for (const Eigen::Index n : {7, 8}) {
    const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0).array().sin();
    const Eigen::VectorXcd X = fft(x);
    EXPECT_LT((ifft_symmetric(X.head(n / 2 + 1), n) - x).cwiseAbs().maxCoeff(), 1e-15) << n;
  }
  EXPECT_THROW(ifft_symmetric(Eigen::VectorXcd::Zero(3), 8), InvalidArgument);
}

TEST(AmplitudeSpectrum, SineOnABinHasItsAmplitudeAndTheOffsetItsValue) {
  // x = 0.3 + 2 sin(2π·5t + 1) sampled at 64 Hz for 1 s: amplitude 2 at 5 Hz, 0.3 at DC, 0 else.
  const double fs = 64.0;
  Eigen::MatrixXd x(64, 1);
  for (Index k = 0; k < 64; ++k)
    x(k, 0) = 0.3 + 2.0 * std::sin(2 * std::numbers::pi * 5.0 * static_cast<double>(k) / fs + 1.0);
  const AmplitudeSpectrum s = amplitude_spectrum(x, fs);
  ASSERT_EQ(s.f.size(), 33);
  EXPECT_DOUBLE_EQ(s.f(32), 32.0);
  VectorXd expected = VectorXd::Zero(33);
  expected(0) = 0.3;
  expected(5) = 2.0;
  EXPECT_TRUE(testing::matrices_near(s.amplitude.col(0), expected, 1e-14));
}

TEST(AmplitudeSpectrum, NyquistCosineIsNotDoubled) {
  Eigen::MatrixXd x(8, 1);
  for (Index k = 0; k < 8; ++k) x(k, 0) = k % 2 == 0 ? 1.5 : -1.5;  // 1.5 cos(πk)
  EXPECT_NEAR(amplitude_spectrum(x, 1.0).amplitude(4, 0), 1.5, 1e-15);
}

TEST(Fft, BadInputsThrow) {
  EXPECT_THROW(fft(VectorXd()), InvalidArgument);
  EXPECT_THROW(fft(VectorXd::Ones(3), -1), InvalidArgument);
  VectorXd nan = VectorXd::Ones(3);
  nan(1) = std::nan("");
  EXPECT_THROW(fft(nan), InvalidArgument);
  EXPECT_THROW(amplitude_spectrum(Eigen::MatrixXd::Ones(4, 1), 0.0), InvalidArgument);
  EXPECT_THROW(ifft(VectorXcd()), InvalidArgument);
}

}  // namespace
}  // namespace quell
