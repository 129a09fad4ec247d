// Tests of care (continuous algebraic Riccati equation, SLICOT SB02OD + balancing + Newton).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "linalg/tolerances.hpp"
#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/riccati.hpp"
#include "test_systems.hpp"

namespace quell {
namespace {

using testing::kClosedFormTolerance;
using testing::kResidualTolerance;
using testing::kSecondMethodTolerance;

using ::testing::HasSubstr;
using testing::matrices_near;

// Oracle: closed form X = (a + √(a² + b²q/r))·r/b², K = bX/r, pole −√(a² + b²q/r).
TEST(Care, ScalarClosedForm) {
  const double a = 0.7, b = 2.0, q = 3.0, r = 0.5;
  const RiccatiSolution s = care(Matrix::Constant(1, 1, a), Matrix::Constant(1, 1, b),
                                 Matrix::Constant(1, 1, q), Matrix::Constant(1, 1, r));
  const double root = std::sqrt(a * a + b * b * q / r);
  EXPECT_NEAR(s.X(0, 0), (a + root) * r / (b * b), kClosedFormTolerance);
  EXPECT_NEAR(s.K(0, 0), b * s.X(0, 0) / r, kClosedFormTolerance);
  EXPECT_NEAR(s.closed_loop_poles(0).real(), -root, kClosedFormTolerance);
  EXPECT_LT(s.residual, kResidualTolerance);
}

// Oracle: the double integrator with Q = I, R = 1 has X = [√3 1; 1 √3], K = [1 √3] (closed form,
// as in Drake's LQR test).
TEST(Care, DoubleIntegratorClosedForm) {
  const Matrix A = (Matrix(2, 2) << 0.0, 1.0, 0.0, 0.0).finished();
  const Matrix B = (Matrix(2, 1) << 0.0, 1.0).finished();
  const RiccatiSolution s = care(A, B, Matrix::Identity(2, 2), Matrix::Identity(1, 1));
  const double r3 = std::sqrt(3.0);
  EXPECT_TRUE(
      matrices_near(s.X, (Matrix(2, 2) << r3, 1.0, 1.0, r3).finished(), kClosedFormTolerance));
  EXPECT_TRUE(matrices_near(s.K, (Matrix(1, 2) << 1.0, r3).finished(), kClosedFormTolerance));
}

// Oracle: the cross term S is removed by u = v − R⁻¹Sᵀx: the same X solves the problem with
// A − BR⁻¹Sᵀ, Q − SR⁻¹Sᵀ and S = 0, and K = K₀ + R⁻¹Sᵀ.
TEST(Care, CrossTermMatchesTransformedProblem) {
  const Eigen::Index n = 6, m = 2;
  const Matrix A = testing::random_matrix(n, n, 51u);
  const Matrix B = testing::random_matrix(n, m, 52u);
  const Matrix S = 0.1 * testing::random_matrix(n, m, 53u);
  const Matrix R = (Matrix(2, 2) << 2.0, 0.5, 0.5, 1.0).finished();
  const Matrix Q = Matrix::Identity(n, n);
  const Matrix RinvSt = R.llt().solve(S.transpose());
  const RiccatiSolution with_s = care(A, B, Q, R, S);
  const RiccatiSolution without_s = care(A - B * RinvSt, B, Q - S * RinvSt, R);
  EXPECT_TRUE(matrices_near(with_s.X, without_s.X, kSecondMethodTolerance));
  EXPECT_TRUE(matrices_near(with_s.K, without_s.K + RinvSt, kSecondMethodTolerance));
  EXPECT_LT(with_s.residual, kResidualTolerance);
}

// Oracle: the residual of the equation recomputed here, independent of SB02OD, and stability
// of eig(A − BK), on seeded random (generically stabilizable) systems. m grows with n: with
// m = 2 at n = 60 the random system is nearly uncontrollable, X is ill-conditioned and the
// residual only reaches ~1e-10.
TEST(Care, RandomResidual) {
  for (const Eigen::Index n : {5, 20, 60}) {
    SCOPED_TRACE(::testing::Message() << "n " << n);
    const Eigen::Index m = 1 + n / 5;
    const Matrix A = testing::random_matrix(n, n, 61u + unsigned(n));
    const Matrix B = testing::random_matrix(n, m, 62u + unsigned(n));
    const Matrix C = testing::random_matrix(n, n, 63u + unsigned(n));
    const Matrix Q = C.transpose() * C;
    const Matrix R = Matrix::Identity(m, m);
    const RiccatiSolution s = care(A, B, Q, R);
    const Matrix XB = s.X * B;
    const Matrix residual = A.transpose() * s.X + s.X * A - XB * XB.transpose() + Q;
    const double scale =
        2.0 * (A.transpose() * s.X).norm() + (XB * XB.transpose()).norm() + Q.norm();
    EXPECT_LT(residual.norm() / scale, kResidualTolerance);
    EXPECT_TRUE(matrices_near(s.K, B.transpose() * s.X, kClosedFormTolerance * s.X.norm()));
    EXPECT_LT(Eigen::EigenSolver<Matrix>(A - B * s.K, false).eigenvalues().real().maxCoeff(), 0.0);
  }
}

// Oracle: residual and closed-loop stability on the thesis cantilever (40 states, 20 modes with
// ζ = 5e-5 and ω from 51.2 to 5.19e4 rad/s, B the mode values at the actuator, C = 2.2 on the
// displacements, Q = 1e6·CᵀC + 1e-6·I, R = 1). Unbalanced, SB02OD fails here (info 4); balanced
// its residual is ~6e-7, after one Newton step ~1e-14.
TEST(Care, ThesisCantileverModalModel) {
  const testing::ModalModel model = testing::thesis_cantilever();
  const Matrix &A = model.A, &B = model.B, &C = model.C;
  const Eigen::Index n = A.rows();
  const Matrix Q = 1e6 * C.transpose() * C + 1e-6 * Matrix::Identity(n, n);
  const Matrix R = Matrix::Identity(1, 1);
  const RiccatiSolution s = care(A, B, Q, R);
  const Matrix XB = s.X * B;
  const Matrix residual = A.transpose() * s.X + s.X * A - XB * XB.transpose() + Q;
  const double scale = 2.0 * (A.transpose() * s.X).norm() + (XB * XB.transpose()).norm() + Q.norm();
  EXPECT_LT(residual.norm() / scale, kResidualTolerance);
  EXPECT_LT(s.residual, kResidualTolerance);
  const ComplexVector poles = Eigen::EigenSolver<Matrix>(A - B * s.K, false).eigenvalues();
  EXPECT_LT(poles.real().maxCoeff(), 0.0);
  EXPECT_EQ(s.closed_loop_poles.size(), n);
}

// Oracle: (A, B) = (diag(1, −1), [0; 1]) is not stabilizable (the mode at +1 is uncontrollable),
// so no stabilizing solution exists (theory).
TEST(Care, UnstabilizableThrows) {
  const Matrix A = (Matrix(2, 2) << 1.0, 0.0, 0.0, -1.0).finished();
  const Matrix B = (Matrix(2, 1) << 0.0, 1.0).finished();
  EXPECT_THAT([&] { (void)care(A, B, Matrix::Identity(2, 2), Matrix::Identity(1, 1)); },
              ::testing::ThrowsMessage<NumericalError>(HasSubstr("not stabilizable")));
}

// Oracle: an undamped oscillator with Q = 0 leaves its modes ±i unobservable on the imaginary
// axis: the Hamiltonian has eigenvalues ±i and no stabilizing solution exists (theory).
TEST(Care, ImaginaryAxisHamiltonianEigenvaluesThrow) {
  const Matrix A = (Matrix(2, 2) << 0.0, 1.0, -1.0, 0.0).finished();
  const Matrix B = (Matrix(2, 1) << 0.0, 1.0).finished();
  EXPECT_THAT([&] { (void)care(A, B, Matrix::Zero(2, 2), Matrix::Identity(1, 1)); },
              ::testing::ThrowsMessage<NumericalError>(HasSubstr("imaginary axis")));
}

// Oracle: the contract (sizes, symmetry, R positive definite) and its message.
TEST(Care, InvalidArgumentsThrow) {
  const Matrix A = -Matrix::Identity(2, 2), B = Matrix::Ones(2, 1), Q = Matrix::Identity(2, 2);
  const Matrix R = Matrix::Identity(1, 1);
  EXPECT_THAT([&] { (void)care(A, Matrix::Ones(3, 1), Q, R); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("B must have 2 rows")));
  EXPECT_THAT([&] { (void)care(A, B, Matrix::Identity(3, 3), R); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("Q must be 2x2, got 3x3")));
  EXPECT_THAT([&] { (void)care(A, B, Q, Matrix::Identity(2, 2)); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("R must be 1x1, got 2x2")));
  EXPECT_THAT([&] { (void)care(A, B, Q, R, Matrix::Ones(1, 1)); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("S must be 2x1 or empty")));
  EXPECT_THAT([&] { (void)care(A, B, Q, -R); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("positive definite")));
  EXPECT_THAT([&] { (void)care(A, B, (Matrix(2, 2) << 1.0, 0.5, 0.0, 1.0).finished(), R); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("Q must be symmetric")));
}

}  // namespace
}  // namespace quell
