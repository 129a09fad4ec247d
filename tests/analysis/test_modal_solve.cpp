// quell::solve_state_matrix. Oracles: the closed-form inverse of a similarity A = S M S⁻¹ with a
// known, well-conditioned M; the blocks' closed-form inverses for a modal A.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "matrix_compare.hpp"
#include "quell/analysis/modal_solve.hpp"

namespace quell {
namespace {

// A well-conditioned M, made badly scaled by S = diag(10^{±6}): A = S M S⁻¹ has entries from
// 1e-12 to 1e12 times those of M (as the Schur-decoupled A of a controller with poles from 7 to
// 1.4e5 rad/s), so its unbalanced LU has rcond ~1e-15 though A is as far from singular as M.
TEST(SolveStateMatrix, BadlyScaledDenseAIsBalancedFirst) {
  constexpr Eigen::Index n = 12;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Matrix M(n, n);
  for (double& m : M.reshaped()) m = uniform(rng);
  M.diagonal().array() -= 4.0;  // diagonally dominant: cond(M) ~ 3
  Vector s(n);
  for (Eigen::Index i = 0; i < n; ++i)
    s(i) = std::pow(10.0, i % 3 == 0 ? 6.0 : (i % 3 == 1 ? -6.0 : 0.0));
  const Matrix A = s.asDiagonal() * M * s.cwiseInverse().asDiagonal();
  Matrix F(n, 2);
  for (double& f : F.reshaped()) f = uniform(rng);
  const Matrix expected = s.asDiagonal() * M.inverse() * s.cwiseInverse().asDiagonal() * F;
  const StateMatrixSolve solve = solve_state_matrix(A, F);
  EXPECT_GT(solve.rcond, 1e-3);         // M's own rcond, up to the powers of two of the balancing
  for (Eigen::Index i = 0; i < n; ++i)  // row-wise relative: the rows differ by 1e12 in size
    EXPECT_LT((solve.X.row(i) - expected.row(i)).norm(), 1e-12 * expected.row(i).norm()) << i;
}

// A modal A: the 2×2 blocks' inverses, exact rcond of the blocks.
TEST(SolveStateMatrix, ModalBlocks) {
  Matrix A = Matrix::Zero(3, 3);
  A.block<2, 2>(0, 0) << 0.0, 1.0, -4.0, -0.4;
  A(2, 2) = -2.0;
  const Matrix F = Matrix::Identity(3, 3);
  Matrix expected = Matrix::Zero(3, 3);
  expected.block<2, 2>(0, 0) << -0.1, -0.25, 1.0, 0.0;
  expected(2, 2) = -0.5;
  const StateMatrixSolve solve = solve_state_matrix(A, F);
  EXPECT_TRUE(testing::matrices_near(solve.X, expected, 1e-15));
  // ‖A‖₁ = 4 (the first column), ‖A⁻¹‖₁ = 1.1 (the first column of the block inverse).
  EXPECT_NEAR(solve.rcond, 1.0 / (4.0 * 1.1), 1e-15);
}

}  // namespace
}  // namespace quell
