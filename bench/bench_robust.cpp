// Google Benchmarks of the robust module: μ bounds at 200 frequencies of a 70-state thesis-like
// modal loop M(s) (ζ = 5e-5, ω 50 .. 5e4 rad/s) for four blocks — complex scalars (AB13MD), real
// scalars (AB13MD with G, the lower bound's real sweeps), and repeated scalars (quell's own D/G
// minimization) — and mussv of one constant matrix per structure. Target (issue 19): < 1 s for
// the 200 frequencies. wcgain of an n-mass chain (a spring and a lumped mass uncertain, position
// feedback) on its default grid, and robstab of it with centred and skewed ranges. musyn (D–K
// iteration) of the 2L2JM's first four modes with an uncertain tip payload (0–0.2 kg) and mode-2
// (hinge-2) stiffness ±50 %, tip and joint angles measured: issue 19's target is under 60 s.
// robstab and monte_carlo of a model array of 8 such chains (the last spring 60–200, not in the
// LFT) on 1 and 2 threads.
#include <benchmark/benchmark.h>

#include <optional>
#include <random>
#include <string>
#include <utility>

#include "quell/analysis/freqresp.hpp"
#include "quell/reduction/modal_truncation.hpp"
#include "quell/robust/monte_carlo.hpp"
#include "quell/robust/monte_carlo_array.hpp"
#include "quell/robust/mussv.hpp"
#include "quell/robust/mussv_frequency.hpp"
#include "quell/robust/musyn.hpp"
#include "quell/robust/robstab.hpp"
#include "quell/robust/robstab_array.hpp"
#include "quell/robust/ucover.hpp"
#include "quell/robust/uncertain_model.hpp"
#include "quell/robust/wcgain.hpp"
#include "quell_test/modal_models.hpp"
#include "quell_test/two_link_uncertain.hpp"

namespace {

using quell::BlockStructure;

const char* const kStructures[] = {"1,1;1,1;1,1;1,1", "-1,0;-1,0;-1,0;-1,0", "2,0;-2,0;1,1;1,1"};

void BM_MussvFrequency200(benchmark::State& state) {
  const BlockStructure blocks = quell::parse_block_structure(kStructures[state.range(0)]);
  const quell::StateSpace M = quell::testing::thesis_like_model(
      70, quell::perturbation_rows(blocks), quell::perturbation_cols(blocks));
  const quell::Vector w = quell::logspace_frequencies(10.0, 1e5, 200);
  double peak = 0.0;
  for (auto _ : state) {
    const quell::MussvFrequencyResult r =
        quell::mussv_frequency(M, blocks, w, {.lower_everywhere = state.range(1) != 0});
    peak = r.peak_upper;
    benchmark::DoNotOptimize(peak);
  }
  state.SetLabel(std::string(kStructures[state.range(0)]) +
                 (state.range(1) != 0 ? ", lower bound everywhere" : ""));
}
// The second argument: 1 computes the lower bound at every frequency (the cost before the
// envelope skip).
BENCHMARK(BM_MussvFrequency200)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMillisecond);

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

// n unit masses in a chain (ground–k–m–k–…–m, k = 100), Rayleigh damping 0.05 M + 2e-3 K, the
// disturbance and the control force at the last mass, its position as e and y.
quell::SecondOrderSystem chain(Eigen::Index n) {
  quell::Matrix K = quell::Matrix::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    K(i, i) = i + 1 < n ? 200.0 : 100.0;
    if (i + 1 < n) K(i, i + 1) = K(i + 1, i) = -100.0;
  }
  const quell::Matrix M = quell::Matrix::Identity(n, n);
  quell::SecondOrderSystem s;
  s.M = M.sparseView();
  s.K = K.sparseView();
  s.C = quell::Matrix(0.05 * M + 2e-3 * K).sparseView();
  s.F = quell::Matrix::Zero(n, 2);
  s.F.row(n - 1).setOnes();
  s.Cd = quell::Matrix::Zero(2, n);
  s.Cd.col(n - 1).setOnes();
  s.Cv = s.Ca = quell::Matrix::Zero(2, n);
  s.base_displacement = s.base_velocity = s.base_acceleration = quell::Matrix::Zero(2, 2);
  s.input_names = {"d", "u"};
  s.output_names = {"e", "y"};
  return s;
}

