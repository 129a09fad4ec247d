// Google Benchmarks of the analysis module on thesis-like lightly damped modal models
// (ζ = 5e-5, ω log-spread over 50 .. 5e4 rad/s, seeded B and C), and the H∞ norm on the models of
// issue 16 (ζ = 5e-5, ω log-uniform in 5 .. 5000 rad/s, 3 inputs, 1 output).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "quell/analysis/descriptor_analysis.hpp"
#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/gram.hpp"
#include "quell/analysis/norm_hinf_difference.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/linalg/linf_norm.hpp"
#include "quell_test/modal_models.hpp"

namespace {

using quell::Matrix;
using quell::StateSpace;

StateSpace modal_model(Eigen::Index modes, Eigen::Index inputs, Eigen::Index outputs) {
  return quell::testing::thesis_like_model_dense_io(modes, inputs, outputs);
}

void BM_Bode200States1000Frequencies(benchmark::State& state) {
  const StateSpace sys = modal_model(100, 2, 2);
  const quell::Vector w = quell::logspace_frequencies(10.0, 1e5, 1000);
  for (auto _ : state) benchmark::DoNotOptimize(quell::bode(sys, w));
}
BENCHMARK(BM_Bode200States1000Frequencies)->Unit(benchmark::kMillisecond);

// A dense realization of the same model (x → T x) at state.range(0) frequencies: below n/2
// points freqresp takes the Hessenberg path (TB05AD), from n/2 the block diagonal one (MB03RD,
// then the residue form); the per-point times of the two sides set kBlockPointsPerState.
void BM_FreqrespDense200States(benchmark::State& state) {
  const StateSpace sys = quell::testing::similarity_transformed(modal_model(100, 2, 2), 3);
  const quell::Vector w = quell::logspace_frequencies(10.0, 1e5, state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(quell::freqresp(sys, w));
}
BENCHMARK(BM_FreqrespDense200States)
    ->Arg(20)
    ->Arg(99)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);

void BM_NormHinf60States(benchmark::State& state) {
  const StateSpace sys = modal_model(30, 3, 2);
  for (auto _ : state) benchmark::DoNotOptimize(quell::norm_hinf(sys));
}
BENCHMARK(BM_NormHinf60States)->Unit(benchmark::kMillisecond);

// The models of issue 16: `modes` modes with ω log-uniform in 5 .. 5000 rad/s, ζ = 5e-5, B (3
// inputs) and C (1 output) standard normal, seeded.
StateSpace issue_model(Eigen::Index modes) {
  return quell::testing::random_modal_model(modes, 5e-5, 5.0, 5000.0, 3, 1, 16);
}

using quell::testing::similarity_transformed;

// The modal H∞ search at 200, 800 and 2000 states (AB13DD fails on the first after 25 s).
void BM_NormHinfModal(benchmark::State& state) {
  const StateSpace sys = issue_model(state.range(0) / 2);
  for (auto _ : state) benchmark::DoNotOptimize(quell::norm_hinf(sys));
}
BENCHMARK(BM_NormHinfModal)->Arg(200)->Arg(800)->Arg(2000)->Unit(benchmark::kMillisecond);

// A reduced model of issue_model(400) as in a reduction to 10 states: the five lowest modes of
// G_osc with 0.1 % frequency errors in a dense realization.
StateSpace five_lowest_modes(const StateSpace& full) {
  std::vector<Eigen::Index> states;
  std::vector<std::pair<double, Eigen::Index>> omega;
  for (Eigen::Index k = 0; k < full.nx() / 2; ++k)
    omega.emplace_back(-full.A()(2 * k + 1, 2 * k), k);
  std::sort(omega.begin(), omega.end());
  for (int i = 0; i < 5; ++i) {
    states.push_back(2 * omega[std::size_t(i)].second);
    states.push_back(2 * omega[std::size_t(i)].second + 1);
  }
  Matrix Ar = full.A()(states, states);
  for (Eigen::Index k = 0; k < 10; k += 2) Ar(k + 1, k) *= 1.002;
  return similarity_transformed(
      StateSpace(Ar, full.B()(states, Eigen::all), full.C()(Eigen::all, states), full.D()), 3);
}

// The error system G_osc − G_red of a reduction to 10 states formed as quell::parallel forms it:
// blkdiag(A_osc modal 800 states, A_red dense 10×10), C_red negated.
void BM_NormHinfErrorSystem800Plus10(benchmark::State& state) {
  const StateSpace full = issue_model(400);
  const StateSpace reduced = five_lowest_modes(full);
  Matrix A = Matrix::Zero(810, 810), B(810, 3), C(1, 810);
  A.topLeftCorner(800, 800) = full.A();
  A.bottomRightCorner(10, 10) = reduced.A();
  B << full.B(), reduced.B();
  C << full.C(), -reduced.C();
  const StateSpace error(A, B, C);
  for (auto _ : state) benchmark::DoNotOptimize(quell::norm_hinf(error));
}
BENCHMARK(BM_NormHinfErrorSystem800Plus10)->Unit(benchmark::kMillisecond);

// The same norm by norm_hinf_difference(G_osc, G_red), which does not form the error system.
void BM_NormHinfDifference800Minus10(benchmark::State& state) {
  const StateSpace full = issue_model(400);
  const StateSpace reduced = five_lowest_modes(full);
  for (auto _ : state) benchmark::DoNotOptimize(quell::norm_hinf_difference(full, reduced));
}
BENCHMARK(BM_NormHinfDifference800Minus10)->Unit(benchmark::kMillisecond);

// A general (non-modal) 60-state model: norm_hinf goes to linf_norm (AB13DD); the level-set
// fallback alone on the same model.
void BM_NormHinf60StatesGeneral(benchmark::State& state) {
  const StateSpace sys = similarity_transformed(modal_model(30, 3, 2), 5);
  for (auto _ : state) benchmark::DoNotOptimize(quell::norm_hinf(sys));
}
BENCHMARK(BM_NormHinf60StatesGeneral)->Unit(benchmark::kMillisecond);

void BM_LinfNormLevelSet60StatesGeneral(benchmark::State& state) {
  const StateSpace sys = similarity_transformed(modal_model(30, 3, 2), 5);
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::linf_norm_level_set(sys.A(), sys.B(), sys.C(), sys.D()));
}
BENCHMARK(BM_LinfNormLevelSet60StatesGeneral)->Unit(benchmark::kMillisecond);

