// Test helper: paths of the repository's files (examples/, tests/ data). ctest sets
// QUELL_SOURCE_DIR (tests/CMakeLists.txt); run by hand, the tests look in the working directory.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

namespace quell::testing {

inline std::filesystem::path source_dir() {
  const char* root = std::getenv("QUELL_SOURCE_DIR");
  return root ? std::filesystem::path(root) : std::filesystem::current_path();
}

// examples/NAME, e.g. example("cantilever/cantilever_modes.csv").
inline std::filesystem::path example(const std::string& name) {
  return source_dir() / "examples" / name;
}

}  // namespace quell::testing
