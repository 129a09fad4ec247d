// A loop delay as an uncertainty of the model, against closed forms: the integrator loop
// L(s) = ω_c/s and the loops L(s) = 1/(s(s + a)) have their delay margins in closed form
// (τ_max = PM/ω_c: π/(2ω_c), and atan(a/ω_c)/ω_c with ω_c² = (√(a⁴ + 4) − a²)/2), which robstab's
// certified delay must not exceed, and its margin is the small-gain theorem's 1/sup|W·T|; Monte
// Carlo's Padé-delayed samples must agree with τ_max on either side; the LFT's frequency response
// is G(jω)(1 + W(jω)δ) by construction of the multiplicative uncertainty; wcgain's worst
// sensitivity against a dense scan of the exact delay.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/robust/delay_cover.hpp"
#include "quell/robust/monte_carlo.hpp"
#include "quell/robust/robstab.hpp"
#include "quell/robust/uncertain_model.hpp"
#include "quell/robust/upper_lft.hpp"
#include "quell/robust/wcgain.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kCrossover = 2.0;  // ω_c of the integrator loop (rad/s)
// The loop's response against the closed form: rounding of a 2-state model.
constexpr double kResponseTolerance = 1e-12;
// robstab's grid (200 points, its peaks refined by golden section to 1e-4 relative in ω) against
// the dense scan: a smooth peak, flat to second order there.
constexpr double kGridMargin = 1e-6;

// G(s) = 1/s, K = ω_c: L = ω_c/s, PM = 90° at ω_c, τ_max = π/(2ω_c).
UncertainModel integrator_with_delay(double max_delay) {
  const UncertainModel G{.P = StateSpace(Matrix::Zero(1, 1), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                                         Matrix::Zero(1, 1))};
  return add_loop_delay(G, {.name = "delay", .max_delay = max_delay, .inputs = {0}});
}
StateSpace integrator_controller() { return StateSpace::gain(Matrix::Constant(1, 1, kCrossover)); }
double integrator_delay_margin() { return kPi / (2.0 * kCrossover); }

Complex cover(double max_delay, double w) {
  const StateSpace W = delay_cover(max_delay);
  return freqresp(W, Vector::Constant(1, w)).response[0](0, 0);
}

TEST(LoopDelay, TheLftIsTheMultiplicativeInputUncertainty) {
  const double tau = 0.3;
  const UncertainModel model = integrator_with_delay(tau);
  ASSERT_EQ(model.delay_channels(), 1);
  EXPECT_EQ(to_string(model.blocks()), "1,1");
  EXPECT_EQ(model.perturbation_size(), 1);
  // Oracle: Fu(P, δ) = G (1 + W δ) at each frequency, for a real δ (upper_lft takes real Δ).
  const double delta = 0.7;
  const StateSpace perturbed = upper_lft(model.P, Matrix::Constant(1, 1, delta));
  for (const double w : {0.1, 1.0, 10.0, 100.0}) {
    const Complex expected = (1.0 + cover(tau, w) * delta) / Complex(0.0, w);
    const Complex got = freqresp(perturbed, Vector::Constant(1, w)).response[0](0, 0);
    EXPECT_LE(std::abs(got - expected), kResponseTolerance * std::abs(expected)) << w;
  }
}

TEST(LoopDelay, EquivalentDelayInvertsTheCoverOnItsCircle) {
  // Oracle: Δ = (e^{−jωθ} − 1)/W(jω) is the delay θ exactly, for θ in [0, 2π/ω).
  const double tau = 0.01, w = 50.0;
  for (const double theta : {0.0, 0.002, 0.01, 0.05, 0.12}) {
    const Complex Delta = (std::exp(Complex(0.0, -w * theta)) - 1.0) / cover(tau, w);
    EXPECT_NEAR(equivalent_delay(tau, w, Delta), theta, 1e-14) << theta;
  }
  EXPECT_EQ(equivalent_delay(tau, 0.0, Complex(1.0, 1.0)), 0.0);
}

