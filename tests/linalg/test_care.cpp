// Tests of care (continuous algebraic Riccati equation: balancing, Laub's Schur method by DGEES
// and a blocked reordering, SLICOT SB02OD (pencil) as the fallback, Newton refinement when the
// residual asks for it).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "linalg/riccati_schur.hpp"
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

// care keeps the Schur solution when its refined relative residual is at most 1e-10 (care.cpp);
// a raw Schur residual below this means the Schur path is the one taken.
constexpr double kCareSchurAccepted = 1e-10;
// care takes a Newton step only above this relative residual (care.cpp's
// kNewtonResidualThreshold): below it, care returns the Schur solution unchanged.
constexpr double kCareNewtonThreshold = 1e-13;
// lqr's bar for an accurate solution (src/control/lqr.cpp): eight correct digits.
constexpr double kCareIllConditionedResidual = 1e-8;

// The relative residual of AᵀX + XA − (XB + S)R⁻¹(BᵀX + Sᵀ) + Q = 0, recomputed here.
double care_relative_residual(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
                              const Matrix& S, const Matrix& X) {
  const Matrix XBS = X * B + S;
  const Matrix coupling = XBS * R.llt().solve(XBS.transpose());
  const Matrix residual = A.transpose() * X + X * A - coupling + Q;
  return residual.norm() / (2.0 * (A.transpose() * X).norm() + coupling.norm() + Q.norm());
}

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

// Oracle: closed form with cross term s (scalar): u = v − (s/r)x leaves ā = a − bs/r,
// q̄ = q − s²/r, X = (ā + √(ā² + b²q̄/r))·r/b², K = (bX + s)/r, pole −√(ā² + b²q̄/r). The raw
// Schur solution already meets the acceptance bound, so care returns the Schur path.
TEST(Care, CrossTermScalarClosedForm) {
  const double a = 0.7, b = 2.0, q = 3.0, r = 0.5, s = 0.4;
  const Matrix A = Matrix::Constant(1, 1, a), B = Matrix::Constant(1, 1, b);
  const Matrix Q = Matrix::Constant(1, 1, q), R = Matrix::Constant(1, 1, r);
  const Matrix S = Matrix::Constant(1, 1, s);
  const double a_bar = a - b * s / r, q_bar = q - s * s / r;
  const double root = std::sqrt(a_bar * a_bar + b * b * q_bar / r);
  const double x = (a_bar + root) * r / (b * b);
  const linalg_detail::RiccatiProblem problem =
      linalg_detail::validated_riccati_problem("care", A, B, Q, R, S);
  const Matrix X_schur = linalg_detail::solve_laub_schur("care", problem);
  EXPECT_LT(care_relative_residual(A, B, Q, R, S, X_schur), kCareSchurAccepted);
  const RiccatiSolution solution = care(A, B, Q, R, S);
  EXPECT_NEAR(solution.X(0, 0), x, kClosedFormTolerance);
  EXPECT_NEAR(solution.K(0, 0), (b * x + s) / r, kClosedFormTolerance);
  EXPECT_NEAR(solution.closed_loop_poles(0).real(), -root, kClosedFormTolerance);
}

// Oracle: a second method, SLICOT SB02OD on the extended pencil (called directly), on seeded
// well-conditioned random problems with a cross term: 20 states and 4 inputs, and 150 states and
// 30 inputs, large enough for the blocked reordering to sweep many windows (a 300×300
// Hamiltonian, windows of 64 rows). The raw Schur solution meets the acceptance bound, so care
// returns the Schur path, and it agrees with the pencil's.
TEST(Care, SchurPathAgreesWithPencil) {
  for (const auto& [n, m, seed] : {std::tuple{20, 4, 91u}, std::tuple{150, 30, 71u}}) {
    SCOPED_TRACE(::testing::Message() << "n " << n);
    const Matrix A = testing::random_matrix(n, n, seed);
    const Matrix B = testing::random_matrix(n, m, seed + 1);
    const Matrix C = testing::random_matrix(n, n, seed + 2);
    const Matrix Q = C.transpose() * C + Matrix::Identity(n, n);
    const Matrix R = Matrix::Identity(m, m) + 0.1 * Matrix::Ones(m, m);
    const Matrix S = 0.1 * testing::random_matrix(n, m, seed + 3);
    const linalg_detail::RiccatiProblem problem =
        linalg_detail::validated_riccati_problem("care", A, B, Q, R, S);
    const Matrix X_schur = linalg_detail::solve_laub_schur("care", problem);
    EXPECT_LT(care_relative_residual(A, B, Q, R, S, X_schur), kCareSchurAccepted);
    const Matrix X_pencil =
        linalg_detail::solve_sb02od("care", linalg_detail::RiccatiTime::continuous, problem);
    EXPECT_TRUE(matrices_near(X_schur, X_pencil, kSecondMethodTolerance * X_pencil.norm()));
    const RiccatiSolution solution = care(A, B, Q, R, S);
    EXPECT_TRUE(matrices_near(solution.X, X_pencil, kSecondMethodTolerance * X_pencil.norm()));
    EXPECT_LT(solution.residual, kResidualTolerance);
    const Matrix closed_loop = A - B * solution.K;
    EXPECT_LT(Eigen::EigenSolver<Matrix>(closed_loop, false).eigenvalues().real().maxCoeff(), 0.0);
  }
}

