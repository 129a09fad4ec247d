// Closed-loop analysis (quell/control/loop_analysis.hpp), controller reduction
// (quell/control/controller_reduction.hpp) and the sampled-data loop.
// Oracles: closed forms of a first-order loop; the balanced-truncation error bound
// ‖K − K_r‖∞ ≤ 2 Σ discarded σ (Glover 1984) on a frequency grid, independent of the
// implementation; matched DC gain of the stable part; the discrete loop converging to the
// continuous one as Ts → 0 (a second computation of the same quantity).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/base/error.hpp"
#include "quell/control/controller_reduction.hpp"
#include "quell/control/loop_analysis.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell_test/modal_models.hpp"

namespace quell {
namespace {

constexpr double kClosedForm = 1e-9;  // norms (AB13DD tol 1e-10) and poles of a 1-state loop

// x' = −x + d + u, y = x: inputs [d, u], output y.
StateSpace first_order_plant() {
  return StateSpace(Matrix::Constant(1, 1, -1.0), Matrix::Constant(1, 2, 1.0),
                    Matrix::Constant(1, 1, 1.0))
      .with_input_names({"d", "u"})
      .with_output_names({"y"});
}

const LoopSignals kFirstOrder{
    .disturbances = {0}, .controls = {1}, .measured = {0}, .performance = {0}};

// u = −k y: d → y is 1/(s + 1 + k), d → u is −k/(s + 1 + k); the pole is −(1 + k).
TEST(LoopAnalysis, FirstOrderLoopMatchesTheClosedForm) {
  const double k = 3.0;
  const LoopAnalysis a =
      analyze_loop(first_order_plant(), StateSpace::gain(Matrix::Constant(1, 1, -k)), kFirstOrder);
  EXPECT_TRUE(a.stable);
  EXPECT_NEAR(a.worst_pole.real(), -(1.0 + k), kClosedForm);
  ASSERT_EQ(a.hinf_db.size(), 2u);
  EXPECT_NEAR(a.hinf_db[0], 20.0 * std::log10(1.0 / (1.0 + k)), kClosedForm);
  EXPECT_NEAR(a.hinf_db[1], 20.0 * std::log10(k / (1.0 + k)), kClosedForm);
  EXPECT_EQ(a.disturbance_loop.output_names(), (std::vector<std::string>{"y", "u"}));
}

// The step response of 1/(s + 4) settles at 1/4 (closed form): lsim's peak after 5 s.
TEST(LoopAnalysis, SimulatedPeaksMatchTheStepResponse) {
  const StateSpace loop = disturbance_loop(
      first_order_plant(), StateSpace::gain(Matrix::Constant(1, 1, -3.0)), kFirstOrder);
  const Vector t = Vector::LinSpaced(5001, 0.0, 5.0);
  const LoopResponse r = simulate_loop(loop, Matrix::Ones(t.size(), 1), t);
  EXPECT_NEAR(r.peak(0), 0.25, 1e-8);
  EXPECT_NEAR(r.peak(1), 0.75, 1e-8);
}

// Open loop: efforts are zero and d → y is 1/(s + 1), 0 dB.
TEST(LoopAnalysis, OpenLoopHasZeroEffort) {
  const LoopAnalysis a =
      analyze_loop(first_order_plant(), StateSpace::gain(Matrix::Zero(1, 1)), kFirstOrder);
  EXPECT_NEAR(a.hinf_db[0], 0.0, kClosedForm);
  EXPECT_EQ(a.hinf_db[1], -std::numeric_limits<double>::infinity());
  const StateSpace open = open_disturbance_loop(first_order_plant(), kFirstOrder);
  EXPECT_EQ(open.D()(1, 0), 0.0);
  EXPECT_TRUE(open.C().row(1).isZero());
}

// A destabilizing gain (positive feedback k = 2: pole +1) is reported, not thrown.
TEST(LoopAnalysis, UnstableLoopIsReported) {
  const LoopAnalysis a =
      analyze_loop(first_order_plant(), StateSpace::gain(Matrix::Constant(1, 1, 2.0)), kFirstOrder);
  EXPECT_FALSE(a.stable);
  EXPECT_NEAR(a.worst_pole_margin, 1.0, kClosedForm);
  EXPECT_EQ(a.hinf_db_total, std::numeric_limits<double>::infinity());
}

TEST(LoopAnalysis, BadSignalsThrow) {
  const StateSpace plant = first_order_plant();
  EXPECT_THROW(loop_signals(plant, {"d"}, {"torque"}, {"y"}, {"y"}), InvalidArgument);
  const LoopSignals two_controls{
      .disturbances = {0}, .controls = {0, 1}, .measured = {0}, .performance = {0}};
  EXPECT_THROW(analyze_loop(plant, StateSpace::gain(Matrix::Zero(1, 1)), two_controls),
               InvalidArgument);
  const LoopSignals out_of_range{
      .disturbances = {2}, .controls = {1}, .measured = {0}, .performance = {0}};
  EXPECT_THROW(analyze_loop(plant, StateSpace::gain(Matrix::Zero(1, 1)), out_of_range),
               InvalidArgument);
}

// A 6-mode stable controller (ζ = 0.05, 1..100 rad/s, seeded) plus an integrator 1/s.
StateSpace controller_with_integrator() {
  const StateSpace stable = testing::random_modal_model(6, 0.05, 1.0, 100.0, 1, 1, 17);
  const StateSpace integrator(Matrix::Zero(1, 1), Matrix::Ones(1, 1), Matrix::Ones(1, 1));
  return parallel(integrator, stable);
}

double max_error_on_grid(const StateSpace& a, const StateSpace& b, const Vector& w) {
  const FrequencyResponse fa = freqresp(a, w), fb = freqresp(b, w);
  double worst = 0.0;
  for (std::size_t k = 0; k < fa.response.size(); ++k)
    worst = std::max(worst, (fa.response[k] - fb.response[k]).norm());  // SISO: |.|
  return worst;
}

// Oracle: ‖K − K_r‖∞ ≤ 2 Σ discarded σ (the integrator is split off and kept exactly, so the
// difference is that of the stable parts); sampled on 4000 frequencies (the grid can only
// under-estimate the peak, so the bound must hold on it). The integrator stays at s = 0.
TEST(ControllerReduction, TruncationErrorWithinTheBalancedBound) {
  const StateSpace K = controller_with_integrator();
  const ControllerReduction r =
      reduce_controller(K, {.method = ModredMethod::truncate, .order = 5});
  ASSERT_EQ(r.controller.nx(), 5);
  EXPECT_EQ(r.split_off_states, 1);
  ASSERT_EQ(r.hsv.size(), 12);
  EXPECT_NEAR(r.error_bound, 2.0 * r.hsv.tail(8).sum(), 1e-12 * r.hsv(0));
  const double error = max_error_on_grid(K, r.controller, logspace_frequencies(1e-2, 1e4, 4000));
  EXPECT_LE(error, r.error_bound * (1.0 + 1e-9));
  EXPECT_GE(error, 0.5 * r.hsv(4));  // ‖K − K_r‖∞ ≥ σ₅ (Hankel lower bound), grid-sampled
  const ComplexVector p = Eigen::EigenSolver<Matrix>(r.controller.A()).eigenvalues();
  EXPECT_LT(p.cwiseAbs().minCoeff(), 1e-12);
  EXPECT_EQ(r.controller.input_names(), K.input_names());
}

// Oracle: matched DC gain keeps the stable part's G(0): K − K_r → 0 as ω → 0 although both
// have the integrator (its residue cancels exactly).
TEST(ControllerReduction, MatchDcKeepsTheLowFrequencyGain) {
  const StateSpace K = controller_with_integrator();
  const ControllerReduction r = reduce_controller(K, {.order = 5});
  const Vector w = Vector::Constant(1, 1e-7);
  const double dc = std::abs(freqresp(K, w).response[0](0, 0));
  EXPECT_LT(max_error_on_grid(K, r.controller, w), 1e-8 * dc);
}

TEST(ControllerReduction, BadOptionsThrow) {
  const StateSpace K = controller_with_integrator();
  EXPECT_THROW(reduce_controller(K, {.order = 0}), InvalidArgument);  // below the integrator
  EXPECT_THROW(reduce_controller(K, {.order = 14}), InvalidArgument);
  EXPECT_THROW(reduce_controller(K, {}), InvalidArgument);
  EXPECT_THROW(reduce_controller(c2d(K, 0.01), {.order = 5}), InvalidArgument);
}

// A lightly damped mode (10 rad/s, ζ = 0.01) with disturbance and control at the same point and
// an LQG controller on the displacement.
struct OscillatorLoop {
  StateSpace plant, controller;
};

OscillatorLoop oscillator_loop() {
  const StateSpace mode = testing::single_mode(10.0, 0.01, 1.0, 1.0);
  const StateSpace plant = StateSpace(mode.A(), Matrix(mode.B().replicate(1, 2)), mode.C());
  const StateSpace control_path =
      subsystem(plant, std::vector<Eigen::Index>{0}, std::vector<Eigen::Index>{1});
  const QuadraticWeights w =
      output_weights(control_path, Matrix::Constant(1, 1, 100.0), Matrix::Identity(1, 1));
  const LqgDesign d = lqg(control_path, {.Q = w.Q,
                                         .R = w.R,
                                         .N = w.N,
                                         .Qn = Matrix::Identity(1, 1),
                                         .Rn = Matrix::Constant(1, 1, 1e-2)});
  return {plant, d.controller};
}

const LoopSignals kOscillator{
    .disturbances = {0}, .controls = {1}, .measured = {0}, .performance = {0}};

// Oracle: the sampled-data loop converges to the continuous design. Measured H∞ errors
// 1.9e-2, 1.3e-4, 1.5e-6 dB at Ts = 1e-2, 1e-3, 1e-4 s (tustin controller): the peak gain
// converges quadratically (the zoh's half-sample delay is a phase error); asserted: each step at
// least 10× smaller, the last below 1e-4 dB.
TEST(DiscreteLoop, ConvergesToTheContinuousLoopAsTsShrinks) {
  const auto [plant, controller] = oscillator_loop();
  const double continuous = analyze_loop(plant, controller, kOscillator).hinf_db[0];
  double previous = std::numeric_limits<double>::infinity();
  for (const double Ts : {1e-2, 1e-3, 1e-4}) {
    const DiscreteLoop d = discretize_loop(plant, controller, kOscillator, Ts);
    ASSERT_TRUE(d.analysis.stable) << Ts;
    EXPECT_DOUBLE_EQ(d.controller.Ts(), Ts);
    const double error = std::abs(d.analysis.hinf_db[0] - continuous);
    EXPECT_LT(error, previous / 10.0) << Ts;
    previous = error;
  }
  EXPECT_LT(previous, 1e-4);
}

// Oracle (closed form): x' = −x + u under zoh with u = −3x sampled: the discrete pole is
// 4e^{−Ts} − 3, stable for Ts < ln 2 and unstable beyond (|λ| − 1 = 0.5285 at Ts = 1 s), while
// the continuous loop (pole −4) is stable at any gain.
TEST(DiscreteLoop, SlowSamplingDestabilizesAsTheClosedFormSays) {
  const StateSpace gain = StateSpace::gain(Matrix::Constant(1, 1, -3.0));
  const C2dOptions zoh{.method = Discretization::zoh};
  const DiscreteLoop fast = discretize_loop(first_order_plant(), gain, kFirstOrder, 0.5, zoh);
  EXPECT_TRUE(fast.analysis.stable);
  EXPECT_NEAR(fast.analysis.worst_pole.real(), 4.0 * std::exp(-0.5) - 3.0, kClosedForm);
  const DiscreteLoop slow = discretize_loop(first_order_plant(), gain, kFirstOrder, 1.0, zoh);
  EXPECT_FALSE(slow.analysis.stable);
  EXPECT_NEAR(slow.analysis.worst_pole_margin, 3.0 - 4.0 * std::exp(-1.0) - 1.0, kClosedForm);
}

}  // namespace
}  // namespace quell
