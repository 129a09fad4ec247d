// Tests of expm.
#include <gtest/gtest.h>

#include <cmath>

#include "linalg/tolerances.hpp"
#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/expm.hpp"

namespace quell {
namespace {

using testing::kClosedFormTolerance;

// Oracle: e^{θJ} of the rotation generator J = [0 −1; 1 0] is [cos θ −sin θ; sin θ cos θ].
TEST(Expm, RotationGeneratorClosedForm) {
  const double theta = 2.3;
  const Matrix M = (Matrix(2, 2) << 0.0, -theta, theta, 0.0).finished();
  const Matrix expected =
      (Matrix(2, 2) << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta))
          .finished();
  EXPECT_TRUE(testing::matrices_near(expm(M), expected, kClosedFormTolerance));
}

// Oracle: for nilpotent N (N³ = 0) the series terminates, e^N = I + N + N²/2.
TEST(Expm, NilpotentClosedForm) {
  const Matrix N = (Matrix(3, 3) << 0.0, 2.0, -1.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0).finished();
  const Matrix expected = Matrix::Identity(3, 3) + N + 0.5 * N * N;
  EXPECT_TRUE(testing::matrices_near(expm(N), expected, kClosedFormTolerance));
}

// Oracle: the contract.
TEST(Expm, NonSquareThrows) { EXPECT_THROW((void)expm(Matrix::Zero(2, 3)), InvalidArgument); }

}  // namespace
}  // namespace quell
