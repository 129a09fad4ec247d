// Tests of delay_margin: closed forms for k/s and k/(s(s + a)), the discrete integrator
// k/(z − 1), the grid widening for extreme gains, and independent checks of the margin by the
// closed loop itself (a Padé delay just below / above the margin; a discrete loop simulated with
// the delay at its margin in samples and one sample beyond).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "quell/analysis/delay_margin.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/lti/delay.hpp"
#include "quell/lti/interconnect.hpp"

namespace quell {
namespace {

constexpr double kPi = std::numbers::pi;
// The crossover is bisected to 1e-12 relative; the margin inherits a few times that.
constexpr double kMarginRtol = 1e-10;

StateSpace first_order(double pole, double gain, double Ts = 0.0) {
  return StateSpace(Matrix::Constant(1, 1, pole), Matrix::Constant(1, 1, 1.0),
                    Matrix::Constant(1, 1, gain), Matrix::Zero(1, 1), Ts);
}

// k/(s(s + a)) in controllable form.
StateSpace integrator_lag(double k, double a) {
  Matrix A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, 0, -a;
  B << 0, 1;
  C << k, 0;
  return StateSpace(A, B, C);
}

StateSpace unit_feedback(const StateSpace& L) {
  return feedback(L, StateSpace::gain(Matrix::Identity(1, 1), L.Ts()));
}

// max |y| over the last quarter of the impulse response of a discrete model, relative to its
// max over the first quarter, stepping x[k+1] = A x + B u by hand (independent of lsim).
double tail_growth(const StateSpace& sys, Eigen::Index samples) {
  Vector x = Vector::Zero(sys.nx());
  double head = 0.0, tail = 0.0;
  for (Eigen::Index k = 0; k < samples; ++k) {
    const double u = k == 0 ? 1.0 : 0.0;
    const double y = (sys.C() * x)(0) + sys.D()(0, 0) * u;
    if (k < samples / 4) head = std::max(head, std::abs(y));
    if (k >= 3 * samples / 4) tail = std::max(tail, std::abs(y));
    x = sys.A() * x + sys.B() * u;
  }
  return tail / head;
}

// Oracle: L = k/s crosses over at ω = k with phase −π/2: PM = π/2, margin π/(2k).
TEST(DelayMargin, IntegratorIsPiOverTwoK) {
  for (const double k : {2.0, 1e-5, 1e5}) {
    const DelayMargin m = delay_margin(first_order(0.0, k));
    ASSERT_EQ(m.crossovers.size(), 1u) << "k = " << k;
    EXPECT_TRUE(m.closed_loop_stable);
    EXPECT_NEAR(m.frequency, k, kMarginRtol * k);
    EXPECT_NEAR(m.crossovers[0].phase_margin, kPi / 2, kMarginRtol);
    EXPECT_NEAR(m.margin, kPi / (2 * k), kMarginRtol * kPi / (2 * k));
    EXPECT_EQ(m.samples, -1);
  }
}

// Oracle: k/(s(s + a)) crosses over at ω_c² = (−a² + √(a⁴ + 4k²))/2 with
// PM = π/2 − atan(ω_c/a), margin PM/ω_c.
TEST(DelayMargin, IntegratorWithLagIsTheClosedForm) {
  const double k = 4.0, a = 1.0;
  const double wc = std::sqrt((-a * a + std::sqrt(a * a * a * a + 4 * k * k)) / 2);
  const double pm = kPi / 2 - std::atan(wc / a);
  const DelayMargin m = delay_margin(integrator_lag(k, a));
  ASSERT_EQ(m.crossovers.size(), 1u);
  EXPECT_NEAR(m.frequency, wc, kMarginRtol * wc);
  EXPECT_NEAR(m.margin, pm / wc, kMarginRtol * pm / wc);
}

// Oracle: the closed loop with the Padé delay e^{−sτ} (order 8, phase error < 1e-9 at
// ω_c τ ≈ 1.2) is stable for τ = 0.98·margin and unstable for 1.02·margin — checked by the poles
// of the loop, not by the margin's own computation.
TEST(DelayMargin, PadeDelayJustBelowTheMarginIsStableAndJustAboveIsNot) {
  const StateSpace L = integrator_lag(4.0, 1.0);
  const double margin = delay_margin(L).margin;
  const auto delayed = [&](double tau) { return delay_input(L, tau, {.pade_order = 8}); };
  EXPECT_EQ(stability(unit_feedback(delayed(0.98 * margin))), Stability::stable);
  EXPECT_EQ(stability(unit_feedback(delayed(1.02 * margin))), Stability::unstable);
}

// Oracle: L = k/(z − 1) (Ts = 1): |L| = k/(2 sin(ω/2)) = 1 at ω_c = 2 asin(k/2), phase
// −(π/2 + ω/2): margin (π/2 − ω_c/2)/ω_c samples (4.716 for k = 0.3, so 4 whole samples).
// Then by simulation: the closed loop with z^{−4} decays, with z^{−5} it grows.
TEST(DelayMargin, DiscreteIntegratorStableAtItsMarginInSamplesUnstableOneBeyond) {
  const double k = 0.3, Ts = 0.01;
  const StateSpace L = first_order(1.0, k, Ts);
  const double wc = 2 * std::asin(k / 2);
  const double samples = (kPi / 2 - wc / 2) / wc;
  const DelayMargin m = delay_margin(L);
  EXPECT_NEAR(m.margin, samples * Ts, kMarginRtol * samples * Ts);
  EXPECT_NEAR(m.frequency, wc / Ts, kMarginRtol * wc / Ts);
  ASSERT_EQ(m.samples, 4);
  const auto loop = [&](Eigen::Index d) { return unit_feedback(series(discrete_delay(d, Ts), L)); };
  // 3000 samples: the slowest closed-loop pole has |λ| ≈ 0.99 at d = 4 and ≈ 1.01 at d = 5.
  EXPECT_LT(tail_growth(loop(m.samples), 3000), 1e-3);
  EXPECT_GT(tail_growth(loop(m.samples + 1), 3000), 1e3);
}

// Oracle: |L| < 1 at every frequency (0.5/(s + 1)): no crossover, so any delay is tolerated.
TEST(DelayMargin, NoCrossoverToleratesAnyDelay) {
  const DelayMargin m = delay_margin(first_order(-1.0, 0.5));
  EXPECT_TRUE(m.crossovers.empty());
  EXPECT_TRUE(m.closed_loop_stable);
  EXPECT_EQ(m.margin, std::numeric_limits<double>::infinity());
}

// Oracle: 1 + L = 0 for L = −2/(s + 1) at s = 1: unstable without delay, margin 0.
TEST(DelayMargin, UnstableClosedLoopHasZeroMargin) {
  const DelayMargin m = delay_margin(first_order(-1.0, -2.0));
  EXPECT_FALSE(m.closed_loop_stable);
  EXPECT_EQ(m.margin, 0.0);
  EXPECT_EQ(m.crossovers.size(), 1u);
}

// Oracle: an integrator with a lightly damped (ζ = 0.02) antiresonance/resonance pair at
// 8.2 and 10.3 rad/s (a collocated flexible mode; off the grid's decade points) crosses over three
// times; the margin is the smallest delay among them (at the resonance, not at the integrator's
// crossover), and the Padé loop confirms it (±2 %).
void expect_smallest_crossover_delay(double zeta, double k) {
  const double wz = 8.2, wn = 10.3, r = wn * wn / (wz * wz);
  Matrix A(2, 2), B(2, 1), C(1, 2);
  // r (s² + 2ζ wz s + wz²)/(s² + 2ζ wn s + wn²) = r + C (sI − A)⁻¹ B.
  A << 0, 1, -wn * wn, -2 * zeta * wn;
  B << 0, 1;
  C << r * (wz * wz - wn * wn), r * (2 * zeta * wz - 2 * zeta * wn);
  const StateSpace mode(A, B, C, Matrix::Constant(1, 1, r));
  const StateSpace L = series(mode, first_order(0.0, k));
  const DelayMargin m = delay_margin(L);
  ASSERT_EQ(m.crossovers.size(), 3u);
  ASSERT_TRUE(m.closed_loop_stable);
  EXPECT_GT(m.frequency, wz);
  for (const GainCrossover& c : m.crossovers) EXPECT_GE(c.delay, m.margin);
  const auto delayed = [&](double tau) { return delay_input(L, tau, {.pade_order = 10}); };
  EXPECT_EQ(stability(unit_feedback(delayed(0.98 * m.margin))), Stability::stable);
  EXPECT_EQ(stability(unit_feedback(delayed(1.02 * m.margin))), Stability::unstable);
}

TEST(DelayMargin, ResonantLoopTakesTheSmallestCrossoverDelay) {
  expect_smallest_crossover_delay(0.02, 2.0);
}

// Oracle: as above with the thesis's ζ = 5e-5 and k = 2e-3, so the peak |L| ≈ 1.12 at
// 10.3 rad/s is above 1 only within ±2.6e-5 relative of it, 200 times narrower than the grid's
// step: its crossovers must still be found (and the margin confirmed by the poles).
TEST(DelayMargin, FindsTheCrossoversOfAThesisDampedResonance) {
  expect_smallest_crossover_delay(5e-5, 2e-3);
}

// Oracle: the contract (SISO only; continuous |D| < 1).
TEST(DelayMargin, RejectsMimoAndNeutralLoops) {
  EXPECT_THROW((void)delay_margin(StateSpace::gain(Matrix::Identity(2, 2))), InvalidArgument);
  EXPECT_THROW((void)delay_margin(StateSpace::gain(Matrix::Constant(1, 1, 2.0))), InvalidArgument);
}

}  // namespace
}  // namespace quell
