// Running the C compilers on generated code through the shell (POSIX popen, the compiler's
// stdout and stderr captured together), and reading `arm-none-eabi-size` (Berkeley format:
// "text data bss dec hex filename", GNU binutils manual, §size).
#include "quell/codegen/c_compiler.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <sstream>

#include "quell/base/error.hpp"

namespace quell::codegen {
namespace {

// A single-quoted shell word ('it'\''s').
std::string quoted(const std::string& word) {
  std::string result = "'";
  for (const char c : word) result += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return result + "'";
}

struct CommandOutput {
  int exit_code = 0;
  std::string output;
};

CommandOutput run(const std::string& command) {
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

constexpr int kCommandNotFound = 127;  // the shell's status for a program it cannot find

}  // namespace

bool program_available(const std::string& program) {
  return run(fmt::format("command -v {} >/dev/null", quoted(program))).exit_code == 0;
}

CompileResult compile_c(const CompilerCommand& command,
                        const std::vector<std::filesystem::path>& sources,
                        const std::filesystem::path& output) {
  CompileResult r;
  std::vector<std::string> words{quoted(command.compiler)};
  for (const std::string& flag : command.flags) words.push_back(quoted(flag));
  for (const auto& source : sources) words.push_back(quoted(source.string()));
  words.insert(words.end(), {"-o", quoted(output.string())});
  r.command = fmt::format("{}", fmt::join(words, " "));
  const CommandOutput out = run(r.command);
  if (out.exit_code == kCommandNotFound && !program_available(command.compiler))
    throw FileError(
        fmt::format("C compiler '{}' not found (install gcc, or give another "
                    "compiler)",
                    command.compiler));
  r.exit_code = out.exit_code;
  r.output = out.output;
  r.ok = out.exit_code == 0;
  return r;
}

std::vector<std::string> strict_c99_flags() {
  return {"-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror"};
}

std::vector<std::string> cortex_m7_flags() {
  std::vector<std::string> flags = strict_c99_flags();
  flags.insert(flags.end(),
               {"-O2", "-mcpu=cortex-m7", "-mfpu=fpv5-d16", "-mfloat-abi=hard", "-mthumb", "-c"});
  return flags;
}

CrossBuild cross_compile_cortex_m7(const std::filesystem::path& source,
                                   const std::filesystem::path& object) {
  for (const char* tool : {"arm-none-eabi-gcc", "arm-none-eabi-size"})
    require<FileError>(program_available(tool),
                       "{} not found: install gcc-arm-none-eabi and libnewlib-arm-none-eabi "
                       "(scripts/install-deps.sh)",
                       tool);
  CrossBuild build{
      compile_c({.compiler = "arm-none-eabi-gcc", .flags = cortex_m7_flags()}, {source}, object),
      std::nullopt};
  if (!build.compile.ok) return build;
  const CommandOutput size = run("arm-none-eabi-size " + quoted(object.string()));
  std::istringstream lines(size.output);
  std::string header;
  std::getline(lines, header);
  ObjectSize s;
  if (size.exit_code == 0 && (lines >> s.text >> s.data >> s.bss)) build.size = s;
  require<FileError>(build.size.has_value(), "arm-none-eabi-size {}: unexpected output '{}'",
                     object.string(), size.output);
  return build;
}

}  // namespace quell::codegen