// The Hamiltonian level-set iteration on the modal models of BM_NormHinfModal: what certifying
// them by the Hamiltonian would cost (norm_hinf does not: the grid is cheaper at every size).
void BM_LinfNormLevelSetModal(benchmark::State& state) {
  const StateSpace sys = issue_model(state.range(0) / 2);
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::linf_norm_level_set(sys.A(), sys.B(), sys.C(), sys.D()));
}
BENCHMARK(BM_LinfNormLevelSetModal)->Arg(60)->Arg(200)->Unit(benchmark::kMillisecond);

// AB13DD on the 60-state modal model of BM_NormHinf60States: what norm_hinf cost before the
// modal search.
void BM_LinfNormAb13dd60StatesModal(benchmark::State& state) {
  const StateSpace sys = modal_model(30, 3, 2);
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::linf_norm(sys.A(), sys.B(), sys.C(), sys.D()));
}
BENCHMARK(BM_LinfNormAb13dd60StatesModal)->Unit(benchmark::kMillisecond);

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

namespace {

// A descriptor model (E = I + 0.1·randn/√n, A = E·A_modal) of n states: its poles (QZ, DGGEV)
// and its controllability Gramian (SG03AD), against the explicit model's BM_Gram60States.
quell::DescriptorSystem descriptor_model(Eigen::Index modes) {
  const StateSpace sys = modal_model(modes, 2, 2);
  const Eigen::Index n = sys.nx();
  std::mt19937 generator(9);
  std::normal_distribution<double> normal;
  Matrix E = Matrix::Identity(n, n);
  for (auto& x : E.reshaped()) x += 0.1 * normal(generator) / std::sqrt(double(n));
  return quell::DescriptorSystem(E, E * sys.A(), E * sys.B(), sys.C(), sys.D());
}

void BM_DescriptorPoles(benchmark::State& state) {
  const quell::DescriptorSystem sys = descriptor_model(state.range(0) / 2);
  for (auto _ : state) benchmark::DoNotOptimize(quell::poles(sys));
}
BENCHMARK(BM_DescriptorPoles)->Arg(60)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_DescriptorGram(benchmark::State& state) {
  const quell::DescriptorSystem sys = descriptor_model(state.range(0) / 2);
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::gram(sys, quell::GramianType::controllability));
}
BENCHMARK(BM_DescriptorGram)->Arg(60)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace
