// Google Benchmarks of the control-toolbox functions of issue 18 on seeded dense stable models
// (A = K − Kᵀ − 0.5 I: eigenvalues −0.5 ± jω, spread by the skew part; B, C Gaussian, seed 18):
// allmargin, disk margins (on loops scaled to be stable), zero, place, minreal, d2c, c2d with a
// fractional delay (on every channel, and per channel), thiran, descriptor zeros.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "quell/analysis/allmargin.hpp"
#include "quell/analysis/diskmargin.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/analysis/zero.hpp"
#include "quell/control/place.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/lti/c2d_delay.hpp"
#include "quell/lti/d2c.hpp"
#include "quell/lti/minreal.hpp"

namespace {

using quell::Matrix;
using quell::StateSpace;

StateSpace seeded_model(Eigen::Index n, Eigen::Index m, Eigen::Index p) {
  std::mt19937 generator(18);
  std::normal_distribution<double> normal;
  Matrix K(n, n), B(n, m), C(p, n);
  for (auto& x : K.reshaped()) x = normal(generator);
  for (auto& x : B.reshaped()) x = normal(generator);
  for (auto& x : C.reshaped()) x = normal(generator);
  return StateSpace(K - K.transpose() - 0.5 * Matrix::Identity(n, n), B, C);
}

// The seeded model scaled to ‖L‖∞ = 0.5: the unit feedback loop is then stable (small gain), so
// the disk margins are computed rather than returned as 0 for an unstable loop.
StateSpace small_gain_loop(Eigen::Index n, Eigen::Index channels) {
  const StateSpace L = seeded_model(n, channels, channels);
  return StateSpace(L.A(), L.B(), 0.5 / quell::norm_hinf(L).value * L.C(), L.D());
}

void BM_Allmargin(benchmark::State& state) {
  const StateSpace L = seeded_model(state.range(0), 1, 1);
  for (auto _ : state) benchmark::DoNotOptimize(quell::allmargin(L));
}
BENCHMARK(BM_Allmargin)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond);

void BM_DiskmarginSiso(benchmark::State& state) {
  const StateSpace L = small_gain_loop(state.range(0), 1);
  for (auto _ : state) benchmark::DoNotOptimize(quell::diskmargin(L));
}
BENCHMARK(BM_DiskmarginSiso)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond);

void BM_MultiloopDiskMargin(benchmark::State& state) {
  const StateSpace L = small_gain_loop(20, state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(quell::multiloop_disk_margin(L));
}
BENCHMARK(BM_MultiloopDiskMargin)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_Zero(benchmark::State& state) {
  const StateSpace sys = seeded_model(state.range(0), 2, 2);
  for (auto _ : state) benchmark::DoNotOptimize(quell::zero(sys));
}
BENCHMARK(BM_Zero)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_Place(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  const StateSpace sys = seeded_model(n, 2, 1);
  quell::ComplexVector poles(n);
  for (Eigen::Index i = 0; i < n; ++i) poles[i] = -1.0 - double(i) / double(n);
  for (auto _ : state) benchmark::DoNotOptimize(quell::place(sys, poles));
}
BENCHMARK(BM_Place)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_Minreal(benchmark::State& state) {
  const StateSpace sys = seeded_model(state.range(0), 2, 2);
  for (auto _ : state) benchmark::DoNotOptimize(quell::minreal(sys));
}
BENCHMARK(BM_Minreal)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_D2cZoh(benchmark::State& state) {
  const StateSpace discrete = quell::c2d(seeded_model(state.range(0), 2, 2), 0.01);
  for (auto _ : state) benchmark::DoNotOptimize(quell::d2c(discrete));
}
BENCHMARK(BM_D2cZoh)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_C2dFractionalInputDelay(benchmark::State& state) {
  const StateSpace sys = seeded_model(state.range(0), 2, 2);
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::c2d_delayed(sys, 0.01, {.input_delay = 0.0234}));
}
BENCHMARK(BM_C2dFractionalInputDelay)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);

// A fractional delay of its own on each input and output (four different fractions).
void BM_C2dDelaysPerChannel(benchmark::State& state) {
  const StateSpace sys = seeded_model(state.range(0), 2, 2);
  const quell::SystemDelays delays{.input_delays = {0.0234, 0.0117},
                                   .output_delays = {0.0051, 0.0312}};
  for (auto _ : state) benchmark::DoNotOptimize(quell::c2d_delayed(sys, 0.01, delays));
}
BENCHMARK(BM_C2dDelaysPerChannel)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);

// Zeros of a descriptor model with E = I + 0.1·randn (SLICOT AG08BD), beside BM_Zero's AB08ND.
void BM_DescriptorZero(benchmark::State& state) {
  const StateSpace sys = seeded_model(state.range(0), 2, 2);
  std::mt19937 generator(19);
  std::normal_distribution<double> normal;
  Matrix E = Matrix::Identity(sys.nx(), sys.nx());
  for (auto& x : E.reshaped()) x += 0.1 * normal(generator) / std::sqrt(double(sys.nx()));
  const quell::DescriptorSystem descriptor(E, E * sys.A(), E * sys.B(), sys.C(), sys.D());
  for (auto _ : state) benchmark::DoNotOptimize(quell::zero(descriptor));
}
BENCHMARK(BM_DescriptorZero)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_Thiran(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(quell::thiran(0.0573, 0.01));
}
BENCHMARK(BM_Thiran);

}  // namespace
