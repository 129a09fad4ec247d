// Tests of the float32 realizations, the error bound and the C99 emitter on seeded modal
// controllers (lightly damped, as the thesis's), the generated code built with the system C
// compiler and run against the same realization in double precision.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "codegen/codegen_fixture.hpp"
#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/codegen/c99_emitter.hpp"
#include "quell/codegen/c_compiler.hpp"
#include "quell/codegen/compiled_controller.hpp"
#include "quell/codegen/float32_error_bound.hpp"
#include "quell/codegen/host_in_the_loop.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell_test/modal_models.hpp"

namespace quell {
namespace {

using codegen::RealizationForm;
using ::testing::HasSubstr;

constexpr double kTs = 1e-3;  // s
// A similarity transform changes the frequency response only by rounding: relative 1e-9 for
// these models (modal condition ≤ 1e3, ζ = 0.05, |z − 1| ≥ 1e-3 at the poles).
constexpr double kResponseTolerance = 1e-9;
// Measured: bound / deviation ≈ 1.5e4 over 3000 samples with an integrator (see the test).
constexpr double kBoundSlack = 1e5;

// 3 modes, ζ = 0.05, ω in [5, 300] rad/s, 1 measurement, 2 commands.
StateSpace seeded_controller(unsigned seed) {
  return testing::random_modal_model(3, 0.05, 5.0, 300.0, 1, 2, seed);
}

// The controller with an integrator on its measurement added to the first command: a marginal
// mode (pole at 0) as the split-off part of a reduced H∞ controller.
StateSpace with_integrator(const StateSpace& K) {
  const StateSpace integrator(Matrix::Zero(1, 1), Matrix::Constant(1, 1, 20.0),
                              (Matrix(2, 1) << 1.0, 0.0).finished(), Matrix::Zero(2, 1));
  return parallel(K, integrator);
}

double response_distance(const StateSpace& a, const StateSpace& b) {
  const Vector w = logspace_frequencies(0.5, 0.9 * 3.14159 / kTs, 60);
  const FrequencyResponse ra = freqresp(a, w), rb = freqresp(b, w);
  double worst = 0.0;
  for (std::size_t k = 0; k < ra.response.size(); ++k)
    worst = std::max(worst, (ra.response[k] - rb.response[k]).norm() / rb.response[k].norm());
  return worst;
}

Matrix seeded_measurements(Eigen::Index samples, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Matrix y(samples, 1);
  for (Eigen::Index k = 0; k < samples; ++k) y(k, 0) = value(generator);
  return y;
}

// Oracle: similarity invariance — the realized controller has the frequency response of the
// input controller discretized directly (c2d of the original realization), and A is block
// diagonal with 1×1/2×2 blocks holding exact zeros elsewhere.
TEST(Float32Realization, ModalFormKeepsTheResponseAndIsBlockDiagonal) {
  const StateSpace K = seeded_controller(7);
  const auto r = codegen::realize_controller(K, {.Ts = kTs});
  EXPECT_LE(response_distance(r.controller, c2d(K, kTs, {.method = Discretization::tustin})),
            kResponseTolerance);
  ASSERT_EQ(r.blocks, (std::vector<Eigen::Index>{2, 2, 2}));
  Matrix outside = r.controller.A();
  for (Eigen::Index b = 0; b < 3; ++b) outside.block(2 * b, 2 * b, 2, 2).setZero();
  EXPECT_EQ(outside.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(std::count(r.integrating.begin(), r.integrating.end(), true), 0);
}

// Oracle: similarity invariance again, for two real poles −3.924 and −3.949 rad/s whose
// eigenvectors are nearly parallel (|cos| = 0.9997; the reduced 5-DOF controller has such a pair):
// they share one 2×2 block on an orthonormal basis, so the basis stays well conditioned.
TEST(Float32Realization, NearlyDefectiveRealPairSharesABlock) {
  const StateSpace K((Matrix(2, 2) << -3.924, 1.0, 0.0, -3.949).finished(),
                     (Matrix(2, 1) << 1.0, 2.0).finished(), (Matrix(1, 2) << 3.0, -1.0).finished(),
                     Matrix::Zero(1, 1));
  const auto r = codegen::realize_controller(K, {.Ts = kTs});
  EXPECT_EQ(r.blocks, (std::vector<Eigen::Index>{2}));
  EXPECT_LT(r.transformation_condition, 1.0 + 1e-12);  // orthonormal
  EXPECT_LE(response_distance(r.controller, c2d(K, kTs, {.method = Discretization::tustin})),
            kResponseTolerance);
}

// Oracle: as above for the balanced form, with the integrator split off first and marked; the
// discrete balanced part has equal diagonal Gramians (Tustin maps balanced to balanced).
TEST(Float32Realization, BalancedFormSplitsOffTheIntegrator) {
  const StateSpace K = with_integrator(seeded_controller(8));
  const auto r = codegen::realize_controller(K, {.Ts = kTs, .form = RealizationForm::balanced});
  EXPECT_LE(response_distance(r.controller, c2d(K, kTs, {.method = Discretization::tustin})),
            kResponseTolerance);
  ASSERT_EQ(r.blocks, (std::vector<Eigen::Index>{1, 6}));
  EXPECT_TRUE(r.integrating[0]);
  EXPECT_EQ(std::count(r.integrating.begin(), r.integrating.end(), true), 1);
  EXPECT_EQ(r.controller.A().row(0).tail(6).cwiseAbs().maxCoeff(), 0.0);
}

// Oracle: the Nyquist rule Ts < π/|λ|max, with |λ|max = 300 rad/s known by construction.
TEST(Float32Realization, SampleTimeAboveNyquistIsAnErrorWithTheMaximum) {
  const StateSpace K = testing::single_mode(300.0, 0.05, 1.0, 1.0);
  const double limit = codegen::max_sample_time(K);
  EXPECT_NEAR(limit, 3.14159265358979 / 300.0, 1e-12);
  EXPECT_THAT([&] { (void)codegen::realize_controller(K, {.Ts = 0.011}); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  HasSubstr("Ts must be < pi/|lambda| = 0.010472 s")));
  EXPECT_NO_THROW((void)codegen::realize_controller(K, {.Ts = 0.0104}));
}

// Oracle: the decimal literals round-trip ("%.9g" of the nearest float), dimensions as
// #defines, and the flop count from the structure: modal n = 6, p = 1, m = 2: C, D 2·(6+1),
// Ã 3 blocks of ≤ 4 entries, B 6, against the dense n² + n(p+m) + pm = 56.
TEST(C99Emitter, TextAndCounts) {
  const auto r = codegen::realize_controller(seeded_controller(9), {.Ts = kTs});
  const codegen::GeneratedCode code = codegen::emit_c99(r, {.prefix = "k9"});
  EXPECT_THAT(code.header, HasSubstr("#define K9_NX 6"));
  EXPECT_THAT(code.header, HasSubstr("void k9_step(k9_state* s, const float y[K9_NY], float "
                                     "u[K9_NU]);"));
  EXPECT_EQ(code.multiply_adds_needed, 36 + 6 * 3 + 2);
  EXPECT_LE(code.multiply_adds, 14 + 12 + 6);
  EXPECT_EQ(code.flops, 2 * code.multiply_adds + 6);
  const float c = float(r.controller.C()(0, 0));
  EXPECT_THAT(code.source, HasSubstr(fmt::format("{:.9g}", double(c))));
  EXPECT_EQ(std::stof(fmt::format("{:.9g}", double(c))), c);
  EXPECT_THAT(code.source, ::testing::Not(HasSubstr("malloc")));
  EXPECT_TRUE(code.warnings.empty());
}

// Oracle: the C compiler itself (gcc -std=c99 -Wall -Wextra -Wpedantic -Werror), for both forms,
// with and without saturation, with and without an integrating state.
TEST(C99Emitter, CompilesWarningFree) {
  const testing::TempDir dir;
  for (const StateSpace& K : {seeded_controller(10), with_integrator(seeded_controller(10))})
    for (const RealizationForm form : {RealizationForm::modal, RealizationForm::balanced})
      for (const bool saturate : {false, true}) {
        const auto r = codegen::realize_controller(K, {.Ts = kTs, .form = form});
        codegen::C99Options options{.prefix = "strict"};
        if (saturate) options.saturation = Vector::Constant(2, 5.0);
        const codegen::GeneratedCode code = codegen::emit_c99(r, options);
        testing::write_code(code, dir.path());
        std::vector<std::string> flags = codegen::strict_c99_flags();
        flags.push_back("-c");
        const codegen::CompileResult built =
            codegen::compile_c({.compiler = "gcc", .flags = flags}, {dir.path() / "strict.c"},
                               dir.path() / "strict.o");
        EXPECT_TRUE(built.ok) << to_string(form) << " saturation " << saturate << ":\n"
                              << built.output;
      }
}

// Oracle: the same realization in double precision (StateSpaceController) on 3000 seeded
// measurements in [−1, 1]: the float32 deviation stays below the first-order bound, and the
// bound is not vacuous: within kBoundSlack of the measured (the bound adds every rounding error
// with the same sign, linear in N for the integrator; actual errors random-walk, ~√N).
TEST(C99Emitter, CompiledCodeMatchesDoubleWithinTheFloat32Bound) {
  const testing::TempDir dir;
  const StateSpace K = with_integrator(seeded_controller(11));
  for (const RealizationForm form : {RealizationForm::modal, RealizationForm::balanced}) {
    const auto r = codegen::realize_controller(K, {.Ts = kTs, .form = form});
    testing::write_code(codegen::emit_c99(r, {.prefix = "hil"}), dir.path());
    codegen::CompiledController generated(dir.path(), "hil", kTs, 1, 2);
    StateSpaceController exact(r.controller);
    const Matrix y = seeded_measurements(3000, 5);
    const codegen::ControllerDeviation dev = codegen::controller_deviation(exact, generated, y);
    const codegen::Float32ErrorBound bound = codegen::float32_error_bound(r, y.rows());
    std::cout << to_string(form) << ": measured " << dev.max_command_deviation << ", bound "
              << bound.bound * dev.max_measurement << "\n";
    EXPECT_GT(dev.max_command_deviation, 0.0);  // it is float32
    EXPECT_LE(dev.max_command_deviation, bound.bound * dev.max_measurement);
    EXPECT_LE(bound.bound * dev.max_measurement, kBoundSlack * dev.max_command_deviation);
  }
}

// Oracle: closed form. A pure integrator u = x, x ← x + 0.5 y (the Tustin integrator of 1/s at
// Ts = 1 has D = 0.5: u = 0.5 y + x, x ← x + y) clamped at 1: without anti-windup the state
// keeps integrating; with conditional integration it is held, so u leaves the limit as soon as
// y changes sign.
TEST(C99Emitter, ConditionalIntegrationHoldsTheIntegratorWhileSaturated) {
  const testing::TempDir dir;
  const StateSpace integrator(Matrix::Zero(1, 1), Matrix::Ones(1, 1), Matrix::Ones(1, 1),
                              Matrix::Zero(1, 1));
  const auto r = codegen::realize_controller(integrator, {.Ts = 1.0});
  ASSERT_TRUE(r.integrating[0]);
  EXPECT_FALSE(codegen::emit_c99(r, {.prefix = "windup"}).warnings.empty());
  testing::write_code(codegen::emit_c99(r, {.prefix = "aw", .saturation = Vector::Ones(1)}),
                      dir.path());
  codegen::CompiledController k(dir.path(), "aw", 1.0, 1, 1);
  Vector u;
  for (int i = 0; i < 10; ++i) k.step(Vector::Ones(1), u);
  EXPECT_EQ(u[0], 1.0);
  EXPECT_GT(k.saturated_steps(), 8u);
  k.step(-Vector::Ones(1), u);  // x held near 1: u = −0.5 + x < 1
  EXPECT_LT(u[0], 1.0);
}

// Oracle: the contract: a non-finite measurement gives u = 0, a reset state and a fault.
TEST(C99Emitter, NonFiniteMeasurementResetsAndCountsAFault) {
  const testing::TempDir dir;
  const auto r = codegen::realize_controller(seeded_controller(12), {.Ts = kTs});
  testing::write_code(codegen::emit_c99(r, {.prefix = "nan"}), dir.path());
  codegen::CompiledController k(dir.path(), "nan", kTs, 1, 2);
  Vector u;
  k.step(Vector::Ones(1), u);
  k.step(Vector::Constant(1, std::numeric_limits<double>::quiet_NaN()), u);
  EXPECT_EQ(u, Vector::Zero(2));
  EXPECT_EQ(k.faults(), 1u);
}

TEST(C99Emitter, BadOptionsAreRejected) {
  const auto r = codegen::realize_controller(seeded_controller(13), {.Ts = kTs});
  EXPECT_THAT([&] { (void)codegen::emit_c99(r, {.prefix = "1abc"}); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("not a C identifier")));
  EXPECT_THAT([&] { (void)codegen::emit_c99(r, {.saturation = Vector::Ones(3)}); },
              ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("3 entries, expected one per "
                                                                  "command (2)")));
  EXPECT_THAT(
      [&] { (void)codegen::realize_controller(seeded_controller(13), {.Ts = 0.0}); },
      ::testing::ThrowsMessage<InvalidArgument>(HasSubstr("a sample time Ts > 0 is needed")));
}

// Oracle: the build's own report: a compile error surfaces with the compiler's message.
TEST(CompiledController, BuildFailureShowsTheCompilerOutput) {
  const testing::TempDir dir;
  std::ofstream(dir.path() / "broken.h") << "#include <stdint.h>\n";
  std::ofstream(dir.path() / "broken.c") << "this is not C;\n";
  EXPECT_THAT([&] { codegen::CompiledController(dir.path(), "broken", kTs, 1, 1); },
              ::testing::ThrowsMessage<FileError>(HasSubstr("host build of")));
  EXPECT_THAT(
      [&] {
        codegen::CompiledController(dir.path(), "broken", kTs, 1, 1,
                                    {.compiler = "no-such-compiler-quell"});
      },
      ::testing::ThrowsMessage<FileError>(HasSubstr("'no-such-compiler-quell' not found")));
}

// Oracle: arm-none-eabi-size of the object built by arm-none-eabi-gcc for the Cortex-M7: code
// in flash, the coefficients as read-only data (in .text for arm-none-eabi-size), no RAM but the
// caller's state struct.
TEST(CrossCompile, CortexM7ObjectHasCodeAndNoStaticRam) {
  if (!codegen::program_available("arm-none-eabi-gcc"))
    GTEST_SKIP() << "arm-none-eabi-gcc not installed (apt-get install gcc-arm-none-eabi "
                    "libnewlib-arm-none-eabi)";
  const testing::TempDir dir;
  const auto r = codegen::realize_controller(seeded_controller(14), {.Ts = kTs});
  const codegen::GeneratedCode code = codegen::emit_c99(r, {.prefix = "m7"});
  testing::write_code(code, dir.path());
  const codegen::CrossBuild b =
      codegen::cross_compile_cortex_m7(dir.path() / "m7.c", dir.path() / "m7.o");
  ASSERT_TRUE(b.compile.ok) << b.compile.output;
  ASSERT_TRUE(b.size.has_value());
  EXPECT_GE(b.size->flash(), 4 * code.coefficients);
  EXPECT_EQ(b.size->ram(), 0);
}

}  // namespace
}  // namespace quell
