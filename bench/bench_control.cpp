// Google Benchmarks of the control module: lqry (tip-like output weight Qy = 1e6, R = 1) on
// thesis-like unscaled modal models (ζ = 5e-5, ω log-spread over 50 .. 5e4 rad/s, 1 input on
// the velocity states, 1 output on the positions, seeded) of 40, 200 and 800 states; the checks
// (PBH tests, definiteness) and the Newton-refined CARE included; and quell::care alone.
#include <benchmark/benchmark.h>

#include <cmath>

#include "quell/control/augw.hpp"
#include "quell/control/hinfsyn.hpp"
#include "quell/control/lqr.hpp"
#include "quell/control/makeweight.hpp"
#include "quell/linalg/riccati.hpp"
#include "thesis_like_models.hpp"

namespace {

using quell::Matrix;
using quell::StateSpace;

StateSpace modal_model(Eigen::Index states) {
  return quell::bench::thesis_like_model(states, 1, 1);
}

void BM_Lqry(benchmark::State& state) {
  const StateSpace sys = modal_model(state.range(0));
  const Matrix Qy = Matrix::Constant(1, 1, 1e6), R = Matrix::Identity(1, 1);
  for (auto _ : state) benchmark::DoNotOptimize(quell::lqry(sys, Qy, R));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_Lqry)->Arg(40)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond)->Iterations(1);

// The bare Riccati solve on the same problem: the cost of lqr's checks is the difference.
void BM_Care(benchmark::State& state) {
  const StateSpace sys = modal_model(state.range(0));
  const Matrix Q = 1e6 * sys.C().transpose() * sys.C(), R = Matrix::Identity(1, 1);
  for (auto _ : state) benchmark::DoNotOptimize(quell::care(sys.A(), sys.B(), Q, R));
}
BENCHMARK(BM_Care)->Arg(40)->Arg(200)->Arg(800)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

namespace {

// hinfsyn on the mixed-sensitivity plant of a thesis-like model with inputs [d, u1, u2] and one
// output (disturbance form, Ws = makeweight(1e3, 10, 0.1), Wu = 0.01, sensor noise 1e-3): the
// assumption checks, ~20 SB10FD solves of the γ bisection (gamma_tol = 1e-3) and the verification
// (lft, poles, norm_hinf) included. 20 and 60 states (the 5-DOF arm's size).
void BM_Hinfsyn(benchmark::State& state) {
  const StateSpace G = quell::bench::thesis_like_model(state.range(0), 3, 1)
                           .with_input_groups({{"disturbance", {0}}});
  const StateSpace P = quell::augw(G, quell::makeweight(1e3, 10.0, 0.1), quell::weight_gain(1e-2),
                                   std::nullopt, {.sensor_noise = 1e-3});
  for (auto _ : state) benchmark::DoNotOptimize(quell::hinfsyn(P, 1, 2, {.gamma_tol = 1e-3}));
}
BENCHMARK(BM_Hinfsyn)->Arg(20)->Arg(60)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
