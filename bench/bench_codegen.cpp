// Benchmarks of the generated controller code (issue 8): one step of the float32 C99 code,
// compiled with the system compiler (cc -O2) and loaded with dlopen, for seeded lightly damped
// modal controllers of n = 4, 12 and 24 states (1 measurement, 2 commands) in the modal and the
// balanced realization, next to the reference: the same realization stepped in double by
// quell::StateSpaceController (Eigen, dense). Instruction counts per step: bench/callgrind_step.sh.
// The fixed-point code generation (issue 23): the ℓ1 scaling (fixed_point_scaling, Q15 and Q31)
// and the emitter (emit_fixed_point_c99), next to the float32 bound and emitter of the same
// realization (their float counterparts: the same impulse-response sums, the same rows).
#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "quell/codegen/c99_emitter.hpp"
#include "quell/codegen/compiled_controller.hpp"
#include "quell/codegen/fixed_point_emitter.hpp"
#include "quell/codegen/fixed_point_scaling.hpp"
#include "quell/codegen/float32_error_bound.hpp"
#include "quell/lti/c2d.hpp"

namespace {

using quell::Matrix;
using quell::StateSpace;
using quell::Vector;
using quell::codegen::RealizationForm;

constexpr double kBenchTs = 1e-3;  // s

// n/2 modes, ω log-spaced over 5..300 rad/s, ζ = 0.05, B and C standard normal (seed 2026).
StateSpace seeded_controller(Eigen::Index n) {
  std::mt19937 generator(2026);
  std::normal_distribution<double> normal;
  Matrix A = Matrix::Zero(n, n), B(n, 1), C(2, n);
  for (Eigen::Index k = 0; k < n / 2; ++k) {
    const double w = 5.0 * std::pow(60.0, double(k) / double(std::max<Eigen::Index>(n / 2 - 1, 1)));
    A(2 * k, 2 * k + 1) = 1.0;
    A(2 * k + 1, 2 * k) = -w * w;
    A(2 * k + 1, 2 * k + 1) = -2.0 * 0.05 * w;
  }
  for (double& b : B.reshaped()) b = normal(generator);
  for (double& c : C.reshaped()) c = normal(generator);
  return StateSpace(A, B, C, Matrix::Zero(2, 1));
}

// The generated code in a temporary directory, built and loaded.
struct Generated {
  std::filesystem::path dir;
  quell::codegen::ControllerRealization realization;
  std::unique_ptr<quell::codegen::CompiledController> controller;
  Generated(Eigen::Index n, RealizationForm form)
      : realization(quell::codegen::realize_controller(seeded_controller(n),
                                                       {.Ts = kBenchTs, .form = form})) {
    std::string pattern = (std::filesystem::temp_directory_path() / "quell-bench-XXXXXX").string();
    dir = mkdtemp(pattern.data());
    const auto code = quell::codegen::emit_c99(realization, {.prefix = "bench"});
    std::ofstream(dir / code.header_name) << code.header;
    std::ofstream(dir / code.source_name) << code.source;
    controller = std::make_unique<quell::codegen::CompiledController>(dir, "bench", kBenchTs, 1, 2);
  }
  ~Generated() { std::filesystem::remove_all(dir); }
};

void run(benchmark::State& state, quell::SampledController& k) {
  Vector y(1), u;
  double phase = 0.0;
  for (auto _ : state) {
    y[0] = std::sin(phase += 0.01);
    k.step(y, u);
    benchmark::DoNotOptimize(u.data());
  }
}

void BM_GeneratedStep(benchmark::State& state) {
  Generated g(state.range(0), RealizationForm(state.range(1)));
  run(state, *g.controller);
}

void BM_DoubleStateSpaceStep(benchmark::State& state) {
  Generated g(state.range(0), RealizationForm(state.range(1)));
  quell::StateSpaceController k(g.realization.controller);
  run(state, k);
}

quell::codegen::ControllerRealization modal_realization(Eigen::Index n) {
  return quell::codegen::realize_controller(seeded_controller(n), {.Ts = kBenchTs});
}

void BM_FixedPointScaling(benchmark::State& state) {
  const auto r = modal_realization(state.range(0));
  const auto format = quell::codegen::FixedPointFormat(state.range(1));
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::codegen::fixed_point_scaling(r, {.format = format}).bound);
}

// The same controllers scaled from a loop with x' = −x + w + 10⁻³ (u1 + u2), y = x (weakly
// coupled: the loop is stable for every n), |w| ≤ 1: the ℓ1 sums of the (n + 1)-state closed loop.
void BM_FixedPointClosedLoopScaling(benchmark::State& state) {
  const auto r = modal_realization(state.range(0));
  Matrix B(1, 3);
  B << 1.0, 1e-3, 1e-3;
  const quell::codegen::ClosedLoopPlant loop{
      quell::c2d(
          StateSpace(Matrix::Constant(1, 1, -1.0), B, Matrix::Ones(1, 1), Matrix::Zero(1, 3)),
          kBenchTs),
      Vector::Ones(1)};
  const auto format = quell::codegen::FixedPointFormat(state.range(1));
  for (auto _ : state)
    benchmark::DoNotOptimize(
        quell::codegen::fixed_point_scaling(r, loop, {.format = format}).bound);
}

void BM_Float32ErrorBound(benchmark::State& state) {
  const auto r = modal_realization(state.range(0));
  const auto horizon = quell::codegen::fixed_point_scaling(r).horizon;
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::codegen::float32_error_bound(r, horizon).bound);
}

void BM_FixedPointEmission(benchmark::State& state) {
  const auto r = modal_realization(state.range(0));
  const auto s = quell::codegen::fixed_point_scaling(
      r, {.format = quell::codegen::FixedPointFormat(state.range(1))});
  for (auto _ : state)
    benchmark::DoNotOptimize(
        quell::codegen::emit_fixed_point_c99(r, s, {.prefix = "bench"}).source.size());
}

void BM_Float32Emission(benchmark::State& state) {
  const auto r = modal_realization(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(quell::codegen::emit_c99(r, {.prefix = "bench"}).source.size());
}

const auto kForms = {int64_t(RealizationForm::modal), int64_t(RealizationForm::balanced)};
const auto kFormats = {int64_t(quell::codegen::FixedPointFormat::q15),
                       int64_t(quell::codegen::FixedPointFormat::q31)};

}  // namespace

BENCHMARK(BM_GeneratedStep)->ArgsProduct({{4, 12, 24}, kForms});
BENCHMARK(BM_DoubleStateSpaceStep)->ArgsProduct({{4, 12, 24}, kForms});
BENCHMARK(BM_FixedPointScaling)->ArgsProduct({{4, 12, 24}, kFormats});
BENCHMARK(BM_FixedPointClosedLoopScaling)->ArgsProduct({{4, 12, 24}, kFormats});
BENCHMARK(BM_Float32ErrorBound)->Arg(4)->Arg(12)->Arg(24);
BENCHMARK(BM_FixedPointEmission)->ArgsProduct({{4, 12, 24}, kFormats});
BENCHMARK(BM_Float32Emission)->Arg(4)->Arg(12)->Arg(24);