// The margin of one complex block is the small-gain theorem's, exactly: μ(M) = |M| for a 1×1
// complex block, so k = 1/sup_ω |W(jω)T(jω)|, T = L/(1 + L) (Zhou, Doyle & Glover 1996, §11.2),
// here by a dense scan independent of robstab's grid.
double small_gain_margin(double tau, const std::function<Complex(double)>& T) {
  constexpr Eigen::Index kPoints = 200001;
  Vector w(kPoints);
  for (Eigen::Index k = 0; k < kPoints; ++k)
    w(k) = std::pow(10.0, -4.0 + 8.0 * double(k) / double(kPoints - 1));
  const FrequencyResponse W = freqresp(delay_cover(tau), w);
  double peak = 0.0;
  for (Eigen::Index k = 0; k < kPoints; ++k)
    peak = std::max(peak, std::abs(W.response[std::size_t(k)](0, 0) * T(w(k))));
  return 1.0 / peak;
}

// Oracle: τ_max = π/(2ω_c) = 0.785 s, and the small-gain margin. The cover is a disc: it also
// changes the loop's gain by up to |W|, which a delay cannot, and the μ peak of W·T lies above
// the crossover (where |W| is larger and |T| not yet small), so the certified delay k·τ is
// well below τ_max: measured 0.72929·τ_max (τ = τ_max/2, k = 1.4586), ≥ the 0.5 the task asks.
TEST(LoopDelay, CertifiedDelayOfTheIntegratorLoopIsBelowTheClosedFormMargin) {
  const double tau_max = integrator_delay_margin(), tau = 0.5 * tau_max;
  const PhysicalRobustStability r = robstab(integrator_with_delay(tau), integrator_controller());
  ASSERT_GE(r.margin.lower, 1.0);  // k ≥ 1: every delay up to k·τ is covered
  const double exact =
      small_gain_margin(tau, [](double w) { return kCrossover / (Complex(0.0, w) + kCrossover); });
  EXPECT_NEAR(r.margin.lower / exact, 1.0, kGridMargin);
  EXPECT_NEAR(r.margin.upper / exact, 1.0, kGridMargin);
  const double certified = r.margin.lower * tau;
  EXPECT_LE(certified, tau_max);
  EXPECT_GE(certified, 0.5 * tau_max);
  EXPECT_NEAR(certified / tau_max, 0.72929, 1e-4);
  ASSERT_EQ(r.destabilizing.size(), 1u);
  ASSERT_EQ(r.delay_Delta.size(), 1);
  EXPECT_NEAR(std::abs(r.delay_Delta(0)), r.margin.upper, 1e-9);
}

// L(s) = 1/(s(s + a)): |L(jω_c)| = 1 at ω_c² = (√(a⁴ + 4) − a²)/2, PM = atan(a/ω_c),
// τ_max = PM/ω_c (a = 1: 1.1506 s; a = 0.1: 0.1002 s).
UncertainModel lag_with_delay(double a, double max_delay) {
  Matrix A(2, 2), B(2, 1), C(1, 2);
  A << 0.0, 1.0, 0.0, -a;
  B << 0.0, 1.0;
  C << 1.0, 0.0;
  const UncertainModel G{.P = StateSpace(A, B, C, Matrix::Zero(1, 1))};
  return add_loop_delay(G, {.name = "delay", .max_delay = max_delay, .inputs = {0}});
}
double lag_crossover(double a) { return std::sqrt(0.5 * (std::sqrt(a * a * a * a + 4.0) - a * a)); }
double lag_delay_margin(double a) { return std::atan(a / lag_crossover(a)) / lag_crossover(a); }

TEST(LoopDelay, CertifiedDelayOfTheLagLoopIsBelowTheClosedFormMargin) {
  const double a = 1.0, tau_max = lag_delay_margin(a), tau = 0.5 * tau_max;
  const StateSpace K = StateSpace::gain(Matrix::Ones(1, 1));
  const PhysicalRobustStability r = robstab(lag_with_delay(a, tau), K);
  ASSERT_GE(r.margin.lower, 1.0);
  const double exact = small_gain_margin(tau, [a](double w) {
    const Complex s(0.0, w);
    return 1.0 / (s * (s + a) + 1.0);
  });
  EXPECT_NEAR(r.margin.lower / exact, 1.0, kGridMargin);
  const double certified = r.margin.lower * tau;
  EXPECT_LE(certified, tau_max);
  EXPECT_GE(certified, 0.5 * tau_max);
  // Measured: 0.7433·τ_max. The destabilizing Δ acts at the μ peak, 0.9817 rad/s, above the
  // crossover 0.7862 rad/s: there |L| ≠ 1, W·Δ is off the delay's circle, and its equivalent
  // delay (0.7035·τ_max) leaves the loop's pole 15 % of ω off the axis (−0.0969 ± 0.8612j).
  EXPECT_NEAR(certified / tau_max, 0.7433, 1e-3);
  EXPECT_NEAR(r.destabilizing.at(0) / tau_max, 0.7035, 1e-3);
  EXPECT_NEAR(r.axis_distance, 0.1546, 1e-3);
}

