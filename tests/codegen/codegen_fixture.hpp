// Test helpers of the codegen tests: a scratch directory per test and writing generated code
// to it.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "quell/codegen/c99_emitter.hpp"

namespace quell::testing {

// A fresh directory under the system's temporary directory, removed at the end of the test.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "quell-codegen-test-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) ADD_FAILURE() << "mkdtemp " << pattern;
    path_ = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void write_code(const codegen::GeneratedCode& code, const std::filesystem::path& dir) {
  std::ofstream(dir / code.header_name) << code.header;
  std::ofstream(dir / code.source_name) << code.source;
}

}  // namespace quell::testing
