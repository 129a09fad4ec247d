// The first half of `make demo` as the Makefile runs it: examples/cantilever/demo.sh with a
// relative path to the binary and a relative output directory (make passes
// build/release/apps/quell/quell and out/demo). The thesis comparison it calls changes into
// each system's directory; with relative paths it used to fail there ("build/release/apps/quell/
// quell: No such file or directory"). Oracle: the files of the report and its figure links,
// relative to the report.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "cli_fixture.hpp"

namespace quell {
namespace demo_test {
namespace {

using ::testing::HasSubstr;

TEST_F(CliTest, DemoRunsWithRelativePaths) {
  const fs::path binary = fs::relative(QUELL_EXE, dir_);
  const std::string command = "cd '" + dir_.string() + "' && QUELL='" + binary.string() + "' '" +
                              kSource + "/examples/cantilever/demo.sh' out/demo >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(dir_ / "out/demo/report.md");
  const std::string report(std::istreambuf_iterator<char>(in), {});
  for (const char* system : {"cantilever", "two_link", "five_dof"}) {
    const std::string figure = std::string("comparison/") + system + "/tip.svg";
    EXPECT_THAT(report, HasSubstr("figure: " + figure));
    EXPECT_TRUE(fs::exists(dir_ / "out/demo" / figure)) << figure;
  }
}

}  // namespace
}  // namespace demo_test
}  // namespace quell
