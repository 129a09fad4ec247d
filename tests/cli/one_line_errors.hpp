// Bad input at the CLI: each command exits with status 2 and prints one line on stderr that
// contains the expected message (the robust commands' tests).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <string>

#include "cli_fixture.hpp"

namespace quell {

struct BadInputCase {
  const char* args;
  const char* message;
};

// `quell` runs `quell ARGS` (CliTest::quell).
template <class Quell>
void expect_one_line_errors(std::initializer_list<BadInputCase> cases, Quell quell) {
  for (const BadInputCase& c : cases) {
    const CliResult run = quell(std::string(c.args));
    EXPECT_EQ(run.status, 2) << c.args;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.args << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  }
}

}  // namespace quell
