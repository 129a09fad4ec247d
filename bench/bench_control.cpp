// Google Benchmarks of the control module: lqry (tip-like output weight Qy = 1e6, R = 1) on
// thesis-like unscaled modal models (ζ = 5e-5, ω log-spread over 50 .. 5e4 rad/s, 1 input on
// the velocity states, 1 output on the positions, seeded) of 40, 200 and 800 states; the checks
// (PBH tests, definiteness) and the Newton-refined CARE included; and quell::care alone.
#include <benchmark/benchmark.h>

#include <cmath>

#include "quell/control/augw.hpp"
#include "quell/control/h2syn.hpp"
#include "quell/control/hinfsyn.hpp"
#include "quell/control/lqr.hpp"
#include "quell/control/makeweight.hpp"
#include "quell/linalg/riccati.hpp"
#include "quell/lti/c2d.hpp"
#include "quell_test/modal_models.hpp"

namespace {

using quell::Matrix;
using quell::StateSpace;

StateSpace modal_model(Eigen::Index states) {
  return quell::testing::thesis_like_model(states, 1, 1);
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
  const StateSpace G = quell::testing::thesis_like_model(state.range(0), 3, 1)
                           .with_input_groups({{"disturbance", {0}}});
  const StateSpace P = quell::augw(G, quell::makeweight(1e3, 10.0, 0.1), quell::weight_gain(1e-2),
                                   std::nullopt, {.sensor_noise = 1e-3});
  for (auto _ : state) benchmark::DoNotOptimize(quell::hinfsyn(P, 1, 2, {.gamma_tol = 1e-3}));
}
BENCHMARK(BM_Hinfsyn)->Arg(20)->Arg(60)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

namespace {

// The BM_Hinfsyn plant discretized (zoh, Ts = 1e-4, below the fastest mode's period 1.3e-4):
// the γ bisection with SLICOT SB10DD at each γ (gamma_tol = 1e-3), verification included.
void BM_HinfsynDiscrete(benchmark::State& state) {
  const StateSpace G = quell::testing::thesis_like_model(state.range(0), 3, 1)
                           .with_input_groups({{"disturbance", {0}}});
  const StateSpace P =
      quell::c2d(quell::augw(G, quell::makeweight(1e3, 10.0, 0.1), quell::weight_gain(1e-2),
                             std::nullopt, {.sensor_noise = 1e-3}),
                 1e-4);
  for (auto _ : state) benchmark::DoNotOptimize(quell::hinfsyn(P, 1, 2, {.gamma_tol = 1e-3}));
}
BENCHMARK(BM_HinfsynDiscrete)->Arg(20)->Arg(60)->Unit(benchmark::kMillisecond)->Iterations(1);

// One suboptimal solve at a fixed γ (10× the optimum's order) on the continuous plant.
void BM_HinfsynFixedGamma(benchmark::State& state) {
  const StateSpace G = quell::testing::thesis_like_model(state.range(0), 3, 1)
                           .with_input_groups({{"disturbance", {0}}});
  const StateSpace P = quell::augw(G, quell::makeweight(1e3, 10.0, 0.1), quell::weight_gain(1e-2),
                                   std::nullopt, {.sensor_noise = 1e-3});
  const double gamma = 10.0 * quell::hinfsyn(P, 1, 2).gamma;
  for (auto _ : state) benchmark::DoNotOptimize(quell::hinfsyn(P, 1, 2, {.gamma = gamma}));
}
BENCHMARK(BM_HinfsynFixedGamma)->Arg(20)->Arg(60)->Unit(benchmark::kMillisecond);

// H2 synthesis (SB10HD / SB10ED) on a mixed-sensitivity plant with a strictly proper Ws (D11 = 0):
// the assumption checks, the two Riccati equations, lft, poles and norm_h2.
StateSpace h2_plant(Eigen::Index states, double Ts) {
  const StateSpace G =
      quell::testing::thesis_like_model(states, 3, 1).with_input_groups({{"disturbance", {0}}});
  const StateSpace Ws(-Matrix::Constant(1, 1, 10.0), Matrix::Constant(1, 1, 10.0),
                      Matrix::Identity(1, 1), Matrix::Zero(1, 1));
  const StateSpace P =
      quell::augw(G, Ws, quell::weight_gain(1e-2), std::nullopt, {.sensor_noise = 1e-3});
  return Ts > 0.0 ? quell::c2d(P, Ts) : P;
}

void BM_H2syn(benchmark::State& state) {
  const StateSpace P = h2_plant(state.range(0), 0.0);
  for (auto _ : state) benchmark::DoNotOptimize(quell::h2syn(P, 1, 2));
}
BENCHMARK(BM_H2syn)->Arg(20)->Arg(60)->Unit(benchmark::kMillisecond);

void BM_H2synDiscrete(benchmark::State& state) {
  const StateSpace P = h2_plant(state.range(0), 1e-4);
  for (auto _ : state) benchmark::DoNotOptimize(quell::h2syn(P, 1, 2));
}
BENCHMARK(BM_H2synDiscrete)->Arg(20)->Arg(60)->Unit(benchmark::kMillisecond);

}  // namespace
