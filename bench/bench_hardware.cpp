// Benchmarks of quell's hardware module: the joint torque envelope (bilinear look-up in a
// 20 × 7 table of the MST342C02's shape, thesis Table 5.1, through a 100:1 gear) on 10⁶ seeded
// queries, and the sensor chain (Fig. 5.2 network, 10-bit ADC) on 10⁶ samples, with the
// inverse counts → displacement.
#include <benchmark/benchmark.h>

#include <random>

#include "quell/hardware/sensor_chain.hpp"
#include "quell/hardware/torque_envelope.hpp"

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

}  // namespace
