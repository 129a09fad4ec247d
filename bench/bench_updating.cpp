// Benchmarks of the updating module (FE model updating by the sensitivity method, Friswell and
// Mottershead 1995, ch. 7): a steel grillage of grillage.hpp (4 × 4 nodes, 20 elements per link:
// 2832 DOFs, 3D) with a 5 kg lumped mass on an inner node; its E and the mass fitted from a 30 %
// softer, 40 % lighter start to the first 8 frequencies of the true structure (Ceres, sparse
// Lanczos solves, analytic sensitivities), and one sensitivity evaluation alone.
#include <benchmark/benchmark.h>

#include <numbers>
#include <numeric>

#include "grillage.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"
#include "quell/fem/structure_parameter.hpp"
#include "quell/updating/eigenvalue_sensitivity.hpp"
#include "quell/updating/model_updating.hpp"

namespace {

constexpr int kTargets = 8;

quell::fem::Structure grillage_with_mass() {
  return quell::fem::parse_structure(quell::bench::grillage_yaml(4, 20) +
                                     "masses:\n  - {at: n1_1, mass: 5}\n");
}

// The first kTargets flexible frequencies of s.
quell::UpdateTargets frequencies_of(const quell::fem::Structure& s) {
  const quell::ModalSolution modes =
      quell::modal_analysis(quell::fem::assemble(s), {.modes = kTargets});
  quell::UpdateTargets t;
  for (int i = 0; i < kTargets; ++i)
    t.targets.push_back({.frequency = modes.omega(i) / (2.0 * std::numbers::pi)});
  return t;
}

void BM_UpdateGrillage(benchmark::State& state) {
  const quell::fem::Structure truth = grillage_with_mass();
  const quell::UpdateTargets targets = frequencies_of(truth);
  quell::fem::Structure start = truth;
  const std::vector<quell::ParameterBounds> bounds = {
      {quell::fem::parse_structure_parameter(start, "materials.steel.E"), 1e11, 4e11},
      {quell::fem::parse_structure_parameter(start, "masses[0].mass"), 0.0, 20.0}};
  quell::fem::set_parameter_value(start, bounds[0].parameter, 0.7 * 2.1e11);
  quell::fem::set_parameter_value(start, bounds[1].parameter, 3.0);
  quell::UpdateResult r;
  for (auto _ : state) r = quell::update_structure(start, bounds, targets);
  state.counters["dofs"] = double(quell::fem::assemble(truth).dofs.size());
  state.counters["iterations"] = r.iterations;
  state.counters["E_error"] = std::abs(r.parameters[0].fitted / 2.1e11 - 1.0);
  state.counters["mass_error"] = std::abs(r.parameters[1].fitted / 5.0 - 1.0);
}
BENCHMARK(BM_UpdateGrillage)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(1);

// One Jacobian's worth: the sensitivities of 8 modes to 2 parameters (4 assemblies, 4 products).
void BM_SensitivitiesGrillage(benchmark::State& state) {
  const quell::fem::Structure s = grillage_with_mass();
  const quell::ModalSolution modes = quell::modal_analysis(quell::fem::assemble(s), {.modes = 8});
  const std::vector<quell::fem::StructureParameter> p = {
      quell::fem::parse_structure_parameter(s, "materials.steel.E"),
      quell::fem::parse_structure_parameter(s, "masses[0].mass")};
  std::vector<int> indices(8);
  std::iota(indices.begin(), indices.end(), 0);
  for (auto _ : state) benchmark::DoNotOptimize(quell::mode_sensitivities(s, modes, indices, p));
}
BENCHMARK(BM_SensitivitiesGrillage)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
