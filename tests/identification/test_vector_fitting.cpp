// Vector fitting of frequency responses. Oracles: the system that made the data (a seeded
// lightly damped modal model, ζ down to 1e-3, continuous or sampled): noise-free, its poles and
// its response come back; with noise, the poles stay within the Cramér–Rao bound of the
// linearized least-squares problem (σ² (JᵀJ)⁻¹ of the pole–residue parameters, computed here
// from the true system); from tfestimate of a simulated record, the modes of the system.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <numbers>
#include <random>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/identification/modal_parameters.hpp"
#include "quell/identification/vector_fitting.hpp"
#include "quell/signal/welch.hpp"
#include "sorted_complex.hpp"
#include "three_modes.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Four modes, 1 input (a force), 3 displacement sensors with seeded shapes: x = [q; q̇],
// q̈ + 2ZΩq̇ + Ω²q = Φᵀf u, y = Φq (Ewins, Modal Testing, §2.3).
StateSpace light_modes(unsigned seed = 3) {
  const double f_hz[] = {2.0, 5.3, 11.7, 17.2}, zeta[] = {1e-3, 5e-3, 2e-2, 1e-2};
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  const Matrix shapes = Matrix::NullaryExpr(3, 4, [&] { return normal(rng); });
  const Matrix force = Matrix::NullaryExpr(3, 1, [&] { return normal(rng); });
  Matrix A = Matrix::Zero(8, 8), B = Matrix::Zero(8, 1), C = Matrix::Zero(3, 8);
  A.topRightCorner(4, 4).setIdentity();
  for (int i = 0; i < 4; ++i) {
    const double w = 2 * std::numbers::pi * f_hz[i];
    A(4 + i, i) = -w * w;
    A(4 + i, 4 + i) = -2 * zeta[i] * w;
  }
  B.bottomRows(4) = shapes.transpose() * force;
  C.leftCols(4) = shapes;
  return StateSpace(A, B, C, Matrix::Zero(3, 1));
}

// rad/s from 0.2 to 25 Hz, every 0.005 Hz (the 2 Hz mode's half-power band is 0.004 Hz).
Vector band() { return 2 * std::numbers::pi * Vector::LinSpaced(4961, 0.2, 25.0); }

std::vector<Complex> sorted(const ComplexVector& v) { return testing::sorted_complex(v); }

double largest_relative_pole_error(const ComplexVector& fitted, const ComplexVector& exact) {
  const std::vector<Complex> a = sorted(fitted), b = sorted(exact);
  double error = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    error = std::max(error, std::abs(a[k] - b[k]) / std::abs(b[k]));
  return error;
}

// Noise-free data: measured 6e-16 relative (poles, both continuous and discrete, after 2 and 3
// relocations) and 2.4e-13 (the fit's relative error); the tolerance is the issue's.
constexpr double kNoiseFreeTol = 1e-8;

TEST(VectorFitting, NoiseFreeContinuousResponseGivesThePolesAndTheResponse) {
  const StateSpace sys = light_modes();
  const Vector w = band();
  const FrequencyResponse data = freqresp(sys, w);
  const VectorFittingResult fit = vector_fitting(w, data.response, {.order = 8});
  EXPECT_TRUE(fit.converged);
  ASSERT_EQ(fit.poles.size(), 8);
  EXPECT_LT(largest_relative_pole_error(fit.poles, poles(sys)), kNoiseFreeTol);
  EXPECT_LT(largest_relative_pole_error(poles(fit.model), poles(sys)), kNoiseFreeTol);
  EXPECT_LT(fit.relative_error, kNoiseFreeTol);
  const FrequencyResponse model = freqresp(fit.model, w);
  for (Eigen::Index k = 0; k < w.size(); k += 97)
    EXPECT_LT((model.response[std::size_t(k)] - data.response[std::size_t(k)]).norm(),
              kNoiseFreeTol * data.response[std::size_t(k)].norm())
        << "at " << w(k) << " rad/s";
}

TEST(VectorFitting, NoiseFreeSampledResponseGivesTheDiscretePoles) {
  const testing::ThreeModes three;
  const Vector w = std::numbers::pi / three.Ts * Vector::LinSpaced(2000, 0.0, 1.0);
  const FrequencyResponse data = freqresp(three.model, w);
  const VectorFittingResult fit = vector_fitting(w, data.response, {.order = 6, .Ts = three.Ts});
  EXPECT_TRUE(fit.converged);
  EXPECT_EQ(fit.model.Ts(), three.Ts);
  EXPECT_LT(largest_relative_pole_error(poles(fit.model), poles(three.model)), kNoiseFreeTol);
  const std::vector<IdentifiedMode> modes = modal_parameters(fit.model);
  ASSERT_EQ(modes.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(modes[i].frequency_hz, three.frequency_hz[i],
                kNoiseFreeTol * three.frequency_hz[i]);
    EXPECT_NEAR(modes[i].damping, three.damping[i], 1e-6 * three.damping[i]);
  }
}

