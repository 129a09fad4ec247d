// A fresh build directory for generated code (mkdtemp(3), POSIX.1-2008) under $TMPDIR (or /tmp),
// removed with its content on destruction: the host build of compiled_controller.cpp and the
// firmware of processor_in_the_loop.cpp.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <string>

#include "quell/base/error.hpp"

namespace quell::codegen::detail {

struct TemporaryDirectory {
  std::filesystem::path path;
  // `stem`: the name's start, e.g. "quell-hil" (quell-hil-XXXXXX). Throws FileError when the
  // directory cannot be created.
  explicit TemporaryDirectory(const std::string& stem) {
    std::string pattern = (std::filesystem::temp_directory_path() / (stem + "-XXXXXX")).string();
    require<FileError>(mkdtemp(pattern.data()) != nullptr, "cannot create a temporary directory {}",
                       pattern);
    path = pattern;
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
};

}  // namespace quell::codegen::detail
