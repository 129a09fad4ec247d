// The Must-show designs of issue 8 (cantilever LQG, 2L2JM and 5-DOF H∞): for each, the
// generated code compiles warning-free with gcc and arm-none-eabi-gcc, and its host-in-the-loop
// run matches the double-precision design loop.
// Oracles: the C compilers (-std=c99 -Wall -Wextra -Wpedantic -Werror); the design's own loop in
// double precision (quell::hardware::HardwareLoop with StateSpaceController, the same plant,
// disturbance, sensor and delay) for the HIL match; the first-order bound of
// float32_error_bound.hpp for the controllers run open loop on the same measurements.
#include <gtest/gtest.h>

#include <iostream>

#include "codegen/codegen_fixture.hpp"
#include "quell/codegen/c99_emitter.hpp"
#include "quell/codegen/c_compiler.hpp"
#include "quell/codegen/compiled_controller.hpp"
#include "quell/codegen/float32_error_bound.hpp"
#include "quell/codegen/host_in_the_loop.hpp"
#include "quell/hardware/sensor_file.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/thesis_designs.hpp"

namespace quell {
namespace {

// Issue 8's target: the float32 loop within 1% of the peak tip displacement of the design.
constexpr double kHilTolerance = 0.01;

struct DesignCheck {
  codegen::GeneratedCode code;
  codegen::HilComparison hil;
  codegen::Float32ErrorBound bound;
};

void expect_compiles(const testing::TempDir& dir, const codegen::GeneratedCode& code) {
  std::vector<std::string> flags = codegen::strict_c99_flags();
  flags.insert(flags.end(), {"-O2", "-c"});
  const codegen::CompileResult host = codegen::compile_c(
      {.compiler = "gcc", .flags = flags}, {dir.path() / code.source_name}, dir.path() / "host.o");
  EXPECT_TRUE(host.ok) << host.output;
  if (!codegen::program_available("arm-none-eabi-gcc")) {
    std::cout << "arm-none-eabi-gcc not installed: cross build skipped\n";
    return;
  }
  const codegen::CrossBuild m7 =
      codegen::cross_compile_cortex_m7(dir.path() / code.source_name, dir.path() / "m7.o");
  ASSERT_TRUE(m7.compile.ok) << m7.compile.output;
  std::cout << code.prefix << ": Cortex-M7 flash " << m7.size->flash() << " B, RAM "
            << m7.size->ram() << " B\n";
}

DesignCheck check_design(const testing::ThesisDesign& design, const hardware::HardwareSetup& hw,
                         codegen::RealizationForm form) {
  const testing::TempDir dir;
  const auto r = codegen::realize_controller(design.controller, {.Ts = design.Ts, .form = form});
  DesignCheck c{.code = codegen::emit_c99(r, {.prefix = design.name}), .hil = {}, .bound = {}};
  testing::write_code(c.code, dir.path());
  expect_compiles(dir, c.code);
  const hardware::HardwareLoop loop(design.plant, design.signals, design.Ts, hw);
  StateSpaceController exact(r.controller);
  codegen::CompiledController generated(dir.path(), design.name, design.Ts, r.controller.nu(),
                                        r.controller.ny());
  c.hil = codegen::host_in_the_loop(loop, exact, generated, design.d);
  c.bound = codegen::float32_error_bound(r, design.d.rows());
  std::cout << design.name << " (" << to_string(form) << ", " << r.controller.nx() << " states, Ts "
            << design.Ts << " s): tip peak " << c.hil.peak_output << ", deviation "
            << c.hil.max_output_deviation << " (" << 100 * c.hil.relative_to_peak
            << "% of peak), effort deviation " << c.hil.max_effort_deviation << " ("
            << 100 * c.hil.effort_relative_to_peak << "% of peak effort); open loop "
            << c.hil.open_loop.max_command_deviation << " <= bound "
            << c.bound.bound * c.hil.open_loop.max_measurement << "; multiply-adds "
            << c.code.multiply_adds << " (dense " << c.code.multiply_adds_needed << ")\n";
  return c;
}

void expect_matches(const DesignCheck& c) {
  EXPECT_LE(c.hil.relative_to_peak, kHilTolerance);
  EXPECT_LE(c.hil.effort_relative_to_peak, kHilTolerance);
  EXPECT_GT(c.hil.open_loop.max_command_deviation, 0.0);  // float32 differs from double
  EXPECT_LE(c.hil.open_loop.max_command_deviation, c.bound.bound * c.hil.open_loop.max_measurement);
}

// With the tip sensor of thesis §5.1 (10-bit ADC, ±5 mm range; its noise seeded) and one sample
// of loop delay: both runs see the same quantized, delayed measurements. Measured (10 kHz, 1 s):
// tip deviation 0.018% (modal) and 1e-4 % (balanced) of the 3.4 mm peak; efforts 0.27% (modal:
// a few ADC counts flip between the runs) and 6e-5 %; Cortex-M7 flash 384 and 428 B.
TEST(ThesisDesigns, CantileverLqg) {
  const testing::ThesisDesign design = testing::cantilever_lqg();
  const hardware::HardwareSetup hw{.sensor = hardware::read_sensor_chain(
                                       testing::example("sensors/bk4370_arduino.yaml").string()),
                                   .delay_samples = 1};
  for (const auto form : {codegen::RealizationForm::modal, codegen::RealizationForm::balanced})
    expect_matches(check_design(design, hw, form));
}

// Measured (13 states, 20 kHz): tip deviation 1.1e-4 % of the 9.6 mm peak, efforts 1.2e-3 %;
// 66 multiply-adds per step (dense 210), flash 884 B.
TEST(ThesisDesigns, TwoLinkHinf) {
  const DesignCheck c = check_design(testing::two_link_hinf(), {}, codegen::RealizationForm::modal);
  expect_matches(c);
}

// The reduced 5-DOF controller has an unstable pair (Re λ = +1.28 rad/s): without a saturation
// the emitter warns that it would wind up. Measured (12 states, 1 kHz): tip deviation 3.6e-4 %
// of the 60 mm peak, efforts 7.9e-5 %; 62 multiply-adds (dense 182), flash 812 B.
TEST(ThesisDesigns, FiveDofHinf) {
  const DesignCheck c = check_design(testing::five_dof_hinf(), {}, codegen::RealizationForm::modal);
  expect_matches(c);
  EXPECT_FALSE(c.code.warnings.empty());
}

}  // namespace
}  // namespace quell