void BM_WcgainChain(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  const quell::UncertainModel plant = quell::uncertain_second_order(
      chain(n), {quell::spring(quell::uncertain_range("k0", 100.0, 50.0, 150.0), 0, -1, n),
                 quell::lumped_mass(quell::uncertain_range("m1", 1.0, 0.5, 1.5), {1}, n)});
  const quell::StateSpace K = quell::StateSpace::gain(quell::Matrix::Constant(1, 1, 10.0));
  double gap = 0.0;
  for (auto _ : state) {
    gap = quell::wcgain(plant, K).gap();
    benchmark::DoNotOptimize(gap);
  }
  state.counters["gap"] = gap;
}
BENCHMARK(BM_WcgainChain)->Arg(3)->Arg(10)->Unit(benchmark::kMillisecond);

// robstab of the chain under the same K with the spring k0 and a loop delay of at most 10 ms at
// the command (add_loop_delay: blocks "-1,0;1,1"), and its Monte Carlo with Padé delays (200
// samples): the margin and the stable count as counters.
void BM_RobstabChainWithDelay(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  const quell::UncertainModel plant = quell::add_loop_delay(
      quell::uncertain_second_order(
          chain(n), {quell::spring(quell::uncertain_range("k0", 100.0, 50.0, 150.0), 0, -1, n)}),
      {.name = "delay", .max_delay = 0.01, .inputs = {1}});
  const quell::StateSpace K = quell::StateSpace::gain(quell::Matrix::Constant(1, 1, 10.0));
  double margin = 0.0;
  int stable = 0;
  for (auto _ : state) {
    margin = quell::robstab(plant, K).margin.lower;
    stable = quell::monte_carlo(plant, K, {.samples = 200}).stable_count;
    benchmark::DoNotOptimize(margin);
  }
  state.counters["margin"] = margin;
  state.counters["stable"] = stable;
}
BENCHMARK(BM_RobstabChainWithDelay)->Arg(3)->Arg(10)->Unit(benchmark::kMillisecond);

// The array of 8 n-mass chains with k0 ∈ [50, 150] uncertain and the last spring (between the
// last two masses) 60, 80, …, 200 (the array's variable), under u = −10 y.
quell::UncertainModelArray chain_array(Eigen::Index n) {
  quell::UncertainModelArray array{.variables = {"k_last"}};
  for (int i = 0; i < 8; ++i) {
    quell::SecondOrderSystem s = chain(n);
    const double k = 60.0 + 20.0 * i, change = k - 100.0;
    quell::Matrix K = quell::Matrix(s.K);
    K.bottomRightCorner(2, 2) += change * (quell::Matrix(2, 2) << 1.0, -1.0, -1.0, 1.0).finished();
    s.K = K.sparseView();
    array.members.push_back(quell::uncertain_second_order(
        s, {quell::spring(quell::uncertain_range("k0", 100.0, 50.0, 150.0), 0, -1, n)}));
    array.values.push_back({k});
  }
  return array;
}

// Arg 0: robstab (the array's margin as counter), 1: monte_carlo of 200 samples per member (the
// pooled stable count); arg 1 the threads.
void BM_ModelArray8(benchmark::State& state) {
  const quell::UncertainModelArray array = chain_array(10);
  const quell::StateSpace K = quell::StateSpace::gain(quell::Matrix::Constant(1, 1, 10.0));
  const int threads = int(state.range(1));
  double figure = 0.0;
  for (auto _ : state) {
    figure = state.range(0) == 0
                 ? quell::robstab(array, K, {}, threads).lower
                 : quell::monte_carlo(array, K, {.samples = 200}, threads).stable_count;
    benchmark::DoNotOptimize(figure);
  }
  state.counters[state.range(0) == 0 ? "margin" : "stable"] = figure;
}
BENCHMARK(BM_ModelArray8)->ArgsProduct({{0, 1}, {1, 2}})->Unit(benchmark::kMillisecond);

