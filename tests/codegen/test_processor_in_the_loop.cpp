// Processor-in-the-loop (issue 23): the generated controller on the emulated ATmega2560 (simavr)
// and Cortex-M7 (QEMU mps2-an500).
// Oracles: the same C compiled for the host (CompiledController, float32) and the same
// realization in double precision (StateSpaceController), both within the first-order float32
// bound of float32_error_bound.hpp; a second run of the emulator (cycle counts reproducible);
// hand-counted kernels (an AVR `dec`/`brne` loop of 3 cycles per iteration, ATmega2560
// instruction set manual; a Thumb-2 `subs`/`bne` loop of 2 instructions per iteration); the
// closed form of the cost model; the board's RAM for a controller that cannot fit.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "codegen/codegen_fixture.hpp"
#include "quell/base/error.hpp"
#include "quell/codegen/c_compiler.hpp"
#include "quell/codegen/compiled_controller.hpp"
#include "quell/codegen/float32_error_bound.hpp"
#include "quell/codegen/host_in_the_loop.hpp"
#include "quell/codegen/pil_target.hpp"
#include "quell/codegen/processor_in_the_loop.hpp"
#include "quell_test/modal_models.hpp"
#include "quell_test/thesis_designs.hpp"

namespace quell {
namespace {

using codegen::PilTarget;
using ::testing::HasSubstr;

constexpr double kPilTs = 1e-3;            // s
constexpr Eigen::Index kPilSamples = 150;  // steps: seconds in both emulators
constexpr Eigen::Index kKernelSteps = 3;   // steps of the hand-counted kernels

#define SKIP_WITHOUT_TOOLS(target)                                                      \
  if (const std::string missing = testing::missing_pil_tools(target); !missing.empty()) \
  GTEST_SKIP() << missing

class ProcessorInTheLoop : public ::testing::TestWithParam<PilTarget> {};

TEST_P(ProcessorInTheLoop, EmulatedCommandsEqualTheHostFloat32BuildWithinTheBound) {
  SKIP_WITHOUT_TOOLS(GetParam());
  const codegen::ControllerRealization r = testing::seeded_pil_realization(11);
  const codegen::GeneratedCode code = codegen::emit_c99(r, {.prefix = "k"});
  const Matrix y = codegen::pil_test_sequence(1, kPilSamples);
  const codegen::PilRun run = codegen::processor_in_the_loop(code, GetParam(), y);
  const testing::TempDir dir;
  testing::write_code(code, dir.path());
  codegen::CompiledController host(dir.path(), "k", kPilTs, 1, 2);
  StateSpaceController design(r.controller);
  const Matrix u_host = codegen::controller_commands(host, y);
  const Matrix u_double = codegen::controller_commands(design, y);
  const double bound = codegen::float32_error_bound(r, kPilSamples).bound * y.cwiseAbs().maxCoeff();
  const double to_host = codegen::command_deviation(run.commands, u_host, y).max_command_deviation;
  const double to_double =
      codegen::command_deviation(run.commands, u_double, y).max_command_deviation;
  std::cout << to_string(GetParam()) << ": deviation from the host float32 build " << to_host
            << ", from double " << to_double << ", bound " << bound << "; " << run.max_count
            << " per step (mean " << run.mean_count << "), flash " << run.flash_bytes << " B, RAM "
            << run.ram_bytes << " B\n";
  EXPECT_LE(to_host, bound);
  EXPECT_LE(to_double, bound);
  EXPECT_GT(to_double, 0.0);  // the target computed in float32
  EXPECT_GT(run.max_count, 0);
  EXPECT_GT(run.flash_bytes, 0);
  EXPECT_GT(run.ram_bytes, 4 * code.states);
}

TEST_P(ProcessorInTheLoop, CountsAreReproducibleRunToRun) {
  SKIP_WITHOUT_TOOLS(GetParam());
  const codegen::GeneratedCode code =
      codegen::emit_c99(testing::seeded_pil_realization(3), {.prefix = "k"});
  const Matrix y = codegen::pil_test_sequence(1, 40, 7);
  const codegen::PilRun a = codegen::processor_in_the_loop(code, GetParam(), y);
  const codegen::PilRun b = codegen::processor_in_the_loop(code, GetParam(), y);
  EXPECT_EQ(a.counts, b.counts);
  EXPECT_EQ(a.commands, b.commands);
}

// A "controller" whose step is a counted loop of `iterations` (2 states, 1 in, 1 out): the
// emulator must see exactly the loop's cost difference between two iteration counts, since the
// call around it is the same.
codegen::GeneratedCode kernel_code(const std::string& assembly) {
  codegen::GeneratedCode code{.prefix = "kern", .states = 2, .measurements = 1, .commands = 1};
  code.header_name = "kern.h";
  code.source_name = "kern.c";
  code.header =
      "#include <stdint.h>\n#define KERN_NX 2\n#define KERN_NY 1\n#define KERN_NU 1\n"
      "typedef struct { float x[KERN_NX]; uint32_t saturated_steps, faults; } kern_state;\n"
      "void kern_init(kern_state* s);\n"
      "void kern_step(kern_state* s, const float y[KERN_NY], float u[KERN_NU]);\n";
  code.source =
      "#include \"kern.h\"\nvoid kern_init(kern_state* s) { s->x[0] = 0.0f; }\n"
      "void kern_step(kern_state* s, const float y[KERN_NY], float u[KERN_NU]) {\n"
      "  (void)s;\n  __asm__ volatile(" +
      assembly + ");\n  u[0] = y[0];\n}\n";
  return code;
}

codegen::GeneratedCode counted_kernel(PilTarget target, int iterations) {
  return kernel_code(
      target == PilTarget::atmega2560
          ? fmt::format(R"("ldi r18, {}\n1: dec r18\n brne 1b" ::: "r18")", iterations)
          : fmt::format(R"("movs r3, #{}\n1: subs r3, #1\n bne 1b" ::: "r3", "cc")", iterations));
}

TEST_P(ProcessorInTheLoop, CountsTheHandCountedKernelExactly) {
  SKIP_WITHOUT_TOOLS(GetParam());
  // ATmega2560: ldi 1 + (N − 1)·(dec 1 + brne taken 2) + dec 1 + brne not taken 1 = 3N cycles;
  // Thumb-2: movs + N·(subs + bne) = 2N + 1 instructions.
  const long long per_iteration = GetParam() == PilTarget::atmega2560 ? 3 : 2;
  const Matrix y = codegen::pil_test_sequence(1, kKernelSteps);
  const codegen::PilRun short_loop =
      codegen::processor_in_the_loop(counted_kernel(GetParam(), 40), GetParam(), y);
  const codegen::PilRun long_loop =
      codegen::processor_in_the_loop(counted_kernel(GetParam(), 100), GetParam(), y);
  std::cout << to_string(GetParam()) << ": 40 iterations " << short_loop.max_count
            << ", 100 iterations " << long_loop.max_count << "\n";
  for (Eigen::Index k = 0; k < kKernelSteps; ++k) {
    EXPECT_EQ(long_loop.counts[std::size_t(k)] - short_loop.counts[std::size_t(k)],
              60 * per_iteration);
    EXPECT_EQ(short_loop.counts[std::size_t(k)], short_loop.counts[0]);  // no data dependence
    EXPECT_EQ(float(long_loop.commands(k, 0)), float(y(k, 0)));          // u = y, bit for bit
  }
}

// Steps longer than Timer1's 2¹⁶ cycles: a 16-bit loop (ldi, ldi, N·(sbiw 2 + brne 2) − 1 =
// 4N + 1 cycles) of 10⁴..4·10⁴ iterations, 40 000..160 000 cycles, across 0, 1, 1 and 2
// overflows: the harness subtracts its overflow interrupt, so they differ by exactly 4ΔN.
TEST(ProcessorInTheLoopAtmega, CountsAcrossTimerOverflowsExactly) {
  SKIP_WITHOUT_TOOLS(PilTarget::atmega2560);
  const Matrix y = codegen::pil_test_sequence(1, 2);
  std::vector<long long> cycles;
  for (const int n : {10000, 20000, 30000, 40000})
    cycles.push_back(
        codegen::processor_in_the_loop(
            kernel_code(fmt::format(R"("ldi r24, lo8({0})\n ldi r25, hi8({0})\n1: sbiw r24, 1\n)"
                                    R"( brne 1b" ::: "r24", "r25")",
                                    n)),
            PilTarget::atmega2560, y)
            .max_count);
  std::cout << "atmega2560: 16-bit loops " << fmt::format("{}", fmt::join(cycles, ", "))
            << " cycles\n";
  for (std::size_t k = 1; k < cycles.size(); ++k) EXPECT_EQ(cycles[k] - cycles[k - 1], 40000) << k;
}

INSTANTIATE_TEST_SUITE_P(Targets, ProcessorInTheLoop,
                         ::testing::Values(PilTarget::atmega2560, PilTarget::cortex_m7),
                         [](const ::testing::TestParamInfo<PilTarget>& target) {
                           return target.param == PilTarget::atmega2560 ? "atmega2560"
                                                                        : "cortex_m7";
                         });

// Oracle: the first-order bound of float32_error_bound.hpp is linear in the unit roundoff, so in
// double precision (u = 2⁻⁵³ instead of 2⁻²⁴) it is the float32 bound × 2⁻²⁹.
TEST(ProcessorInTheLoopDouble, CortexM7DoubleCodeMatchesTheDoubleDesignWithinTheScaledBound) {
  SKIP_WITHOUT_TOOLS(PilTarget::cortex_m7);
  const codegen::ControllerRealization r = testing::seeded_pil_realization(11);
  const codegen::GeneratedCode code =
      codegen::emit_c99(r, {.prefix = "k", .precision = codegen::Precision::float64});
  EXPECT_THAT(code.header, HasSubstr("double x[6];"));
  const Matrix y = codegen::pil_test_sequence(1, kPilSamples);
  const codegen::PilRun run = codegen::processor_in_the_loop(code, PilTarget::cortex_m7, y);
  StateSpaceController design(r.controller);
  const double deviation =
      codegen::command_deviation(run.commands, codegen::controller_commands(design, y), y)
          .max_command_deviation;
  const double bound = codegen::float32_error_bound(r, kPilSamples).bound *
                       y.cwiseAbs().maxCoeff() * std::ldexp(1.0, -29);
  std::cout << "cortex-m7 double: deviation " << deviation << ", bound " << bound << ", "
            << run.max_count << " instructions per step, flash " << run.flash_bytes << " B\n";
  EXPECT_LE(deviation, bound);
}

TEST(ProcessorInTheLoopDouble, AtmegaRefusesDoubleItsDoubleIsFloat) {
  const codegen::GeneratedCode code =
      codegen::emit_c99(testing::seeded_pil_realization(3),
                        {.prefix = "k", .precision = codegen::Precision::float64});
  try {
    (void)codegen::processor_in_the_loop(code, PilTarget::atmega2560,
                                         codegen::pil_test_sequence(1, 2));
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("avr-gcc's double is 32-bit"));
  }
}

// A balanced 80-state controller (dense 80×80 Ã: 25.6 kB of float coefficients, which avr-gcc
// places in SRAM) cannot fit the ATmega2560's 8 KiB: the message says by how much.
TEST(ProcessorInTheLoopErrors, ControllerTooLargeForTheAtmegaRamSaysByHowMuch) {
  SKIP_WITHOUT_TOOLS(PilTarget::atmega2560);
  const auto r =
      codegen::realize_controller(testing::random_modal_model(40, 0.05, 5.0, 300.0, 1, 1, 5),
                                  {.Ts = kPilTs, .form = codegen::RealizationForm::balanced});
  const codegen::GeneratedCode code = codegen::emit_c99(r, {.prefix = "big"});
  try {
    (void)codegen::processor_in_the_loop(code, PilTarget::atmega2560,
                                         codegen::pil_test_sequence(1, 2));
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("does not fit the Arduino MEGA 2560 (ATmega2560)'s RAM"));
    EXPECT_THAT(e.what(), HasSubstr("the board has 8192"));
    EXPECT_THAT(e.what(), HasSubstr("too many"));
  }
}

