// Tests of the sampled-data loop with actuators, sensor and delay (hardware_loop.hpp). Oracles:
// lsim of discretize_loop's closed loop (a second method) for the plain loop; the loop with
// discrete_delay in series before the controller (a second method) for the delay; hand
// simulations of a scalar plant for the ideal and slew limits; the closed-form intervals of a
// square-wave request; the sensor chain's quantization bound; the TorqueEnvelope queried
// independently for the motor; and the bad inputs' messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/hardware/hardware_loop.hpp"
#include "quell/hardware/motor_file.hpp"
#include "quell/hardware/sensor_file.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/lti/delay.hpp"
#include "quell/lti/interconnect.hpp"
#include "thrown_message.hpp"

namespace quell::hardware {
namespace {

using ::testing::HasSubstr;
using testing::matrices_near;
using testing::thrown_message;

// Two implementations of the same recurrence in double precision (sparse vs dense products,
// another summation order) over 1000 samples of a lightly damped loop: a few hundred ulps.
constexpr double kSameRecurrenceTol = 1e-10;
// A hand simulation of the same scalar recurrence: rounding only.
constexpr double kLoopHandTol = 1e-13;

// A seeded modal plant, inputs [d, u1, u2], outputs [tip, rate1]: modes at 0 (rigid), 2, 30 and
// 300 rad/s with ζ = 5e-5, the blocks [0 1; −ω² −2ζω] of the thesis's modal form.
StateSpace modal_plant() {
  const std::vector<double> omega = {0.0, 2.0, 30.0, 300.0};
  const double zeta = 5e-5;
  const Eigen::Index n = 2 * Eigen::Index(omega.size());
  Matrix A = Matrix::Zero(n, n), B = Matrix::Zero(n, 3), C = Matrix::Zero(2, n);
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const Eigen::Index q = 2 * Eigen::Index(i);
    A(q, q + 1) = 1.0;
    A(q + 1, q) = -omega[i] * omega[i];
    A(q + 1, q + 1) = -2.0 * zeta * omega[i];
    for (Eigen::Index j = 0; j < 3; ++j) B(q + 1, j) = entry(generator);
    C(0, q) = entry(generator);
    C(1, q + 1) = entry(generator);
  }
  return StateSpace(A, B, C, Matrix::Zero(2, 3))
      .with_input_names({"d", "u1", "u2"})
      .with_output_names({"tip", "rate1"});
}

const LoopSignals kModalSignals{
    .disturbances = {0}, .controls = {1, 2}, .measured = {0}, .performance = {0}};

// A seeded stable controller tip → [u1, u2] with 2 states (poles −5, −50).
StateSpace modal_controller() {
  Matrix A(2, 2), B(2, 1), C(2, 2), D(2, 1);
  A << -5.0, 0.0, 0.0, -50.0;
  B << 1.0, -2.0;
  C << -3.0, 1.0, 0.5, -2.0;
  D << -0.5, 0.2;
  return StateSpace(A, B, C, D);
}

Matrix seeded_disturbance(Eigen::Index samples, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> force(-1.0, 1.0);
  Matrix d(samples, 1);
  for (Eigen::Index k = 0; k < samples; ++k) d(k, 0) = force(generator);
  return d;
}

// The scalar plant x' = −2x + u + d, y = z = x.
StateSpace scalar_plant() {
  return StateSpace(Matrix::Constant(1, 1, -2.0), (Matrix(1, 2) << 1.0, 1.0).finished(),
                    Matrix::Ones(1, 1), Matrix::Zero(1, 2))
      .with_input_names({"u", "d"})
      .with_output_names({"x"});
}

const LoopSignals kScalarSignals{
    .disturbances = {1}, .controls = {0}, .measured = {0}, .performance = {0}};

// r[k] = high for k mod period < period/2, else 0, whatever the measurement.
class SquareWave final : public SampledController {
 public:
  SquareWave(double high, Eigen::Index period, double Ts) : high_(high), period_(period), Ts_(Ts) {}
  Eigen::Index measurements() const override { return 1; }
  Eigen::Index commands() const override { return 1; }
  double Ts() const override { return Ts_; }
  void reset() override { k_ = 0; }
  void step(const Vector&, Vector& u) override {
    u.resize(1);
    u(0) = (k_++ % period_) < period_ / 2 ? high_ : 0.0;
  }