// A lightly damped loop (a = 0.1: PM 5.7°, ω_cτ_max = 0.0999): T peaks at the crossover, where
// W·Δ of the destabilizing Δ lies on the delay's circle e^{−jωθ} − 1, and the cover is tight
// (ωτ small); its equivalent delay, built as a Padé delay, puts a closed-loop pole on the axis.
TEST(LoopDelay, EquivalentDelayOfATightCoverPutsAPoleOnTheAxis) {
  const double a = 0.1, tau_max = lag_delay_margin(a), tau = 0.5 * tau_max;
  const PhysicalRobustStability r =
      robstab(lag_with_delay(a, tau), StateSpace::gain(Matrix::Ones(1, 1)));
  // Measured: the pole −0.00024 ± 0.99753j at the crossover 0.99750 rad/s (0.25 % of ω from
  // the axis), the equivalent delay 0.9951·τ_max, the certified delay 0.8214·τ_max.
  EXPECT_NEAR(r.destabilizing.at(0) / tau_max, 1.0, 0.01);
  EXPECT_NEAR(r.margin.critical_frequency / lag_crossover(a), 1.0, 0.01);
  EXPECT_LE(r.margin.lower * tau, tau_max);
  EXPECT_LE(r.axis_distance, 0.01);
}

TEST(LoopDelay, MonteCarloAgreesWithTheClosedFormMarginOnEitherSide) {
  const double tau_max = lag_delay_margin(1.0);
  const StateSpace K = StateSpace::gain(Matrix::Ones(1, 1));
  const MonteCarloOptions options{.samples = 100, .seed = 19};
  const MonteCarloResult inside = monte_carlo(lag_with_delay(1.0, 0.9 * tau_max), K, options);
  EXPECT_EQ(inside.stable_count, options.samples);
  const MonteCarloResult beyond = monte_carlo(lag_with_delay(1.0, 2.0 * tau_max), K, options);
  EXPECT_GT(beyond.stable_count, 0);
  EXPECT_LT(beyond.stable_count, options.samples);
  // Each sample's verdict is the closed form's: stable iff θ < τ_max (Padé of order 8).
  for (std::size_t k = 0; k < beyond.values.size(); ++k)
    EXPECT_EQ(beyond.stable[k], beyond.values[k][0] < tau_max) << beyond.values[k][0];
}

// y = (d + e^{−sθ}u)/s, e = y, u = −ω_c y: the channel d → e is 1/(s + ω_c e^{−sθ}). Oracle: its
// peak over θ ∈ [0, τ] and ω by a dense scan of the exact delay (no Padé, no μ).
double scanned_worst_gain(double tau) {
  double worst = 0.0;
  for (int i = 0; i <= 100; ++i) {
    const double theta = tau * i / 100.0;
    for (int k = 0; k <= 10000; ++k) {
      const double w = std::pow(10.0, -2.0 + 5.0 * k / 10000.0);
      worst = std::max(
          worst, 1.0 / std::abs(Complex(0.0, w) + kCrossover * std::exp(Complex(0.0, -w * theta))));
    }
  }
  return worst;
}

