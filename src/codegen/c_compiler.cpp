// Running the C compilers on generated code through the shell (POSIX popen, the compiler's
// stdout and stderr captured together), and reading `arm-none-eabi-size` (Berkeley format:
// "text data bss dec hex filename", GNU binutils manual, §size).
#include "quell/codegen/c_compiler.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <sstream>

#include "codegen/shell_command.hpp"
#include "quell/base/error.hpp"

namespace quell::codegen {
using detail::CommandOutput;
using detail::quoted;
using detail::run_shell;

bool program_available(const std::string& program) {
  return run_shell(fmt::format("command -v {} >/dev/null", quoted(program))).exit_code == 0;
}

CompileResult compile_c(const CompilerCommand& command,
                        const std::vector<std::filesystem::path>& sources,
                        const std::filesystem::path& output) {
  CompileResult r;
  std::vector<std::string> words{quoted(command.compiler)};
  for (const std::string& flag : command.flags) words.push_back(quoted(flag));
  for (const auto& source : sources) words.push_back(quoted(source.string()));
  for (const std::string& library : command.libraries) words.push_back(quoted(library));
  words.insert(words.end(), {"-o", quoted(output.string())});
  r.command = fmt::format("{}", fmt::join(words, " "));
  const CommandOutput out = run_shell(r.command);
  if (out.exit_code == detail::kCommandNotFound && !program_available(command.compiler))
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

ObjectSize object_size(const std::string& size_tool, const std::filesystem::path& file) {
  const CommandOutput size = run_shell(quoted(size_tool) + " " + quoted(file.string()));
  std::istringstream lines(size.output);
  std::string header;
  std::getline(lines, header);
  ObjectSize s;
  require<FileError>(size.exit_code == 0 && bool(lines >> s.text >> s.data >> s.bss),
                     "{} {}: unexpected output '{}'", size_tool, file.string(), size.output);
  return s;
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
  if (build.compile.ok) build.size = object_size("arm-none-eabi-size", object);
  return build;
}

}  // namespace quell::codegen