 private:
  double high_;
  Eigen::Index period_, k_ = 0;
  double Ts_;
};

// Oracle (a second method): without actuators, sensor and delay, the loop is the discrete
// closed loop of discretize_loop (plant zoh, controller tustin) simulated by lsim.
TEST(HardwareLoop, PlainLoopEqualsLsimOfTheDiscreteClosedLoop) {
  const double Ts = 1e-3;
  const StateSpace plant = modal_plant(), K = modal_controller();
  const DiscreteLoop reference = discretize_loop(plant, K, kModalSignals, Ts);
  const Matrix d = seeded_disturbance(1000, 3);
  const Vector t = Vector::LinSpaced(d.rows(), 0.0, Ts * double(d.rows() - 1));
  const LoopResponse expected = simulate_loop(reference.analysis.disturbance_loop, d, t);
  StateSpaceController k(reference.controller);
  const HardwareLoopResult r = simulate_hardware_loop(plant, kModalSignals, k, d);
  ASSERT_FALSE(r.diverged);
  EXPECT_TRUE(matrices_near(r.t, expected.response.t, kSameRecurrenceTol));
  EXPECT_TRUE(matrices_near(r.performance, expected.response.y.leftCols(1), kSameRecurrenceTol));
  EXPECT_TRUE(matrices_near(r.applied, expected.response.y.rightCols(2), kSameRecurrenceTol));
  EXPECT_TRUE(matrices_near(r.requested, r.applied, 0.0));
  std::cout << "plain loop vs lsim: max |dz| "
            << (r.performance - expected.response.y.leftCols(1)).cwiseAbs().maxCoeff()
            << " of peak " << expected.peak(0) << ", max |du| "
            << (r.applied - expected.response.y.rightCols(2)).cwiseAbs().maxCoeff() << "\n";
  EXPECT_NEAR(r.peak(0), expected.peak(0), kSameRecurrenceTol * expected.peak(0));
  EXPECT_NEAR(r.rms(0), std::sqrt(r.performance.col(0).squaredNorm() / 1000.0), kLoopHandTol);
  for (const ActuatorReport& a : r.actuators) {
    EXPECT_TRUE(a.saturation.empty());
    EXPECT_TRUE(a.feasible);
  }
}

// Oracle (a second method): the loop delay of d samples is discrete_delay(d, Ts) in series
// before the controller (lti/delay.hpp).
TEST(HardwareLoop, DelayEqualsDiscreteDelayInSeries) {
  const double Ts = 1e-3;
  const Eigen::Index delay = 3;
  const StateSpace plant = modal_plant();
  const StateSpace Kd = c2d(modal_controller(), Ts, {.method = Discretization::tustin});
  const Matrix d = seeded_disturbance(800, 4);
  StateSpaceController delayed_inside(Kd);
  const HardwareLoopResult r =
      simulate_hardware_loop(plant, kModalSignals, delayed_inside, d, {.delay_samples = delay});
  StateSpaceController with_delay_model(series(discrete_delay(delay, Ts, 1), Kd));
  const HardwareLoopResult expected =
      simulate_hardware_loop(plant, kModalSignals, with_delay_model, d);
  EXPECT_TRUE(matrices_near(r.performance, expected.performance, kSameRecurrenceTol));
  EXPECT_TRUE(matrices_near(r.applied, expected.applied, kSameRecurrenceTol));
  EXPECT_TRUE(r.measured.topRows(delay).isZero(0.0));
  // The controller saw the tip d samples late.
  EXPECT_FALSE(matrices_near(
      r.performance, simulate_hardware_loop(plant, kModalSignals, delayed_inside, d).performance,
      1e-6));
}

// Oracle: a hand simulation of x[k+1] = Φx + Γ(u + d), Φ = e^{−2Ts}, Γ = (1 − Φ)/2, with
// u = clamp(−5x, ±0.3): the ideal ±limit.
TEST(HardwareLoop, IdealLimitMatchesAHandSimulation) {
  const double Ts = 0.01, limit = 0.3, gain = -5.0;
  const Eigen::Index N = 300;
  Matrix d = Matrix::Ones(N, 1);
  d.bottomRows(N / 2).setConstant(-1.0);
  StateSpaceController k(StateSpace::gain(Matrix::Constant(1, 1, gain), Ts));
  const HardwareLoopResult r = simulate_hardware_loop(
      scalar_plant(), kScalarSignals, k, d, {.actuators = {{.control = "u", .limit = limit}}});
  const double Phi = std::exp(-2.0 * Ts), Gamma = (1.0 - Phi) / 2.0;
  double x = 0.0, saturated = 0.0;
  for (Eigen::Index i = 0; i < N; ++i) {
    const double request = gain * x, u = std::clamp(request, -limit, limit);
    EXPECT_NEAR(r.performance(i, 0), x, kLoopHandTol);
    EXPECT_NEAR(r.requested(i, 0), request, kLoopHandTol);
    EXPECT_NEAR(r.applied(i, 0), u, kLoopHandTol);
    saturated += u != request;
    x = Phi * x + Gamma * (u + d(i, 0));
  }
  const ActuatorReport& a = r.actuators[0];
  EXPECT_GT(saturated, 0.0);
  EXPECT_NEAR(a.saturated_fraction, saturated / double(N), kLoopHandTol);
  EXPECT_FALSE(a.feasible);
  EXPECT_NEAR(a.peak_applied, limit, kLoopHandTol);
  EXPECT_NEAR(a.worst_ratio, a.peak_request / limit, kLoopHandTol);
}

// Oracle (closed form): a request of 3 for 5 samples out of 10 against a ±2 limit saturates on
// [10i·Ts, (10i + 5)·Ts) with ratio 1.5, half the time; the last interval is cut by the run's
// end (43 samples: [40Ts, 43Ts)).
TEST(HardwareLoop, SquareWaveRequestGivesItsSaturationIntervals) {
  const double Ts = 0.01;
  SquareWave wave(3.0, 10, Ts);
  const HardwareLoopResult r =
      simulate_hardware_loop(scalar_plant(), kScalarSignals, wave, Matrix::Zero(43, 1),
                             {.actuators = {{.control = "u", .limit = 2.0}}});
  const ActuatorReport& a = r.actuators[0];
  ASSERT_EQ(a.saturation.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const SaturationInterval& s = a.saturation[i];
    EXPECT_NEAR(s.start, 10.0 * double(i) * Ts, kLoopHandTol);
    EXPECT_NEAR(s.duration, (i < 4 ? 5.0 : 3.0) * Ts, kLoopHandTol);
    EXPECT_NEAR(s.end, s.start + s.duration, kLoopHandTol);
    EXPECT_NEAR(s.worst_ratio, 1.5, kLoopHandTol);
  }
  EXPECT_NEAR(a.saturated_fraction, 23.0 / 43.0, kLoopHandTol);
  EXPECT_EQ(a.peak_request, 3.0);
  EXPECT_EQ(a.peak_applied, 2.0);
}

// Oracle (closed form): a slew limit of 100/s at Ts = 0.01 moves u by at most 1 per sample, so
// the square wave 0 → 3 → 0 is applied as 1, 2, 3, 3, 3, 2, 1, 0, 0, 0.
TEST(HardwareLoop, SlewLimitRampsTheCommand) {
  const double Ts = 0.01;
  SquareWave wave(3.0, 10, Ts);
  const HardwareLoopResult r =
      simulate_hardware_loop(scalar_plant(), kScalarSignals, wave, Matrix::Zero(10, 1),
                             {.actuators = {{.control = "u", .slew_limit = 100.0}}});
  const Vector expected = (Vector(10) << 1, 2, 3, 3, 3, 2, 1, 0, 0, 0).finished();
  EXPECT_TRUE(matrices_near(r.applied.col(0), expected, kLoopHandTol));
  EXPECT_LT(r.actuators[0].saturation[0].worst_ratio, 1.0);  // slew-, not amplitude-limited
}

SensorChain noiseless_chain() {
  SensorChainSpec spec =
      read_sensor_chain(std::string(QUELL_SOURCE_DIR) + "/examples/sensors/bk4370_arduino.yaml")
          .spec();
  spec.noise_v = 0.0;
  return SensorChain(spec);
}

// Oracle: the sensor chain's contract, counts → displacement within half a quantization step
// inside the range (here ±4 mm of the chain's −5…+4.92 mm).
TEST(HardwareLoop, SensorChainQuantizesWithinHalfAStep) {
  const double Ts = 1e-3;
  const Eigen::Index N = 2000;
  Matrix d(N, 1);
  for (Eigen::Index k = 0; k < N; ++k)
    d(k, 0) = 0.045 * std::sin(2.0 * std::numbers::pi * 3.0 * double(k) * Ts);
  StateSpaceController zero(StateSpace::gain(Matrix::Zero(1, 1), Ts));
  const SensorChain chain = noiseless_chain();
  const HardwareLoopResult r =
      simulate_hardware_loop(scalar_plant(), kScalarSignals, zero, d, {.sensor = chain});
  ASSERT_GT(r.performance.cwiseAbs().maxCoeff(), 2.5e-3);
  ASSERT_LT(r.performance.cwiseAbs().maxCoeff(), 4.5e-3);
  const double error = (r.measured - r.performance).cwiseAbs().maxCoeff();
  EXPECT_LE(error, 0.5 * chain.quantization_step_m() * (1.0 + 1e-9));
  EXPECT_GT(error, 0.1 * chain.quantization_step_m());  // it does quantize
}

// Oracle: seeded noise is reproducible (the same seed gives the same run, another seed another).
TEST(HardwareLoop, SensorNoiseIsSeeded) {
  const double Ts = 1e-3;
  const Matrix d = 1e-3 * seeded_disturbance(500, 5);
  StateSpaceController zero(StateSpace::gain(Matrix::Zero(1, 1), Ts));
  const SensorChain chain =
      read_sensor_chain(std::string(QUELL_SOURCE_DIR) + "/examples/sensors/bk4370_arduino.yaml");
  const auto run = [&](std::uint64_t seed) {
    return simulate_hardware_loop(scalar_plant(), kScalarSignals, zero, d,
                                  {.sensor = chain, .sensor_seed = seed})
        .measured;
  };
  EXPECT_TRUE(matrices_near(run(3), run(3), 0.0));
  EXPECT_FALSE(matrices_near(run(3), run(4), 1e-12));
}

// A joint θ'' = (u + d)/J, J = 10 kg·m², with outputs [θ, ω, α] (α has the feedthrough 1/J).
StateSpace joint_plant() {
  const double J = 10.0;
  Matrix A(2, 2), B(2, 2), C(3, 2), D = Matrix::Zero(3, 2);
  A << 0.0, 1.0, 0.0, 0.0;
  B << 0.0, 0.0, 1.0 / J, 1.0 / J;
  C << 1.0, 0.0, 0.0, 1.0, 0.0, 0.0;
  D(2, 0) = D(2, 1) = 1.0 / J;
  return StateSpace(A, B, C, D)
      .with_input_names({"m2", "d"})
      .with_output_names({"theta", "m2_rate", "m2_acc"});
}

// Oracle: the TorqueEnvelope queried on its own at the reported ω and α, and α from its
// definition (the acceleration output at u[k − 1]).
TEST(HardwareLoop, MotorEnvelopeLimitsByTheJointRateAndAcceleration) {
  const double Ts = 1e-3, J = 10.0;
  const TorqueEnvelope envelope(
      read_stepper_motor(std::string(QUELL_SOURCE_DIR) + "/examples/motors/mst342c02.yaml"));
  const LoopSignals signals{
      .disturbances = {1}, .controls = {0}, .measured = {0, 1}, .performance = {1}};
  StateSpaceController k(StateSpace::gain((Matrix(1, 2) << -2e5, -3e4).finished(), Ts));
  Matrix d = Matrix::Zero(400, 1);
  d.topRows(100).setConstant(1500.0);
  const HardwareLoopResult r = simulate_hardware_loop(joint_plant(), signals, k, d,
                                                      {.actuators = {{.control = "m2",
                                                                      .motor = envelope,
                                                                      .rate_output = "m2_rate",
                                                                      .accel_output = "m2_acc"}}});
  ASSERT_FALSE(r.diverged);
  const ActuatorReport& a = r.actuators[0];
  EXPECT_GT(a.saturated_fraction, 0.0);
  for (Eigen::Index i = 0; i < r.t.size(); ++i) {
    const double limit = envelope.max_joint_torque(r.joint_rate(i, 0), r.joint_accel(i, 0));
    EXPECT_EQ(r.limit(i, 0), limit);
    EXPECT_EQ(r.applied(i, 0), std::clamp(r.requested(i, 0), -limit, limit));
    EXPECT_EQ(r.joint_rate(i, 0), r.performance(i, 0));  // ω is the rate output
    const double previous = i > 0 ? r.applied(i - 1, 0) : 0.0;
    EXPECT_NEAR(r.joint_accel(i, 0), (previous + d(i, 0)) / J, kLoopHandTol * 1e3);
  }
  EXPECT_DOUBLE_EQ(a.max_rate, envelope.max_joint_rate());
  EXPECT_DOUBLE_EQ(a.max_accel, 2.0 * std::numbers::pi * 35.0 / 100.0);
  EXPECT_FALSE(a.feasible);
  EXPECT_GT(a.worst_ratio, 1.0);
}

// A loop with positive feedback diverges: flagged, stopped before the limit, nothing non-finite.
TEST(HardwareLoop, DivergenceIsFlaggedNotReturnedAsNaN) {
  const double Ts = 0.01;
  StateSpaceController k(StateSpace::gain(Matrix::Constant(1, 1, 50.0), Ts));
  const HardwareLoopResult r = simulate_hardware_loop(
      scalar_plant(), kScalarSignals, k, Matrix::Ones(100000, 1), {}, {.divergence_limit = 1e6});
  EXPECT_TRUE(r.diverged);
  EXPECT_LT(r.t.size(), 100000);
  EXPECT_NEAR(r.diverged_at, double(r.t.size()) * Ts, kLoopHandTol);
  EXPECT_TRUE(r.performance.allFinite() && r.applied.allFinite());
  EXPECT_LE(r.peak(0), 1e6);
  // Without a limit the run stops at the first non-finite value instead.
  const HardwareLoopResult overflow =
      simulate_hardware_loop(scalar_plant(), kScalarSignals, k, Matrix::Ones(100000, 1));
  EXPECT_TRUE(overflow.diverged);
  EXPECT_TRUE(overflow.performance.allFinite());
}

TEST(HardwareLoop, BadInputsNameTheSignal) {
  const double Ts = 1e-3;
  const StateSpace plant = modal_plant();
  EXPECT_THAT(thrown_message<InvalidArgument>([&] {
                HardwareLoop(plant, kModalSignals, Ts, {.actuators = {{.control = "d"}}});
              }),
              HasSubstr("actuator 'd': not one of the loop's control inputs (u1, u2)"));
  EXPECT_THAT(thrown_message<InvalidArgument>([&] {
                HardwareLoop(plant, kModalSignals, Ts, {.actuators = {{.control = "tau9"}}});
              }),
              HasSubstr("tau9"));
  const TorqueEnvelope envelope(
      read_stepper_motor(std::string(QUELL_SOURCE_DIR) + "/examples/motors/mst342c02.yaml"));
  EXPECT_THAT(thrown_message<InvalidArgument>([&] {
                HardwareLoop(plant, kModalSignals, Ts,
                             {.actuators = {{.control = "u1", .motor = envelope}}});
              }),
              HasSubstr("actuator 'u1': a motor needs rate_output"));
  EXPECT_THAT(thrown_message<InvalidArgument>([&] {
                HardwareLoop(plant, kModalSignals, Ts,
                             {.actuators = {{.control = "u1", .limit = -1}}});
              }),
              HasSubstr("limit must be > 0, found -1"));
  const LoopSignals acceleration_measured{
      .disturbances = {1}, .controls = {0}, .measured = {2}, .performance = {0}};
  EXPECT_THAT(thrown_message<InvalidArgument>(
                  [&] { HardwareLoop(joint_plant(), acceleration_measured, Ts); }),
              HasSubstr("feedthrough from the controls"));
  StateSpaceController slow(StateSpace::gain(Matrix::Zero(2, 1), 2e-3));
  EXPECT_THAT(thrown_message<InvalidArgument>(
                  [&] { HardwareLoop(plant, kModalSignals, Ts).run(slow, Matrix::Zero(10, 1)); }),
              HasSubstr("the controller's Ts is 0.002 s, the loop's 0.001 s"));
}

}  // namespace
}  // namespace quell::hardware