TEST(ProcessorInTheLoopErrors, MissingCrossCompilerNamesItAndItsPackage) {
  const codegen::GeneratedCode code =
      codegen::emit_c99(testing::seeded_pil_realization(3), {.prefix = "k"});
  try {
    (void)codegen::processor_in_the_loop(code, PilTarget::atmega2560,
                                         codegen::pil_test_sequence(1, 2),
                                         {.compiler = "quell-no-such-avr-gcc"});
    FAIL() << "expected FileError";
  } catch (const FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("quell-no-such-avr-gcc not found: install gcc-avr"));
  }
}

TEST(ProcessorInTheLoopErrors, MeasurementsOfTheWrongWidth) {
  const codegen::GeneratedCode code =
      codegen::emit_c99(testing::seeded_pil_realization(3), {.prefix = "k"});
  EXPECT_THROW((void)codegen::processor_in_the_loop(code, PilTarget::cortex_m7, Matrix::Zero(5, 2)),
               InvalidArgument);
}

// Closed form: (N/f + p·t_adc)(1 + margin); the ATmega2560's analogRead is 13 ADC clocks at
// 16 MHz/128 = 104 µs (datasheet §26.4).
TEST(PilTarget, MinSampleTimeIsTheStatedCostModel) {
  const codegen::TargetProfile avr = codegen::target_profile(PilTarget::atmega2560);
  EXPECT_DOUBLE_EQ(avr.adc_read_s, 104e-6);
  EXPECT_DOUBLE_EQ(codegen::min_sample_time(avr, 16000.0, 1), (1e-3 + 104e-6) * 1.25);
  const codegen::TargetProfile m7 = codegen::target_profile(PilTarget::cortex_m7);
  EXPECT_DOUBLE_EQ(codegen::min_sample_time(m7, 600.0, 0), 1e-6 * 1.25);
  EXPECT_EQ(codegen::parse_pil_target("cortex-m7"), PilTarget::cortex_m7);
  EXPECT_THROW((void)codegen::parse_pil_target("pic16"), InvalidArgument);
}

