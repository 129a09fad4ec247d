// Google Benchmarks of the vibration module: ISO 8608 profile generation (one inverse real FFT
// of 10⁶ points), the harmonic transmissibility of a 40-state thesis-like modal model (19 modes,
// ζ = 5e-5, ω log-spread over 50 .. 5e4 rad/s, and the two base states) over 1000 frequencies,
// its exact peaks, and a random-transmissibility estimate from a 10⁵-sample simulation.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "quell/vibration/excitation.hpp"
#include "quell/vibration/iso8608.hpp"
#include "quell/vibration/transmissibility.hpp"
#include "quell/vibration/transmissibility_peaks.hpp"

namespace {

using quell::Matrix;
using quell::StateSpace;

// Modal states [q, q̇] per mode (b = −Γ on q̇, c = φ on q), then the base states ab_x, ab_v,
// absolute output tip = Σ φ q + x_b: quell ss's layout for a base(uy) input.
StateSpace base_excited_model(Eigen::Index modes) {
  constexpr double zeta = 5e-5;
  std::mt19937_64 engine(42);
  const Eigen::Index n = 2 * modes + 2;
  Matrix A = Matrix::Zero(n, n), B = Matrix::Zero(n, 1), C = Matrix::Zero(1, n);
  std::vector<std::string> states;
  for (Eigen::Index k = 0; k < modes; ++k) {
    const double w = 50.0 * std::pow(1e3, double(k) / double(modes - 1));
    A.block<2, 2>(2 * k, 2 * k) << 0.0, 1.0, -w * w, -2.0 * zeta * w;
    B(2 * k + 1, 0) = -(quell::uniform_01(engine) - 0.5);
    C(0, 2 * k) = quell::uniform_01(engine) - 0.5;
    states.push_back(fmt::format("q{}", k + 1));
    states.push_back(fmt::format("q{}_dot", k + 1));
  }
  A(n - 2, n - 1) = 1.0;
  B(n - 1, 0) = 1.0;
  C(0, n - 2) = 1.0;
  states.push_back("ab_x");
  states.push_back("ab_v");
  return StateSpace(A, B, C).with_input_names({"ab"}).with_output_names({"tip"}).with_state_names(
      states);
}

void BM_Iso8608Profile1e6Samples(benchmark::State& state) {
  const quell::Iso8608Options options{.road_class = quell::RoadClass::C, .speed = 10.0};
  const quell::SampleGrid grid{.fs = 1000.0, .duration = 999.999};  // 10⁶ samples
  for (auto _ : state) benchmark::DoNotOptimize(quell::iso8608_profile(options, grid));
}
BENCHMARK(BM_Iso8608Profile1e6Samples)->Unit(benchmark::kMillisecond);

void BM_HarmonicTransmissibility40States1000Frequencies(benchmark::State& state) {
  const StateSpace sys = base_excited_model(19);
  const quell::Vector f = quell::logspace_hz(0.1, 100.0, 1000);
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::harmonic_transmissibility(sys, "ab", "tip", f));
}
BENCHMARK(BM_HarmonicTransmissibility40States1000Frequencies)->Unit(benchmark::kMillisecond);

void BM_HarmonicPeaks40States(benchmark::State& state) {
  const StateSpace sys = base_excited_model(19);
  for (auto _ : state) benchmark::DoNotOptimize(quell::harmonic_peaks(sys, "ab", "tip", 0.1, 1e4));
}
BENCHMARK(BM_HarmonicPeaks40States)->Unit(benchmark::kMillisecond);

void BM_RandomTransmissibility40States1e5Samples(benchmark::State& state) {
  const StateSpace sys = base_excited_model(19);
  const quell::TimeSeries base = quell::uniform_noise(0.01, {.fs = 1000.0, .duration = 99.999});
  for (auto _ : state) {
    const quell::TimeSeries y = quell::simulate_base_motion(sys, "ab", "tip", base);
    benchmark::DoNotOptimize(quell::random_transmissibility(y.values().col(0), y.values().col(1),
                                                            {.fs = 1000.0, .nperseg = 10000}));
  }
}
BENCHMARK(BM_RandomTransmissibility40States1e5Samples)->Unit(benchmark::kMillisecond);

}  // namespace
