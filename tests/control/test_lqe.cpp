// Tests of quell::lqe: the scalar Kalman filter in closed form (continuous and discrete), the
// filter Riccati equation's residual written here, duality with lqr, and the detectability
// message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/control/lqe.hpp"
#include "quell/control/lqr.hpp"
#include "quell_test/modal_models.hpp"

namespace quell {
namespace lqe_test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::matrices_near;

constexpr double kClosedFormTolerance = 1e-12;  // a few rounding errors of the data

Matrix scalar(double value) { return Matrix::Constant(1, 1, value); }

// Oracle: x' = ax + gw, y = cx + v: 2aP − c²P²/r + g²q = 0, P = r(a + √(a² + c²g²q/r))/c²,
// L = Pc/r, observer pole −√(a² + c²g²q/r).
TEST(Lqe, ScalarClosedForm) {
  const double a = -0.5, c = 2.0, g = 1.5, q = 3.0, r = 0.25;
  const StateSpace sys(scalar(a), scalar(1.0), scalar(c));
  const LqeResult result = lqe(sys, scalar(g), scalar(q), scalar(r));
  const double root = std::sqrt(a * a + c * c * g * g * q / r);
  const double P = r * (a + root) / (c * c);
  EXPECT_NEAR(result.P(0, 0), P, kClosedFormTolerance * P);
  EXPECT_NEAR(result.L(0, 0), P * c / r, kClosedFormTolerance * P * c / r);
  EXPECT_NEAR(result.poles(0).real(), -root, kClosedFormTolerance * root);
}

// Oracle: the discrete predictor P = a²P − a²c²P²/(c²P + r) + g²q (the DARE with b → c), and
// L = acP/(c²P + r) (MATLAB kalman's L for a discrete model).
TEST(Lqe, DiscreteScalarClosedForm) {
  const double a = 0.9, c = 1.0, g = 1.0, q = 0.5, r = 2.0;
  const StateSpace sys(scalar(a), scalar(1.0), scalar(c), scalar(0.0), 0.01);
  const LqeResult result = lqe(sys, scalar(g), scalar(q), scalar(r));
  const double linear = r - q * c * c - a * a * r;
  const double P = (-linear + std::sqrt(linear * linear + 4.0 * c * c * q * r)) / (2.0 * c * c);
  EXPECT_NEAR(result.P(0, 0), P, kClosedFormTolerance * P);
  EXPECT_NEAR(result.L(0, 0), a * c * P / (c * c * P + r), kClosedFormTolerance);
}

// Oracle: the filter Riccati equation AP + PAᵀ − (PCᵀ + GNn)Rn⁻¹(CP + NnᵀGᵀ) + GQnGᵀ = 0
// written here, and duality: L = Kᵀ of lqr(Aᵀ, Cᵀ, GQnGᵀ, Rn, GNn) (a second route).
TEST(Lqe, FilterEquationAndDuality) {
  const StateSpace sys = testing::random_modal_model(5, 0.02, 1.0, 50.0, 2, 2, 5);
  const Matrix G = sys.B();
  const Matrix Qn = (Matrix(2, 2) << 2.0, 0.3, 0.3, 1.0).finished();
  const Matrix Rn = (Matrix(2, 2) << 0.1, 0.0, 0.0, 0.2).finished();
  const Matrix Nn = (Matrix(2, 2) << 0.01, 0.0, 0.02, 0.01).finished();
  const LqeResult result = lqe(sys, G, Qn, Rn, Nn);
  const Matrix& A = sys.A();
  const Matrix& C = sys.C();
  const Matrix& P = result.P;
  const Matrix gain = P * C.transpose() + G * Nn;
  const Matrix coupling = gain * Rn.inverse() * gain.transpose();
  const Matrix residual = A * P + P * A.transpose() - coupling + G * Qn * G.transpose();
  EXPECT_LE(residual.norm() / (2.0 * (A * P).norm() + coupling.norm()), 1e-12);
  EXPECT_TRUE(matrices_near(result.L, gain * Rn.inverse(), 1e-10));
  const LqrResult dual = lqr(A.transpose(), C.transpose(), G * Qn * G.transpose(), Rn, G * Nn);
  EXPECT_TRUE(matrices_near(result.L, dual.K.transpose(), 1e-10));
}

// Oracle: a rigid mode (ω = 0) that the output does not see.
TEST(Lqe, UndetectableModeIsNamed) {
  Matrix A = Matrix::Zero(4, 4);
  A(0, 1) = 1.0;
  A.block<2, 2>(2, 2) << 0.0, 1.0, -100.0, -0.1;
  const Matrix C = (Matrix(1, 4) << 0.0, 0.0, 1.0, 0.0).finished();
  const StateSpace sys =
      StateSpace(A, Matrix::Ones(4, 1), C).with_state_names({"q1", "q1_dot", "q2", "q2_dot"});
  EXPECT_THAT(
      [&] { (void)lqe(sys, sys.B(), scalar(1.0), scalar(1.0)); },
      ::testing::ThrowsMessage<InvalidArgument>(AllOf(
          HasSubstr("lqe: (A, C) is not detectable"),
          HasSubstr("(0 rad/s) is not detectable from the outputs"), HasSubstr("state q1;"))));
}

// Oracle: eigenvalues of the covariances by hand.
TEST(Lqe, CovariancesThatAreNotDefiniteAreRejected) {
  const StateSpace sys(scalar(-1.0), scalar(1.0), scalar(1.0));
  EXPECT_THAT([&] { (void)lqe(sys, scalar(1.0), scalar(-1.0), scalar(1.0)); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("lqe: Qn must be positive semidefinite")));
  EXPECT_THAT(
      [&] { (void)lqe(sys, scalar(1.0), scalar(1.0), scalar(0.0)); },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("lqe: Rn must be positive definite")));
  EXPECT_THAT([&] { (void)lqe(sys, Matrix::Ones(2, 1), scalar(1.0), scalar(1.0)); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("G must have 1 rows")));
}

}  // namespace
}  // namespace lqe_test
}  // namespace quell
