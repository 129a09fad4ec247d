// Benchmarks of quell's hardware module: the joint torque envelope (bilinear look-up in a
// 20 × 7 table of the MST342C02's shape, thesis Table 5.1, through a 100:1 gear) on 10⁶ seeded
// queries, and the sensor chain (Fig. 5.2 network, 10-bit ADC) on 10⁶ samples, with the
// inverse counts → displacement; and the sampled-data loop (hardware_loop.hpp) of a seeded modal
// plant with two geared motors, the sensor chain and a one-sample delay, next to lsim of the
// same loop without hardware (the reference: the discrete closed loop of discretize_loop).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "quell/hardware/hardware_loop.hpp"
#include "quell/hardware/sensor_chain.hpp"
#include "quell/hardware/torque_envelope.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/simulation/time_response.hpp"

namespace {

using namespace quell::hardware;
using Eigen::Index;

constexpr Index kQueries = 1000000;

// Table 5.1's shape: speeds 0.5..10 rev/s, accelerations 5..35 rev/s², torque falling by 1/6
// Nm per 5 rev/s² and by 0.25 Nm per 0.5 rev/s (an approximation of the measured cells).
StepperMotor table_motor() {
  StepperMotor m;
  m.name = "bench";
  m.gear_ratio = 100.0;
  m.holding_torque_nm = 9.0;
  m.dynamic.speed_rev_s = Eigen::VectorXd::LinSpaced(20, 0.5, 10.0);
  m.dynamic.accel_rev_s2 = Eigen::VectorXd::LinSpaced(7, 5.0, 35.0);
  m.dynamic.torque_nm.resize(20, 7);
  for (Index i = 0; i < 20; ++i)
    for (Index j = 0; j < 7; ++j)
      m.dynamic.torque_nm(i, j) = 7.0 - 0.25 * double(i) - double(j) / 6.0;
  m.stall = {m.dynamic.speed_rev_s, Eigen::VectorXd::Constant(20, 6.0),
             Eigen::VectorXd::Constant(20, 5.0)};
  return m;
}

SensorChain arduino_chain() {
  return SensorChain({.name = "bench",
                      .sensitivity_v_per_m = 1000.0,
                      .range_v = 5.0,
                      .noise_v = 0.002,
                      .network = {.supply_v = 5.0,
                                  .output = "adc",
                                  .resistors = {{"R1", 50e3, "input", "adc"},
                                                {"R2", 3e6, "adc", "ground"},
                                                {"R3", 50e3, "supply", "adc"}}},
                      .adc_bits = 10,
                      .adc_reference_v = 5.0,
                      .sample_rate_hz = 148.0});
}

Eigen::VectorXd uniform(double low, double high, unsigned seed) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> u(low, high);
  Eigen::VectorXd v(kQueries);
  for (Index i = 0; i < kQueries; ++i) v[i] = u(generator);
  return v;
}

// 10⁶ saturations at seeded joint rates within ±0.7 rad/s (some beyond the 0.628 rad/s limit)
// and accelerations within ±2.5 rad/s².
void BM_TorqueEnvelope(benchmark::State& state) {
  const TorqueEnvelope envelope(table_motor());
  const Eigen::VectorXd rate = uniform(-0.7, 0.7, 1), accel = uniform(-2.5, 2.5, 2);
  const Eigen::VectorXd request = uniform(-900.0, 900.0, 3);
  for (auto _ : state) {
    double sum = 0.0;
    for (Index i = 0; i < kQueries; ++i) sum += envelope.saturate(request[i], rate[i], accel[i]);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kQueries);
}
BENCHMARK(BM_TorqueEnvelope)->Unit(benchmark::kMillisecond);

// 10⁶ readings (displacement → counts) and inverses (counts → displacement) within ±5 mm.
void BM_SensorChain(benchmark::State& state) {
  const SensorChain chain = arduino_chain();
  const Eigen::VectorXd x = uniform(-0.005, 0.005, 4), noise = uniform(-0.004, 0.004, 5);
  for (auto _ : state) {
    double sum = 0.0;
    for (Index i = 0; i < kQueries; ++i)
      sum += chain.displacement(chain.read(x[i], noise[i]).counts);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kQueries);
}
BENCHMARK(BM_SensorChain)->Unit(benchmark::kMillisecond);

