// Benchmarks of the identification module: the eigensystem realization of a hammer-test-like
// record (10 lightly damped modes, 1 input, 3 sensors).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "quell/identification/era.hpp"

namespace {

// h_k = C A^{k−1} B of 10 sampled modes (z = e^{λ Ts}, rotation blocks) at 500 Hz.
std::vector<quell::Matrix> hammer_record(int count) {
  const int modes = 10;
  const double Ts = 0.002;
  std::mt19937 rng(1);
  std::normal_distribution<double> normal;
  quell::Matrix A = quell::Matrix::Zero(2 * modes, 2 * modes);
  for (int k = 0; k < modes; ++k) {
    const double w = 2 * std::numbers::pi * (8.0 + 6.0 * k), zeta = 0.01;
    const double r = std::exp(-zeta * w * Ts), phi = w * std::sqrt(1 - zeta * zeta) * Ts;
    A.block<2, 2>(2 * k, 2 * k) << r * std::cos(phi), r * std::sin(phi), -r * std::sin(phi),
        r * std::cos(phi);
  }
  const quell::Matrix B = quell::Matrix::NullaryExpr(2 * modes, 1, [&] { return normal(rng); });
  const quell::Matrix C = quell::Matrix::NullaryExpr(3, 2 * modes, [&] { return normal(rng); });
  std::vector<quell::Matrix> h{quell::Matrix::Zero(3, 1)};
  quell::Matrix AkB = B;
  for (int k = 1; k < count; ++k, AkB = A * AkB) h.push_back(C * AkB);
  return h;
}

void BM_EraHammerRecord(benchmark::State& state) {
  const std::vector<quell::Matrix> h = hammer_record(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(quell::era(h, 0.002, {.order = 20}));
}
BENCHMARK(BM_EraHammerRecord)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond);

}  // namespace