// The standard deviation of each pole's estimate for white complex noise of deviation σ in each
// real and imaginary part: σ² (JᵀJ)⁻¹ for the parameters (α, β) of each pole α + jβ (Im > 0), the
// residue coefficients c′, c″ per pole and response and the constant d per response of
// f_c(x) = Σᵢ (c′ + jc″)/(x − a) + (c′ − jc″)/(x − ā) + d_c — the bound an unbiased
// least-squares estimate reaches for small noise.
struct PoleDeviation {
  Complex pole;  // Im > 0
  double deviation = 0.0;
};

std::vector<PoleDeviation> pole_deviations(const StateSpace& sys, const Vector& w, double sigma) {
  const Eigen::ComplexEigenSolver<ComplexMatrix> eig(sys.A().cast<Complex>());
  const ComplexMatrix V = eig.eigenvectors(), left = V.inverse() * sys.B().cast<Complex>();
  std::vector<Eigen::Index> upper;
  for (Eigen::Index i = 0; i < V.cols(); ++i)
    if (eig.eigenvalues()(i).imag() > 0) upper.push_back(i);
  const Eigen::Index modes = Eigen::Index(upper.size()), p = sys.C().rows(), K = w.size();
  const Eigen::Index parameters = 2 * modes + 2 * modes * p + p;
  ComplexMatrix J = ComplexMatrix::Zero(K * p, parameters);
  const Complex j(0, 1);
  for (Eigen::Index m = 0; m < modes; ++m) {
    const Complex a = eig.eigenvalues()(upper[std::size_t(m)]);
    const ComplexVector r =
        sys.C().cast<Complex>() * V.col(upper[std::size_t(m)]) * left(upper[std::size_t(m)], 0);
    for (Eigen::Index k = 0; k < K; ++k) {
      const Complex x = j * w(k), g = 1.0 / (x - a), h = 1.0 / (x - std::conj(a));
      for (Eigen::Index c = 0; c < p; ++c) {
        const Eigen::Index row = c * K + k;
        J(row, 2 * m) += r(c) * g * g + std::conj(r(c)) * h * h;
        J(row, 2 * m + 1) += j * r(c) * g * g - j * std::conj(r(c)) * h * h;
        J(row, 2 * modes + 2 * (m * p + c)) = g + h;
        J(row, 2 * modes + 2 * (m * p + c) + 1) = j * (g - h);
      }
    }
  }
  for (Eigen::Index c = 0; c < p; ++c) J.block(c * K, parameters - p + c, K, 1).setOnes();
  Matrix real(2 * J.rows(), parameters);
  real << J.real(), J.imag();
  const Matrix covariance = sigma * sigma * (real.transpose() * real).inverse();
  std::vector<PoleDeviation> deviations;
  for (Eigen::Index m = 0; m < modes; ++m)
    deviations.push_back({eig.eigenvalues()(upper[std::size_t(m)]),
                          std::sqrt(covariance(2 * m, 2 * m) + covariance(2 * m + 1, 2 * m + 1))});
  std::sort(
      deviations.begin(), deviations.end(),
      [](const PoleDeviation& a, const PoleDeviation& b) { return a.pole.imag() < b.pole.imag(); });
  return deviations;
}

TEST(VectorFitting, NoisyResponseGivesPolesWithinTheCramerRaoBound) {
  const StateSpace sys = light_modes();
  const Vector w = band();
  FrequencyResponse data = freqresp(sys, w);
  const double sigma = 1e-4 * data.response[0].norm();  // 1e-4 of the static response
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0.0, sigma);
  for (ComplexMatrix& h : data.response)
    h += ComplexMatrix::NullaryExpr(h.rows(), h.cols(),
                                    [&] { return Complex(normal(rng), normal(rng)); });
  const VectorFittingResult fit = vector_fitting(w, data.response, {.order = 8});
  EXPECT_TRUE(fit.converged);
  const std::vector<PoleDeviation> exact = pole_deviations(sys, w, sigma);
  std::vector<Complex> found;
  for (const Complex& a : fit.poles)
    if (a.imag() > 0) found.push_back(a);
  std::sort(found.begin(), found.end(), [](Complex a, Complex b) { return a.imag() < b.imag(); });
  ASSERT_EQ(found.size(), exact.size());
  // Measured: 0.77, 1.4, 0.83 and 1.6 standard deviations (seed 5).
  // 5 standard deviations of a 2-D Gaussian: exceeded with probability e^{−25} (equal variances)
  // to 6e-7 (all of it in one component).
  constexpr double kDeviations = 5.0;
  for (std::size_t i = 0; i < found.size(); ++i) {
    EXPECT_GT(exact[i].deviation, 0.0);
    EXPECT_LT(std::abs(found[i] - exact[i].pole), kDeviations * exact[i].deviation)
        << "pole " << exact[i].pole << " (deviation " << exact[i].deviation << ")";
  }
}

