// Benchmarks of Newmark integration (the transient reference of thesis sections 3.8–3.11): a
// fixed–free chain of n equal masses and springs (tridiagonal K and M, Rayleigh C), a force at the
// free end, its displacement as output, 1000 steps of 1e-4 s; and the normalized-RMS comparison
// of two 40-state modal models on 10^4 samples.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "quell/simulation/compare_models.hpp"
#include "quell/simulation/newmark.hpp"

namespace {

using quell::Matrix;
using quell::SecondOrderSystem;
using quell::TimeSeries;
using quell::Vector;
using Index = Eigen::Index;

SecondOrderSystem chain(Index n) {
  std::vector<Eigen::Triplet<double>> k, m;
  for (Index i = 0; i < n; ++i) {
    k.emplace_back(i, i, i + 1 < n ? 2e6 : 1e6);
    m.emplace_back(i, i, 1.0);
    if (i + 1 < n) {
      k.emplace_back(i, i + 1, -1e6);
      k.emplace_back(i + 1, i, -1e6);
    }
  }
  SecondOrderSystem s;
  s.K.resize(n, n);
  s.M.resize(n, n);
  s.K.setFromTriplets(k.begin(), k.end());
  s.M.setFromTriplets(m.begin(), m.end());
  s.C = 0.1 * s.M + 1e-6 * s.K;
  s.F = Matrix::Zero(n, 1);
  s.F(n - 1, 0) = 1.0;
  s.Cd = Matrix::Zero(1, n);
  s.Cd(0, n - 1) = 1.0;
  s.Cv = s.Ca = Matrix::Zero(1, n);
  s.base_displacement = s.base_velocity = s.base_acceleration = Matrix::Zero(1, 1);
  s.input_names = {"f"};
  s.output_names = {"tip"};
  return s;
}

TimeSeries input(Index samples, double h) {
  const Vector t = Vector::LinSpaced(samples, 0.0, h * static_cast<double>(samples - 1));
  return TimeSeries(t, t.array().sin().matrix(), "f");
}

void BM_NewmarkChain(benchmark::State& state) {
  const SecondOrderSystem s = chain(state.range(0));
  const TimeSeries u = input(1001, 1e-4);
  for (auto _ : state) benchmark::DoNotOptimize(quell::newmark(s, u));
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_NewmarkChain)->Arg(100)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

quell::StateSpace modal(Index modes, double gain) {
  Matrix A = Matrix::Zero(2 * modes, 2 * modes), B = Matrix::Zero(2 * modes, 1);
  Matrix C = Matrix::Zero(1, 2 * modes);
  for (Index k = 0; k < modes; ++k) {
    const double w = 50.0 * static_cast<double>((k + 1) * (k + 1));
    A(2 * k, 2 * k + 1) = 1.0;
    A(2 * k + 1, 2 * k) = -w * w;
    A(2 * k + 1, 2 * k + 1) = -1e-4 * w;
    B(2 * k + 1, 0) = gain * std::cos(static_cast<double>(k));
    C(0, 2 * k) = 1.0;
  }
  return quell::StateSpace(A, B, C).with_input_names({"f"}).with_output_names({"tip"});
}

void BM_CompareModels(benchmark::State& state) {
  const TimeSeries u = input(10000, 1e-4);
  const TimeSeries ref = quell::lsim(modal(20, 1.0), u, {.hold = quell::InputHold::foh});
  const std::vector<quell::StateSpace> models{modal(20, 1.0), modal(20, 1.1)};
  for (auto _ : state) benchmark::DoNotOptimize(quell::compare_models(ref, models, u, "tip"));
}
BENCHMARK(BM_CompareModels)->Unit(benchmark::kMillisecond);

}  // namespace
