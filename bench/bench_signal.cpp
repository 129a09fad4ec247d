// Benchmarks of quell's signal module: Welch PSD of 10⁵, 10⁶ and 10⁷ samples (SciPy's defaults
// for nperseg = 1024: periodic Hann, 50 % overlap, mean removal; the side-by-side run with SciPy
// is bench/compare_scipy_welch.sh), MATLAB's default Welch segmentation (8 segments) of 10⁶
// samples, fir1 design, and filtfilt of 10⁶ samples (a 4th-order IIR and a 101-tap FIR).
#include <benchmark/benchmark.h>

#include <random>

#include "quell/signal/filter.hpp"
#include "quell/signal/fir1.hpp"
#include "quell/signal/welch.hpp"

namespace {

using Eigen::VectorXd;

VectorXd seeded_noise(Eigen::Index n) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> normal;
  VectorXd x(n);
  for (Eigen::Index k = 0; k < n; ++k) x(k) = normal(rng);
  return x;
}

void BM_WelchScipyDefaults(benchmark::State& state) {
  const VectorXd x = seeded_noise(state.range(0));
  const quell::WelchOptions options{.fs = 1000.0,
                                    .window = quell::WindowType::hann,
                                    .symmetry = quell::WindowSymmetry::periodic,
                                    .nperseg = 1024,
                                    .detrend_mean = true};
  for (auto _ : state) benchmark::DoNotOptimize(quell::welch(x, options));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_WelchScipyDefaults)
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Arg(10'000'000)
    ->Unit(benchmark::kMillisecond);

void BM_WelchMatlabDefaults(benchmark::State& state) {
  const VectorXd x = seeded_noise(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(quell::welch(x, {.fs = 1000.0}));
}
BENCHMARK(BM_WelchMatlabDefaults)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

void BM_Fir1(benchmark::State& state) {
  const VectorXd cutoff = (VectorXd(2) << 0.2, 0.4).finished();
  const auto method =
      state.range(1) == 0 ? quell::FirMethod::window : quell::FirMethod::octave_frequency_sampling;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        quell::fir1(state.range(0), cutoff, quell::FirType::bandpass, {.method = method}));
}
BENCHMARK(BM_Fir1)->Args({100, 0})->Args({1000, 0})->Args({100, 1})->Args({1000, 1});

void BM_FiltfiltIir(benchmark::State& state) {
  const VectorXd x = seeded_noise(1'000'000);
  // Butterworth, 4th order, cutoff 0.2 of Nyquist (Octave's butter(4, 0.2)).
  const VectorXd b = (VectorXd(5) << 0.0048243433577162, 0.0192973734308649, 0.0289460601462973,
                      0.0192973734308649, 0.0048243433577162)
                         .finished();
  const VectorXd a = (VectorXd(5) << 1.0, -2.3695130071820376, 2.3139884144158804,
                      -1.0546654058785676, 0.1873794923682840)
                         .finished();
  for (auto _ : state) benchmark::DoNotOptimize(quell::filtfilt(b, a, x));
}
BENCHMARK(BM_FiltfiltIir)->Unit(benchmark::kMillisecond);

void BM_FiltfiltFir(benchmark::State& state) {
  const VectorXd x = seeded_noise(1'000'000);
  const VectorXd b = quell::fir1(100, VectorXd::Constant(1, 0.1), quell::FirType::lowpass);
  for (auto _ : state) benchmark::DoNotOptimize(quell::filtfilt(b, VectorXd::Ones(1), x));
}
BENCHMARK(BM_FiltfiltFir)->Unit(benchmark::kMillisecond);

}  // namespace
