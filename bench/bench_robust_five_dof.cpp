// Google Benchmark of μ over frequency for the 5-DOF arm's loop (issue 19's speed target: μ
// bounds at 200 frequencies for the 5-DOF loop, ≈70 states, 4 blocks, under 1 s): today's
// roll-off H∞ design (15 states, thesis_designs.hpp) around the full 58-state plant with the
// frequencies of modes 3 and 8 ±5 %, mode 3's damping 5e-5…0.02 (three real scalars) and the
// 2 ms delay cover on both moments (a repeated complex scalar), quell_test/five_dof_uncertain.hpp:
// 75 states, "-1,0;-1,0;-1,0;2,0". The certificate over all frequencies (mu_interval_bound)
// of the same design with mode 4's frequency ±5 % alone, the case a grid overestimates
// (docs/robust.md): its bound (1/0.214 from the poles), intervals and μ evaluations.
#include <benchmark/benchmark.h>

#include <utility>

#include "quell/analysis/freqresp.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/robust/mu_interval_bound.hpp"
#include "quell/robust/mussv_frequency.hpp"
#include "quell_test/five_dof_uncertain.hpp"
#include "quell_test/thesis_designs.hpp"
#include "quell_test/uncertain_loops.hpp"

namespace {

void BM_MussvFrequencyFiveDof200(benchmark::State& state) {
  const quell::UncertainModel arm =
      quell::testing::control_channels(quell::testing::uncertain_five_dof(
          quell::testing::kFiveDofAllModes,
          {.payload = false, .frequency_modes = {3, 8}, .damping_modes = {3}}));
  const quell::StateSpace M =
      quell::lft(quell::testing::with_moment_delay(arm, quell::testing::kFiveDofMaxDelay).P,
                 quell::testing::five_dof_hinf(false).controller);
  quell::BlockStructure blocks = arm.blocks();
  blocks.push_back({.kind = quell::BlockKind::repeated_complex, .rows = 2, .cols = 2});
  const quell::Vector w = quell::logspace_frequencies(1.0, 1e4, 200);
  double peak = 0.0;
  for (auto _ : state) {
    peak = quell::mussv_frequency(M, blocks, w).peak_upper;
    benchmark::DoNotOptimize(std::as_const(peak));
  }
  state.counters["states"] = double(M.nx());
  state.counters["peak_upper"] = peak;
}
BENCHMARK(BM_MussvFrequencyFiveDof200)->Unit(benchmark::kMillisecond);

void BM_MuIntervalBoundFiveDofModeFour(benchmark::State& state) {
  const quell::UncertainModel arm =
      quell::testing::control_channels(quell::testing::uncertain_five_dof(
          quell::testing::kFiveDofAllModes, {.payload = false, .frequency_modes = {4}}));
  const quell::StateSpace M = quell::lft(arm.P, quell::testing::five_dof_hinf(false).controller);
  // Started as robstab starts it, from the peak of the upper bound on the default grid.
  const double start =
      quell::mussv_frequency(M, arm.blocks(), quell::default_frequencies(M, 200)).peak_upper;
  quell::MuIntervalCertificate c;
  for (auto _ : state) {
    c = quell::mu_interval_bound(M, arm.blocks(), {.start = start});
    benchmark::DoNotOptimize(c.bound);
  }
  state.counters["states"] = double(M.nx());
  state.counters["bound"] = c.bound;
  state.counters["intervals"] = c.intervals;
  state.counters["evaluations"] = c.evaluations;
}
BENCHMARK(BM_MuIntervalBoundFiveDofModeFour)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
