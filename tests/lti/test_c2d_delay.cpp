// Tests of c2d_delayed and thiran: the step response of a first-order lag with fractional input
// and output delays against the delayed continuous response in closed form (exact at the
// samples), per-channel delays on both sides against the continuous delayed MIMO system and
// against the single-channel discretization, and the Thiran all-pass against its first-order closed
// form, |H| = 1 and the group delay D at low frequency.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "discrete_response.hpp"
#include "lti/transfer_function.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/expm.hpp"
#include "quell/lti/c2d_delay.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

// The discrete model is exact at the samples: the error is the exponentials' rounding.
constexpr double kSampleTol = 1e-13;

// y[k] of a SISO discrete model for u[k] = 1, k ≥ 0, from x = 0, stepped by hand.
std::vector<double> step_samples(const StateSpace& sys, int samples) {
  Vector x = Vector::Zero(sys.nx());
  std::vector<double> y;
  for (int k = 0; k < samples; ++k) {
    y.push_back((sys.C() * x)(0) + sys.D()(0, 0));
    x = sys.A() * x + sys.B() * Vector::Ones(1);
  }
  return y;
}

// Oracle: G = 1/(s + a) driven by a unit step delayed by τ (input and output delays add for a
// SISO model): y(t) = (1 − e^{−a(t − τ)})/a for t ≥ τ, 0 before.
TEST(C2dDelayed, StepResponseOfADelayedLagIsExactAtTheSamples) {
  const double a = 3.0, Ts = 0.1;
  const StateSpace G(Matrix::Constant(1, 1, -a), Matrix::Ones(1, 1), Matrix::Ones(1, 1));
  const SystemDelays cases[] = {{.input_delay = 0.25},
                                {.output_delay = 0.13},
                                {.input_delay = 0.2},
                                {.input_delay = 0.04, .output_delay = 0.3},
                                {.input_delay = 0.1, .output_delay = 0.07},
                                {.input_delay = 0.05, .output_delay = 0.13}};  // two-sided
  for (const SystemDelays& delays : cases) {
    const double tau = delays.input_delay + delays.output_delay;
    const std::vector<double> y = step_samples(c2d_delayed(G, Ts, delays), 30);
    for (int k = 0; k < 30; ++k) {
      const double t = k * Ts;
      const double expected = t < tau ? 0.0 : (1.0 - std::exp(-a * (t - tau))) / a;
      EXPECT_NEAR(y[std::size_t(k)], expected, kSampleTol) << "tau " << tau << ", k " << k;
    }
  }
  EXPECT_EQ(c2d_delayed(G, Ts, {.input_delay = 0.25}).nx(), 1 + 3);  // d + 1 = 3 past inputs
}

TEST(C2dDelayed, RefusesNegativeDelaysAndWrongCounts) {
  const StateSpace G(Matrix::Constant(1, 1, -1.0), Matrix::Ones(1, 1), Matrix::Ones(1, 1));
  EXPECT_EQ(
      testing::thrown_message<InvalidArgument>([&] { c2d_delayed(G, 0.1, {.input_delay = -0.1}); }),
      "c2d: the input delay must be finite and >= 0, got -0.1");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] {
              c2d_delayed(G, 0.1, {.input_delays = {0.1, 0.2}});
            }),
            "c2d: the input delays must have one entry per input (1), got 2");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { c2d_delayed(G, 0.1, {.output_delays = {-0.2}}); }),
            "c2d: the delay of output 1 must be finite and >= 0, got -0.2");
}

// A coupled two-input, two-output plant with a direct feedthrough (D ≠ 0), so that the delays
// of the feedthrough are tested as well as those of the states.
StateSpace coupled_plant() {
  Matrix A(3, 3), B(3, 2), C(2, 3), D(2, 2);
  A << -1.0, 2.0, 0.0, -2.0, -1.0, 0.5, 0.3, 0.0, -4.0;
  B << 1.0, 0.0, 0.0, 1.0, 0.5, -1.0;
  C << 1.0, 0.0, 1.0, 0.0, 2.0, -1.0;
  D << 0.2, 0.0, -0.1, 0.3;
  return StateSpace(A, B, C, D);
}

// The step response of the continuous G_ij, S(t) = c_i ∫₀ᵗ e^{Ar} dr b_j + d_ij for t ≥ 0 and 0
// before, from the exponential of the augmented matrix [A b_j; 0 0]·t (Van Loan 1978).
double continuous_step(const StateSpace& G, Eigen::Index i, Eigen::Index j, double t) {
  if (t < 0.0) return 0.0;
  const Eigen::Index n = G.nx();
  Matrix M = Matrix::Zero(n + 1, n + 1);
  M.topLeftCorner(n, n) = G.A() * t;
  M.topRightCorner(n, 1) = G.B().col(j) * t;
  return (G.C().row(i) * expm(M).topRightCorner(n, 1))(0, 0) + G.D()(i, j);
}

