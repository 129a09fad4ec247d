// Tests of dare (discrete algebraic Riccati equation, SLICOT SB02OD + balancing + Newton).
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

using testing::matrices_near;

// Oracle: closed form, the positive root of b²x² − (a²r − r + qb²)x − qr = 0.
TEST(Dare, ScalarClosedForm) {
  const double a = 1.2, b = 0.5, q = 2.0, r = 0.3;
  const RiccatiSolution s = dare(Matrix::Constant(1, 1, a), Matrix::Constant(1, 1, b),
                                 Matrix::Constant(1, 1, q), Matrix::Constant(1, 1, r));
  const double p = a * a * r - r + q * b * b;
  const double x = (p + std::sqrt(p * p + 4.0 * b * b * q * r)) / (2.0 * b * b);
  EXPECT_NEAR(s.X(0, 0), x, kClosedFormTolerance * x);
  EXPECT_NEAR(s.K(0, 0), b * x * a / (b * b * x + r), kClosedFormTolerance);
  EXPECT_LT(std::abs(s.closed_loop_poles(0)), 1.0);
}

// Oracle: a constructed solution. For the discrete double integrator and a chosen positive
// definite X0, Q := X0 − AᵀX0A + AᵀX0B(BᵀX0B + R)⁻¹BᵀX0A makes X0 a solution; it is the
// stabilizing one because A − BK(X0) is Schur-stable (checked), and the stabilizing solution is
// unique.
TEST(Dare, ConstructedTwoByTwoSolution) {
  const Matrix A = (Matrix(2, 2) << 1.0, 0.1, 0.0, 1.0).finished();
  const Matrix B = (Matrix(2, 1) << 0.005, 0.1).finished();
  const Matrix R = Matrix::Constant(1, 1, 0.01);
  const Matrix X0 = (Matrix(2, 2) << 3.0, 1.0, 1.0, 2.0).finished();
  const Matrix K0 = (B.transpose() * X0 * B + R).inverse() * B.transpose() * X0 * A;
  ASSERT_LT(Eigen::EigenSolver<Matrix>(A - B * K0, false).eigenvalues().cwiseAbs().maxCoeff(), 1.0);
  const Matrix Q = X0 - A.transpose() * X0 * A + A.transpose() * X0 * B * K0;
  const RiccatiSolution s = dare(A, B, 0.5 * (Q + Q.transpose()), R);
  EXPECT_TRUE(matrices_near(s.X, X0, kClosedFormTolerance * 10.0));
  EXPECT_TRUE(matrices_near(s.K, K0, kClosedFormTolerance * 10.0));
}

// Oracle: u = v − R⁻¹Sᵀx removes the cross term: the same X solves the problem with A − BR⁻¹Sᵀ,
// Q − SR⁻¹Sᵀ, S = 0, and K = K₀ + R⁻¹Sᵀ.
TEST(Dare, CrossTermMatchesTransformedProblem) {
  const Eigen::Index n = 6, m = 2;
  const Matrix A = testing::random_matrix(n, n, 71u);
  const Matrix B = testing::random_matrix(n, m, 72u);
  const Matrix S = 0.1 * testing::random_matrix(n, m, 73u);
  const Matrix R = (Matrix(2, 2) << 2.0, 0.5, 0.5, 1.0).finished();
  const Matrix Q = Matrix::Identity(n, n);
  const Matrix RinvSt = R.llt().solve(S.transpose());
  const RiccatiSolution with_s = dare(A, B, Q, R, S);
  const RiccatiSolution without_s = dare(A - B * RinvSt, B, Q - S * RinvSt, R);
  EXPECT_TRUE(matrices_near(with_s.X, without_s.X, kSecondMethodTolerance));
  EXPECT_TRUE(matrices_near(with_s.K, without_s.K + RinvSt, kSecondMethodTolerance));
}

// Oracle: the residual recomputed here, independent of SB02OD, and |eig(A − BK)| < 1, on seeded
// random systems with spectral radius 1.5 (open-loop unstable).
TEST(Dare, RandomResidual) {
  for (const Eigen::Index n : {5, 20, 60}) {
    SCOPED_TRACE(::testing::Message() << "n " << n);
    const Eigen::Index m = 2;
    const Matrix A = testing::random_schur_stable(n, 81u + unsigned(n), 1.5);
    const Matrix B = testing::random_matrix(n, m, 82u + unsigned(n));
    const Matrix Q = Matrix::Identity(n, n);
    const Matrix R = Matrix::Identity(m, m);
    const RiccatiSolution s = dare(A, B, Q, R);
    const Matrix AtXA = A.transpose() * s.X * A;
    const Matrix coupling = A.transpose() * s.X * B * s.K;
    const Matrix residual = AtXA - s.X - coupling + Q;
    const double scale = AtXA.norm() + s.X.norm() + coupling.norm() + Q.norm();
    EXPECT_LT(residual.norm() / scale, kResidualTolerance);
    EXPECT_LT(Eigen::EigenSolver<Matrix>(A - B * s.K, false).eigenvalues().cwiseAbs().maxCoeff(),
              1.0);
  }
}

// Oracle: the mode at 2 of (diag(2, 0.5), [0; 1]) is uncontrollable: no stabilizing solution.
TEST(Dare, UnstabilizableThrows) {
  const Matrix A = (Matrix(2, 2) << 2.0, 0.0, 0.0, 0.5).finished();
  const Matrix B = (Matrix(2, 1) << 0.0, 1.0).finished();
  EXPECT_THROW((void)dare(A, B, Matrix::Identity(2, 2), Matrix::Identity(1, 1)), NumericalError);
}

}  // namespace
}  // namespace quell
