// Products with a symmetric matrix through BLAS DSYMV/DSYMM (quell/linalg/symmetric_product.hpp)
// against Eigen's general product of the full symmetric matrix (a second method), with the
// upper triangle filled with garbage to show that only the lower one is read.
#include <gtest/gtest.h>

#include <limits>

#include "quell/base/error.hpp"
#include "quell/linalg/symmetric_product.hpp"

namespace quell {
namespace {

// A random symmetric S (full) and the same with NaN above the diagonal.
struct Symmetric {
  Matrix full, lower_only;
};

Symmetric random_symmetric(Eigen::Index n) {
  std::srand(7);
  const Matrix R = Matrix::Random(n, n);
  Symmetric s{R + R.transpose(), R + R.transpose()};
  s.lower_only.triangularView<Eigen::StrictlyUpper>().setConstant(
      std::numeric_limits<double>::quiet_NaN());
  return s;
}

TEST(SymmetricProduct, VectorProductIsTheFullProduct) {
  for (const Eigen::Index n : {1, 7, 130}) {
    const Symmetric s = random_symmetric(n);
    const Vector x = Vector::Random(n);
    Vector y(n);
    symmetric_times(s.lower_only, x, y);
    EXPECT_LE((y - s.full * x).norm(), 1e-13 * s.full.norm() * x.norm()) << "n = " << n;
  }
}

TEST(SymmetricProduct, MatrixProductIsTheFullProduct) {
  for (const Eigen::Index n : {1, 9, 130}) {
    const Symmetric s = random_symmetric(n);
    const Matrix X = Matrix::Random(n, 5);
    const Matrix P = symmetric_times(s.lower_only, X);
    EXPECT_LE((P - s.full * X).norm(), 1e-13 * s.full.norm() * X.norm()) << "n = " << n;
  }
}

TEST(SymmetricProduct, EmptyOperandsGiveEmptyResults) {
  EXPECT_EQ(symmetric_times(Matrix(0, 0), Matrix(0, 3)).cols(), 3);
  Vector y(0);
  EXPECT_NO_THROW(symmetric_times(Matrix(0, 0), Vector(0), y));
}

TEST(SymmetricProduct, MismatchedSizesAreRefused) {
  Vector y(3);
  EXPECT_THROW(symmetric_times(Matrix::Identity(3, 3), Vector::Ones(2), y), InvalidArgument);
  EXPECT_THROW(symmetric_times(Matrix::Identity(3, 2), Matrix::Ones(3, 1)), InvalidArgument);
  Vector x = Vector::Ones(3);
  EXPECT_THROW(symmetric_times(Matrix::Identity(3, 3), x, x), InvalidArgument);
}

}  // namespace
}  // namespace quell
