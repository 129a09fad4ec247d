// The fixed-point controller (issue 23): the ℓ1 scaling of fixed_point_scaling.hpp, the Q15 / Q31
// code of fixed_point_emitter.hpp on the host and on the emulated ATmega2560 and Cortex-M7.
// Oracles: the worst-case input of the ℓ1 bound (y_k = sign of the impulse response, which
// attains it: Jackson 1970) run in double; the same realization in double precision
// (StateSpaceController) within the predicted bound, and the bound within kFixedBoundSlack of the
// measured deviation; the host build of the same integer code, bit for bit, on both emulators;
// the double controller fed the clipped measurement for an input beyond the range.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "codegen/codegen_fixture.hpp"
#include "quell/base/error.hpp"
#include "quell/codegen/c_compiler.hpp"
#include "quell/codegen/compiled_controller.hpp"
#include "quell/codegen/fixed_point_emitter.hpp"
#include "quell/codegen/fixed_point_scaling.hpp"
#include "quell/codegen/float32_error_bound.hpp"
#include "quell/codegen/host_in_the_loop.hpp"
#include "quell/codegen/processor_in_the_loop.hpp"
#include "quell_test/modal_models.hpp"
#include "quell_test/thesis_designs.hpp"

namespace quell {
namespace {

using codegen::FixedPointFormat;
using codegen::PilTarget;
using ::testing::HasSubstr;

constexpr Eigen::Index kHostSamples = 3000;     // 3 s: the slowest mode (5 rad/s, ζ 0.05) decays
constexpr Eigen::Index kFixedPilSamples = 100;  // seconds in both emulators
// The bound adds every rounding at its worst with the same sign; the measured deviation of
// rounding errors of random sign is smaller. Measured: bound / deviation 48–159 (Q15 and Q31,
// seeds 11, 3, 7; the test prints it), against ~1.5e4 for the float32 bound (test_c99_emitter).
constexpr double kFixedBoundSlack = 300.0;

class FixedPoint : public ::testing::TestWithParam<FixedPointFormat> {};

// Oracle: y_k = sign((A^(N−1−k) B)_j) drives x_j[N] to Σ_t |(A^t B)_j|, the ℓ1 bound itself.
TEST_P(FixedPoint, StateRangesHoldTheWorstCaseInputAndRowsCannotOverflow) {
  const codegen::ControllerRealization r = testing::seeded_pil_realization(11);
  const codegen::FixedPointScaling s = codegen::fixed_point_scaling(r, {.format = GetParam()});
  const StateSpace& K = r.controller;
  const Eigen::Index N = s.horizon;
  for (Eigen::Index j = 0; j < K.nx(); ++j) {
    std::vector<double> sign(static_cast<std::size_t>(N));
    Vector impulse = K.B().col(0);
    for (Eigen::Index t = 0; t < N; ++t, impulse = K.A() * impulse)
      sign[std::size_t(N - 1 - t)] = impulse[j] >= 0.0 ? 1.0 : -1.0;
    Vector x = Vector::Zero(K.nx());
    for (Eigen::Index k = 0; k < N; ++k) x = K.A() * x + K.B().col(0) * sign[std::size_t(k)];
    EXPECT_NEAR(x[j], s.state_bound[j], 1e-9 * s.state_bound[j]) << "state " << j;
    EXPECT_GE(std::ldexp(1.0, s.state_exponent[std::size_t(j)]), s.state_bound[j]);
    EXPECT_LT(std::ldexp(1.0, s.state_exponent[std::size_t(j)] - 1), s.state_bound[j]);
  }
  const double word = std::ldexp(1.0, s.fraction_bits);
  for (const codegen::IntegerMatrix* M : {&s.A, &s.B, &s.C, &s.D})
    EXPECT_LT(double(M->cwiseAbs().maxCoeff()), word);
  for (Eigen::Index i = 0; i < K.nx(); ++i)  // Σ|coefficient| ≤ 2^F (+ ½ per rounded term)
    EXPECT_LE(double(s.A.row(i).cwiseAbs().sum() + s.B.row(i).cwiseAbs().sum()), word + 2.0);
  for (Eigen::Index i = 0; i < K.ny(); ++i)
    EXPECT_LE(double(s.C.row(i).cwiseAbs().sum() + s.D.row(i).cwiseAbs().sum()), word + 2.0);
}

TEST_P(FixedPoint, HostBuildIsWithinThePredictedBoundAndNotFarInside) {
  const testing::TempDir dir;
  for (const unsigned seed : {11u, 3u, 7u}) {
    const codegen::ControllerRealization r = testing::seeded_pil_realization(seed);
    const codegen::FixedPointScaling s = codegen::fixed_point_scaling(r, {.format = GetParam()});
    const codegen::GeneratedCode code = codegen::emit_fixed_point_c99(r, s, {.prefix = "k"});
    testing::write_code(code, dir.path());
    codegen::CompiledController host(dir.path(), code);
    StateSpaceController exact(r.controller);
    const Matrix y = codegen::pil_test_sequence(1, kHostSamples, seed);
    const double deviation = codegen::controller_deviation(host, exact, y).max_command_deviation;
    std::cout << to_string(GetParam()) << " seed " << seed << ": deviation " << deviation
              << ", bound " << s.bound << " (ratio " << s.bound / deviation << "), "
              << code.multiply_adds << " multiply-adds\n";
    EXPECT_LE(deviation, s.bound);
    EXPECT_LE(s.bound, kFixedBoundSlack * deviation);
    EXPECT_EQ(host.saturated_steps(), 0u);  // within the range nothing clips
  }
}

// Oracle: the double controller on the measurement clipped to the largest Q value; a wrapped
// input (4 is 2^17 LSBs of Q15 and 2^33 of Q31: both wrap to 0) would give no command at all.
TEST_P(FixedPoint, AnInputBeyondTheRangeClipsInsteadOfWrapping) {
  const codegen::ControllerRealization r = testing::seeded_pil_realization(3);
  const codegen::FixedPointScaling s = codegen::fixed_point_scaling(r, {.format = GetParam()});
  const codegen::GeneratedCode code = codegen::emit_fixed_point_c99(r, s, {.prefix = "k"});
  const testing::TempDir dir;
  testing::write_code(code, dir.path());
  codegen::CompiledController host(dir.path(), code);
  StateSpaceController exact(r.controller);
  const double largest = (std::ldexp(1.0, s.fraction_bits) - 1.0) * s.input_lsb[0];
  const Matrix beyond = Matrix::Constant(400, 1, 4.0), clipped = Matrix::Constant(400, 1, largest);
  const Matrix u = codegen::controller_commands(host, beyond);
  const Matrix u_exact = codegen::controller_commands(exact, clipped);
  EXPECT_LE((u - u_exact).cwiseAbs().maxCoeff(), s.bound);
  EXPECT_GT(u.cwiseAbs().maxCoeff(), 0.1 * u_exact.cwiseAbs().maxCoeff());
  EXPECT_EQ(codegen::to_fixed(4.0, s.input_lsb[0], GetParam()),
            std::int64_t(std::ldexp(1.0, s.fraction_bits)) - 1);
  EXPECT_EQ(codegen::to_fixed(-4.0, s.input_lsb[0], GetParam()),
            -std::int64_t(std::ldexp(1.0, s.fraction_bits)));
}

// A command limit at half the commands' peak on the test sequence (the double controller's):
// every command within ±limit (to the LSB), the clipped steps counted.
TEST_P(FixedPoint, CommandSaturationClipsAndCounts) {
  const codegen::ControllerRealization r = testing::seeded_pil_realization(3);
  const codegen::FixedPointScaling s = codegen::fixed_point_scaling(r, {.format = GetParam()});
  const Matrix y = codegen::pil_test_sequence(1, 500);
  StateSpaceController exact(r.controller);
  const Vector limit = 0.5 * codegen::controller_commands(exact, y).cwiseAbs().colwise().maxCoeff();
  const codegen::GeneratedCode code =
      codegen::emit_fixed_point_c99(r, s, {.prefix = "k", .saturation = limit});
  const testing::TempDir dir;
  testing::write_code(code, dir.path());
  codegen::CompiledController host(dir.path(), code);
  const Matrix u = codegen::controller_commands(host, y);
  for (Eigen::Index i = 0; i < u.cols(); ++i)
    EXPECT_LE(u.col(i).cwiseAbs().maxCoeff(), limit[i] + s.output_lsb[i]);
  EXPECT_GT(host.saturated_steps(), 0u);
}

TEST_P(FixedPoint, CodeIsStrictC99) {
  const codegen::ControllerRealization r = testing::seeded_pil_realization(7);
  const codegen::GeneratedCode code =
      codegen::emit_fixed_point_c99(r, codegen::fixed_point_scaling(r, {.format = GetParam()}),
                                    {.prefix = "k", .saturation = Vector::Constant(2, 1.0)});
  const testing::TempDir dir;
  testing::write_code(code, dir.path());
  std::vector<std::string> flags = codegen::strict_c99_flags();
  flags.push_back("-c");
  const codegen::CompileResult b = codegen::compile_c({.compiler = "cc", .flags = flags},
                                                      {dir.path() / "k.c"}, dir.path() / "k.o");
  EXPECT_TRUE(b.ok) << b.command << "\n" << b.output;
  EXPECT_THAT(code.source, ::testing::Not(HasSubstr("float")));
  EXPECT_EQ(code.precision, GetParam() == FixedPointFormat::q15 ? codegen::Precision::q15
                                                                : codegen::Precision::q31);
}

INSTANTIATE_TEST_SUITE_P(Formats, FixedPoint,
                         ::testing::Values(FixedPointFormat::q15, FixedPointFormat::q31),
                         [](const auto& format) { return std::string(to_string(format.param)); });

TEST(FixedPointScaling, ControllersThatCannotBeScaledAreRefused) {
  // An integrator (a pole at s = 0: its state's peak is unbounded).
  const StateSpace integrator(Matrix::Zero(1, 1), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                              Matrix::Zero(1, 1));
  const codegen::ControllerRealization r = codegen::realize_controller(integrator, {.Ts = 1e-3});
  EXPECT_THAT([&] { (void)codegen::fixed_point_scaling(r); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("cannot be scaled: the states m1 belong to marginal or unstable")));
  // A stable pole at z = 1 − 1e-7 whose impulse response has not decayed in 1000 samples.
  const StateSpace slow(Matrix::Constant(1, 1, 1.0 - 1e-7), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                        Matrix::Zero(1, 1), 1e-3);
  const codegen::ControllerRealization rs =
      codegen::realize_controller(slow, {.stability_margin = 0.0});
  EXPECT_THAT(
      [&] { (void)codegen::fixed_point_scaling(rs, {.horizon = 1000}); },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("has not decayed within 1000 samples")));
}

TEST(FixedPointScaling, BadOptionsNameTheInput) {
  const codegen::ControllerRealization r = testing::seeded_pil_realization(3);
  const auto throws = [&](const codegen::FixedPointOptions& o, const char* message) {
    EXPECT_THAT([&] { (void)codegen::fixed_point_scaling(r, o); },
                ::testing::ThrowsMessage<InvalidArgument>(HasSubstr(message)));
  };
  throws({.headroom = 0.5}, "the headroom must be finite and >= 1, found 0.5");
  throws({.input_range = Vector::Ones(2)},
         "the input_range has 2 entries, expected one per "
         "measurement (1)");
  throws({.input_range = Vector::Zero(1)}, "input_range[0] must be finite and > 0, found 0");
  EXPECT_THAT([] { (void)codegen::parse_fixed_point_format("q7"); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("unknown format 'q7', expected one of q15, q31")));
}

class FixedPointInTheLoop
    : public ::testing::TestWithParam<std::tuple<PilTarget, FixedPointFormat>> {};

// Oracle: the host build of the same integer code; integer arithmetic has no rounding mode and
// no FMA contraction, so every command must be the same integer. A second emulator run gives
// the same counts (simavr counts cycles exactly, QEMU's trace the instructions).
TEST_P(FixedPointInTheLoop, EmulatedCommandsEqualTheHostBuildBitForBit) {
  const auto [target, format] = GetParam();
  if (const std::string missing = testing::missing_pil_tools(target); !missing.empty())
    GTEST_SKIP() << missing;
  const codegen::ControllerRealization r = testing::seeded_pil_realization(11);
  const codegen::FixedPointScaling s = codegen::fixed_point_scaling(r, {.format = format});
  const codegen::GeneratedCode code = codegen::emit_fixed_point_c99(r, s, {.prefix = "k"});
  const Matrix y = codegen::pil_test_sequence(1, kFixedPilSamples);
  const codegen::PilRun run = codegen::processor_in_the_loop(code, target, y);
  const testing::TempDir dir;
  testing::write_code(code, dir.path());
  codegen::CompiledController host(dir.path(), code);
  EXPECT_EQ(run.commands, codegen::controller_commands(host, y));
  StateSpaceController exact(r.controller);
  const double deviation =
      codegen::command_deviation(run.commands, codegen::controller_commands(exact, y), y)
          .max_command_deviation;
  std::cout << fmt::format(
      "{} {}: {} per step (mean {:.0f}), flash {} B, RAM {} B, deviation "
      "{:.3g} <= bound {:.3g}\n",
      to_string(target), to_string(format), run.max_count, run.mean_count, run.flash_bytes,
      run.ram_bytes, deviation, s.bound);
  EXPECT_LE(deviation, s.bound);
  EXPECT_EQ(codegen::processor_in_the_loop(code, target, y).counts, run.counts);
}

INSTANTIATE_TEST_SUITE_P(
    Targets, FixedPointInTheLoop,
    ::testing::Combine(::testing::Values(PilTarget::atmega2560, PilTarget::cortex_m7),
                       ::testing::Values(FixedPointFormat::q15, FixedPointFormat::q31)),
    [](const auto& pair) {
      std::string name = fmt::format("{}_{}", to_string(std::get<0>(pair.param)),
                                     to_string(std::get<1>(pair.param)));
      std::erase(name, '-');
      return name;
    });

// The thesis's controllers on the MEGA 2560 (issue 23's numbers; printed for docs/hardware.md):
// float32 against Q15 and Q31, each emulated step's cycles, the shortest Ts, flash and RAM, and
// the deviation from the double realization within its own bound (float32_error_bound; the
// fixed-point scaling's), or the reason a controller cannot be scaled.
TEST(FixedPointThesis, DesignsOnTheMegaInFloatQ15AndQ31) {
  if (const std::string missing = testing::missing_pil_tools(PilTarget::atmega2560);
      !missing.empty())
    GTEST_SKIP() << missing;
  const codegen::TargetProfile board = codegen::target_profile(PilTarget::atmega2560);
  for (const testing::ThesisDesign& design :
       {testing::cantilever_lqg(), testing::two_link_hinf(), testing::five_dof_hinf(),
        testing::five_dof_hinf(false)}) {
    const auto r = codegen::realize_controller(design.controller, {.Ts = design.Ts});
    const Matrix y = codegen::pil_test_sequence(r.controller.nu(), kFixedPilSamples);
    StateSpaceController exact(r.controller);
    const Matrix u_double = codegen::controller_commands(exact, y);
    const auto report = [&](const codegen::GeneratedCode& code, double bound) {
      const codegen::PilRun run = codegen::processor_in_the_loop(code, PilTarget::atmega2560, y);
      const double deviation =
          codegen::command_deviation(run.commands, u_double, y).max_command_deviation;
      std::cout << fmt::format(
          "{} (n = {}) {}: {} cycles per step (mean {:.0f}), min Ts {:.3g} s, flash {} B, RAM {} "
          "B, deviation {:.3g} <= bound {:.3g}\n",
          design.name, code.states, to_string(code.precision), run.max_count, run.mean_count,
          codegen::min_sample_time(board, double(run.max_count), code.measurements),
          run.flash_bytes, run.ram_bytes, deviation, bound);
      EXPECT_LE(deviation, bound) << design.name << " " << to_string(code.precision);
    };
    report(codegen::emit_c99(r, {.prefix = "k"}),
           codegen::float32_error_bound(r, y.rows()).bound * y.cwiseAbs().maxCoeff());
    for (const FixedPointFormat format : {FixedPointFormat::q15, FixedPointFormat::q31}) {
      try {
        const codegen::FixedPointScaling s = codegen::fixed_point_scaling(r, {.format = format});
        report(codegen::emit_fixed_point_c99(r, s, {.prefix = "k"}), s.bound);
      } catch (const InvalidArgument& e) {
        std::cout << design.name << " " << to_string(format) << ": " << e.what() << "\n";
        EXPECT_THAT(e.what(), HasSubstr("cannot be scaled"));
      }
    }
  }
}

}  // namespace
}  // namespace quell
