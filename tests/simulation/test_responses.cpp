// Tests of impulse, step, initial and default_time_grid against closed forms.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"
#include "quell/simulation/time_response.hpp"

namespace quell {
namespace responses_test {
namespace {

constexpr double kRoundingTol = 1e-13;  // a few dozen steps of a scalar recurrence

Vector grid(Eigen::Index N, double h) { return Vector::LinSpaced(N, 0.0, h * double(N - 1)); }

// x[k+1] = a x[k] + b u[k], y[k] = c x[k] + d u[k].
StateSpace first_order_difference(double a, double b, double c, double d, double Ts) {
  return StateSpace(Matrix::Constant(1, 1, a), Matrix::Constant(1, 1, b), Matrix::Constant(1, 1, c),
                    Matrix::Constant(1, 1, d), Ts);
}

// Oracle: the closed form of the step response, y[0] = d, y[k] = d + c b (1 − aᵏ)/(1 − a).
TEST(Step, DiscreteFirstOrderIsTheGeometricSum) {
  const double a = 0.8, b = 0.5, c = 2.0, d = 0.25, Ts = 0.1;
  const Vector t = grid(30, Ts);
  const Vector y = step(first_order_difference(a, b, c, d, Ts), t)[0].y.col(0);
  for (Eigen::Index k = 0; k < t.size(); ++k)
    EXPECT_NEAR(y(k), d + c * b * (1 - std::pow(a, double(k))) / (1 - a), kRoundingTol);
}

// Oracle: the closed form under MATLAB's convention (unit-area pulse u[0] = 1/Ts):
// y[0] = d/Ts, y[k] = c a^{k−1} b/Ts.
TEST(Impulse, DiscreteFirstOrderIsTheScaledMarkovSequence) {
  const double a = -0.7, b = 1.5, c = 0.4, d = 0.3, Ts = 0.05;
  const Vector t = grid(30, Ts);
  const Vector y = impulse(first_order_difference(a, b, c, d, Ts), t)[0].y.col(0);
  EXPECT_NEAR(y(0), d / Ts, kRoundingTol);
  for (Eigen::Index k = 1; k < t.size(); ++k)
    EXPECT_NEAR(y(k), c * std::pow(a, double(k - 1)) * b / Ts, kRoundingTol * 100);
}

// Oracle: y(t) = C e^{At} B for a continuous model (the D δ(t) term is disregarded): for the
// first-order lag with D = 5 that is e^{−t}, with no trace of D.
TEST(Impulse, ContinuousIgnoresTheFeedthrough) {
  const StateSpace sys(Matrix::Constant(1, 1, -1.0), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                       Matrix::Constant(1, 1, 5.0));
  const Vector t = grid(50, 0.1);
  const Vector y = impulse(sys, t)[0].y.col(0);
  for (Eigen::Index k = 0; k < t.size(); ++k) EXPECT_NEAR(y(k), std::exp(-t(k)), kRoundingTol);
}

// Oracle: one step and impulse response per input, each of the single channel's closed form.
TEST(Impulse, GivesOneResponsePerInput) {
  const StateSpace sys(Matrix::Constant(1, 1, -2.0), Matrix::Constant(1, 2, 1.0),
                       Matrix::Ones(1, 1));
  const Vector t = grid(20, 0.05);
  EXPECT_EQ(impulse(sys, t).size(), 2U);
  const auto steps = step(sys, t);
  ASSERT_EQ(steps.size(), 2U);
  EXPECT_NEAR(steps[1].y(19, 0), (1 - std::exp(-2 * t(19))) / 2, kRoundingTol);
}

// Oracle: the free response of a single mode x' = [−σ ω; −ω −σ] x is
// x(t) = e^{−σt}[cos ωt  sin ωt; −sin ωt  cos ωt] x0.
TEST(Initial, SingleModeIsTheRotationClosedForm) {
  const double sigma = 0.1, w = 2 * std::numbers::pi * 3;
  Matrix A(2, 2);
  A << -sigma, w, -w, -sigma;
  const StateSpace sys(A, Matrix::Zero(2, 1), Matrix::Identity(2, 2));
  const Vector t = grid(1001, 1e-3);
  const Vector x0 = Vector::Unit(2, 0);
  const Matrix y = initial(sys, x0, t).y;
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    const double decay = std::exp(-sigma * t(k));
    EXPECT_NEAR(y(k, 0), decay * std::cos(w * t(k)), 1e-12);
    EXPECT_NEAR(y(k, 1), -decay * std::sin(w * t(k)), 1e-12);
  }
}

TEST(Initial, RejectsAGridNotStartingAtZeroAndAWrongStateCount) {
  const StateSpace sys(Matrix::Constant(1, 1, -1.0), Matrix::Ones(1, 1), Matrix::Ones(1, 1));
  const Vector shifted = Vector::LinSpaced(10, 1.0, 2.0);
  EXPECT_THROW(initial(sys, Vector::Ones(1), shifted), InvalidArgument);
  EXPECT_THROW(step(sys, shifted), InvalidArgument);
  EXPECT_THROW(initial(sys, Vector::Ones(2), grid(10, 0.1)), InvalidArgument);
}

// Oracle: the contract (a finite grid); a NaN in the second sample was reported as a grid not
// starting at 0 before (the step t(1) − t(0) was NaN), now the entry is named.
TEST(Step, NamesANonFiniteSampleOfTheGrid) {
  const StateSpace sys(Matrix::Constant(1, 1, -1.0), Matrix::Ones(1, 1), Matrix::Ones(1, 1));
  Vector t = grid(5, 0.1);
  t(1) = std::nan("");
  EXPECT_THAT([&] { (void)step(sys, t); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  ::testing::HasSubstr("step: the time grid t must be finite, got t(2) = nan")));
  t(1) = HUGE_VAL;
  EXPECT_THAT([&] { (void)impulse(sys, t); },
              ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr("t(2) = inf")));
}

// Oracle: the rule documented in default_time_grid.cpp, worked by hand for
// G = ω²/(s² + 2ζωs + ω²), |λ| = ω: h = π/(10ω), T = 7/(ζω), N = ⌈T/h⌉ + 1.
TEST(DefaultTimeGrid, FollowsTheDocumentedRule) {
  const double w = 20.0, zeta = 0.1;
  Matrix A(2, 2);
  A << 0, 1, -w * w, -2 * zeta * w;
  const StateSpace sys(A, Matrix::Zero(2, 1), Matrix::Ones(1, 2));
  const Vector t = default_time_grid(sys);
  const double h = std::numbers::pi / (10 * w), T = 7 / (zeta * w);
  ASSERT_EQ(t.size(), static_cast<Eigen::Index>(std::ceil(T / h)) + 1);
  EXPECT_DOUBLE_EQ(t(0), 0.0);
  EXPECT_NEAR(t(1), h, 1e-12);
  // Capped: the step is kept, the horizon shortened.
  const Vector capped = default_time_grid(sys, 50);
  ASSERT_EQ(capped.size(), 50);
  EXPECT_NEAR(capped(1), h, 1e-12);
  // A discrete model keeps its sample time.
  const StateSpace discrete(Matrix::Constant(1, 1, 0.5), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                            Matrix::Zero(1, 1), 0.2);
  const Vector td = default_time_grid(discrete);
  EXPECT_NEAR(td(1) - td(0), 0.2, 1e-12);
  EXPECT_NEAR(td(td.size() - 1), 0.2 * std::ceil(7 / (std::log(2.0) / 0.2) / 0.2), 1e-9);
}

}  // namespace
}  // namespace responses_test
}  // namespace quell
