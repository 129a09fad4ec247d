// Frequency response, Bode and singular-value data against closed-form transfer functions and
// against dense O(n³) solves (a second method).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <random>

#include "matrix_compare.hpp"
#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell_test/modal_models.hpp"

namespace quell {
namespace {

using std::numbers::pi;
constexpr double kDegrees = 180.0 / pi;
// Closed forms evaluated in double precision; the Hessenberg solve adds a few ulps times the
// condition of sI − A (≤ 1e3 for these well-damped models).
constexpr double kFormulaTol = 1e-10;

StateSpace first_order_lag(double gain, double tau) {
  return StateSpace(Matrix::Constant(1, 1, -1.0 / tau), Matrix::Constant(1, 1, gain / tau),
                    Matrix::Constant(1, 1, 1.0));
}

// ωn² / (s² + 2ζωn s + ωn²) in series with 1 / (τs + 1): the phase runs from 0 to −270°.
StateSpace mode_and_lag(double wn, double zeta, double tau) {
  Matrix A(3, 3), B(3, 1), C(1, 3);
  A << 0, 1, 0, -wn * wn, -2 * zeta * wn, 0, wn * wn / tau, 0, -1 / tau;
  B << 0, 1, 0;
  C << 0, 0, 1;
  return StateSpace(A, B, C);
}

// Oracle: closed form |K/(jωτ + 1)| and −atan(ωτ).
TEST(Bode, FirstOrderLagMatchesFormula) {
  const double K = 3.0, tau = 0.2;
  const Vector w = logspace_frequencies(1e-2, 1e3, 200);
  const BodeResponse bode_data = bode(first_order_lag(K, tau), w);
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const double wt = w(k) * tau;
    EXPECT_NEAR(bode_data.magnitude_db(k, 0), 20 * std::log10(K / std::hypot(1.0, wt)),
                kFormulaTol);
    EXPECT_NEAR(bode_data.phase_deg(k, 0), -std::atan(wt) * kDegrees, kFormulaTol);
  }
}

// Oracle: closed form; the phase −atan2(2ζωnω, ωn² − ω²) − atan(ωτ) passes −180° continuously
// (unwrapped) and tends to −270°.
TEST(Bode, SecondOrderModeUnwrapsPhaseThroughMinus180) {
  const double wn = 10.0, zeta = 0.05, tau = 0.5;
  const Vector w = logspace_frequencies(1e-1, 1e3, 400);
  const BodeResponse bode_data = bode(mode_and_lag(wn, zeta, tau), w);
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const std::complex<double> s(0.0, w(k));
    const std::complex<double> G =
        wn * wn / ((s * s + 2 * zeta * wn * s + wn * wn) * (tau * s + 1.0));
    const double phase =
        -(std::atan2(2 * zeta * wn * w(k), wn * wn - w(k) * w(k)) + std::atan(w(k) * tau)) *
        kDegrees;
    EXPECT_NEAR(bode_data.magnitude_db(k, 0), 20 * std::log10(std::abs(G)), kFormulaTol);
    EXPECT_NEAR(bode_data.phase_deg(k, 0), phase, kFormulaTol);
  }
  EXPECT_LT(bode_data.phase_deg(w.size() - 1, 0), -260.0);
}

// Oracle: the singular values of a diagonal G are |G_ii|, sorted descending.
TEST(Sigma, DiagonalSystemGivesSortedMagnitudes) {
  Matrix A = Matrix::Zero(3, 3);
  A.diagonal() << -1.0, -10.0, -100.0;
  const Matrix B = Vector(Eigen::Vector3d(1.0, 20.0, 50.0)).asDiagonal();
  const StateSpace sys(A, B, Matrix::Identity(3, 3));
  const Vector w = logspace_frequencies(1e-2, 1e4, 50);
  const SigmaResponse sv = sigma(sys, w);
  ASSERT_EQ(sv.sv.cols(), 3);
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    Vector expected(3);
    for (int i = 0; i < 3; ++i)
      expected(i) = B(i, i) / std::abs(std::complex<double>(-A(i, i), w(k)));
    std::sort(expected.begin(), expected.end(), std::greater<>());
    EXPECT_TRUE(testing::matrices_near(sv.sv.row(k).transpose(), expected, kFormulaTol));
  }
}

