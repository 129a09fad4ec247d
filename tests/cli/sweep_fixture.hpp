// The fixture of the `quell sweep` CLI tests: the test directory holds small.yaml, the small
// cantilever case of the sweep tests (quell_test/sweep_case.hpp).
#pragma once

#include <fstream>
#include <iterator>
#include <string>

#include "cli_fixture.hpp"
#include "quell_test/sweep_case.hpp"

namespace quell {

// The bytes of a file ("" when it cannot be read).
inline std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

class CliSweepFixture : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    file("small.yaml", testing::small_case_text());
  }
};

}  // namespace quell
