// Google Benchmarks of the robust module: μ bounds at 200 frequencies of a 70-state thesis-like
// modal loop M(s) (ζ = 5e-5, ω 50 .. 5e4 rad/s) for four blocks — complex scalars (AB13MD), real
// scalars (AB13MD with G, the lower bound's real sweeps), and repeated scalars (quell's own D/G
// minimization) — and mussv of one constant matrix per structure. Target (issue 19): < 1 s for
// the 200 frequencies.
#include <benchmark/benchmark.h>

#include <random>

#include "quell/analysis/freqresp.hpp"
#include "quell/robust/mussv.hpp"
#include "quell/robust/mussv_frequency.hpp"
#include "thesis_like_models.hpp"

namespace {

using quell::BlockStructure;

const char* const kStructures[] = {"1,1;1,1;1,1;1,1", "-1,0;-1,0;-1,0;-1,0", "2,0;-2,0;1,1;1,1"};

void BM_MussvFrequency200(benchmark::State& state) {
  const BlockStructure blocks = quell::parse_block_structure(kStructures[state.range(0)]);
  const quell::StateSpace M = quell::bench::thesis_like_model(70, quell::perturbation_rows(blocks),
                                                              quell::perturbation_cols(blocks));
  const quell::Vector w = quell::logspace_frequencies(10.0, 1e5, 200);
  double peak = 0.0;
  for (auto _ : state) {
    const quell::MussvFrequencyResult r = quell::mussv_frequency(M, blocks, w);
    peak = r.peak_upper;
    benchmark::DoNotOptimize(peak);
  }
  state.SetLabel(kStructures[state.range(0)]);
}
BENCHMARK(BM_MussvFrequency200)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_MussvConstant(benchmark::State& state) {
  const BlockStructure blocks = quell::parse_block_structure(kStructures[state.range(0)]);
  std::mt19937_64 generator(5);
  std::normal_distribution<double> normal;
  quell::ComplexMatrix M(quell::perturbation_cols(blocks), quell::perturbation_rows(blocks));
  for (Eigen::Index k = 0; k < M.size(); ++k)
    M(k) = quell::Complex(normal(generator), normal(generator));
  for (auto _ : state) benchmark::DoNotOptimize(quell::mussv(M, blocks).upper);
  state.SetLabel(kStructures[state.range(0)]);
}
BENCHMARK(BM_MussvConstant)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

}  // namespace
