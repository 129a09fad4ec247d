// Tests of quell::lqr / dlqr / lqry: closed forms (scalar CARE and DARE, the double integrator),
// Riccati residuals written here independently of the implementation on seeded random and
// thesis-like modal models, the closed-loop cost by a Lyapunov equation (lqry with D ≠ 0), and
// the messages of the checks made before solving.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/control/lqr.hpp"
#include "quell_test/modal_models.hpp"

namespace quell {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::matrices_near;

// Closed forms evaluated in double precision agree with the Newton-refined solution to a few
// rounding errors of the data.
constexpr double kClosedFormTolerance = 1e-12;
// Relative residuals of the refined Riccati solution (care / dare reach ~1e-14; allow 100×).
constexpr double kResidualTolerance = 1e-12;

Matrix scalar(double value) { return Matrix::Constant(1, 1, value); }

// ‖AᵀX + XA − (XB + N)R⁻¹(BᵀX + Nᵀ) + Q‖_F relative to the terms: written here from the
// equation, not taken from care.
double care_residual(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
                     const Matrix& N, const Matrix& X) {
  const Matrix XBN = X * B + N;
  const Matrix coupling = XBN * R.inverse() * XBN.transpose();
  const Matrix residual = A.transpose() * X + X * A - coupling + Q;
  return residual.norm() / (2.0 * (A.transpose() * X).norm() + coupling.norm() + Q.norm());
}

bool all_stable(const ComplexVector& poles, bool discrete) {
  for (const Complex& pole : poles)
    if (discrete ? std::abs(pole) >= 1.0 : pole.real() >= 0.0) return false;
  return true;
}

// Oracle: the scalar CARE 2aX − b²X²/r + q = 0 has the stabilizing root
// X = r (a + √(a² + b²q/r)) / b², K = bX/r, closed-loop pole −√(a² + b²q/r).
TEST(Lqr, ScalarClosedForm) {
  const double a = 1.0, b = 2.0, q = 3.0, r = 4.0;
  const double root = std::sqrt(a * a + b * b * q / r);
  const LqrResult result = lqr(scalar(a), scalar(b), scalar(q), scalar(r));
  const double X = r * (a + root) / (b * b);
  EXPECT_NEAR(result.X(0, 0), X, kClosedFormTolerance * X);
  EXPECT_NEAR(result.K(0, 0), b * X / r, kClosedFormTolerance * b * X / r);
  EXPECT_NEAR(result.poles(0).real(), -root, kClosedFormTolerance * root);
  EXPECT_LE(result.residual, kResidualTolerance);
}

// Oracle: the double integrator with Q = I, R = 1 has K = [1, √3], X = [√3 1; 1 √3] (Drake's
// linear_quadratic_regulator_test; by hand from the 2×2 CARE).
TEST(Lqr, DoubleIntegratorClosedForm) {
  Matrix A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const LqrResult result = lqr(A, B, Matrix::Identity(2, 2), scalar(1.0));
  Matrix K(1, 2), X(2, 2);
  K << 1.0, std::sqrt(3.0);
  X << std::sqrt(3.0), 1.0, 1.0, std::sqrt(3.0);
  EXPECT_TRUE(matrices_near(result.K, K, kClosedFormTolerance));
  EXPECT_TRUE(matrices_near(result.X, X, kClosedFormTolerance));
}

// Oracle: the scalar DARE X = a²X − a²b²X²/(b²X + r) + q, i.e. b²X² + (r − qb² − a²r)X − qr = 0,
// has the positive root below; K = abX/(b²X + r). a = 1.2 is unstable open loop.
TEST(Lqr, DiscreteScalarClosedForm) {
  const double a = 1.2, b = 0.5, q = 2.0, r = 3.0;
  const double linear = r - q * b * b - a * a * r;
  const double X = (-linear + std::sqrt(linear * linear + 4.0 * b * b * q * r)) / (2.0 * b * b);
  const LqrResult result = dlqr(scalar(a), scalar(b), scalar(q), scalar(r));
  EXPECT_NEAR(result.X(0, 0), X, kClosedFormTolerance * X);
  EXPECT_NEAR(result.K(0, 0), a * b * X / (b * b * X + r), kClosedFormTolerance);
  EXPECT_LT(std::abs(result.poles(0)), 1.0);
}

// Oracle: the CARE residual written above, on seeded random unstable systems with a cross term
// (Q − N R⁻¹ Nᵀ ≥ 0 by construction), and eig(A − BK) recomputed here.
TEST(Lqr, RandomSystemsWithCrossTermSatisfyTheRiccatiEquation) {
  std::mt19937 generator(7);
  std::normal_distribution<double> normal;
  const auto random = [&](Eigen::Index rows, Eigen::Index cols) {
    return Matrix(Matrix::NullaryExpr(rows, cols, [&] { return normal(generator); }));
  };
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Index n = 6 + trial, m = 2;
    const Matrix A = random(n, n), B = random(n, m), F = random(n, n + m);
    const Matrix W = F * F.transpose() / double(n);  // Q > 0
    const Matrix Q = W, N = 0.1 * random(n, m),
                 R = Matrix::Identity(m, m) + N.transpose() * Q.ldlt().solve(N);
    const LqrResult result = lqr(A, B, Q, R, N);
    EXPECT_LE(care_residual(A, B, Q, R, N, result.X), kResidualTolerance) << "trial " << trial;
    EXPECT_TRUE(
        matrices_near(result.K, R.inverse() * (B.transpose() * result.X + N.transpose()), 1e-10));
    const ComplexVector poles = Eigen::EigenSolver<Matrix>(A - B * result.K).eigenvalues();
    EXPECT_TRUE(all_stable(poles, false)) << "trial " << trial;
  }
}

// Oracle: with u = −Kx the cost of lqry is ∫ xᵀMx, M = (C − DK)ᵀQy(C − DK) + KᵀRK, whose
// value from x₀ is x₀ᵀXx₀ iff (A − BK)ᵀX + X(A − BK) + M = 0: a Lyapunov residual on the closed
// loop, independent of how the weights were transformed. D ≠ 0 (an acceleration output).
TEST(Lqr, OutputWeightedCostIsTheClosedLoopCost) {
  const StateSpace modal = testing::random_modal_model(4, 0.01, 1.0, 100.0, 2, 2, 3);
  const Matrix D = (Matrix(2, 2) << 0.5, 0.1, -0.2, 0.3).finished();
  const StateSpace sys(modal.A(), modal.B(), modal.C(), D);
  const Matrix Qy = (Matrix(2, 2) << 10.0, 1.0, 1.0, 5.0).finished();
  const Matrix R = Matrix::Identity(2, 2);
  const LqrResult result = lqry(sys, Qy, R);
  const Matrix& K = result.K;
  const Matrix Cc = sys.C() - D * K, Ac = sys.A() - sys.B() * K;
  const Matrix M = Cc.transpose() * Qy * Cc + K.transpose() * R * K;
  const Matrix lyapunov = Ac.transpose() * result.X + result.X * Ac + M;
  EXPECT_LE(lyapunov.norm() / (2.0 * (Ac.transpose() * result.X).norm() + M.norm()), 1e-11);
}

// Oracle: the CARE residual on thesis-like unscaled modal models (ζ = 5e-5, ω 50 .. 5e4 rad/s,
// where Octave's lqr reports "not stabilizable" at 200 states); the closed loop must be stable.
TEST(Lqr, UnscaledModalModelOf200States) {
  const StateSpace sys = testing::random_modal_model(100, 5e-5, 50.0, 5e4, 1, 1, 11);
  const Matrix Q = sys.C().transpose() * sys.C() * 1e6;
  const LqrResult result = lqr(sys, Q, scalar(1.0));
  EXPECT_LE(care_residual(sys.A(), sys.B(), Q, scalar(1.0), Matrix::Zero(200, 1), result.X),
            kResidualTolerance);
  EXPECT_TRUE(all_stable(result.poles, false));
}

// Oracle: the mode with ω = 0 (states q1, q1_dot) has no input column: not stabilizable.
TEST(Lqr, RigidModeWithoutInputIsNamed) {
  Matrix A = Matrix::Zero(4, 4), B = Matrix::Zero(4, 1);
  A(0, 1) = 1.0;
  A.block<2, 2>(2, 2) << 0.0, 1.0, -100.0, -0.1;
  B(3, 0) = 1.0;
  const StateSpace sys =
      StateSpace(A, B, Matrix::Identity(4, 4)).with_state_names({"q1", "q1_dot", "q2", "q2_dot"});
  try {
    (void)lqr(sys, Matrix::Identity(4, 4), scalar(1.0));
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(),
                AllOf(HasSubstr("lqr: (A, B) is not stabilizable"),
                      HasSubstr("the mode at lambda = 0+0i (0 rad/s)"),
                      HasSubstr("not stabilizable from the inputs"), HasSubstr("state q1_dot")));
  }
}

