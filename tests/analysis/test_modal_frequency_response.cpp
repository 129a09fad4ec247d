// The residue form of modal models against the Hessenberg method (SLICOT TB05AD, a second method
// that does not use the block structure), dense complex LU solves, and closed forms.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <limits>
#include <random>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/modal_frequency_response.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/hessenberg_frequency_response.hpp"
#include "quell_test/modal_models.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

// Both methods are backward stable; near a resonance of ζ = 5e-5 the condition of sI − A is
// about 1/ζ, so a few ulps become ~1e-11 relative.
constexpr double kSecondMethodTol = 1e-9;
// The same sums in another order (matrix-matrix against matrix-vector products): a few ulps of the
// largest term, which near a resonance is ~1/ζ times the result at worst.
constexpr double kSummationOrderTol = 1e-11;

// A modal model with every kind of block: lightly damped modes, an overdamped 2×2 block, a
// rigid mode [0 1; 0 0], a real pole (1×1) and a general 2×2 block [α β; −β α]; seeded B, C, D.
StateSpace mixed_blocks_model(unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal;
  const Index n = 11, m = 3, p = 2;
  Matrix A = Matrix::Zero(n, n);
  A.block<2, 2>(0, 0) << 0.0, 1.0, -2500.0, -2.0 * 5e-5 * 50.0;  // ω = 50, ζ = 5e-5
  A.block<2, 2>(2, 2) << 0.0, 1.0, -2.5e9, -2.0 * 5e-5 * 5e4;    // ω = 5e4
  A.block<2, 2>(4, 4) << 0.0, 1.0, -4.0, -10.0;                  // overdamped, ζ = 2.5
  A.block<2, 2>(6, 6) << 0.0, 1.0, 0.0, 0.0;                     // rigid
  A(8, 8) = -3.0;                                                // real pole
  A.block<2, 2>(9, 9) << -0.5, 7.0, -7.0, -0.5;                  // rotation form
  Matrix B(n, m), C(p, n), D(p, m);
  for (auto* M : {&B, &C, &D})
    for (auto& x : M->reshaped()) x = normal(generator);
  return StateSpace(A, B, C, D);
}

ComplexMatrix dense_solve(const StateSpace& sys, Complex s) {
  const Index n = sys.nx();
  const ComplexMatrix sI_A = s * ComplexMatrix::Identity(n, n) - sys.A().cast<Complex>();
  return sys.C() * sI_A.partialPivLu().solve(sys.B().cast<Complex>()) + sys.D();
}

// Oracle: dense complex LU solves and TB05AD (Hessenberg), at frequencies on and between the
// blocks' resonances, none at the rigid mode's s = 0.
TEST(ModalFrequencyResponse, EveryBlockKindMatchesDenseAndHessenbergSolves) {
  const StateSpace sys = mixed_blocks_model(7);
  const ModalFrequencyResponse modal(sys);
  ASSERT_EQ(modal.terms().size(), std::size_t(6));
  const HessenbergFrequencyResponse hessenberg(sys.A(), sys.B(), sys.C());
  for (const double w :
       {1e-3, 0.7, 2.0, 7.0, 50.0, 50.0 * std::sqrt(1.0 - 2.0 * 2.5e-9), 1e3, 5e4, 1e6}) {
    const Complex s(0.0, w);
    const ComplexMatrix G = modal(s);
    const ComplexMatrix dense = dense_solve(sys, s);
    const ComplexMatrix tb05 = hessenberg(s) + sys.D();
    EXPECT_LE((G - dense).norm(), kSecondMethodTol * dense.norm()) << "w = " << w;
    EXPECT_LE((G - tb05).norm(), kSecondMethodTol * tb05.norm()) << "w = " << w;
  }
  // Off the imaginary axis (the general complex branch of the denominator).
  const Complex s(-0.3, 4.0);
  EXPECT_LE((modal(s) - dense_solve(sys, s)).norm(), kSecondMethodTol * dense_solve(sys, s).norm());
}

// Oracle: at s = jω the mode bc/(s² + 2ζωs + ω²) is bc/(2jζω²) exactly; the residue form has
// no cancellation there (q(jω) = ω² − ω² + 2jζω² with ω² − ω² = 0 exactly).
TEST(ModalFrequencyResponse, LightlyDampedModeAtResonanceIsExact) {
  constexpr double kResonanceTol = 4.0 * std::numeric_limits<double>::epsilon();
  for (const double omega : {5.0, 5e3, 5e4}) {
    const double zeta = 5e-5, bc = 3.0;
    const ModalFrequencyResponse modal(testing::single_mode(omega, zeta, 1.0, bc));
    const Complex expected = bc / Complex(0.0, 2.0 * zeta * omega * omega);
    const Complex G = modal(Complex(0.0, omega))(0, 0);
    EXPECT_LE(std::abs(G - expected), kResonanceTol * std::abs(expected)) << "omega " << omega;
  }
}

