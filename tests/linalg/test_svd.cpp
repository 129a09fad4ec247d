// Tests of svd (DGESDD) and svd_leading (DGEBRD + DBDSQR + DBDSVDX + DORMBR).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "quell/base/error.hpp"
#include "quell/linalg/svd.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

// Two backward-stable SVD algorithms on well-conditioned random matrices: singular values agree
// to a few ulps of σ₁ times the dimension.
constexpr double kValueTolerance = 1e-13;
// Singular vectors of well-separated values (random matrices: gaps ~0.1 σ₁) agree to ~eps/gap.
constexpr double kVectorTolerance = 1e-11;

Matrix seeded_matrix(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  std::srand(seed);
  return Matrix::Random(rows, cols);
}

// Oracle: diag(3, 2, 1) has σ = (3, 2, 1) and unit vectors (up to sign).
TEST(SvdLeading, DiagonalClosedForm) {
  const Vector diagonal = Vector::LinSpaced(3, 1.0, 3.0);
  const SingularValueDecomposition s = svd_leading(Matrix(diagonal.asDiagonal()), 1);
  EXPECT_NEAR(s.sigma(0), 3.0, kValueTolerance);
  EXPECT_NEAR(s.sigma(1), 2.0, kValueTolerance);
  EXPECT_NEAR(s.sigma(2), 1.0, kValueTolerance);
  EXPECT_NEAR(std::abs(s.U(2, 0)), 1.0, kValueTolerance);
  EXPECT_NEAR(std::abs(s.V(2, 0)), 1.0, kValueTolerance);
}

// Oracle: a second algorithm (DGESDD) for the values and, up to sign, the leading vectors; and the
// residuals A v = σ u, Aᵀ u = σ v of each leading triplet, independent of both.
void expect_matches_full_svd(const Matrix& A, Eigen::Index k) {
  const SingularValueDecomposition full = svd(A, true);
  const SingularValueDecomposition lead = svd_leading(A, k);
  const double scale = full.sigma(0);
  ASSERT_EQ(lead.sigma.size(), full.sigma.size());
  EXPECT_LT((lead.sigma - full.sigma).cwiseAbs().maxCoeff(), kValueTolerance * scale);
  ASSERT_EQ(lead.U.cols(), k);
  ASSERT_EQ(lead.V.cols(), k);
  for (Eigen::Index i = 0; i < k; ++i) {
    EXPECT_NEAR(std::abs(lead.U.col(i).dot(full.U.col(i))), 1.0, kVectorTolerance) << i;
    EXPECT_NEAR(std::abs(lead.V.col(i).dot(full.V.col(i))), 1.0, kVectorTolerance) << i;
    EXPECT_LT((A * lead.V.col(i) - lead.sigma(i) * lead.U.col(i)).norm(), kVectorTolerance * scale);
    EXPECT_LT((A.transpose() * lead.U.col(i) - lead.sigma(i) * lead.V.col(i)).norm(),
              kVectorTolerance * scale);
  }
}

TEST(SvdLeading, SquareAgreesWithFullSvd) { expect_matches_full_svd(seeded_matrix(40, 40, 3), 7); }

TEST(SvdLeading, TallAndWideAgreeWithFullSvd) {
  expect_matches_full_svd(seeded_matrix(30, 12, 5), 12);
  expect_matches_full_svd(seeded_matrix(12, 30, 7), 4);
}

// Oracle: with k = 0 only the values are returned, the same as svd(A, false).
TEST(SvdLeading, NoVectors) {
  const Matrix A = seeded_matrix(20, 20, 11);
  const SingularValueDecomposition lead = svd_leading(A, 0);
  EXPECT_EQ(lead.U.cols(), 0);
  EXPECT_LT((lead.sigma - svd(A, false).sigma).cwiseAbs().maxCoeff(),
            kValueTolerance * lead.sigma(0));
}

TEST(SvdLeading, RejectsBadK) {
  try {
    svd_leading(seeded_matrix(5, 4, 1), 5);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("k = 5 is outside 0..4"));
  }
}

}  // namespace
}  // namespace quell
