// Running a C compiler on generated code: the host build for the host-in-the-loop check (a
// shared object loaded with dlopen), warning checks (gcc -std=c99 -Wall -Wextra -Wpedantic
// -Werror), and the Cortex-M7 cross build with its flash and RAM use (arm-none-eabi-gcc,
// arm-none-eabi-size; Debian gcc-arm-none-eabi and libnewlib-arm-none-eabi).
//
//   const CompileResult r = compile_c({.compiler = "cc", .flags = {"-std=c99", "-c"}},
//                                     {"dir/k.c"}, "dir/k.o");
//   if (!r.ok) fmt::print("{}\n", r.output);   // the compiler's messages
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace quell::codegen {

struct CompilerCommand {
  std::string compiler = "cc";         // a program on PATH or a path
  std::vector<std::string> flags;      // e.g. {"-std=c99", "-O2", "-c"}
  std::vector<std::string> libraries;  // after the sources (link order), e.g. {"-lm"}
};

struct CompileResult {
  bool ok = false;
  int exit_code = 0;
  std::string command;  // as run
  std::string output;   // stdout and stderr of the compiler
};

// Whether `program` can be run (found on PATH, or an executable path).
bool program_available(const std::string& program);

// compiler flags sources libraries -o output. Never throws for a failing build (ok = false, the
// output says why); throws FileError when the compiler cannot be started at all.
CompileResult compile_c(const CompilerCommand& command,
                        const std::vector<std::filesystem::path>& sources,
                        const std::filesystem::path& output);

// The warning flags every generated file must pass: -std=c99 -Wall -Wextra -Wpedantic -Werror.
std::vector<std::string> strict_c99_flags();

// The Teensy 4.1 (i.MX RT1062, Cortex-M7 with double-precision FPU) flags: -std=c99 -O2
// -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb plus strict_c99_flags, -c.
std::vector<std::string> cortex_m7_flags();

struct ObjectSize {
  long long text = 0, data = 0, bss = 0;
  long long flash() const { return text + data; }  // code + initialized data
  long long ram() const { return data + bss; }
};

// text, data and bss of an object or executable, read from a Berkeley-format size tool
// (`avr-size`, `arm-none-eabi-size`). Throws FileError when the tool fails or prints something
// else.
ObjectSize object_size(const std::string& size_tool, const std::filesystem::path& file);

struct CrossBuild {
  CompileResult compile;
  std::optional<ObjectSize> size;  // from arm-none-eabi-size when the build succeeded
};

// Cross-compiles one source for the Cortex-M7 into `object` and sizes it. Throws FileError when
// arm-none-eabi-gcc or arm-none-eabi-size is missing (program_available tells beforehand).
CrossBuild cross_compile_cortex_m7(const std::filesystem::path& source,
                                   const std::filesystem::path& object);

}  // namespace quell::codegen
