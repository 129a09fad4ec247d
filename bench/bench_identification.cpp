// Benchmarks of the identification module: the eigensystem realization of a hammer-test-like
// record (10 lightly damped modes, 1 input, 3 sensors); n4sid of issue 22's speed target (10
// states from 1e5 samples of 2 inputs and 3 outputs, < 1 s), of the same record as two
// experiments, and the stabilization diagram of it; vector fitting of a measured FRF; the data
// handling before identification (decimation, clipping and outlier checks).
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "quell/identification/era.hpp"
#include "quell/identification/n4sid.hpp"
#include "quell/identification/stabilization_diagram.hpp"
#include "quell/identification/vector_fitting.hpp"
#include "quell/signal/decimate.hpp"
#include "quell/signal/sample_checks.hpp"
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

// ERA's stabilization diagram of the hammer record over orders 2..40: one SVD of the Hankel
// matrix and a realization per order (against 39 calls of era, each with its own SVD). Measured
// on the loaded shared machine: 81 ms CPU, twice one era of the same record (40 ms).
void BM_EraStabilizationDiagram(benchmark::State& state) {
  const std::vector<quell::Matrix> h = hammer_record(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(quell::era_stabilization_diagram(h, 0.002, 2, 40));
}
BENCHMARK(BM_EraStabilizationDiagram)->Arg(800)->Unit(benchmark::kMillisecond);

// Five sampled modes (10 states), 2 inputs, 3 outputs driven by seeded white noise, with output
// noise of 1e-3 (or none: BM_N4sidTenStatesNoiseFree, where IB01AD leaves its Cholesky path for
// QR: 1.35 s with the fast paths' workspace, 0.50 s with subspace_factor's larger one for QR,
// measured side by side on the shared machine).
struct SubspaceRecord {
  quell::Matrix u, y;
};

SubspaceRecord subspace_record(Eigen::Index samples, double noise = 1e-3) {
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
             noise * random(samples, 3);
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

// The same record without output noise: IB01AD's Cholesky factorization fails and it falls back
// to QR, with the workspace subspace_factor gives it ((NS + 2)·2(m + l)s, NS capped at 4096).
void BM_N4sidTenStatesNoiseFree(benchmark::State& state) {
  const SubspaceRecord r = subspace_record(100000, 0.0);
  for (auto _ : state) benchmark::DoNotOptimize(quell::n4sid(r.u, r.y, 0.002, {.order = 10}));
}
BENCHMARK(BM_N4sidTenStatesNoiseFree)->Unit(benchmark::kMillisecond);

void BM_StabilizationDiagram(benchmark::State& state) {
  const SubspaceRecord r = subspace_record(20000);
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::stabilization_diagram(r.u, r.y, 0.002, 2, state.range(0)));
}
BENCHMARK(BM_StabilizationDiagram)->Arg(16)->Unit(benchmark::kMillisecond);

// The noise-free record (IB01AD's Cholesky factorization fails on it and QR is used: the slow
// case of issue 22, 19 s for orders 2..16 when each order compressed the data again).
void BM_StabilizationDiagramNoiseFree(benchmark::State& state) {
  const SubspaceRecord r = subspace_record(20000, 0.0);
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::stabilization_diagram(r.u, r.y, 0.002, 2, 16));
}
BENCHMARK(BM_StabilizationDiagramNoiseFree)->Unit(benchmark::kMillisecond);

// The 1e5-sample record as two experiments of 5e4 (IB01AD's sequential batches).
void BM_N4sidTwoExperiments(benchmark::State& state) {
  const SubspaceRecord r = subspace_record(100000);
  const std::vector<quell::Matrix> u{r.u.topRows(50000), r.u.bottomRows(50000)};
  const std::vector<quell::Matrix> y{r.y.topRows(50000), r.y.bottomRows(50000)};
  for (auto _ : state) benchmark::DoNotOptimize(quell::n4sid(u, y, 0.002, {.order = 10}));
}
BENCHMARK(BM_N4sidTwoExperiments)->Unit(benchmark::kMillisecond);

// A measured FRF's size: 10 modes (20 poles) at 2049 frequencies to the Nyquist frequency of
// 500 Hz, 3 sensors (the hammer record's system), fitted in the z-domain.
void BM_VectorFitting(benchmark::State& state) {
  std::mt19937 rng(1);
  std::normal_distribution<double> normal;
  const quell::Matrix A = sampled_modes(10);
  const quell::Matrix B = quell::Matrix::NullaryExpr(20, 1, [&] { return normal(rng); });
  const quell::Matrix C = quell::Matrix::NullaryExpr(3, 20, [&] { return normal(rng); });
  const quell::Vector w = std::numbers::pi / 0.002 * quell::Vector::LinSpaced(2049, 0.0, 1.0);
  std::vector<quell::ComplexMatrix> response;
  for (const double wk : w) {
    const quell::Complex z = std::polar(1.0, wk * 0.002);
    const quell::ComplexMatrix resolvent =
        (z * quell::ComplexMatrix::Identity(20, 20) - A.cast<quell::Complex>()).inverse();
    response.push_back(C.cast<quell::Complex>() * resolvent * B.cast<quell::Complex>());
  }
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::vector_fitting(w, response, {.order = 20, .Ts = 0.002}));
}
BENCHMARK(BM_VectorFitting)->Unit(benchmark::kMillisecond);

// 1e5 samples of 3 channels: decimation by 4, the clipping and the outlier checks.
void BM_DataHandling(benchmark::State& state) {
  const SubspaceRecord r = subspace_record(100000);
  for (auto _ : state) {
    switch (state.range(0)) {
      case 0:
        benchmark::DoNotOptimize(quell::decimate(r.y, 4));
        break;
      case 1:
        benchmark::DoNotOptimize(quell::find_clipping(r.y));
        break;
      default:
        benchmark::DoNotOptimize(quell::find_outliers(r.y));
        break;
    }
  }
}
BENCHMARK(BM_DataHandling)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace
