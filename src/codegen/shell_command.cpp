// Shell commands of the code generation (shell_command.hpp): popen(3) with "2>&1", the status
// decoded by WIFEXITED/WEXITSTATUS (POSIX.1-2017, wait).
#include "codegen/shell_command.hpp"

#include <fmt/format.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>

#include "quell/base/error.hpp"

namespace quell::codegen::detail {

std::string quoted(const std::string& word) {
  std::string result = "'";
  for (const char c : word) result += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return result + "'";
}

CommandOutput run_shell(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) throw FileError(fmt::format("cannot start '{}'", command));
  CommandOutput r;
  std::array<char, 4096> buffer{};
  std::size_t read = 0;
  while ((read = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    r.output.append(buffer.data(), read);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace quell::codegen::detail
