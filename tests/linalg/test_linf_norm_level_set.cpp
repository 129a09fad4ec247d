// The Hamiltonian level set and quell's level-set L∞ norm against closed forms (one lightly
// damped mode, a first-order lag with feedthrough, first-order discrete systems) and against
// SLICOT AB13DD (a second method) on seeded random models.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "quell/base/error.hpp"
#include "quell/linalg/hamiltonian_level_set.hpp"
#include "quell/linalg/linf_norm.hpp"
#include "test_systems.hpp"
#include "tolerances.hpp"

namespace quell {
namespace {

using testing::kClosedFormTolerance;

// The level-set frequencies are simple eigenvalues of the Hamiltonian, computed to about
// ε·‖H‖/|dλ/dγ|; 1e-9 relative holds for the well-separated crossings below.
constexpr double kLevelSetTolerance = 1e-9;
// The norm is accurate to 2·tol (tol = 1e-10) plus the rounding of the gain at the peak,
// ≈ ε/ζ ≈ 4e-12 for ζ = 5e-5.
constexpr double kNormTolerance = 3e-10;

struct Mode {
  Matrix A, B, C, D;
};

// G(s) = bc/(s² + 2ζωs + ω²), position output.
Mode single_mode(double omega, double zeta, double b, double c) {
  Mode mode{Matrix(2, 2), Matrix(2, 1), Matrix(1, 2), Matrix::Zero(1, 1)};
  mode.A << 0.0, 1.0, -omega * omega, -2.0 * zeta * omega;
  mode.B << 0.0, b;
  mode.C << c, 0.0;
  return mode;
}

// Oracle: closed form. |G(jω)| = γ ⇔ x = ω² solves x² − 2ω0²(1 − 2ζ²)x + ω0⁴ − (bc/γ)² = 0.
TEST(LevelSet, SingleModeMatchesClosedForm) {
  const double omega = 300.0, zeta = 0.01, b = 2.0, c = 1.5;
  const Mode mode = single_mode(omega, zeta, b, c);
  const double peak = b * c / (2 * zeta * omega * omega * std::sqrt(1 - zeta * zeta));
  const double gamma = 0.5 * peak;
  const std::vector<double> level = level_set_frequencies(mode.A, mode.B, mode.C, mode.D, gamma);
  const double w2 = omega * omega, center = w2 * (1 - 2 * zeta * zeta);
  const double root = std::sqrt(center * center - w2 * w2 + std::pow(b * c / gamma, 2));
  ASSERT_EQ(level.size(), 2u);
  EXPECT_NEAR(level[0] / std::sqrt(center - root), 1.0, kLevelSetTolerance);
  EXPECT_NEAR(level[1] / std::sqrt(center + root), 1.0, kLevelSetTolerance);
  EXPECT_TRUE(level_set_frequencies(mode.A, mode.B, mode.C, mode.D, 1.01 * peak).empty());
}

// Oracle: closed form. G = 1/(s + 1) + 1/2 has |G(jω)|² = (9/4 + ω²/4)/(1 + ω²), decreasing from
// 9/4 to 1/4: |G| = γ at ω² = (9/4 − γ²)/(γ² − 1/4), for 1/2 < γ < 3/2.
TEST(LevelSet, FeedthroughMatchesClosedForm) {
  const Matrix A = Matrix::Constant(1, 1, -1.0), B = Matrix::Ones(1, 1), C = Matrix::Ones(1, 1);
  const Matrix D = Matrix::Constant(1, 1, 0.5);
  const double gamma = 1.1;
  const std::vector<double> level = level_set_frequencies(A, B, C, D, gamma);
  ASSERT_EQ(level.size(), 1u);
  EXPECT_NEAR(level[0], std::sqrt((2.25 - gamma * gamma) / (gamma * gamma - 0.25)),
              kLevelSetTolerance);
  EXPECT_THROW(level_set_frequencies(A, B, C, D, 0.4), InvalidArgument);
}

// Oracle: closed form, the peak of one lightly damped mode bc/(2ζω²√(1 − ζ²)).
TEST(LinfNormLevelSet, LightlyDampedModeMatchesClosedForm) {
  for (const double omega : {5.0, 5000.0}) {
    const double zeta = 5e-5, b = 3.0, c = -0.7;
    const Mode mode = single_mode(omega, zeta, b, c);
    const PeakGain peak = linf_norm_level_set(mode.A, mode.B, mode.C, mode.D);
    const double expected =
        std::abs(b * c) / (2 * zeta * omega * omega * std::sqrt(1 - zeta * zeta));
    EXPECT_NEAR(peak.value / expected, 1.0, kNormTolerance) << "omega " << omega;
    EXPECT_EQ(peak.method, PeakGainMethod::level_set);
  }
}

// Oracle: closed forms of G(z) = d + b/(z − a): |d + b/(1 − a)| at ω = 0 for a, b, d > 0, and
// |b|/(1 − |a|) at the Nyquist frequency π/Ts for a < 0, d = 0.
TEST(LinfNormLevelSet, DiscreteFirstOrderMatchesClosedForm) {
  const double Ts = 0.05;
  const PeakGain low = linf_norm_level_set(Matrix::Constant(1, 1, 0.8), Matrix::Ones(1, 1),
                                           Matrix::Ones(1, 1), Matrix::Constant(1, 1, 0.5), Ts);
  EXPECT_NEAR(low.value, 5.5, 5.5 * kNormTolerance);
  EXPECT_NEAR(low.frequency, 0.0, kClosedFormTolerance);
  const PeakGain high =
      linf_norm_level_set(Matrix::Constant(1, 1, -0.6), Matrix::Constant(1, 1, 2.0),
                          Matrix::Ones(1, 1), Matrix::Zero(1, 1), Ts);
  EXPECT_NEAR(high.value, 5.0, 5.0 * kNormTolerance);
  EXPECT_NEAR(high.frequency, std::numbers::pi / Ts, 1e-9);
}

// Oracle: the contract of linf_norm: a pole on the boundary (an integrator, a discrete one at
// z = −1) gives +inf at the pole's frequency.
TEST(LinfNormLevelSet, BoundaryPoleIsInfinite) {
  Matrix A(2, 2);
  A << 0.0, 1.0, 0.0, -3.0;  // poles 0 and −3
  const Matrix B = Matrix::Ones(2, 1), C = Matrix::Ones(1, 2), D = Matrix::Zero(1, 1);
  const PeakGain continuous = linf_norm_level_set(A, B, C, D);
  EXPECT_EQ(continuous.value, std::numeric_limits<double>::infinity());
  EXPECT_EQ(continuous.frequency, 0.0);
  const double Ts = 0.1;
  const PeakGain discrete = linf_norm_level_set(-Matrix::Identity(1, 1), Matrix::Ones(1, 1),
                                                Matrix::Ones(1, 1), Matrix::Zero(1, 1), Ts);
  EXPECT_EQ(discrete.value, std::numeric_limits<double>::infinity());
  EXPECT_NEAR(discrete.frequency, std::numbers::pi / Ts, 1e-12);
}

// Oracle: a second method, SLICOT AB13DD, on seeded random stable MIMO models (continuous and
// discrete, with feedthrough).
TEST(LinfNormLevelSet, RandomModelsMatchAb13dd) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Eigen::Index n = 12, m = 3, p = 2;
    const Matrix B = testing::random_matrix(n, m, seed + 10);
    const Matrix C = testing::random_matrix(p, n, seed + 20);
    const Matrix D = 0.3 * testing::random_matrix(p, m, seed + 30);
    const Matrix Ac = testing::random_hurwitz(n, seed, 0.05);
    const PeakGain reference = linf_norm(Ac, B, C, D);
    ASSERT_EQ(reference.method, PeakGainMethod::ab13dd);
    const PeakGain continuous = linf_norm_level_set(Ac, B, C, D);
    EXPECT_NEAR(continuous.value / reference.value, 1.0, kNormTolerance) << "seed " << seed;
    const Matrix Ad = testing::random_schur_stable(n, seed, 0.95);
    const double Ts = 0.01;
    const PeakGain discrete = linf_norm_level_set(Ad, B, C, D, Ts);
    EXPECT_NEAR(discrete.value / linf_norm(Ad, B, C, D, Ts).value, 1.0, kNormTolerance)
        << "seed " << seed;
  }
}

}  // namespace
}  // namespace quell
