// Tests of glyap / dglyap (SLICOT SG03AD), glyapchol / dglyapchol (SLICOT SG03BD) and
// generalized_eigenvalues (LAPACK DGGEV). Oracles: the factors' products against SG03AD's
// solutions (a second method: Bartels–Stewart instead of Hammarling);
// closed forms of the scalar equations; E invertible reduces each to the standard equation of
// E⁻¹A (quell::lyap / dlyap, SB03MD: a second method); the pencil diag(−2, 1) − λ diag(1, 0),
// whose finite eigenvalue is −2 and whose other one is infinite; the residual; the messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "linalg/tolerances.hpp"
#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/generalized_eigenvalues.hpp"
#include "quell/linalg/generalized_lyap.hpp"
#include "quell/linalg/lyap.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using testing::kClosedFormTolerance;
using testing::kResidualTolerance;
using testing::kSecondMethodTolerance;
using testing::matrices_near;

Matrix scalar(double v) { return Matrix::Constant(1, 1, v); }

// Oracle: a x e + e x a + q = 0 → x = −q/(2ae); a x a − e x e + q = 0 → x = q/(e² − a²).
TEST(Glyap, ScalarClosedForms) {
  EXPECT_NEAR(glyap(scalar(-3.0), scalar(2.0), scalar(6.0)).X(0, 0), 0.5, kClosedFormTolerance);
  EXPECT_NEAR(dglyap(scalar(0.5), scalar(2.0), scalar(3.0)).X(0, 0), 3.0 / 3.75,
              kClosedFormTolerance);
}

// A stable F − 4I (F randn), E = 2I + 0.3·randn and G randn (n×2), seed 18: the pencil
// (E F, E) is stable and Schur stable for 0.1·F.
struct Pencil {
  Matrix F, E, G;
};

Pencil seeded_pencil() {
  std::mt19937 rng(18);
  std::normal_distribution<double> n(0.0, 1.0);
  Matrix F(4, 4), E(4, 4), G(4, 2);
  for (auto& x : F.reshaped()) x = n(rng);
  for (auto& x : E.reshaped()) x = 0.3 * n(rng);
  for (auto& x : G.reshaped()) x = n(rng);
  E += 2.0 * Matrix::Identity(4, 4);
  F -= 4.0 * Matrix::Identity(4, 4);  // stable enough for both equations below
  return {F, E, G};
}

// Oracle: with X the solution of the standard equation of F = E⁻¹A and E⁻¹ Q E⁻ᵀ, A X Eᵀ + E X Aᵀ
// + Q = E (F X + X Fᵀ + E⁻¹QE⁻ᵀ) Eᵀ = 0: the same X.
TEST(Glyap, InvertibleEIsTheStandardEquationOfEInverseA) {
  const auto [F, E, G] = seeded_pencil();
  const Matrix A = E * F, Q = G * G.transpose();
  const Matrix Einv = E.inverse();
  const Matrix Qs = Einv * Q * Einv.transpose();
  const LyapunovSolution c = glyap(A, E, Q);
  EXPECT_TRUE(matrices_near(c.X, lyap(F, 0.5 * (Qs + Qs.transpose())).X, kSecondMethodTolerance));
  EXPECT_LT(c.residual, kResidualTolerance);
  const Matrix Ad = E * (0.1 * F);
  const LyapunovSolution d = dglyap(Ad, E, Q);
  EXPECT_TRUE(
      matrices_near(d.X, dlyap(0.1 * F, 0.5 * (Qs + Qs.transpose())).X, kSecondMethodTolerance));
  EXPECT_LT(d.residual, kResidualTolerance);
}

TEST(Glyap, MessagesNameTheInput) {
  EXPECT_THAT(
      [] { (void)glyap(scalar(-1.0), Matrix::Identity(2, 2), scalar(1.0)); },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("glyap: E must be 1x1, got 2x2")));
  // The eigenvalue λ = a/e = 0 makes λ + λ = 0: singular.
  EXPECT_THAT([] { (void)glyap(scalar(0.0), scalar(1.0), scalar(1.0)); },
              ::testing::ThrowsMessage<NumericalError>(HasSubstr("singular")));
}

// Oracle: Rᵀ R of SG03BD's factor equals SG03AD's solution of the same equation with Q = B Bᵀ,
// and R is upper triangular with a nonnegative diagonal.
TEST(Glyapchol, FactorsProductIsTheSg03adSolution) {
  const auto [F, E, B] = seeded_pencil();
  const Matrix Q = B * B.transpose();
  const LyapunovFactor c = glyapchol(E * F, E, B);
  EXPECT_TRUE(matrices_near(c.R.transpose() * c.R, glyap(E * F, E, Q).X, kSecondMethodTolerance));
  EXPECT_TRUE(c.R.isUpperTriangular(0.0));
  EXPECT_GE(c.R.diagonal().minCoeff(), 0.0);
  EXPECT_LT(c.residual, kResidualTolerance);
  const Matrix Ad = E * (0.1 * F);  // |λ(E⁻¹A)| < 1
  const LyapunovFactor d = dglyapchol(Ad, E, B);
  EXPECT_TRUE(matrices_near(d.R.transpose() * d.R, dglyap(Ad, E, Q).X, kSecondMethodTolerance));
  EXPECT_TRUE(d.R.isUpperTriangular(0.0));
  EXPECT_LT(d.residual, kResidualTolerance);
}

// Oracle (scalar closed form): a x e + e x a + b² = 0 → x = −b²/(2ae), r = √x.
TEST(Glyapchol, ScalarClosedFormAndMessages) {
  EXPECT_NEAR(glyapchol(scalar(-3.0), scalar(2.0), scalar(6.0)).R(0, 0), std::sqrt(3.0),
              kClosedFormTolerance);
  EXPECT_THAT([] { (void)glyapchol(scalar(1.0), scalar(2.0), scalar(1.0)); },
              ::testing::ThrowsMessage<NumericalError>(
                  HasSubstr("glyapchol: the pencil A - lambda E is not stable (Re < 0): it has "
                            "the eigenvalue 0.5")));
  EXPECT_THAT([] { (void)dglyapchol(scalar(3.0), scalar(2.0), scalar(1.0)); },
              ::testing::ThrowsMessage<NumericalError>(HasSubstr("is not Schur stable")));
  EXPECT_THAT([] { (void)glyapchol(scalar(-1.0), scalar(1.0), Matrix::Ones(2, 1)); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("glyapchol: B must be 1x")));
}

// Oracle: det(A − λE) = (−2 − λ)(1 − 0·λ): one finite eigenvalue −2, one infinite.
TEST(GeneralizedEigenvalues, CountsTheInfiniteOnes) {
  const Matrix A = Eigen::Vector2d(-2.0, 1.0).asDiagonal();
  const Matrix E = Eigen::Vector2d(1.0, 0.0).asDiagonal();
  const GeneralizedEigenvalues g = generalized_eigenvalues(A, E);
  ASSERT_EQ(g.finite.size(), 1);
  EXPECT_NEAR(std::abs(g.finite(0) - Complex(-2.0, 0.0)), 0.0, kClosedFormTolerance);
  EXPECT_EQ(g.infinite, 1);
  // A = E = diag(0, 1): det(A − λE) = 0·(1 − λ) for every λ.
  const Matrix Z = Eigen::Vector2d(0.0, 1.0).asDiagonal();
  EXPECT_THAT(
      [&] { (void)generalized_eigenvalues(Z, Z); },
      ::testing::ThrowsMessage<NumericalError>(HasSubstr("the pencil A - lambda E is singular")));
}

}  // namespace
}  // namespace quell