// A modal plant of `modes` modes (ω = 0 and 5..2000 rad/s, ζ = 5e-5, seeded mode rows) with
// inputs [d, m2, m3] and outputs [tip, m2_rate, m3_rate].
quell::StateSpace loop_plant(Index modes) {
  const Index n = 2 * modes;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B = Eigen::MatrixXd::Zero(n, 3);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(3, n);
  std::mt19937_64 generator(11);
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  for (Index i = 0; i < modes; ++i) {
    const double w = i == 0 ? 0.0 : 5.0 * std::pow(400.0, double(i - 1) / double(modes - 1));
    A(2 * i, 2 * i + 1) = 1.0;
    A(2 * i + 1, 2 * i) = -w * w;
    A(2 * i + 1, 2 * i + 1) = -2.0 * 5e-5 * w;
    for (Index j = 0; j < 3; ++j) B(2 * i + 1, j) = entry(generator);
    C(0, 2 * i) = 1e-3 * entry(generator);
    C(1, 2 * i + 1) = 1e-3 * entry(generator);
    C(2, 2 * i + 1) = 1e-3 * entry(generator);
  }
  return quell::StateSpace(A, B, C, Eigen::MatrixXd::Zero(3, 3))
      .with_input_names({"d", "m2", "m3"})
      .with_output_names({"tip", "m2_rate", "m3_rate"});
}

// A 15-state discrete controller tip → [m2, m3]: seeded, stable (poles within |z| ≤ 0.9).
quell::StateSpace loop_controller(double Ts) {
  std::mt19937_64 generator(12);
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(15, 15), B(15, 1), C(2, 15), D(2, 1);
  for (Index i = 0; i < 15; ++i) A(i, i) = 0.9 * entry(generator);
  for (Index i = 0; i + 1 < 15; ++i) A(i, i + 1) = 0.1 * entry(generator);
  for (Index i = 0; i < 15; ++i) B(i, 0) = entry(generator);
  for (Index i = 0; i < 30; ++i) C(i % 2, i / 2) = 10.0 * entry(generator);
  D << -1.0, 1.0;
  return quell::StateSpace(A, B, C, D, Ts);
}

constexpr Index kLoopSamples = 10000;  // 10 s at 1 kHz
const quell::LoopSignals kBenchSignals{
    .disturbances = {0}, .controls = {1, 2}, .measured = {0}, .performance = {0}};

// The loop with both motors (envelope by rate and backward-difference acceleration), the sensor
// chain and a one-sample delay, 10⁴ samples; Arg: modes (30: the 5-DOF arm's size).
void BM_HardwareLoop(benchmark::State& state) {
  const double Ts = 1e-3;
  const TorqueEnvelope motor(table_motor());
  const HardwareLoop loop(
      loop_plant(state.range(0)), kBenchSignals, Ts,
      {.actuators = {{.control = "m2", .motor = motor, .rate_output = "m2_rate"},
                     {.control = "m3", .motor = motor, .rate_output = "m3_rate"}},
       .sensor = arduino_chain(),
       .delay_samples = 1});
  quell::StateSpaceController k(loop_controller(Ts));
  const Eigen::MatrixXd d = 100.0 * uniform(-1.0, 1.0, 6).head(kLoopSamples);
  for (auto _ : state) benchmark::DoNotOptimize(loop.run(k, d).rms);
  state.SetItemsProcessed(state.iterations() * kLoopSamples);
}
BENCHMARK(BM_HardwareLoop)->Arg(30)->Arg(300)->Unit(benchmark::kMillisecond);

// The reference: lsim of the same (linear) loop, plant zoh and controller closed, no hardware.
void BM_HardwareLoopReferenceLsim(benchmark::State& state) {
  const double Ts = 1e-3;
  const quell::StateSpace plant = quell::c2d(loop_plant(state.range(0)), Ts);
  const quell::StateSpace closed =
      quell::disturbance_loop(plant, loop_controller(Ts), kBenchSignals);
  const Eigen::MatrixXd d = 100.0 * uniform(-1.0, 1.0, 6).head(kLoopSamples);
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(kLoopSamples, 0.0, Ts * (kLoopSamples - 1));
  for (auto _ : state) benchmark::DoNotOptimize(quell::lsim(closed, d, t).y);
  state.SetItemsProcessed(state.iterations() * kLoopSamples);
}
BENCHMARK(BM_HardwareLoopReferenceLsim)->Arg(30)->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace
