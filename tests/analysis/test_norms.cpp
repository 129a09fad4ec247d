// H∞ and H2 norms against closed forms (single lightly damped modes, first-order discrete
// systems) and against a dense frequency sweep near every peak (a second method).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/norms.hpp"
#include "quell_test/modal_models.hpp"

namespace quell {
namespace norms_test {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
// AB13DD evaluates the gain at each mode's ω√(1 − 2ζ²), the exact single-mode peak, among its
// first test frequencies; that evaluation loses ≈ ε/ζ ≈ 4e-12 at resonance (measured ≤ 3e-13).
constexpr double kNormTol = 1e-11;

struct ModeCase {
  double omega, zeta;
};

class SingleMode : public ::testing::TestWithParam<ModeCase> {};

// Oracle: closed form. |G(jω)|² = (bc)² / ((ω0² − ω²)² + (2ζω0ω)²) peaks at ω0√(1 − 2ζ²) with
// value |bc| / (2ζω0²√(1 − ζ²)).
TEST_P(SingleMode, HinfMatchesClosedForm) {
  const auto [omega, zeta] = GetParam();
  const double b = 3.0, c = -0.7;
  const HinfNorm norm = norm_hinf(testing::single_mode(omega, zeta, b, c));
  const double peak = std::abs(b * c) / (2 * zeta * omega * omega * std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(norm.value / peak, 1.0, kNormTol);
  // The gain is flat at its peak: the frequency is determined to about √tol only.
  EXPECT_NEAR(norm.peak_frequency / (omega * std::sqrt(1 - 2 * zeta * zeta)), 1.0, 1e-6);
}

// Oracle: closed form ‖G‖₂² = (bc)² / (4ζω³) for the position output.
TEST_P(SingleMode, H2MatchesClosedForm) {
  const auto [omega, zeta] = GetParam();
  const double b = 3.0, c = -0.7;
  const double h2 = norm_h2(testing::single_mode(omega, zeta, b, c));
  const double expected = std::abs(b * c) / std::sqrt(4 * zeta * omega * omega * omega);
  EXPECT_NEAR(h2 / expected, 1.0, kNormTol);
}

INSTANTIATE_TEST_SUITE_P(LightlyDamped, SingleMode,
                         ::testing::Values(ModeCase{1, 5e-5}, ModeCase{100, 5e-5},
                                           ModeCase{5e4, 5e-5}, ModeCase{1, 0.02},
                                           ModeCase{100, 0.02}, ModeCase{5e4, 0.02}));

// Oracle: 1/s² has a double pole at s = 0: both norms are infinite, the H∞ peak at ω = 0.
TEST(Norms, RigidModeIsInfiniteAtZero) {
  const StateSpace rigid = testing::single_mode(0.0, 0.0, 1.0, 1.0);
  const HinfNorm norm = norm_hinf(rigid);
  EXPECT_EQ(norm.value, inf);
  EXPECT_EQ(norm.peak_frequency, 0.0);
  EXPECT_EQ(norm_h2(rigid), inf);
}

// Oracle: an unstable mode (ζ < 0) makes both norms infinite; the H∞ frequency is |Im λ|.
TEST(Norms, UnstableIsInfiniteAtPoleFrequency) {
  const StateSpace unstable = testing::single_mode(10.0, -0.1, 1.0, 1.0);
  const HinfNorm norm = norm_hinf(unstable);
  EXPECT_EQ(norm.value, inf);
  EXPECT_NEAR(norm.peak_frequency, 10.0 * std::sqrt(1 - 0.01), 1e-12);
  EXPECT_EQ(norm_h2(unstable), inf);
}

// Oracle: MATLAB's convention, ‖G‖₂ = ∞ for a continuous model with D ≠ 0; ‖G‖∞ ≥ σ_max(D).
TEST(Norms, ContinuousFeedthrough) {
  const StateSpace sys(Matrix::Constant(1, 1, -1.0), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                       Matrix::Constant(1, 1, -3.0));
  EXPECT_EQ(norm_h2(sys), inf);
  // G = 1/(s + 1) − 3 is −2 at ω = 0 and tends to −3: the peak is at infinite frequency.
  const HinfNorm norm = norm_hinf(sys);
  EXPECT_NEAR(norm.value, 3.0, 3.0 * kNormTol);
  const StateSpace gain = StateSpace::gain(Matrix::Constant(2, 1, 4.0));
  EXPECT_NEAR(norm_hinf(gain).value, std::sqrt(32.0), kNormTol);
  EXPECT_EQ(norm_h2(StateSpace::gain(Matrix::Zero(1, 1))), 0.0);
}

// Oracle: closed forms for G(z) = d + b/(z − a): ‖G‖₂² = d² + b²/(1 − a²) (impulse response d,
// b, ba, ba², …), and ‖G‖∞ = |d + b/(1 − a)| at ω = 0 for a, b, d > 0, and |b|/(1 − |a|) at the
// Nyquist frequency for a < 0, d = 0.
TEST(Norms, DiscreteFirstOrder) {
  const double Ts = 0.05;
  const StateSpace low(Matrix::Constant(1, 1, 0.8), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                       Matrix::Constant(1, 1, 0.5), Ts);
  const HinfNorm low_norm = norm_hinf(low);
  EXPECT_NEAR(low_norm.value / 5.5, 1.0, kNormTol);
  EXPECT_NEAR(low_norm.peak_frequency, 0.0, 1e-12);
  EXPECT_NEAR(norm_h2(low) / std::sqrt(0.25 + 1.0 / 0.36), 1.0, kNormTol);

  const StateSpace high(Matrix::Constant(1, 1, -0.6), Matrix::Constant(1, 1, 2.0),
                        Matrix::Ones(1, 1), Matrix::Zero(1, 1), Ts);
  const HinfNorm high_norm = norm_hinf(high);
  EXPECT_NEAR(high_norm.value / (2.0 / 0.4), 1.0, kNormTol);
  EXPECT_NEAR(high_norm.peak_frequency, std::numbers::pi / Ts, 1e-9);
  EXPECT_NEAR(norm_h2(high) / std::sqrt(4.0 / 0.64), 1.0, kNormTol);

  // An integrator 1/(z − 1) is on the boundary.
  const StateSpace integrator(Matrix::Ones(1, 1), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                              Matrix::Zero(1, 1), Ts);
  EXPECT_EQ(norm_hinf(integrator).value, inf);
  EXPECT_EQ(norm_h2(integrator), inf);
}

// max σ(G(jω)) over a sweep of 101 points within ±10ζω_k of every damped frequency, refined three
// times by 101 points within ±2 spacings of the best one (final spacing ≈ 1.3e-5·ζω_k).
struct SweepPeak {
  double value = 0.0, frequency = 0.0;
};

SweepPeak sweep_peaks(const StateSpace& sys, const Vector& omega, double zeta) {
  SweepPeak best;
  for (const double wk : omega) {
    const double center = wk * std::sqrt(1 - 2 * zeta * zeta), half = 10 * zeta * wk;
    double lo = center - half, hi = center + half;
    for (int stage = 0; stage < 4; ++stage) {
      const Vector w = Vector::LinSpaced(101, lo, hi);
      const SigmaResponse sv = sigma(sys, w);
      Eigen::Index arg = 0;
      const double value = sv.sv.col(0).maxCoeff(&arg);
      if (value > best.value) best = {value, w(arg)};
      const double step = (hi - lo) / 100;
      lo = w(arg) - 2 * step;
      hi = w(arg) + 2 * step;
    }
  }
  return best;
}

// Oracle: a second method, a dense frequency sweep near each peak. 60 states, ζ = 5e-5,
// ω in 50 .. 5e4 rad/s, 3 inputs, 2 outputs.
TEST(Norms, LightlyDampedMimoMatchesSweep) {
  const double zeta = 5e-5;
  const StateSpace sys = testing::random_modal_model(30, zeta, 50.0, 5e4, 3, 2, 7);
  Vector omega(30);
  for (Eigen::Index k = 0; k < 30; ++k) omega(k) = std::sqrt(-sys.A()(2 * k + 1, 2 * k));
  const HinfNorm norm = norm_hinf(sys);
  const SweepPeak sweep = sweep_peaks(sys, omega, zeta);
  // Sampled gains never exceed the norm (beyond its tolerance 1e-10); the final sweep spacing
  // leaves a relative shortfall of (spacing/2ζω)²/2 ≈ 1e-10 at most.
  EXPECT_LE(sweep.value, norm.value * (1 + 1e-10));
  EXPECT_NEAR(sweep.value / norm.value, 1.0, 1e-9);
  EXPECT_NEAR(norm.peak_frequency / sweep.frequency, 1.0, 1e-6);
}

}  // namespace
}  // namespace norms_test
}  // namespace quell