TEST(LoopDelay, WorstCaseGainBracketsTheScannedDelay) {
  const double tau = 0.3 * integrator_delay_margin();
  Matrix B(1, 2), C(2, 1);
  B << 1.0, 1.0;
  C << 1.0, 1.0;
  const UncertainModel G{.P = StateSpace(Matrix::Zero(1, 1), B, C, Matrix::Zero(2, 2))};
  const UncertainModel plant =
      add_loop_delay(G, {.name = "delay", .max_delay = tau, .inputs = {1}});
  const WorstCaseGain r = wcgain(plant, integrator_controller());
  const double scanned = scanned_worst_gain(tau);
  ASSERT_EQ(r.worst.size(), 1u);
  EXPECT_GE(r.worst[0], 0.0);
  EXPECT_LE(r.worst[0], tau);
  // The lower bound is attained by the Padé-delayed plant at r.worst: at most the exact worst
  // (plus the Padé error), and the search finds it within the scan's grid.
  EXPECT_LE(r.lower, scanned * (1.0 + 1e-6));
  EXPECT_GE(r.lower, scanned * (1.0 - 1e-3));
  EXPECT_GE(r.upper, scanned);
  EXPECT_LT(r.nominal, r.lower);
}

TEST(LoopDelay, BadDelaysAreNamed) {
  const UncertainModel G{.P = StateSpace::gain(Matrix::Ones(1, 2))};
  const auto message = [&](LoopDelay d) {
    return testing::thrown_message<InvalidArgument>([&] { add_loop_delay(G, d); });
  };
  EXPECT_EQ(message({.name = "delay", .max_delay = 0.0, .inputs = {0}}),
            "add_loop_delay: delay 'delay': the maximum delay is 0 s (expected a finite delay > "
            "0)");
  EXPECT_EQ(message({.name = "delay", .max_delay = std::nan(""), .inputs = {0}}),
            "add_loop_delay: delay 'delay': the maximum delay is nan s (expected a finite delay "
            "> 0)");
  EXPECT_EQ(message({.name = "delay", .max_delay = 1e-3, .inputs = {2}}),
            "add_loop_delay: delay 'delay': input 2 is not a plant input (expected 0..1)");
  EXPECT_EQ(message({.name = "delay", .max_delay = 1e-3, .inputs = {1, 1}}),
            "add_loop_delay: delay 'delay': input 1 is named twice");
  EXPECT_EQ(message({.name = "delay", .max_delay = 1e-3, .inputs = {}}),
            "add_loop_delay: delay 'delay' has no inputs");
  const UncertainModel once =
      add_loop_delay(G, {.name = "delay", .max_delay = 1e-3, .inputs = {0}});
  EXPECT_EQ(testing::thrown_message<InvalidArgument>(
                [&] { add_loop_delay(once, {.name = "delay", .max_delay = 1e-3, .inputs = {1}}); }),
            "add_loop_delay: 'delay' already names a delay");
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { instantiate(once, {2e-3}); }),
            "instantiate: delay 'delay' = 0.002 s is outside [0, 0.001]");
}

// The values of a delay on two inputs are named by the plant's input names, or by the inputs'
// positions when the plant has the default names; the delay's channels get their own names
// and the plant's signals keep theirs (oracle: the names given).
TEST(LoopDelay, ValuesOfADelayOnTwoInputsAreNamedByTheInputs) {
  const StateSpace G = StateSpace::gain(Matrix::Ones(1, 3));
  const LoopDelay delay{.name = "delay", .max_delay = 1e-3, .inputs = {1, 2}};
  const UncertainModel numbered = add_loop_delay({.P = G}, delay);
  EXPECT_EQ(value_names(numbered), (std::vector<std::string>{"delay[1]", "delay[2]"}));
  EXPECT_EQ(numbered.P.input_names(), numbered_names("u", 5));

  const UncertainModel named = add_loop_delay(
      {.P = G.with_input_names({"d", "tau1", "tau2"}).with_output_names({"tip"})}, delay);
  EXPECT_EQ(value_names(named), (std::vector<std::string>{"delay[tau1]", "delay[tau2]"}));
  EXPECT_EQ(named.P.input_names(),
            (std::vector<std::string>{"delay:w1", "delay:w2", "d", "tau1", "tau2"}));
  EXPECT_EQ(named.P.output_names(), (std::vector<std::string>{"delay:z1", "delay:z2", "tip"}));
  // A second delay sees the first one's channels before the plant's inputs.
  const UncertainModel twice =
      add_loop_delay(named, {.name = "lag", .max_delay = 2e-3, .inputs = {0, 2}});
  EXPECT_EQ(value_names(twice),
            (std::vector<std::string>{"delay[tau1]", "delay[tau2]", "lag[d]", "lag[tau2]"}));
}

}  // namespace
}  // namespace quell
