// Poles, stability classes and DC gains against closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "matrix_compare.hpp"
#include "quell/analysis/dcgain.hpp"
#include "quell/analysis/poles.hpp"
#include "quell_test/modal_models.hpp"

namespace quell {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
// Eigenvalues of the decoupled 2×2 blocks: a few ulps relative to ω.
constexpr double kPoleTol = 1e-13;
// LU solves of well-conditioned small systems.
constexpr double kGainTol = 1e-12;

// Oracle: closed form. Each block [0 1; −ω² −2ζω] has poles −ζω ± jω√(1 − ζ²); a rigid block
// [0 1; 0 0] has a double pole at 0.
TEST(Poles, ModalModelMatchesClosedForm) {
  const double zeta = 5e-5;
  Vector omega(4);
  omega << 0.0, 50.0, 3e3, 5e4;
  const StateSpace sys = testing::modal_model(omega, zeta, Matrix::Ones(8, 1), Matrix::Ones(1, 8));
  const ComplexVector lambda = poles(sys);
  ASSERT_EQ(lambda.size(), 8);
  std::vector<Complex> expected;
  for (const double w : omega)
    for (const double sign : {1.0, -1.0})
      expected.emplace_back(-zeta * w, sign * w * std::sqrt(1 - zeta * zeta));
  for (const Complex& e : expected) {
    double closest = inf;
    for (const Complex& l : lambda) closest = std::min(closest, std::abs(l - e));
    EXPECT_LE(closest, kPoleTol * std::max(1.0, std::abs(e))) << "expected pole " << e;
  }
}

// Oracle: the definitions of quell/analysis/poles.hpp on hand-made spectra.
TEST(Stability, Classes) {
  EXPECT_EQ(stability(testing::single_mode(5e4, 5e-5, 1, 1)), Stability::stable);
  EXPECT_EQ(stability(testing::single_mode(1.0, 5e-5, 1, 1)), Stability::stable);
  EXPECT_EQ(stability(testing::single_mode(0.0, 0.0, 1, 1)), Stability::marginal);  // rigid
  EXPECT_EQ(stability(testing::single_mode(2.0, 0.0, 1, 1)), Stability::marginal);  // undamped
  EXPECT_EQ(stability(testing::single_mode(2.0, -1e-3, 1, 1)), Stability::unstable);
  EXPECT_EQ(stability(StateSpace::gain(Matrix::Ones(1, 1))), Stability::stable);
  const auto discrete = [](double a) {
    return StateSpace(Matrix::Constant(1, 1, a), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                      Matrix::Zero(1, 1), 0.1);
  };
  EXPECT_EQ(stability(discrete(0.99)), Stability::stable);
  EXPECT_EQ(stability(discrete(-1.0)), Stability::marginal);
  EXPECT_EQ(stability(discrete(1.01)), Stability::unstable);
  EXPECT_STREQ(to_string(Stability::marginal), "marginal");
  EXPECT_STREQ(to_string(Stability::unstable), "unstable");
  EXPECT_STREQ(to_string(Stability::stable), "stable");
}

// Oracle: closed forms G(0) = bc/ω² for a mode, K for a lag, b/(1 − a) + d in discrete time.
TEST(Dcgain, ClosedForms) {
  EXPECT_NEAR(dcgain(testing::single_mode(5e4, 5e-5, 3.0, 2.0))(0, 0) / (6.0 / 2.5e9), 1.0,
              kGainTol);
  const StateSpace lag(Matrix::Constant(1, 1, -5.0), Matrix::Constant(1, 1, 15.0),
                       Matrix::Ones(1, 1), Matrix::Constant(1, 1, 0.5));
  EXPECT_NEAR(dcgain(lag)(0, 0), 3.5, kGainTol);
  const StateSpace discrete(Matrix::Constant(1, 1, 0.6), Matrix::Constant(1, 1, 2.0),
                            Matrix::Ones(1, 1), Matrix::Constant(1, 1, 1.0), 0.01);
  EXPECT_NEAR(dcgain(discrete)(0, 0), 6.0, kGainTol);
  Matrix D(1, 2);
  D << 1.0, -2.0;
  EXPECT_TRUE(testing::matrices_near(dcgain(StateSpace::gain(D)), D, 0.0));
}

// Oracle: as MATLAB, 1/s → +inf, −1/s → −inf, 1/(z − 1) → inf.
TEST(Dcgain, IntegratorIsInfinite) {
  const StateSpace integrator(Matrix::Zero(1, 1), Matrix::Ones(1, 1), Matrix::Ones(1, 1));
  EXPECT_EQ(dcgain(integrator)(0, 0), inf);
  const StateSpace negative(Matrix::Zero(1, 1), Matrix::Ones(1, 1), -Matrix::Ones(1, 1));
  EXPECT_EQ(dcgain(negative)(0, 0), -inf);
  const StateSpace discrete(Matrix::Ones(1, 1), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                            Matrix::Zero(1, 1), 0.1);
  EXPECT_EQ(dcgain(discrete)(0, 0), inf);
}

// Oracle: closed forms channel by channel. A rigid mode (1/s² in position, 1/s in velocity) and a
// flexible mode ω = 100: outputs that see the rigid mode are inf, the others finite; a rigid mode
// the input does not drive is not seen at all.
TEST(Dcgain, OnlyChannelsThatSeeTheRigidModeAreInfinite) {
  Vector omega(2);
  omega << 0.0, 100.0;
  Matrix B(4, 2), C(3, 4);
  B << 0, 0,        //
      1, 0,         // u1 drives the rigid mode
      0, 0,         //
      1, 2;         // both inputs drive the flexible mode
  C << 1, 0, 0, 0,  // rigid position
      0, -1, 0, 0,  // minus rigid velocity
      0, 0, 1, 0;   // flexible position
  const Matrix G = dcgain(testing::modal_model(omega, 0.02, B, C));
  Matrix expected(3, 2);
  expected << inf, 0.0, -inf, 0.0, 1e-4, 2e-4;
  for (Eigen::Index i = 0; i < 3; ++i)
    for (Eigen::Index j = 0; j < 2; ++j)
      if (std::isinf(expected(i, j)))
        EXPECT_EQ(G(i, j), expected(i, j)) << i << "," << j;
      else
        EXPECT_NEAR(G(i, j), expected(i, j), kGainTol) << i << "," << j;
}

}  // namespace
}  // namespace quell