// Oracle: a second method, dense LU solves C (jωI − A)⁻¹ B + D at O(n³) per frequency, on a
// seeded random stable model (n states, m inputs, p outputs) at `points` frequencies.
void expect_dense_solves(Eigen::Index n, Eigen::Index m, Eigen::Index p, Eigen::Index points,
                         unsigned seed) {
  // Both methods are backward stable; (jωI − A) has condition ≈ 1e2 here, and so has the
  // similarity X of the block diagonal path.
  constexpr double kSecondMethodTol = 1e-10;
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal;
  Matrix A(n, n), B(n, m), C(p, n), D(p, m);
  for (auto* M : {&A, &B, &C, &D})
    for (auto& x : M->reshaped()) x = normal(generator);
  A = A / std::sqrt(double(n)) - 1.5 * Matrix::Identity(n, n);
  const StateSpace sys(A, B, C, D);
  const Vector w = logspace_frequencies(1e-2, 1e2, points);
  const FrequencyResponse response = freqresp(sys, w);
  ASSERT_EQ(response.response.size(), std::size_t(w.size()));
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const ComplexMatrix sI_A =
        Complex(0.0, w(k)) * ComplexMatrix::Identity(n, n) - A.cast<Complex>();
    const ComplexMatrix expected = C * sI_A.partialPivLu().solve(B.cast<Complex>()) + D;
    const ComplexMatrix& actual = response.response[std::size_t(k)];
    EXPECT_LE((actual - expected).norm(), kSecondMethodTol * expected.norm()) << "w = " << w(k);
  }
}

// A short grid: the Hessenberg path (TB05AD).
TEST(Freqresp, RandomModelMatchesDenseSolves) { expect_dense_solves(200, 3, 2, 12, 20261213); }

// A grid long enough (one frequency per state) for the block diagonal path: the residue form of
// X⁻¹AX by the well-conditioned similarity of MB03RD.
TEST(Freqresp, LongGridOnGeneralModelMatchesDenseSolves) {
  expect_dense_solves(80, 2, 3, 80, 20261223);
}

// Oracle: the modal model itself (residue form of the exact blocks) for its dense realization
// x → T x, on a long grid through every resonance of modes with ζ = 5e-5 (50 … 5e4 rad/s, the
// thesis's range). Near a resonance the response moves by δλ/(ζω) for an eigenvalue error δλ, so
// the tolerance is the rounding of T·A·T⁻¹ (ε·‖A‖ ~ 1e-7 on ω² = 2.5e9) over ζω. Measured:
// 1.2e-5 at worst here (the Hessenberg path, TB05AD: 3.3e-6).
TEST(Freqresp, LongGridOnLightlyDampedDenseModelMatchesModalForm) {
  constexpr double kZeta = 5e-5, kResonanceTol = 1e-4;
  const StateSpace modal = testing::random_modal_model(40, kZeta, 50.0, 5e4, 2, 2, 7);
  const StateSpace dense = testing::similarity_transformed(modal, 11);
  const Vector w = logspace_frequencies(1.0, 1e5, 400);
  const FrequencyResponse expected = freqresp(modal, w), actual = freqresp(dense, w);
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const ComplexMatrix& e = expected.response[std::size_t(k)];
    EXPECT_LE((actual.response[std::size_t(k)] - e).norm(), kResonanceTol * e.norm())
        << "w = " << w(k);
  }
}

// Oracle: dense LU solves, on the block-triangular A of a mixed-sensitivity generalized plant
// (three plant states driving four first-order weights, as augw builds it), whose balancing
// isolates eigenvalues by non-commuting permutations. SLICOT 5.0's TB05AD, balancing with
// permutations, got this one wrong by a factor 65 at ω = 0 (27264.8 for 0.578868 in an augw
// plant); quell balances without permutations.
TEST(Freqresp, GeneralizedPlantStructureMatchesDenseSolves) {
  constexpr Eigen::Index n = 7, m = 4, p = 8;
  constexpr double kSecondMethodTol = 1e-10;
  std::mt19937 generator(11);
  std::normal_distribution<double> normal;
  const auto random = [&](Eigen::Index rows, Eigen::Index cols) {
    return Matrix(Matrix::NullaryExpr(rows, cols, [&] { return normal(generator); }));
  };
  Matrix A = Matrix::Zero(n, n);
  A.topLeftCorner(3, 3) = random(3, 3) - 4.0 * Matrix::Identity(3, 3);
  A.bottomLeftCorner(4, 3) = 100.0 * random(4, 3);
  A.bottomRightCorner(4, 4).diagonal() << -0.0433, -0.0433, -229.8, -229.8;
  Matrix B = random(n, m), C = random(p, n);
  B.block(3, 0, 4, 2).setZero();
  C.block(2, 0, 2, n).setZero();
  const Vector w = logspace_frequencies(1e-2, 1e2, 5);
  const FrequencyResponse response = freqresp(StateSpace(A, B, C, Matrix::Zero(p, m)), w);
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const ComplexMatrix sI_A =
        Complex(0.0, w(k)) * ComplexMatrix::Identity(n, n) - A.cast<Complex>();
    const ComplexMatrix expected = C * sI_A.partialPivLu().solve(B.cast<Complex>());
    EXPECT_LE((response.response[std::size_t(k)] - expected).norm(),
              kSecondMethodTol * expected.norm())
        << "w = " << w(k);
  }
}

