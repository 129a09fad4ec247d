// Google Benchmark of the study pipeline (quell/study/run_study.hpp, docs/case-file.md) on the
// bundled thesis cases: the case file read once, then run_study — model, BMDC reduction (thesis
// section 3.6), the Newmark reference comparison (Table 3.6), the controller designed on the
// reduced model and verified on the full one (chapter 4), the vibration evaluation and the
// sampled loop with the hardware (chapter 5), the identification of a measured record — as `quell
// run` computes them, without the report.
// Run from the repository root or with QUELL_SOURCE_DIR set (quell_test/example_paths.hpp).
#include <benchmark/benchmark.h>

#include "quell/study/case_reader.hpp"
#include "quell/study/run_study.hpp"
#include "quell_test/example_paths.hpp"

namespace {

void run_case(benchmark::State& state, const char* case_file) {
  const quell::study::StudySpec spec =
      quell::study::read_case_file(quell::testing::example(case_file).string());
  for (auto _ : state) benchmark::DoNotOptimize(quell::study::run_study(spec));
}

// The cantilever (Appendix K, 40 states): BMDC to 4 states, the LQG controller of section 4.2.
void BM_RunStudyCantilever(benchmark::State& state) { run_case(state, "cantilever/case.yaml"); }
BENCHMARK(BM_RunStudyCantilever)->Unit(benchmark::kMillisecond);

// The 5-DOF arm (Appendix M, 60 states): BMDC to 10 states, the H∞ design on the relative tip,
// the sampled loop with two geared stepper motors.
void BM_RunStudyFiveDof(benchmark::State& state) { run_case(state, "five_dof/case.yaml"); }
BENCHMARK(BM_RunStudyFiveDof)->Unit(benchmark::kMillisecond);

// The 2L2JM lab test (examples/identification, thesis chapter 5): the identify: stage on the
// 120 s, 148 Hz record of ADC counts — the chain's inverse, N4SID of order 8, the stabilization
// diagram over orders 2..24, MAC against the 10-mode FE model, the FRF overlay.
void BM_RunStudyIdentification(benchmark::State& state) {
  run_case(state, "identification/case.yaml");
}
BENCHMARK(BM_RunStudyIdentification)->Unit(benchmark::kMillisecond);

// The 2L2JM joint-angle H∞ case with the `uncertainty:` stage (payload 0–0.2 kg, hinge-2
// stiffness ±50 %: robstab of the 40-state loop and 200 Monte-Carlo plants).
void BM_RunStudyTwoLinkRobust(benchmark::State& state) {
  run_case(state, "two_link/case_robust.yaml");
}
BENCHMARK(BM_RunStudyTwoLinkRobust)->Unit(benchmark::kMillisecond);

}  // namespace
