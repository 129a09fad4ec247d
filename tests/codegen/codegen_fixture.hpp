// Test helpers of the codegen tests: writing generated code to a scratch directory
// (testing::TempDir of quell_test/temp_dir.hpp), the seeded controller of the PIL tests, the
// tools a PIL target needs.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "quell/codegen/c99_emitter.hpp"
#include "quell/codegen/c_compiler.hpp"
#include "quell/codegen/controller_realization.hpp"
#include "quell/codegen/pil_target.hpp"
#include "quell_test/modal_models.hpp"
#include "quell_test/temp_dir.hpp"

namespace quell::testing {

inline void write_code(const codegen::GeneratedCode& code, const std::filesystem::path& dir) {
  std::ofstream(dir / code.header_name) << code.header;
  std::ofstream(dir / code.source_name) << code.source;
}

// 3 modes, ζ = 0.05, ω in [5, 300] rad/s, 1 measurement, 2 commands, at 1 kHz (as
// test_c99_emitter.cpp).
inline codegen::ControllerRealization seeded_pil_realization(unsigned seed) {
  return codegen::realize_controller(random_modal_model(3, 0.05, 5.0, 300.0, 1, 2, seed),
                                     {.Ts = 1e-3});
}

// Empty when the target's compiler, size tool and emulator are installed; the reason otherwise.
inline std::string missing_pil_tools(codegen::PilTarget target) {
  const std::vector<std::string> tools =
      target == codegen::PilTarget::atmega2560
          ? std::vector<std::string>{"avr-gcc", "avr-size", "simavr"}
          : std::vector<std::string>{"arm-none-eabi-gcc", "arm-none-eabi-size", "qemu-system-arm"};
  for (const std::string& tool : tools)
    if (!codegen::program_available(tool))
      return tool + " not installed (scripts/install-deps.sh installs it)";
  return "";
}

}  // namespace quell::testing