// Oracle: the continuous delayed system driven by a held random input, in closed form: a zoh
// input is a sum of steps of height u_j[k] − u_j[k − 1] at kTs, so y_i(kTs) =
// Σ_j Σ_l (u_j[l] − u_j[l − 1])·S_ij(kTs − lTs − τi_j − τo_i), every channel with its own
// fractional delays on both sides, exact at the samples.
TEST(C2dDelayed, EachChannelMatchesTheContinuousDelayedSystem) {
  // The sum of steps cancels terms of size |u|·|S| ~ 1: the error is a few ulps of those.
  constexpr double kSuperposition = 1e-12;
  const StateSpace G = coupled_plant();
  const double Ts = 0.1;
  const SystemDelays delays{
      .input_delay = 0.02, .input_delays = {0.013, 0.25}, .output_delays = {0.0, 0.171}};
  const StateSpace Gd = c2d_delayed(G, Ts, delays);
  // Registers: input 1 at 0.033 s (1 sample), input 2 at 0.27 s (3), output 2 at 0.171 s (2).
  EXPECT_EQ(Gd.nx(), 3 + 1 + 3 + 2);
  const double tau_in[] = {0.033, 0.27}, tau_out[] = {0.0, 0.171};
  std::mt19937 generator(18);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const Eigen::Index samples = 40;
  Matrix U(2, samples);
  for (auto& u : U.reshaped()) u = uniform(generator);
  const Matrix Y = Matrix(testing::discrete_response(Gd, U.transpose()).transpose());
  for (Eigen::Index i = 0; i < 2; ++i)
    for (Eigen::Index k = 0; k < samples; ++k) {
      double expected = 0.0;
      for (Eigen::Index j = 0; j < 2; ++j)
        for (Eigen::Index l = 0; l <= k; ++l)
          expected += (U(j, l) - (l > 0 ? U(j, l - 1) : 0.0)) *
                      continuous_step(G, i, j, double(k - l) * Ts - tau_in[j] - tau_out[i]);
      EXPECT_NEAR(Y(i, k), expected, kSuperposition) << "output " << i << ", k " << k;
    }
}

// Oracle: channel (i, j) of the per-channel discretization equals the single-channel one of the
// SISO G_ij with the delay τi_j + τo_i on its input (for a SISO model input and output delays
// commute), sample by sample.
TEST(C2dDelayed, EachChannelEqualsItsSingleChannelDiscretization) {
  constexpr double kSameExponentials = 1e-13;  // the same e^{At} blocks, summed differently
  const StateSpace G = coupled_plant();
  const double Ts = 0.05;
  const std::vector<double> in = {0.012, 0.1}, out = {0.07, 0.033};
  const StateSpace Gd = c2d_delayed(G, Ts, {.input_delays = in, .output_delays = out});
  const Eigen::Index samples = 30;
  for (Eigen::Index j = 0; j < 2; ++j) {
    Matrix U = Matrix::Zero(2, samples);
    U.row(j).setOnes();
    const Matrix Y = Matrix(testing::discrete_response(Gd, U.transpose()).transpose());
    for (Eigen::Index i = 0; i < 2; ++i) {
      const StateSpace Gij(G.A(), G.B().col(j), G.C().row(i), G.D().block(i, j, 1, 1));
      const Matrix single = testing::discrete_response(
          c2d_delayed(Gij, Ts, {.input_delay = in[std::size_t(j)] + out[std::size_t(i)]}),
          Matrix::Ones(samples, 1));
      EXPECT_LE((Y.row(i).transpose() - single).cwiseAbs().maxCoeff(), kSameExponentials) << i << j;
    }
  }
}

// Oracle: the first-order Thiran filter H(z) = (a₁z + 1)/(z + a₁), a₁ = (1 − D)/(1 + D)
// (Thiran 1971; Välimäki & Laakso, "Principles of fractional delay filters", ICASSP 2000).
TEST(Thiran, FirstOrderClosedForm) {
  const double D = 0.4, a1 = (1 - D) / (1 + D);
  const StateSpace H = thiran(0.04, 0.1);
  ASSERT_EQ(H.nx(), 1);
  EXPECT_NEAR(H.A()(0, 0), -a1, 1e-15);
  EXPECT_NEAR(H.D()(0, 0), a1, 1e-15);
  EXPECT_NEAR((H.C() * H.B())(0, 0), 1 - a1 * a1, 1e-15);
}

// Oracle: the defining properties — all-pass |H(e^{jω})| = 1, and the phase −Dω near ω = 0
// (maximally flat group delay D) — for D = 2.4 (order 3) and 5.7 (order 6).
TEST(Thiran, AllPassWithGroupDelayD) {
  const double Ts = 0.01;
  for (const double D : {2.4, 5.7}) {
    const StateSpace H = thiran(D * Ts, Ts);
    EXPECT_EQ(H.nx(), int(std::ceil(D)));
    for (const double theta : {0.3, 1.0, 2.5}) {
      const Complex h = testing::transfer_function(H, std::polar(1.0, theta))(0, 0);
      EXPECT_NEAR(std::abs(h), 1.0, 1e-12) << "D " << D << ", theta " << theta;
    }
    const double theta = 1e-4;
    const Complex h = testing::transfer_function(H, std::polar(1.0, theta))(0, 0);
    EXPECT_NEAR(-std::arg(h) / theta, D, 1e-6);
  }
  EXPECT_EQ(thiran(0.03, 0.01).nx(), 3);  // whole samples: the exact z^-3
}

}  // namespace
}  // namespace quell