// Oracle: an undamped oscillator (poles ±i) reachable from u but absent from Q makes the
// Hamiltonian singular on the imaginary axis.
TEST(Lqr, UnweightedModeOnTheImaginaryAxisIsNamed) {
  Matrix A = Matrix::Zero(3, 3), B = Matrix::Ones(3, 1), Q = Matrix::Zero(3, 3);
  A.block<2, 2>(0, 0) << 0.0, 1.0, -1.0, 0.0;
  A(2, 2) = 1.0;  // unstable, weighted
  Q(2, 2) = 1.0;
  EXPECT_THAT([&] { (void)lqr(A, B, Q, scalar(1.0)); },
              ::testing::ThrowsMessage<InvalidArgument>(AllOf(
                  HasSubstr("(1 rad/s) on the imaginary axis"), HasSubstr("not weighted by Q"))));
}

// Oracle: with A = B R⁻¹ Nᵀ and Q = N R⁻¹ Nᵀ the transformed problem has Ã = A − B R⁻¹ Nᵀ = 0 and
// Q̃ = Q − N R⁻¹ Nᵀ = 0 in exact arithmetic: the mode at 0 is on the axis and unweighted, so no
// stabilizing solution exists (X = 0 gives A − BK = 0). In floating point Q̃ is rounding of either
// sign, which must count as neither indefinite nor a weight; n = 1, a PBH matrix with a single
// singular value.
TEST(Lqr, WeightCancelledByTheCrossTermIsNotAWeight) {
  const double n = 0.7, r = 0.3;
  const Matrix A = scalar(n / r), B = Matrix::Ones(1, 1);
  EXPECT_THAT([&] { (void)lqr(A, B, scalar(n * n / r), scalar(r), scalar(n)); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  AllOf(HasSubstr("on the imaginary axis"), HasSubstr("not weighted by Q"))));
}

// Oracle: a discrete mode at z = 1 without input.
TEST(Lqr, DiscreteModeOnTheUnitCircleWithoutInputIsNamed) {
  const Matrix A = (Matrix(2, 2) << 1.0, 0.0, 0.0, 0.5).finished();
  const Matrix B = (Matrix(2, 1) << 0.0, 1.0).finished();
  EXPECT_THAT([&] { (void)dlqr(A, B, Matrix::Identity(2, 2), scalar(1.0)); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  AllOf(HasSubstr("the mode at z = 1+0i"), HasSubstr("state x1"))));
}

// Oracle: eigenvalues of the weights by hand.
TEST(Lqr, WeightsThatAreNotDefiniteAreRejected) {
  const Matrix A = Matrix::Identity(2, 2), B = Matrix::Identity(2, 2);
  const Matrix indefinite = (Matrix(2, 2) << 1.0, 0.0, 0.0, -0.5).finished();
  EXPECT_THAT([&] { (void)lqr(A, B, indefinite, Matrix::Identity(2, 2)); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("lqr: Q must be positive semidefinite, its smallest eigenvalue is "
                            "-0.5")));
  EXPECT_THAT([&] { (void)lqr(A, B, Matrix::Identity(2, 2), Matrix::Zero(2, 2)); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("lqr: R must be positive definite, its smallest eigenvalue is 0")));
  // Q = I ≥ 0 but Q − N R⁻¹ Nᵀ = I − 4I < 0.
  EXPECT_THAT(
      [&] {
        (void)lqr(A, B, Matrix::Identity(2, 2), Matrix::Identity(2, 2),
                  2.0 * Matrix::Identity(2, 2));
      },
      ::testing::ThrowsMessage<InvalidArgument>(
          HasSubstr("Q - N R^-1 (N)^T must be positive semidefinite, its smallest "
                    "eigenvalue is -3")));
  EXPECT_THAT([&] { (void)lqr(A, B, Matrix::Identity(3, 3), Matrix::Identity(2, 2)); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("Q must be 2x2, got 3x3")));
}

}  // namespace
}  // namespace quell
