// Tests of quell::hinfsyn on discrete plants (SLICOT SB10DD) and in the fixed-γ (suboptimal)
// mode. Oracles: the bilinear (Tustin) transform maps the stable continuous controllers one to
// one onto the stable discrete ones and keeps every H∞ norm (the unit circle is the image of the
// imaginary axis), and it commutes with the LFT, so the discrete optimum of c2d(P, Ts, tustin) is
// the continuous optimum of P, known in closed form (test_hinfsyn.cpp: γ_opt = a + √(a² + 2));
// the zero-order-hold discretization at a fine Ts, whose optimum tends to the continuous one;
// the closed-loop norm by quell::norm_hinf (discrete), which no controller pushes below the
// optimum and the theory keeps at or below γ; Octave 7.3.0's hinfsyn on the same plants.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "control/first_order_problem.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/base/error.hpp"
#include "quell/control/hinfsyn.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/lti/interconnect.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;

using testing::first_order_problem;
using testing::kGammaTol;
using testing::kNormSlack;
using testing::kRounding;
using testing::optimal_gamma;

// Octave's hinfsyn stops its own bisection at a 1 % bracket (its default tolgam 0.01).
constexpr double kDiscreteOctaveAgreement = 0.01;

void expect_discrete_stable(const HinfResult& r) {
  for (const Complex& pole : r.closed_loop_poles) EXPECT_LT(std::abs(pole), 1.0);
}

TEST(HinfsynDiscrete, TustinPlantReachesTheContinuousOptimum) {
  const double Ts = 0.1;
  const StateSpace Pd = c2d(first_order_problem(1.0), Ts, {.method = Discretization::tustin});
  const HinfResult r = hinfsyn(Pd, 1, 1, {.gamma_tol = kGammaTol});
  const double gamma_opt = optimal_gamma(1.0);
  EXPECT_GE(r.gamma, gamma_opt * (1.0 - kRounding));
  EXPECT_LE(r.gamma, gamma_opt / (1.0 - kGammaTol) * (1.0 + kRounding));
  EXPECT_GE(r.closed_loop_hinf.value(), gamma_opt * (1.0 - kNormSlack));
  EXPECT_LE(r.closed_loop_hinf.value(), r.gamma * (1.0 + kNormSlack));
  EXPECT_DOUBLE_EQ(r.K.Ts(), Ts);
  EXPECT_EQ(r.shift_used, 0.0);
  expect_discrete_stable(r);
  // The closed loop recomputed here from P and K (an independent lft and norm).
  EXPECT_NEAR(norm_hinf(lft(Pd, r.K)).value, *r.closed_loop_hinf, kNormSlack * r.gamma);
  // Published: Octave 7.3.0 hinfsyn(c2d(P, 0.1, 'tustin'), 1, 1) gives γ = 2.733136837.
  EXPECT_NEAR(r.gamma, 2.733136837, kDiscreteOctaveAgreement * r.gamma);
}

// The zero-order hold at Ts = 1e-3 (ωTs ≪ 1 over the loop's band): the discrete optimum is
// within 1 % of the continuous one; Octave reports 2.739772949 for this plant.
TEST(HinfsynDiscrete, FineZohPlantIsCloseToTheContinuousDesign) {
  constexpr double kFineSamplingAgreement = 0.01;  // O(Ts) discretization effect, with margin
  const StateSpace Pd = c2d(first_order_problem(1.0), 1e-3);
  const HinfResult r = hinfsyn(Pd, 1, 1, {.gamma_tol = kGammaTol});
  EXPECT_NEAR(r.gamma, optimal_gamma(1.0), kFineSamplingAgreement * optimal_gamma(1.0));
  EXPECT_LE(r.closed_loop_hinf.value(), r.gamma * (1.0 + kNormSlack));
  EXPECT_NEAR(r.gamma, 2.739772949, kDiscreteOctaveAgreement * r.gamma);
  expect_discrete_stable(r);
}

// Oracle: the closed form γ_opt(1) = 1 + √3 ≈ 2.732: γ = 3 is achievable, γ = 2.5 is not.
TEST(HinfsynFixedGamma, OneSolveAtTheGivenLevel) {
  const StateSpace P = first_order_problem(1.0);
  const HinfResult r = hinfsyn(P, 1, 1, {.gamma = 3.0});
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LE(r.gamma, 3.0 * (1.0 + kRounding));
  EXPECT_GE(r.gamma, optimal_gamma(1.0) * (1.0 - kRounding));
  EXPECT_NEAR(r.closed_loop_hinf.value(), r.gamma, kNormSlack * r.gamma);
  // gamma_min = gamma_max is the same fixed level (MATLAB's [gmin, gmax] with gmin = gmax).
  const HinfResult same = hinfsyn(P, 1, 1, {.gamma_min = 3.0, .gamma_max = 3.0});
  EXPECT_EQ(same.iterations, 1);
  EXPECT_DOUBLE_EQ(same.gamma, r.gamma);
  try {
    hinfsyn(P, 1, 1, {.gamma = 2.5});
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("gamma = 2.5 is not achievable"));
  }
}

TEST(HinfsynFixedGamma, DiscretePlant) {
  const StateSpace Pd = c2d(first_order_problem(1.0), 0.1, {.method = Discretization::tustin});
  const HinfResult r = hinfsyn(Pd, 1, 1, {.gamma = 3.0});
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LE(r.closed_loop_hinf.value(), 3.0 * (1.0 + kNormSlack));
  EXPECT_GE(r.closed_loop_hinf.value(), optimal_gamma(1.0) * (1.0 - kNormSlack));
  expect_discrete_stable(r);
  EXPECT_THROW(hinfsyn(Pd, 1, 1, {.gamma = 2.5}), NumericalError);
}

void expect_invalid(const StateSpace& P, const HinfOptions& options, const std::string& text) {
  try {
    hinfsyn(P, 1, 1, options);
    FAIL() << "expected InvalidArgument containing: " << text;
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr(text));
  }
}

TEST(HinfsynFixedGamma, RejectsInconsistentOptions) {
  const StateSpace P = first_order_problem(1.0);
  expect_invalid(P, {.gamma_min = 1.0, .gamma = 3.0}, "a fixed gamma = 3 excludes the bracket");
  expect_invalid(P, {.gamma = -1.0}, "gamma must be finite and >= 0");
  expect_invalid(c2d(P, 0.1), {.shift = 0.5}, "shift = 0.5 is for continuous plants only");
}

// Oracle (by hand): a discrete plant with its unstable pole z = 2 unreachable from u.
TEST(HinfsynDiscrete, AssumptionsOnTheUnitCircle) {
  Matrix A(2, 2), B(2, 3), C(3, 2), D = Matrix::Zero(3, 3);
  A << 2.0, 0.0, 0.0, 0.5;
  B << 1.0, 0.0, 0.0, 0.0, 1.0, 1.0;
  C << 1.0, 0.0, 0.0, 0.0, 1.0, 1.0;
  D(1, 2) = 1.0;
  D(2, 1) = 1.0;
  expect_invalid(StateSpace(A, B, C, D, 0.1), {}, "(A, B2) is not stabilizable");
}

}  // namespace
}  // namespace quell
