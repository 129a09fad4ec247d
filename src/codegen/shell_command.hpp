// Running an external program of the code generation (compilers, size tools, emulators) through
// the shell: POSIX popen, stdout and stderr captured together (c_compiler.cpp,
// processor_in_the_loop.cpp).
#pragma once

#include <string>

namespace quell::codegen::detail {

// A single-quoted shell word ('it'\''s').
std::string quoted(const std::string& word);

struct CommandOutput {
  int exit_code = 0;
  std::string output;  // stdout and stderr
};

// Runs `command` with /bin/sh; exit_code is -1 when it did not exit normally. Throws FileError
// when the shell cannot be started.
CommandOutput run_shell(const std::string& command);

// The shell's status for a program it cannot find.
inline constexpr int kCommandNotFound = 127;

}  // namespace quell::codegen::detail