// Oracle: SB02OD (a second method) and the residual recomputed here, on a seeded 120-state modal
// model (ζ = 0.02, ω 50 .. 500 rad/s, Q = 1e6·CᵀC, R = 1): the raw Schur solution (relative
// residual 1.8e-14) is already below the Newton threshold, so care returns it unchanged (no
// Lyapunov solve), bit for bit. SB02OD's raw solution is the less accurate one here (residual
// 2.3e-11): the two agree to 2.7e-10 relative (Frobenius), hence kPencilAgreement.
TEST(Care, ModalModelSkipsNewtonBelowThreshold) {
  constexpr double kPencilAgreement = 1e-8;  // 2.7e-10 measured, the pencil's own error
  const testing::ModalModel model = testing::mild_modal_model(60, 81u);
  const Matrix Q = 1e6 * model.C.transpose() * model.C;
  const Matrix R = Matrix::Identity(1, 1), S = Matrix::Zero(model.A.rows(), 1);
  const linalg_detail::RiccatiProblem problem =
      linalg_detail::validated_riccati_problem("care", model.A, model.B, Q, R, S);
  const Matrix X_schur = linalg_detail::solve_laub_schur("care", problem);
  const Matrix X_pencil =
      linalg_detail::solve_sb02od("care", linalg_detail::RiccatiTime::continuous, problem);
  EXPECT_LT((X_schur - X_pencil).norm(), kPencilAgreement * X_pencil.norm());
  EXPECT_LT(care_relative_residual(model.A, model.B, Q, R, S, X_schur), kCareNewtonThreshold);
  const RiccatiSolution solution = care(model.A, model.B, Q, R);
  EXPECT_EQ(solution.X, X_schur);
  EXPECT_LT(solution.closed_loop_poles.real().maxCoeff(), 0.0);
}

// Oracle: the residual recomputed here. On the thesis cantilever (ζ = 5e-5, ω to 5.19e4 rad/s)
// the raw Schur solution misses the Newton threshold (relative residual 1.6e-10), so care
// refines it: the returned residual is below the raw one and at rounding level (5e-17).
TEST(Care, LightlyDampedModelTakesNewtonStep) {
  const testing::ModalModel model = testing::thesis_cantilever();
  const Eigen::Index n = model.A.rows();
  const Matrix Q = 1e6 * model.C.transpose() * model.C + 1e-6 * Matrix::Identity(n, n);
  const Matrix R = Matrix::Identity(1, 1), S = Matrix::Zero(n, 1);
  const linalg_detail::RiccatiProblem problem =
      linalg_detail::validated_riccati_problem("care", model.A, model.B, Q, R, S);
  const double raw = care_relative_residual(model.A, model.B, Q, R, S,
                                            linalg_detail::solve_laub_schur("care", problem));
  EXPECT_GT(raw, kCareNewtonThreshold);
  const RiccatiSolution solution = care(model.A, model.B, Q, R);
  const double refined = care_relative_residual(model.A, model.B, Q, R, S, solution.X);
  EXPECT_LT(refined, raw);
  EXPECT_LT(refined, kResidualTolerance);
}

// Oracle: the residual recomputed here and a second formulation. R = [1 + ε, 1; 1, 1] with
// ε = 1e-14 (Arnold & Laub's ill-conditioned R, cond ~4e14; A = diag(−0.1, −0.02),
// B = [0.1 0; 0.001 0.01], Q = CᵀC, C = [10 100]): forming G = BR⁻¹Bᵀ for the Schur method loses
// about 14 digits (raw Schur residual 7e-3) and the refined Schur solution misses the acceptance
// bound, so care also solves on the pencil and keeps the better solution (residual 3.8e-10);
// lqr's bar must still hold.
// The input change u = Vv with R = VΛVᵀ gives the same X for (A, BV, Q, Λ); the two agree to
// 2e-9 relative (X depends weakly on the cheap input direction; K only to cond(R)·eps ~ 1e-2).
TEST(Care, IllConditionedRFallsBackAndStaysAccurate) {
  const double epsilon = 1e-14;
  const Matrix A = (Matrix(2, 2) << -0.1, 0.0, 0.0, -0.02).finished();
  const Matrix B = (Matrix(2, 2) << 0.1, 0.0, 0.001, 0.01).finished();
  const Matrix C = (Matrix(1, 2) << 10.0, 100.0).finished();
  const Matrix Q = C.transpose() * C;
  const Matrix R = (Matrix(2, 2) << 1.0 + epsilon, 1.0, 1.0, 1.0).finished();
  const RiccatiSolution solution = care(A, B, Q, R);
  EXPECT_LT(care_relative_residual(A, B, Q, R, Matrix::Zero(2, 2), solution.X),
            kCareIllConditionedResidual);
  EXPECT_LT(solution.residual, kCareIllConditionedResidual);
  EXPECT_LT(solution.closed_loop_poles.real().maxCoeff(), 0.0);
  const Eigen::SelfAdjointEigenSolver<Matrix> eigen(R);
  const RiccatiSolution rotated =
      care(A, B * eigen.eigenvectors(), Q, Matrix(eigen.eigenvalues().asDiagonal()));
  constexpr double kTwoFormulationsTolerance = 1e-7;  // 2e-9 measured, 50x margin
  EXPECT_TRUE(matrices_near(solution.X, rotated.X, kTwoFormulationsTolerance * solution.X.norm()));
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
