// Google Benchmarks of the reduction module and the Gramians on thesis-like modal models
// (ζ = 5e-5, ω log-spread over 50 .. 5e4 rad/s, 2 inputs on the velocity states, 2 outputs on the
// positions, seeded) of 40, 200 and 800 states: Gramians by the modal (O(n²)) and the dense
// (SB03MD, O(n³)) paths, hsvd (all values; the 10 leading ones), and matched-DC reduction to 10
// states (without the H∞ error).
#include <benchmark/benchmark.h>

#include <cmath>

#include "quell/analysis/gram.hpp"
#include "quell/reduction/balreal.hpp"
#include "quell/reduction/reduce.hpp"
#include "thesis_like_models.hpp"

namespace {

using quell::Matrix;
using quell::StateSpace;

StateSpace modal_model(Eigen::Index states) {
  return quell::bench::thesis_like_model(states, 2, 2);
}

void BM_GramModal(benchmark::State& state) {
  const StateSpace sys = modal_model(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(
        quell::gram(sys, quell::GramianType::controllability, quell::GramMethod::modal));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_GramModal)->Arg(40)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond)->Complexity();

void BM_GramDense(benchmark::State& state) {
  const StateSpace sys = modal_model(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(
        quell::gram(sys, quell::GramianType::controllability, quell::GramMethod::dense));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_GramDense)->Arg(40)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond)->Complexity();

void BM_Hsvd(benchmark::State& state) {
  const StateSpace sys = modal_model(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(quell::hsvd(sys));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_Hsvd)->Arg(40)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond)->Complexity();

void BM_HsvdLeading10(benchmark::State& state) {
  const StateSpace sys = modal_model(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(quell::hsvd(sys, 10));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_HsvdLeading10)
    ->Arg(200)
    ->Arg(400)
    ->Arg(800)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNSquared);

void BM_ReduceMatchDcTo10(benchmark::State& state) {
  const StateSpace sys = modal_model(state.range(0));
  const quell::ReductionOptions options{
      .method = quell::ReductionMethod::match_dc, .order = 10, .compute_hinf_error = false};
  for (auto _ : state) benchmark::DoNotOptimize(quell::reduce(sys, options));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ReduceMatchDcTo10)
    ->Arg(40)
    ->Arg(200)
    ->Arg(800)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();

}  // namespace