// Oracle: the many-point evaluation is the one-point evaluation column by column, and freqresp
// of a modal model is the Hessenberg method's result.
TEST(ModalFrequencyResponse, GridEvaluationAndFreqrespAgreeWithOnePointAndHessenberg) {
  const StateSpace sys = testing::random_modal_model(100, 5e-5, 5.0, 5000.0, 3, 2, 16);
  const ModalFrequencyResponse modal(sys);
  const Vector w = logspace_frequencies(1.0, 1e4, 301);
  ComplexVector s(w.size());
  for (Index k = 0; k < w.size(); ++k) s(k) = Complex(0.0, w(k));
  const ComplexMatrix grid = modal.evaluate(s);
  const FrequencyResponse response = freqresp(sys, w);
  const HessenbergFrequencyResponse hessenberg(sys.A(), sys.B(), sys.C());
  for (Index k = 0; k < w.size(); ++k) {
    const ComplexMatrix one = modal(s(k));
    EXPECT_LE((grid.col(k) - one.reshaped()).norm(), kSummationOrderTol * one.norm())
        << "w = " << w(k);
    EXPECT_LE((response.response[std::size_t(k)] - one).norm(), kSummationOrderTol * one.norm())
        << "w = " << w(k);
    const ComplexMatrix tb05 = hessenberg(s(k)) + sys.D();
    EXPECT_LE((one - tb05).norm(), kSecondMethodTol * tb05.norm()) << "w = " << w(k);
  }
}

// Oracle: dense LU solves at z = e^{jωTs} of a discrete modal model (each block a discretized
// mode: rotation-and-decay form).
TEST(ModalFrequencyResponse, DiscreteModelMatchesDenseSolves) {
  const double Ts = 1e-3;
  Matrix A = Matrix::Zero(5, 5);
  A.block<2, 2>(0, 0) << 0.99, 0.05, -0.05, 0.99;
  A.block<2, 2>(2, 2) << 0.5, 0.2, -0.1, 0.6;
  A(4, 4) = -0.4;
  Matrix B(5, 2), C(1, 5), D(1, 2);
  B << 1, 0, 0, 1, 1, 1, 0.5, -1, 2, 0.3;
  C << 1, -1, 0.5, 2, 1;
  D << 0.1, 0;
  const StateSpace sys(A, B, C, D, Ts);
  const Vector w = logspace_frequencies(0.1, 3000.0, 40);
  const FrequencyResponse response = freqresp(sys, w);
  for (Index k = 0; k < w.size(); ++k) {
    const ComplexMatrix dense = dense_solve(sys, std::polar(1.0, w(k) * Ts));
    EXPECT_LE((response.response[std::size_t(k)] - dense).norm(), kSecondMethodTol * dense.norm())
        << "w = " << w(k);
  }
}

TEST(ModalFrequencyResponse, PoleOnTheGridIsNamed) {
  const StateSpace sys = mixed_blocks_model(3);  // rigid mode: a double pole at s = 0
  Vector w(3);
  w << 1.0, 0.0, 2.0;
  const std::string message =
      testing::thrown_message<NumericalError>([&] { static_cast<void>(freqresp(sys, w)); });
  EXPECT_NE(message.find("freqresp: frequency w(2) = 0 rad/s is a pole of the model"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("block at states 7..8"), std::string::npos) << message;
}

TEST(ModalFrequencyResponse, NonModalModelIsRefusedByTheConstructorOnly) {
  Matrix A(3, 3);
  A << -1, 1, 1, 0, -2, 1, 0, 0, -3;  // upper triangular: not block diagonal
  const StateSpace sys(A, Matrix::Ones(3, 1), Matrix::Ones(1, 3));
  EXPECT_FALSE(ModalFrequencyResponse::of(sys).has_value());
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { ModalFrequencyResponse{sys}; }),
            "modal frequency response: A (3x3) is not block diagonal with 1x1 and 2x2 blocks");
  const ModalFrequencyResponse modal(testing::single_mode(2.0, 0.1, 1.0, 1.0));
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] {
              static_cast<void>(modal(Complex(std::numeric_limits<double>::infinity(), 0.0)));
            }),
            "modal frequency response: point 1 must be finite, got inf+0i");
}

}  // namespace
}  // namespace quell
