// Google Benchmarks of the analysis module on thesis-like lightly damped modal models
// (ζ = 5e-5, ω log-spread over 50 .. 5e4 rad/s, seeded B and C).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/gram.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/analysis/poles.hpp"

namespace {

using quell::Matrix;
using quell::StateSpace;

StateSpace modal_model(Eigen::Index modes, Eigen::Index inputs, Eigen::Index outputs) {
  constexpr double zeta = 5e-5;
  std::mt19937 generator(42);
  std::normal_distribution<double> normal;
  const Eigen::Index n = 2 * modes;
  Matrix A = Matrix::Zero(n, n), B(n, inputs), C(outputs, n);
  for (Eigen::Index k = 0; k < modes; ++k) {
    const double w = 50.0 * std::pow(1e3, double(k) / double(modes - 1));
    A.block<2, 2>(2 * k, 2 * k) << 0.0, 1.0, -w * w, -2.0 * zeta * w;
  }
  for (auto& x : B.reshaped()) x = normal(generator);
  for (auto& x : C.reshaped()) x = normal(generator);
  return StateSpace(A, B, C);
}

void BM_Bode200States1000Frequencies(benchmark::State& state) {
  const StateSpace sys = modal_model(100, 2, 2);
  const quell::Vector w = quell::logspace_frequencies(10.0, 1e5, 1000);
  for (auto _ : state) benchmark::DoNotOptimize(quell::bode(sys, w));
}
BENCHMARK(BM_Bode200States1000Frequencies)->Unit(benchmark::kMillisecond);

void BM_NormHinf60States(benchmark::State& state) {
  const StateSpace sys = modal_model(30, 3, 2);
  for (auto _ : state) benchmark::DoNotOptimize(quell::norm_hinf(sys));
}
BENCHMARK(BM_NormHinf60States)->Unit(benchmark::kMillisecond);

void BM_Poles200States(benchmark::State& state) {
  const StateSpace sys = modal_model(100, 2, 2);
  for (auto _ : state) benchmark::DoNotOptimize(quell::poles(sys));
}
BENCHMARK(BM_Poles200States)->Unit(benchmark::kMillisecond);

void BM_Gram60States(benchmark::State& state) {
  const StateSpace sys = modal_model(30, 3, 2);
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::gram(sys, quell::GramianType::controllability));
}
BENCHMARK(BM_Gram60States)->Unit(benchmark::kMillisecond);

}  // namespace
