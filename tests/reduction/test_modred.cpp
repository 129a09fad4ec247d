// State elimination against closed forms.
#include <gtest/gtest.h>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/reduction/modred.hpp"

namespace quell {
namespace {

constexpr double kExact = 1e-14;  // a few roundings on O(1) numbers

// G(s) = 1/(s + 1) + 1/(s + 10) as x1' = −x1 + u, x2' = −10 x2 + u, y = x1 + x2.
StateSpace two_poles() {
  Matrix A(2, 2), B(2, 1), C(1, 2);
  A << -1, 0, 0, -10;
  B << 1, 1;
  C << 1, 1;
  return StateSpace(A, B, C);
}

// Oracle: closed form. Eliminating x2 with ẋ2 = 0 gives x2 = u/10: G_r = 1/(s + 1) + 0.1, so
// G_r(0) = 1.1 = G(0); truncation gives 1/(s + 1).
TEST(Modred, ClosedFormTwoPoles) {
  const StateSpace dc = modred(two_poles(), {1}, ModredMethod::match_dc);
  EXPECT_TRUE(testing::matrices_near(dc.A(), Matrix::Constant(1, 1, -1.0), kExact));
  EXPECT_TRUE(testing::matrices_near(dc.B(), Matrix::Constant(1, 1, 1.0), kExact));
  EXPECT_TRUE(testing::matrices_near(dc.C(), Matrix::Constant(1, 1, 1.0), kExact));
  EXPECT_TRUE(testing::matrices_near(dc.D(), Matrix::Constant(1, 1, 0.1), kExact));
  EXPECT_EQ(dc.state_names(), std::vector<std::string>{"x1"});
  const StateSpace cut = modred(two_poles(), {1}, ModredMethod::truncate);
  EXPECT_TRUE(testing::matrices_near(cut.D(), Matrix::Zero(1, 1), kExact));
}

TEST(Modred, BadInput) {
  EXPECT_THROW(modred(two_poles(), {2}, ModredMethod::truncate), InvalidArgument);
  EXPECT_THROW(modred(two_poles(), {0, 0}, ModredMethod::truncate), InvalidArgument);
  Matrix A(2, 2);
  A << -1, 0, 0, 0;  // eliminating the pole at 0: A22 singular
  const StateSpace rigid(A, Matrix::Ones(2, 1), Matrix::Ones(1, 2));
  try {
    modred(rigid, {1}, ModredMethod::match_dc);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("A22"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace quell
