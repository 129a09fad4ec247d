// Benchmarks of the fem and modal modules: assembly (about 1e4, 1e5, 1e6 DOFs, 1 and 2 threads;
// the lattice at 1e6) and the lowest 30 modes (sparse shift-invert Lanczos, 1e4 and 1e5 DOFs) of
// the 3D frames of grillage.hpp — a square grillage of m × m nodes 1 m apart in the x–y plane,
// steel tube links meshed into e elements each, clamped at the four corners.
// Peak memory of one assembly: /usr/bin/time -v build/release/bench/bench_fem
//   --benchmark_filter='BM_Assemble3dFrame/1000000/2' (minus the ~0.1 GB of the parsed structure).
#include <benchmark/benchmark.h>

#include <map>

#include "grillage.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/modal_assurance.hpp"

namespace {

using quell::bench::grillage_size;
using quell::bench::grillage_yaml;

const quell::fem::FeModel& grillage(long dofs) {
  static std::map<long, quell::fem::FeModel> models;
  if (!models.contains(dofs)) {
    const auto [m, e] = grillage_size(dofs);
    models.emplace(dofs, quell::fem::assemble(quell::fem::parse_structure(grillage_yaml(m, e))));
  }
  return models.at(dofs);
}

// Times the assembly of the frame grillage_yaml(m, e) with state.range(1) threads; the structure
// file is parsed once, outside the timing.
void time_assembly(benchmark::State& state, int m, int e) {
  const quell::fem::Structure s = quell::fem::parse_structure(grillage_yaml(m, e));
  Eigen::Index dofs = 0;
  for (auto _ : state) {
    const quell::fem::FeModel fe = quell::fem::assemble(s, {.threads = int(state.range(1))});
    dofs = fe.dofs.size();
  }
  state.counters["dofs"] = double(dofs);
}

// Arguments: about `dofs`, threads.
void BM_Assemble3dFrame(benchmark::State& state) {
  const auto [m, e] = grillage_size(state.range(0));
  time_assembly(state, m, e);
}
BENCHMARK(BM_Assemble3dFrame)
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The lattice of about 1e6 DOFs (71 × 71 nodes, 18 elements per link): many junctions, a larger
// kinematic problem for the rigid-body modes.
void BM_AssembleLattice(benchmark::State& state) {
  const auto [m, e] = quell::bench::lattice_size(state.range(0));
  time_assembly(state, m, e);
}
BENCHMARK(BM_AssembleLattice)->Args({1000000, 2})->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_Lowest30Modes3dFrame(benchmark::State& state) {
  const quell::fem::FeModel& fe = grillage(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(
        quell::modal_analysis(fe, {.modes = 30, .method = quell::EigenMethod::sparse}));
  state.counters["dofs"] = double(fe.dofs.size());
}
BENCHMARK(BM_Lowest30Modes3dFrame)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// Mode tracking between two poses: MAC of range(0) modes on 3000 DOFs against the same modes in
// reverse order, slightly perturbed, and their pairing.
void BM_MacAndPairing(benchmark::State& state) {
  const Eigen::Index modes = state.range(0);
  const quell::Matrix a = quell::Matrix::Random(3000, modes);
  const quell::Matrix b = a.rowwise().reverse() + 0.01 * quell::Matrix::Random(3000, modes);
  for (auto _ : state) benchmark::DoNotOptimize(quell::pair_modes(quell::modal_assurance(a, b)));
}
BENCHMARK(BM_MacAndPairing)->Arg(10)->Arg(50)->Unit(benchmark::kMicrosecond);

}  // namespace
