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
#include "quell/reduction/unstable_balred.hpp"
#include "quell/reduction/weighted_balred.hpp"
#include "quell_test/modal_models.hpp"

namespace {

using quell::Matrix;
using quell::StateSpace;

StateSpace modal_model(Eigen::Index states) {
  return quell::testing::thesis_like_model(states, 2, 2);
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

namespace {

// MATLAB balred of an unstable plant: the thesis-like model plus two unstable poles (1 and
// 2 rad/s, in parallel), split by TB01KD, the stable part reduced to 10 states.
StateSpace with_unstable_poles(Eigen::Index states) {
  const StateSpace G = modal_model(states);
  const Eigen::Index n = G.nx();
  Matrix A = Matrix::Zero(n + 2, n + 2), B(n + 2, G.nu()), C(G.ny(), n + 2);
  A.topLeftCorner(n, n) = G.A();
  A(n, n) = 1.0;
  A(n + 1, n + 1) = 2.0;
  B << G.B(), Matrix::Ones(2, G.nu());
  C << G.C(), Matrix::Ones(G.ny(), 2);
  return StateSpace(A, B, C);
}

void BM_BalredUnstableTo12(benchmark::State& state) {
  const StateSpace sys = with_unstable_poles(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(
        quell::balred_unstable(sys, {.method = quell::ModredMethod::truncate, .order = 12}));
}
BENCHMARK(BM_BalredUnstableTo12)->Arg(40)->Arg(200)->Unit(benchmark::kMillisecond);

// quell reduce of the same unstable plant (a modal A: the unstable 1×1 blocks split off with the
// rigid selection, the stable part reduced by matched DC), beside balred_unstable's TB01KD split.
void BM_ReduceUnstableTo12(benchmark::State& state) {
  const StateSpace sys = with_unstable_poles(state.range(0));
  quell::ReductionOptions options{.method = quell::ReductionMethod::match_dc, .order = 12};
  options.compute_hinf_error = false;
  for (auto _ : state) benchmark::DoNotOptimize(quell::reduce(sys, options));
}
BENCHMARK(BM_ReduceUnstableTo12)->Arg(40)->Arg(200)->Unit(benchmark::kMillisecond);

// Frequency-weighted balanced truncation (AB09ID, Enns) to 10 states with a first-order input
// weight 100/(s + 100) on each input.
void BM_WeightedBalredTo10(benchmark::State& state) {
  const StateSpace sys = modal_model(state.range(0));
  const StateSpace W(-100.0 * Matrix::Identity(2, 2), 100.0 * Matrix::Identity(2, 2),
                     Matrix::Identity(2, 2), Matrix::Zero(2, 2));
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::weighted_balred(sys, {.order = 10, .input_weight = W}));
}
BENCHMARK(BM_WeightedBalredTo10)->Arg(40)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace
