// The closed-loop fixed-point scaling of fixed_point_scaling.hpp (issue 23): an integrating
// controller (a PI, refused by the open-loop scaling) in a loop with a first-order plant.
// Oracles: the loop simulated in double sample by sample (a second method against the scaling's
// closed-loop matrices): the ℓ1 sums of the simulated impulse responses equal the bounds, the
// worst-case sequence w_k = w̄ · sign(h[N−1−k]) attains a state's bound (Jackson 1970), and a
// random run stays within every range; the Q31 code compiled for the host, run in the same loop,
// deviates from the double controller by less than the predicted bound.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "codegen/codegen_fixture.hpp"
#include "quell/base/error.hpp"
#include "quell/codegen/compiled_controller.hpp"
#include "quell/codegen/fixed_point_emitter.hpp"
#include "quell/codegen/fixed_point_scaling.hpp"
#include "quell/codegen/processor_in_the_loop.hpp"
#include "quell/lti/c2d.hpp"
#include "quell_test/thesis_designs.hpp"

namespace quell {
namespace {
namespace closed_loop_scaling {  // a unity build shares anonymous namespaces

using codegen::FixedPointFormat;
using ::testing::HasSubstr;

constexpr double kTs = 1e-3;
constexpr double kExogenousRange = 0.5;  // |w| ≤ 0.5 (a disturbance force at the plant's input)
constexpr Eigen::Index kRunSamples = 20000;

// x' = −x + w + u, y = x: inputs [w; u], no feedthrough; sampled by zoh at kTs.
StateSpace continuous_plant() {
  return StateSpace(Matrix::Constant(1, 1, -1.0), Matrix::Ones(1, 2), Matrix::Ones(1, 1),
                    Matrix::Zero(1, 2));
}

StateSpace first_order_plant() { return c2d(continuous_plant(), kTs); }

// u = −(kp y + ki ∫ y): a pole at s = 0 (the realization's integrating state). The loop is
// s² + (1 + kp) s + ki: stable for kp = 2, ki = 5; kp = −2, ki = −5 gives s² − s − 5, unstable.
codegen::ControllerRealization pi_controller(double kp, double ki) {
  return codegen::realize_controller(
      StateSpace(Matrix::Zero(1, 1), Matrix::Ones(1, 1), Matrix::Constant(1, 1, -ki),
                 Matrix::Constant(1, 1, -kp)),
      {.Ts = kTs});
}

// The loop in double, sample by sample: y = C_P x_P + D_w w (the plant has no D_u), u = C x + D y,
// x ← A x + B y, x_P ← A_P x_P + B_w w + B_u u. Rows: samples; the controller's states, its
// commands and the measurements.
struct LoopRun {
  Matrix state, command, measurement;
};

LoopRun run_loop(const StateSpace& P, const StateSpace& K, const Vector& w) {
  const Eigen::Index N = w.size();
  LoopRun run{Matrix(N, K.nx()), Matrix(N, K.ny()), Matrix(N, K.nu())};
  Vector xp = Vector::Zero(P.nx()), x = Vector::Zero(K.nx());
  for (Eigen::Index k = 0; k < N; ++k) {
    const Vector y = P.C() * xp + P.D().col(0) * w[k];
    const Vector u = K.C() * x + K.D() * y;
    run.state.row(k) = x.transpose();
    run.command.row(k) = u.transpose();
    run.measurement.row(k) = y.transpose();
    x = K.A() * x + K.B() * y;
    xp = P.A() * xp + P.B().col(0) * w[k] + P.B().rightCols(K.ny()) * u;
  }
  return run;
}

// The commands of `controller` (reset) in the same loop.
Matrix loop_commands(const StateSpace& P, SampledController& controller, const Vector& w) {
  controller.reset();
  Matrix commands(w.size(), controller.commands());
  Vector xp = Vector::Zero(P.nx()), u;
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    controller.step(P.C() * xp + P.D().col(0) * w[k], u);
    commands.row(k) = u.transpose();
    xp = P.A() * xp + P.B().col(0) * w[k] + P.B().rightCols(u.size()) * u;
  }
  return commands;
}

double l1(const Eigen::Ref<const Vector>& h) { return h.cwiseAbs().sum(); }

TEST(FixedPointClosedLoop, AnIntegratingControllerGetsRangesThatHoldAlongTheLoop) {
  const codegen::ControllerRealization r = pi_controller(2.0, 5.0);
  ASSERT_TRUE(r.integrating[0]);
  EXPECT_THAT([&] { (void)codegen::fixed_point_scaling(r); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("marginal or unstable")));
  const StateSpace P = first_order_plant();
  const codegen::FixedPointScaling s = codegen::fixed_point_scaling(
      r, {P, Vector::Constant(1, kExogenousRange)}, {.format = FixedPointFormat::q31});
  const StateSpace& K = r.controller;
  const Eigen::Index N = s.horizon;
  Vector impulse = Vector::Zero(N);
  impulse[0] = 1.0;
  const LoopRun h = run_loop(P, K, impulse);
  EXPECT_NEAR(kExogenousRange * l1(h.state.col(0)), s.state_bound[0], 1e-9 * s.state_bound[0]);
  EXPECT_NEAR(kExogenousRange * l1(h.command.col(0)), s.output_bound[0], 1e-9 * s.output_bound[0]);
  EXPECT_NEAR(kExogenousRange * l1(h.measurement.col(0)), s.input_range[0],
              1e-9 * s.input_range[0]);
  // x[N] = Σ_k h[N−k] w[k]: the signs of h[1..N−1] reversed attain the bound (the sum over the
  // N samples of h, h[0] = 0) at sample N; h[N] is beyond the horizon, so w[0] = 0.
  Vector worst(N + 1);
  for (Eigen::Index k = 0; k <= N; ++k)
    worst[k] =
        k == 0 || k == N ? 0.0 : (h.state(N - k, 0) >= 0.0 ? kExogenousRange : -kExogenousRange);
  EXPECT_NEAR(run_loop(P, K, worst).state(N, 0), s.state_bound[0], 1e-6 * s.state_bound[0]);
  EXPECT_GE(std::ldexp(1.0, s.state_exponent[0]), s.state_bound[0]);
  const LoopRun run =
      run_loop(P, K, kExogenousRange * codegen::pil_test_sequence(1, kRunSamples, 5).col(0));
  EXPECT_LE(run.state.cwiseAbs().maxCoeff(), s.state_bound[0]);
  EXPECT_LE(run.command.cwiseAbs().maxCoeff(), s.output_bound[0]);
  EXPECT_LE(run.measurement.cwiseAbs().maxCoeff(), s.input_range[0]);
  std::cout << "PI in the loop: state bound " << s.state_bound[0] << " (run peak "
            << run.state.cwiseAbs().maxCoeff() << "), command bound " << s.output_bound[0]
            << ", measurement bound " << s.input_range[0] << ", horizon " << N << "\n";
}

TEST(FixedPointClosedLoop, Q31InTheLoopIsWithinThePredictedBound) {
  const codegen::ControllerRealization r = pi_controller(2.0, 5.0);
  const StateSpace P = first_order_plant();
  const codegen::FixedPointScaling s = codegen::fixed_point_scaling(
      r, {P, Vector::Constant(1, kExogenousRange)}, {.format = FixedPointFormat::q31});
  const testing::TempDir dir;
  const codegen::GeneratedCode code = codegen::emit_fixed_point_c99(r, s, {.prefix = "k"});
  testing::write_code(code, dir.path());
  codegen::CompiledController host(dir.path(), code);
  StateSpaceController exact(r.controller);
  const Vector w = kExogenousRange * codegen::pil_test_sequence(1, kRunSamples, 7).col(0);
  const double deviation =
      (loop_commands(P, host, w) - loop_commands(P, exact, w)).cwiseAbs().maxCoeff();
  std::cout << "Q31 PI in the loop: deviation " << deviation << ", bound " << s.bound << " (ratio "
            << s.bound / deviation << ")\n";
  EXPECT_GT(deviation, 0.0);
  EXPECT_LE(deviation, s.bound);
}

TEST(FixedPointClosedLoop, AnUnstableLoopAndBadInputsAreRefused) {
  const StateSpace P = first_order_plant();
  const auto throws = [](const codegen::ControllerRealization& r,
                         const codegen::ClosedLoopPlant& loop, const char* message) {
    EXPECT_THAT([&] { (void)codegen::fixed_point_scaling(r, loop); },
                ::testing::ThrowsMessage<InvalidArgument>(HasSubstr(message)));
  };
  const Vector range = Vector::Constant(1, kExogenousRange);
  throws(pi_controller(-2.0, -5.0), {P, range},
         "the closed loop of the controller and the plant is not stable (largest |pole| 1.00");
  const codegen::ControllerRealization r = pi_controller(2.0, 5.0);
  throws(r, {c2d(continuous_plant(), 2 * kTs), range}, "sampled at the controller's Ts = 0.001 s");
  throws(r, {P, Vector::Zero(1)}, "exogenous_range[0] must be finite and > 0, found 0");
  throws(r, {P, Vector::Ones(2)}, "the exogenous_range has 2 entries, expected one per exogenous");
  EXPECT_THAT(
      [&] {
        (void)codegen::fixed_point_scaling(r, {P, range}, {.input_range = Vector::Ones(1)});
      },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("the input range is the closed loop's")));
}

// The thesis's 2L2JM H∞ controller (refused open loop: a pole too close to the unit circle) in
// its loop with the 40-state plant: the plant's rigid-body double pole at z = 1 stays in the
// closed loop (numerically split to |z| = 1 ± 7e-8), so the loop is marginal and its states have
// no bound either: refused, naming the pole.
TEST(FixedPointClosedLoopThesis, TwoLinkLoopIsMarginalAndRefused) {
  const testing::ThesisDesign design = testing::two_link_hinf();
  const auto r = codegen::realize_controller(design.controller, {.Ts = design.Ts});
  const hardware::HardwareLoop loop(design.plant, design.signals, design.Ts);
  const Vector range = design.d.cwiseAbs().colwise().maxCoeff().transpose();
  EXPECT_THAT(
      [&] { (void)codegen::fixed_point_scaling(r, codegen::closed_loop_plant(loop, range)); },
      ::testing::ThrowsMessage<InvalidArgument>(
          HasSubstr("the closed loop of the controller and the plant is not stable (largest "
                    "|pole| 1.0000000")));
}

// The thesis's cantilever LQG scaled from its loop (the 40-state plant, the disturbance's peak as
// range), Q31 in the loop on the emulated ATmega2560. Oracle: the host build of the same integer
// code, bit for bit (then the emulated loop is the host loop).
TEST(FixedPointClosedLoopThesis, CantileverScaledInTheLoopRunsBitForBitOnTheMega) {
  if (const std::string missing = testing::missing_pil_tools(codegen::PilTarget::atmega2560);
      !missing.empty())
    GTEST_SKIP() << missing;
  const testing::ThesisDesign design = testing::cantilever_lqg();
  const auto r = codegen::realize_controller(design.controller, {.Ts = design.Ts});
  const hardware::HardwareLoop loop(design.plant, design.signals, design.Ts);
  const Matrix d = design.d.topRows(std::min<Eigen::Index>(design.d.rows(), 1000));
  const codegen::FixedPointScaling s = codegen::fixed_point_scaling(
      r, codegen::closed_loop_plant(loop, d.cwiseAbs().colwise().maxCoeff().transpose()),
      {.format = FixedPointFormat::q31});
  StateSpaceController exact(r.controller);
  const codegen::PilLoop c = codegen::processor_in_the_loop(
      loop, exact, codegen::emit_fixed_point_c99(r, s, {.prefix = "k"}),
      codegen::PilTarget::atmega2560, d);
  std::cout << "cantilever LQG Q31 scaled in the loop: " << c.run.max_count
            << " cycles per step, tip deviation " << c.hil.relative_to_peak << " of its peak\n";
  EXPECT_TRUE(c.identical);
  EXPECT_EQ(c.max_command_difference, 0.0);
}

}  // namespace closed_loop_scaling
}  // namespace
}  // namespace quell
