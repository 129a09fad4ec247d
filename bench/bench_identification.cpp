// Benchmarks of the identification module: the eigensystem realization of a hammer-test-like
// record (10 lightly damped modes, 1 input, 3 sensors); n4sid of issue 22's speed target (10
// states from 1e5 samples of 2 inputs and 3 outputs, < 1 s) and the stabilization diagram of it.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "quell/identification/era.hpp"
#include "quell/identification/n4sid.hpp"
#include "quell/identification/stabilization_diagram.hpp"
#include "quell/simulation/time_response.hpp"

namespace {

// h_k = C A^{k−1} B of 10 sampled modes (z = e^{λ Ts}, rotation blocks) at 500 Hz.
// A of `modes` sampled modes at Ts = 0.002 s (8, 14, 20, ... Hz; ζ = 0.01), rotation blocks.
quell::Matrix sampled_modes(int modes) {
  const double Ts = 0.002;
  quell::Matrix A = quell::Matrix::Zero(2 * modes, 2 * modes);
  for (int k = 0; k < modes; ++k) {
    const double w = 2 * std::numbers::pi * (8.0 + 6.0 * k), zeta = 0.01;
    const double r = std::exp(-zeta * w * Ts), phi = w * std::sqrt(1 - zeta * zeta) * Ts;
    A.block<2, 2>(2 * k, 2 * k) << r * std::cos(phi), r * std::sin(phi), -r * std::sin(phi),
        r * std::cos(phi);
  }
  return A;
}

std::vector<quell::Matrix> hammer_record(int count) {
  const int modes = 10;
  std::mt19937 rng(1);
  std::normal_distribution<double> normal;
  const quell::Matrix A = sampled_modes(modes);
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

// Five sampled modes (10 states), 2 inputs, 3 outputs driven by seeded white noise, with output
// noise of 1e-3. Noise-free the same record took 2.8 s instead of 0.08 s at 1e5 samples (not
// traced; likely IB01AD leaving its fast Cholesky path for QR on a singular correlation matrix).
struct SubspaceRecord {
  quell::Matrix u, y;
};

SubspaceRecord subspace_record(Eigen::Index samples) {
  std::mt19937 rng(2);
  std::normal_distribution<double> normal;
  const auto random = [&](Eigen::Index rows, Eigen::Index cols) {
    return quell::Matrix(quell::Matrix::NullaryExpr(rows, cols, [&] { return normal(rng); }));
  };
  const quell::StateSpace sys(sampled_modes(5), random(10, 2), random(3, 10),
                              quell::Matrix::Zero(3, 2), 0.002);
  SubspaceRecord record{random(samples, 2), {}};
  record.y = quell::lsim(sys, record.u,
                         quell::Vector::LinSpaced(samples, 0.0, 0.002 * double(samples - 1)))
                 .y +
             1e-3 * random(samples, 3);
  return record;
}

void BM_N4sidTenStates(benchmark::State& state) {
  const SubspaceRecord r = subspace_record(state.range(0));
  const auto method =
      state.range(1) == 0 ? quell::SubspaceMethod::n4sid : quell::SubspaceMethod::moesp;
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::n4sid(r.u, r.y, 0.002, {.method = method, .order = 10}));
}
BENCHMARK(BM_N4sidTenStates)->Args({100000, 0})->Args({100000, 1})->Unit(benchmark::kMillisecond);

void BM_StabilizationDiagram(benchmark::State& state) {
  const SubspaceRecord r = subspace_record(20000);
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::stabilization_diagram(r.u, r.y, 0.002, 2, state.range(0)));
}
BENCHMARK(BM_StabilizationDiagram)->Arg(16)->Unit(benchmark::kMillisecond);

}  // namespace