// Oracle: closed form b / (z − a) + d at z = e^{jωTs}.
TEST(Freqresp, DiscreteFirstOrderMatchesFormula) {
  const double a = 0.7, b = 2.0, d = 0.25, Ts = 0.01;
  const StateSpace sys(Matrix::Constant(1, 1, a), Matrix::Constant(1, 1, b),
                       Matrix::Constant(1, 1, 1.0), Matrix::Constant(1, 1, d), Ts);
  Vector w(4);
  w << 0.0, 1.0, 100.0, pi / Ts;
  const FrequencyResponse response = freqresp(sys, w);
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const Complex z = std::polar(1.0, w(k) * Ts);
    EXPECT_LE(std::abs(response.response[std::size_t(k)](0, 0) - (b / (z - a) + d)), kFormulaTol);
  }
}

// Oracle: a static gain G = D at every frequency.
TEST(Freqresp, StaticGainIsD) {
  Matrix D(2, 2);
  D << 1, -2, 3, 0.5;
  Vector w(3);
  w << 0.0, 1.0, 1e6;
  const FrequencyResponse response = freqresp(StateSpace::gain(D), w);
  for (const auto& G : response.response)
    EXPECT_TRUE(testing::matrices_near(G, D.cast<Complex>(), 0.0));
  const BodeResponse bode_data = bode(StateSpace::gain(D), w);
  EXPECT_NEAR(bode_data.magnitude_db(2, 1), 20 * std::log10(3.0), kFormulaTol);  // y2, u1
  EXPECT_NEAR(bode_data.phase_deg(0, 2), 180.0, kFormulaTol);                    // y1, u2: −2
}

// Oracle: the lightly damped single mode bc/(s² + 2ζωs + ω²) at its resonance, where
// (jωI − A) has condition ≈ 1/ζ: the balanced Hessenberg solve keeps full relative accuracy.
TEST(Freqresp, LightlyDampedModeAtResonance) {
  constexpr double kResonanceTol = 1e-9;  // ε/ζ ≈ 4e-12, with margin
  for (const double omega : {1.0, 100.0, 5e4}) {
    const double zeta = 5e-5, bc = 2.0;
    const Vector w = Vector::Constant(1, omega);
    const Complex G = freqresp(testing::single_mode(omega, zeta, 1.0, bc), w).response[0](0, 0);
    const Complex expected = bc / Complex(0.0, 2 * zeta * omega * omega);
    EXPECT_LE(std::abs(G - expected), kResonanceTol * std::abs(expected)) << "omega " << omega;
  }
}

TEST(Freqresp, RejectsNegativeFrequency) {
  Vector w(2);
  w << 1.0, -1.0;
  try {
    freqresp(first_order_lag(1.0, 1.0), w);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "freqresp: frequency w(2) must be finite and >= 0 rad/s, got -1");
  }
}

TEST(Freqresp, RejectsNaNFrequency) {
  Vector w = Vector::Constant(1, std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(bode(first_order_lag(1.0, 1.0), w), InvalidArgument);
  try {
    sigma(first_order_lag(1.0, 1.0), w);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "freqresp: frequency w(1) must be finite and >= 0 rad/s, got nan");
  }
}

// Oracle: an undamped mode ω = 2 has poles ±2j, so jωI − A is exactly singular at ω = 2; an
// integrator at ω = 0.
TEST(Freqresp, FrequencyAtPoleThrowsNumericalError) {
  const StateSpace undamped = testing::single_mode(2.0, 0.0, 1.0, 1.0);
  Vector w(2);
  w << 1.0, 2.0;
  try {
    freqresp(undamped, w);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("w(2) = 2 rad/s is a pole"), std::string::npos)
        << e.what();
  }
  const StateSpace integrator(Matrix::Zero(1, 1), Matrix::Ones(1, 1), Matrix::Ones(1, 1));
  EXPECT_THROW(freqresp(integrator, Vector::Zero(1)), NumericalError);
}

// Oracle: logspace end points are exact and the ratio between points is constant.
TEST(Frequencies, LogspaceAndDefaultGrid) {
  const Vector w = logspace_frequencies(0.1, 1000.0, 5);
  EXPECT_EQ(w(0), 0.1);
  EXPECT_EQ(w(4), 1000.0);
  EXPECT_NEAR(w(2), 10.0, 1e-12);
  EXPECT_THROW(logspace_frequencies(0.0, 1.0, 10), InvalidArgument);
  // Poles at |λ| = 1 and 5e4 (and a rigid mode at 0): 1e-2 .. 1e7.
  Vector omega(3);
  omega << 0.0, 1.0, 5e4;
  const StateSpace sys = testing::modal_model(omega, 5e-5, Matrix::Ones(6, 1), Matrix::Ones(1, 6));
  const Vector grid = default_frequencies(sys, 100);
  EXPECT_EQ(grid.size(), 100);
  EXPECT_NEAR(grid(0), 1e-2, 1e-15);
  EXPECT_NEAR(grid(99), 1e7, 1e-3);
  // Discrete: clipped at the Nyquist frequency π/Ts.
  const StateSpace discrete(Matrix::Constant(1, 1, 0.5), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                            Matrix::Zero(1, 1), 0.1);
  EXPECT_NEAR(default_frequencies(discrete, 10)(9), pi / 0.1, 1e-12);
}

}  // namespace
}  // namespace quell