// Oracle: uniform_noise of the vibration module, channel j with seed + j, in [−1, 1).
TEST(PilTarget, TestSequenceIsSeededUniformNoisePerChannel) {
  const Matrix y = codegen::pil_test_sequence(2, 50, 9);
  EXPECT_EQ(y.col(1), uniform_noise(1.0, {.fs = 1.0, .duration = 49.0}, 10).values().col(0));
  EXPECT_LT(y.cwiseAbs().maxCoeff(), 1.0);
}

// The thesis's controllers (issue 23's numbers; printed for docs/codegen.md): each on both
// targets, the emulated commands within the float32 bound of the double design.
TEST(ProcessorInTheLoopThesis, DesignsOnBothTargetsStayWithinTheFloat32Bound) {
  SKIP_WITHOUT_TOOLS(PilTarget::atmega2560);
  SKIP_WITHOUT_TOOLS(PilTarget::cortex_m7);
  for (const testing::ThesisDesign& design :
       {testing::cantilever_lqg(), testing::two_link_hinf(), testing::five_dof_hinf(),
        testing::five_dof_hinf(false)}) {
    const auto r = codegen::realize_controller(design.controller, {.Ts = design.Ts});
    const codegen::GeneratedCode code = codegen::emit_c99(r, {.prefix = design.name});
    const Matrix y = codegen::pil_test_sequence(code.measurements, 100);
    StateSpaceController exact(r.controller);
    const Matrix u_double = codegen::controller_commands(exact, y);
    const double bound = codegen::float32_error_bound(r, y.rows()).bound;
    for (const PilTarget target : {PilTarget::atmega2560, PilTarget::cortex_m7}) {
      const codegen::PilRun run = codegen::processor_in_the_loop(code, target, y);
      const double deviation =
          codegen::command_deviation(run.commands, u_double, y).max_command_deviation;
      const codegen::TargetProfile board = codegen::target_profile(target);
      std::cout << fmt::format(
          "{} (n = {}) on {}: {} {} per step (mean {:.0f}), min Ts {:.3g} s, flash {} B, RAM {} "
          "B, deviation {:.3g} <= bound {:.3g}\n",
          design.name, code.states, to_string(target), run.max_count, board.count_unit,
          run.mean_count, codegen::min_sample_time(board, double(run.max_count), code.measurements),
          run.flash_bytes, run.ram_bytes, deviation, bound);
      EXPECT_LE(deviation, bound) << design.name << " on " << to_string(target);
    }
  }
}

}  // namespace
}  // namespace quell
