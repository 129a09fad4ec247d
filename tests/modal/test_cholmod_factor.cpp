// CholmodFactor (src/modal/cholmod_factor.hpp): CHOLMOD's supernodal or simplicial LLᵀ of a
// seeded sparse SPD matrix, its triangular solves, and its failures.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "matrix_compare.hpp"
#include "modal/cholmod_factor.hpp"
#include "quell/base/error.hpp"

namespace quell {
namespace cholmod_factor_test {
namespace {

using quell::testing::matrices_near;
using ::testing::AllOf;
using ::testing::HasSubstr;

// Backward error of a Cholesky factorization: ‖LLᵀ − A‖ ≲ c·n·ε·‖A‖ with entries of A ≤ ~10 and
// n ≤ ~1000 here (Higham, Accuracy and Stability, Thm. 10.3): 1e-12 leaves a factor ~10 margin.
constexpr double kResidual = 1e-12;
// Two stable solvers of the same well-conditioned (diagonally dominant, κ ≲ 10) system.
constexpr double kSolversAgree = 1e-12;

// A seeded random sparse symmetric matrix, about `per_row` off-diagonal entries in [−1, 1] per
// row, made strictly diagonally dominant with a positive diagonal (hence positive definite).
Eigen::SparseMatrix<double> random_spd(int n, int per_row, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> column(0, n - 1);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd dominance = Eigen::VectorXd::Ones(n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < per_row / 2; ++k) {
      const int j = column(rng);
      if (j == i) continue;
      const double v = value(rng);
      t.emplace_back(i, j, v);
      t.emplace_back(j, i, v);
      dominance[i] += std::abs(v);
      dominance[j] += std::abs(v);
    }
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, dominance[i]);
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// P A Pᵀ as a dense matrix, from the index vector p: (P A Pᵀ)(k, l) = A(p[k], p[l]).
Eigen::MatrixXd permuted(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXi& p) {
  const Eigen::MatrixXd dense(A);
  return dense(p, p);
}

bool is_permutation(const Eigen::VectorXi& p) {
  Eigen::VectorXi sorted = p;
  std::sort(sorted.begin(), sorted.end());
  return sorted == Eigen::VectorXi::LinSpaced(p.size(), 0, int(p.size()) - 1);
}

struct Case {
  const char* name;
  Eigen::SparseMatrix<double> A;
  bool supernodal;
};

std::vector<Case> cases() {
  // ~6 entries per row fill little (simplicial); ~40 per row fill L almost completely, so
  // flops/nnz(L) ≈ 2n/3 is above the supernodal switch.
  return {{"sparse SPD (simplicial)", random_spd(400, 6, 20261213u), false},
          {"denser SPD (supernodal)", random_spd(900, 40, 20261214u), true}};
}

// Oracle: a residual independent of the implementation — L is lower triangular with a positive
// diagonal, p is a permutation, and L Lᵀ = P A Pᵀ to backward-error accuracy.
TEST(CholmodFactor, ReproducesPermutedMatrix) {
  for (const Case& c : cases()) {
    const CholmodFactor llt(c.A);
    EXPECT_EQ(llt.supernodal(), c.supernodal) << c.name;
    ASSERT_TRUE(is_permutation(llt.permutation())) << c.name;
    const Eigen::MatrixXd L(llt.matrix_L());
    EXPECT_TRUE(L.isLowerTriangular(0.0)) << c.name;
    EXPECT_GT(L.diagonal().minCoeff(), 0.0) << c.name;
    const Eigen::MatrixXd PAPt = permuted(c.A, llt.permutation());
    EXPECT_TRUE(matrices_near(Eigen::MatrixXd(L * L.transpose()), PAPt, kResidual)) << c.name;
  }
}

// Oracle: a second method — Eigen's dense LLT of P A Pᵀ (the Cholesky factor with a positive
// diagonal is unique, so both solve with the same L): L⁻¹B and L⁻ᵀB for several right-hand
// sides, then for one (the workspaces are resized between calls).
TEST(CholmodFactor, SolvesAgreeWithDenseCholesky) {
  std::mt19937 rng(7u);
  std::normal_distribution<double> normal;
  for (const Case& c : cases()) {
    const CholmodFactor llt(c.A);
    const Eigen::LLT<Eigen::MatrixXd> dense(permuted(c.A, llt.permutation()));
    ASSERT_EQ(dense.info(), Eigen::Success) << c.name;
    for (const Eigen::Index k : {3, 1, 1}) {
      const Eigen::MatrixXd B =
          Eigen::MatrixXd::NullaryExpr(c.A.rows(), k, [&] { return normal(rng); });
      Eigen::MatrixXd X = B, Y = B;
      llt.solve_L(X);
      llt.solve_Lt(Y);
      EXPECT_TRUE(matrices_near(X, Eigen::MatrixXd(dense.matrixL().solve(B)), kSolversAgree))
          << c.name;
      EXPECT_TRUE(matrices_near(Y, Eigen::MatrixXd(dense.matrixU().solve(B)), kSolversAgree))
          << c.name;
    }
  }
}

// Oracle: Sylvester's criterion — A is diagonally dominant with a positive diagonal except at
// row/column j, where A(j, j) < 0. Every principal submatrix without j is positive definite, so
// in any elimination order the first non-positive pivot is j's, and the message names it.
TEST(CholmodFactor, IndefiniteMatrixNamesTheFailingColumn) {
  constexpr int kFailing = 123;
  for (Case& c : cases()) {
    c.A.coeffRef(kFailing, kFailing) = -1.0;
    EXPECT_THAT([&] { const CholmodFactor llt(c.A); },
                ::testing::ThrowsMessage<NumericalError>(
                    AllOf(HasSubstr("not positive definite"), HasSubstr("row/column 123 "))))
        << c.name;
  }
}

// Oracle: the contract — non-square, non-finite and mis-sized right-hand sides are rejected with
// a message naming what was found.
TEST(CholmodFactor, RejectsBadInput) {
  EXPECT_THAT([] { const CholmodFactor llt(Eigen::SparseMatrix<double>(3, 4)); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("square, got 3x4")));
  Eigen::SparseMatrix<double> A = random_spd(50, 4, 5u);
  A.coeffRef(7, 7) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { const CholmodFactor llt(A); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("non-finite")));
  const CholmodFactor llt(random_spd(50, 4, 5u));
  Eigen::MatrixXd B(49, 1);
  EXPECT_THAT([&] { llt.solve_L(B); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("50 rows, got 49")));
}

}  // namespace
}  // namespace cholmod_factor_test
}  // namespace quell