TEST(VectorFitting, UnstablePolesAreReflectedIntoTheStableRegion) {
  // One unstable mode a = 0.5 ± 10j: no stable model fits it, but the fit stays stable.
  const Complex a(0.5, 10.0), r(1.0, 2.0), j(0, 1);
  const Vector w = Vector::LinSpaced(400, 0.1, 30.0);
  std::vector<ComplexMatrix> data;
  for (const double wk : w)
    data.push_back(
        ComplexMatrix::Constant(1, 1, r / (j * wk - a) + std::conj(r) / (j * wk - std::conj(a))));
  const VectorFittingResult fit = vector_fitting(w, data, {.order = 2});
  ASSERT_EQ(fit.poles.size(), 2);
  for (const Complex& p : fit.poles) EXPECT_LE(p.real(), 0.0) << p;
  for (const Complex& p : poles(fit.model)) EXPECT_LE(p.real(), 0.0) << p;
}

// tfestimate (Welch H1, 63 Hamming segments of 8192 samples at 200 Hz: 0.024 Hz bins, 5 in the
// 3 Hz mode's half-power band) of a seeded white-noise record of the sampled three-mode system.
// The response decays over τ = 1/(ζω) = 2.7 s of the 41 s segments, so H1 is biased by about
// τ/T near the first peak (measured 2.8 %): measured errors of the fit are 5e-5 (frequency) and
// 2.4 % (damping, the first mode); the tolerances allow about twice that. (Uniform weights over
// the whole band: 13 Hz off by 0.4 %, the fit spent on the first peak's bias.)
TEST(VectorFitting, TfestimateOfASimulatedRecordGivesTheModes) {
  const testing::ThreeModes three;
  Matrix u;
  const Matrix y = three.record(1 << 18, u).y;
  const WelchOptions welch{.fs = 1.0 / three.Ts, .nperseg = 8192};
  std::vector<ComplexMatrix> response;
  Vector w;
  for (Eigen::Index c = 0; c < 3; ++c) {
    const TransferEstimate h = tfestimate(u.col(0), y.col(c), welch);
    if (c == 0) {
      w = 2 * std::numbers::pi * h.f;
      response.assign(std::size_t(w.size()), ComplexMatrix(3, 1));
    }
    for (Eigen::Index k = 0; k < w.size(); ++k) response[std::size_t(k)](c, 0) = h.h(k);
  }
  // The band up to 40 Hz, where H1 is within 3 % (above, the tail 1e-4 of the peaks holds the
  // estimate's noise), fitted in relative error so the 13 Hz mode (70× below the 3 Hz peak)
  // counts as much.
  const Eigen::Index band = (w.array() <= 2 * std::numbers::pi * 40.0).count();
  const std::vector<ComplexMatrix> fitted(response.begin(), response.begin() + band);
  const VectorFittingResult fit = vector_fitting(
      w.head(band), fitted,
      {.order = 6, .Ts = three.Ts, .weight = VectorFittingWeight::inverse_magnitude});
  EXPECT_TRUE(fit.converged);
  const std::vector<IdentifiedMode> modes = modal_parameters(fit.model);
  ASSERT_EQ(modes.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(modes[i].frequency_hz, three.frequency_hz[i], 2e-4 * three.frequency_hz[i]);
    EXPECT_NEAR(modes[i].damping, three.damping[i], 0.05 * three.damping[i]);
  }
}

// Oracle: the contract in vector_fitting.hpp.
TEST(VectorFitting, BadInputNamesWhatIsWrong) {
  const Vector w = Vector::LinSpaced(10, 1.0, 10.0);
  const std::vector<ComplexMatrix> h(10, ComplexMatrix::Ones(1, 1));
  EXPECT_THAT([&] { vector_fitting(w, h, {}); },
              ThrowsMessage<InvalidArgument>(HasSubstr("order must be >= 1, got 0")));
  EXPECT_THAT([&] { vector_fitting(w, h, {.order = 10}); },
              ThrowsMessage<InvalidArgument>(HasSubstr("10 frequencies are too few for order 10")));
  EXPECT_THAT([&] { vector_fitting(w.reverse(), h, {.order = 2}); },
              ThrowsMessage<InvalidArgument>(HasSubstr("frequencies must ascend")));
  EXPECT_THAT([&] { vector_fitting(w, h, {.order = 2, .Ts = 1.0}); },
              ThrowsMessage<InvalidArgument>(HasSubstr("above the Nyquist frequency")));
  std::vector<ComplexMatrix> bad = h;
  bad[3](0, 0) = Complex(std::nan(""), 0.0);
  EXPECT_THAT([&] { vector_fitting(w, bad, {.order = 2}); },
              ThrowsMessage<InvalidArgument>(HasSubstr("response 3 (at 4 rad/s) is not finite")));
  bad = h;
  bad[2] = ComplexMatrix::Ones(2, 1);
  EXPECT_THAT([&] { vector_fitting(w, bad, {.order = 2}); },
              ThrowsMessage<InvalidArgument>(HasSubstr("response 2 is 2x1, expected 1x1")));
  EXPECT_THAT([&] { vector_fitting(w.head(9), h, {.order = 2}); },
              ThrowsMessage<InvalidArgument>(HasSubstr("9 frequencies but 10 responses")));
}

}  // namespace
}  // namespace quell