// robstab of the same chain (K on the last output and input) with the ranges grown about nominals
// off their centres (the level search, robstab.cpp) against the centred ranges (one sweep):
// arg 1 puts each nominal at its range's lower end.
void BM_RobstabChainSkewed(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  const bool skewed = state.range(1) == 1;
  const double lower = skewed ? 100.0 : 50.0, upper = skewed ? 200.0 : 150.0;
  const quell::UncertainModel plant = quell::uncertain_second_order(
      chain(n), {quell::spring(quell::uncertain_range("k0", 100.0, lower, upper), 0, -1, n),
                 quell::lumped_mass(quell::uncertain_range("m1", 1.0, lower / 100.0, upper / 100.0),
                                    {1}, n)});
  const quell::StateSpace K = quell::StateSpace::gain(quell::Matrix::Constant(1, 1, 10.0));
  double margin = 0.0;
  for (auto _ : state) {
    margin = quell::robstab(plant, K).margin.lower;
    benchmark::DoNotOptimize(margin);
  }
  state.counters["margin"] = margin;
}
BENCHMARK(BM_RobstabChainSkewed)->ArgsProduct({{3, 10}, {0, 1}})->Unit(benchmark::kMillisecond);

// The 2L2JM design model (4 modes, 8 states) of quell_test/two_link_uncertain.hpp, D scales of
// order 4 fitted on 0.1–1e4 rad/s (P's default_frequencies, from 1e-3 rad/s, left only constant
// scales; musyn's own default grid, musyn_frequencies, does not: docs/robust.md).
// musyn of a 2L2JM plant with the test's blocks, 3 measurements and 2 controls, D scales of
// `order` on 0.1–1e4 rad/s; its history and stop reason as counters and label.
quell::MusynResult musyn_two_link(benchmark::State& state, const quell::StateSpace& P, int order) {
  const BlockStructure blocks = quell::parse_block_structure(quell::testing::kTwoLinkBlocks);
  std::optional<quell::MusynResult> r;
  for (auto _ : state) {
    r.emplace(
        quell::musyn(P, blocks, 3, 2,
                     {.frequencies = quell::logspace_frequencies(0.1, 1e4, 100), .order = order}));
    benchmark::DoNotOptimize(std::as_const(r->peak_mu));  // the const overload: reads only
  }
  state.counters["iterations"] = double(r->history.size());
  state.counters["mu_first"] = r->history.front().peak_mu;
  state.counters["mu_best"] = r->peak_mu;
  state.SetLabel(std::string(quell::to_string(r->stop)) + " " + r->stop_message);
  return *std::move(r);
}

void BM_MusynTwoLink(benchmark::State& state) {
  const quell::MusynResult r =
      musyn_two_link(state, quell::testing::two_link_performance_plant(4), 4);
  state.counters["mu_last"] = r.history.back().peak_mu;
  state.counters["gamma_first"] = r.history.front().gamma;
}
BENCHMARK(BM_MusynTwoLink)->Unit(benchmark::kSecond)->Iterations(1);

// The μ design of docs/robust.md: the 8-mode (16-state) design model with today's roll-off Wu
// on the torques (two_link_roll_off_plant), D scales of order 2 on 0.1–1e4 rad/s (as the test).
void BM_MusynTwoLinkRollOff(benchmark::State& state) {
  const quell::MusynResult r = musyn_two_link(state, quell::testing::two_link_roll_off_plant(8), 2);
  state.counters["controller_states"] = double(r.K.nx());
}
BENCHMARK(BM_MusynTwoLinkRollOff)->Unit(benchmark::kSecond)->Iterations(1);

// The additive cover of the neglected modes of a thesis-like model (ζ = 5e-5, 50–5e4 rad/s, one
// input and output) truncated to its first quarter of modes: the default grid (200 points and
// each resonance's half-power band) and W of order 4.
void BM_UcoverNeglectedModes(benchmark::State& state) {
  const quell::StateSpace full = quell::testing::thesis_like_model(state.range(0), 1, 1);
  const quell::StateSpace reduced = quell::modal_truncation(full, state.range(0) / 8);
  std::optional<quell::UncertaintyCover> c;
  for (auto _ : state) {
    c.emplace(quell::ucover(reduced, {full}, {.order = 4}));
    benchmark::DoNotOptimize(std::as_const(c->min_ratio));
  }
  state.counters["frequencies"] = double(c->frequency.size());
  state.counters["weight_peak_over_envelope_peak"] = c->weight.maxCoeff() / c->envelope.maxCoeff();
}
BENCHMARK(BM_UcoverNeglectedModes)->Arg(40)->Arg(160)->Unit(benchmark::kMillisecond);

}  // namespace
