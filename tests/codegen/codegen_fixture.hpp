// Test helpers of the codegen tests: writing generated code to a scratch directory
// (testing::TempDir of quell_test/temp_dir.hpp).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "quell/codegen/c99_emitter.hpp"
#include "quell_test/temp_dir.hpp"

namespace quell::testing {

inline void write_code(const codegen::GeneratedCode& code, const std::filesystem::path& dir) {
  std::ofstream(dir / code.header_name) << code.header;
  std::ofstream(dir / code.source_name) << code.source;
}

}  // namespace quell::testing
