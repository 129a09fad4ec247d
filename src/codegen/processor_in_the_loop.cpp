// Processor-in-the-loop (processor_in_the_loop.hpp): the firmware of pil_harness built in a fresh
// directory, sized (Berkeley `size`; the AVR's .rodata from `size -A`), checked against the
// board, run in its emulator under coreutils `timeout -s KILL`, and its lines read back: the
// commands from the bits of each float, the counts from the harness (simavr: Timer1, less the
// empty measurement and the cycles of its overflow interrupts) or from
// QEMU's execution trace (one line per instruction with -singlestep: the lines between the
// calls of quell_pil_begin and quell_pil_end).
#include "quell/codegen/processor_in_the_loop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>

#include "codegen/pil_harness.hpp"
#include "codegen/shell_command.hpp"
#include "codegen/temporary_directory.hpp"
#include "quell/base/error.hpp"
#include "quell/codegen/c_compiler.hpp"
#include "quell/codegen/compiled_controller.hpp"

namespace quell::codegen {
namespace {

namespace fs = std::filesystem;
using detail::quoted;

constexpr Eigen::Index kAvrTableBytes = 32 * 1024;  // PROGMEM read by near pointers (< 64 KiB)
constexpr Eigen::Index kTraceSteps = 2000;          // trace lines: ~ 100 bytes per instruction
constexpr int kKilled = 128 + 9;                    // timeout -s KILL: the shell's 128 + SIGKILL

struct Toolchain {
  std::string compiler, size, emulator;
  const char* packages;  // Debian packages that install them
  std::vector<std::string> flags, libraries;
};

Toolchain toolchain(PilTarget target, const PilOptions& o) {
  if (target == PilTarget::atmega2560) {
    std::vector<std::string> flags{"-mmcu=atmega2560", "-Os"};
    for (std::string& flag : strict_c99_flags()) flags.push_back(std::move(flag));
    return {o.compiler.empty() ? "avr-gcc" : o.compiler,
            "avr-size",
            o.emulator.empty() ? "simavr" : o.emulator,
            "gcc-avr avr-libc simavr",
            flags,
            {"-lm"}};
  }
  std::vector<std::string> flags = cortex_m7_flags();
  std::erase(flags, std::string("-c"));  // the harness links
  return {o.compiler.empty() ? "arm-none-eabi-gcc" : o.compiler,
          "arm-none-eabi-size",
          o.emulator.empty() ? "qemu-system-arm" : o.emulator,
          "gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm",
          flags,
          {}};
}

void require_tools(const Toolchain& t) {
  for (const std::string& tool : {t.compiler, t.size, t.emulator})
    require<FileError>(program_available(tool),
                       "pil: {} not found: install {} (scripts/install-deps.sh)", tool, t.packages);
  require<FileError>(program_available("timeout"), "pil: timeout not found: install coreutils");
}

// Bytes of one y, u or x in the code's type (float, double, int16_t, int32_t).
Eigen::Index word_bytes(Precision precision) {
  if (precision == Precision::float64) return 8;
  return precision == Precision::q15 ? 2 : 4;
}

void require_measurements(const GeneratedCode& code, PilTarget target, const Matrix& y) {
  require(!code.prefix.starts_with("quell_pil"),
          "pil: the prefix '{}' is reserved for the harness (quell_pil_*): choose another",
          code.prefix);
  require(y.rows() >= 1 && y.cols() == code.measurements,
          "pil: the measurement sequence is {}×{}, expected samples × {} (the controller's "
          "measurements)",
          y.rows(), y.cols(), code.measurements);
  require(target == PilTarget::cortex_m7 || code.precision != Precision::float64,
          "pil: double precision needs a double FPU: avr-gcc's double is 32-bit on the "
          "ATmega2560 (use float32, or --target cortex-m7)");
  require((y.array().abs() <= double(std::numeric_limits<float>::max())).all(),
          "pil: a measurement is not a finite float");
  if (target == PilTarget::atmega2560)
    require(y.size() * word_bytes(code.precision) <= kAvrTableBytes,
            "pil: {} samples × {} measurements need {} bytes of table, the ATmega2560 harness "
            "holds {}",
            y.rows(), y.cols(), y.size() * word_bytes(code.precision), kAvrTableBytes);
  else
    require(y.rows() <= kTraceSteps, "pil: {} samples on the Cortex-M7, at most {} are traced",
            y.rows(), kTraceSteps);
}

// The sum of the sections whose names start with ".rodata" in `size -A` (SysV) output.
long long rodata_bytes(const std::string& size_tool, const fs::path& object) {
  const detail::CommandOutput out =
      detail::run_shell(quoted(size_tool) + " -A " + quoted(object.string()));
  require<FileError>(out.exit_code == 0, "{} -A {}: {}", size_tool, object.string(), out.output);
  std::istringstream lines(out.output);
  long long total = 0;
  std::string name;
  long long bytes = 0;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    if ((words >> name >> bytes) && name.starts_with(".rodata")) total += bytes;
  }
  return total;
}

void require_fits(const GeneratedCode& code, const TargetProfile& board, const ObjectSize& fw) {
  require(fw.flash() <= board.flash_bytes,
          "pil: {} does not fit the {}'s flash: the firmware needs {} bytes, the board has {} "
          "({} too many)",
          code.prefix, board.board, fw.flash(), board.flash_bytes, fw.flash() - board.flash_bytes);
  const long long ram = fw.ram() + board.stack_reserve_bytes;
  require(ram <= board.ram_bytes,
          "pil: {} does not fit the {}'s RAM: the firmware needs {} bytes (.data + .bss) + {} for "
          "the stack = {}, the board has {} ({} too many)",
          code.prefix, board.board, fw.ram(), board.stack_reserve_bytes, ram, board.ram_bytes,
          ram - board.ram_bytes);
}

std::string emulator_command(PilTarget target, const Toolchain& t, const fs::path& dir,
                             const PilOptions& o) {
  const std::string limit = fmt::format("timeout -s KILL {:g} ", o.timeout_s);
  const std::string elf = quoted((dir / "pil.elf").string());
  if (target == PilTarget::atmega2560)
    return limit + quoted(t.emulator) + " -m atmega2560 -f 16000000 " + elf;
  return limit + quoted(t.emulator) +
         " -M mps2-an500 -nographic -monitor none -serial none"
         " -semihosting-config enable=on,target=native -singlestep -d exec,nochain -D " +
         quoted((dir / "trace.txt").string()) + " -kernel " + elf;
}

// A harness line without the ANSI colour escapes simavr puts around its UART lines.
std::string without_escapes(std::string line) {
  for (std::size_t escape; (escape = line.find('\033')) != std::string::npos;)
    line.erase(escape, line.find('m', escape) - escape + 1);
  return line;
}

// The hexadecimal words (8 or 16 digits) of a harness line "TAG W1 W2 ... E" (simavr may append
// a '.' to the line): nullopt for another line.
std::optional<std::vector<std::uint64_t>> harness_words(const std::string& line, char tag) {
  std::istringstream words(without_escapes(line));
  std::string word;
  if (!(words >> word) || word != std::string(1, tag)) return std::nullopt;
  std::vector<std::uint64_t> values;
  while (words >> word && word[0] != 'E') {
    require<FileError>(
        (word.size() == 8 || word.size() == 16) &&
            std::all_of(word.begin(), word.end(), [](unsigned char c) { return std::isxdigit(c); }),
        "pil: unexpected harness word '{}' in '{}'", word, line);
    values.push_back(std::stoull(word, nullptr, 16));
  }
  if (word.empty() || word[0] != 'E') return std::nullopt;
  return values;
}

// Command i from its bits: a float (the low 32 bits), a double, or a fixed-point integer
// (sign-extended to 32 bits) times the command's LSB.
double command_value(std::uint64_t bits, const GeneratedCode& code, Eigen::Index i) {
  switch (code.precision) {
    case Precision::float64:
      return std::bit_cast<double>(bits);
    case Precision::q15:
    case Precision::q31:
      return double(std::bit_cast<std::int32_t>(std::uint32_t(bits))) * code.output_lsb[i];
    case Precision::float32:
      break;
  }
  return double(std::bit_cast<float>(std::uint32_t(bits)));
}

struct HarnessOutput {
  Matrix commands;
  std::vector<long long> counts;  // atmega2560: the raw Timer1 counts per step
  long long empty = 0;            // atmega2560: the empty measurement
  long long overflow = 0;         // atmega2560: one overflow interrupt
};

HarnessOutput read_harness(PilTarget target, const GeneratedCode& code, Eigen::Index samples,
                           const std::string& output) {
  HarnessOutput h{.commands = Matrix(samples, code.commands)};
  const std::size_t counted = target == PilTarget::atmega2560 ? 1 : 0;
  Eigen::Index k = 0;
  bool done = false;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (const auto c = harness_words(line, 'C'); c && c->size() == 2) {
      h.empty = static_cast<long long>((*c)[0]);
      h.overflow = static_cast<long long>((*c)[1]);
    }
    const std::string text = without_escapes(line);
    done = done || text == "D" || text == "D.";
    const auto s = harness_words(line, 'S');
    if (!s) continue;
    require<FileError>(k < samples && s->size() == counted + std::size_t(code.commands),
                       "pil: unexpected harness line '{}'", line);
    if (counted) h.counts.push_back((*s)[0]);
    for (Eigen::Index i = 0; i < code.commands; ++i)
      h.commands(k, i) = command_value((*s)[counted + std::size_t(i)], code, i);
    ++k;
  }
  require<FileError>(k == samples && done,
                     "pil: the emulator reported {} of {} steps; its output:\n{}", k, samples,
                     output.substr(0, 2000));
  return h;
}

// Instructions between each quell_pil_begin and the next quell_pil_end in QEMU's trace
// ("Trace N: HOST [flags/pc/flags/flags] SYMBOL", one line per instruction); the first pair is
// the empty one.
std::vector<long long> traced_counts(const fs::path& trace) {
  std::ifstream in(trace);
  require<FileError>(bool(in), "pil: {}: no execution trace", trace.string());
  std::vector<long long> counts;
  long long n = 0;
  bool counting = false;
  for (std::string line; std::getline(in, line);) {
    const std::string_view symbol = std::string_view(line).substr(line.rfind(' ') + 1);
    if (symbol == "quell_pil_begin") {
      counting = true;
      n = 0;
    } else if (symbol == "quell_pil_end" && counting) {
      counts.push_back(n);
      counting = false;
    } else if (counting) {
      ++n;
    }
  }
  return counts;
}

struct Firmware {
  fs::path elf;
  std::string link_command;
  ObjectSize controller, whole;  // the controller's object, the linked firmware
  long long controller_rodata = 0;
};

// The controller's object and the firmware with the harness, built in `dir` and sized.
Firmware build_firmware(const GeneratedCode& code, PilTarget target, const Toolchain& tools,
                        const fs::path& dir, const Matrix& y) {
  const detail::PilFirmwareSource harness = detail::pil_harness(target, code, y);
  std::ofstream(dir / code.header_name) << code.header;
  std::ofstream(dir / code.source_name) << code.source;
  std::ofstream(dir / "pil_main.c") << harness.main_source;
  std::vector<std::string> link = tools.flags;
  // avr-ld's own check of the 8 KiB data region would only say "not within region `data'":
  // widened to the address space, so that require_fits can say by how much.
  if (target == PilTarget::atmega2560) link.push_back("-Wl,--defsym=__DATA_REGION_LENGTH__=0xfe00");
  if (target == PilTarget::cortex_m7) {
    std::ofstream(dir / "pil.ld") << harness.linker_script;
    link.insert(link.end(),
                {"--specs=nano.specs", "-nostartfiles", "-T", (dir / "pil.ld").string()});
  }
  std::vector<std::string> object_flags = tools.flags;
  object_flags.push_back("-c");
  const fs::path object = dir / "controller.o";
  Firmware fw{.elf = dir / "pil.elf"};
  const auto build = [&](const std::vector<std::string>& flags,
                         const std::vector<fs::path>& sources, const fs::path& output) {
    const CompileResult built =
        compile_c({.compiler = tools.compiler, .flags = flags, .libraries = tools.libraries},
                  sources, output);
    require<FileError>(built.ok, "pil: the {} build failed ({}):\n{}", to_string(target),
                       built.command, built.output);
    return built.command;
  };
  build(object_flags, {dir / code.source_name}, object);
  fw.link_command = build(link, {dir / "pil_main.c", dir / code.source_name}, fw.elf);
  fw.controller = object_size(tools.size, object);
  fw.whole = object_size(tools.size, fw.elf);
  if (target == PilTarget::atmega2560) fw.controller_rodata = rodata_bytes(tools.size, object);
  return fw;
}

// The cost of each step: the harness's Timer1 counts less the empty measurement and the
// overflow interrupts (each count's upper 16 bits are its overflows), or the traced
// instructions less the empty pair's.
std::vector<long long> step_counts(PilTarget target, const HarnessOutput& h, const fs::path& trace,
                                   Eigen::Index samples) {
  std::vector<long long> counts;
  if (target == PilTarget::atmega2560) {
    for (const long long c : h.counts) counts.push_back(c - h.empty - (c >> 16) * h.overflow);
    return counts;
  }
  const std::vector<long long> traced = traced_counts(trace);
  require<FileError>(traced.size() == std::size_t(samples) + 1,
                     "pil: the trace holds {} measured steps, expected {}", traced.size(),
                     samples + 1);
  for (std::size_t k = 1; k < traced.size(); ++k) counts.push_back(traced[k] - traced[0]);
  return counts;
}

}  // namespace

Matrix pil_test_sequence(Eigen::Index measurements, Eigen::Index samples, std::uint64_t seed) {
  require(measurements >= 1 && samples >= 1,
          "pil_test_sequence: {} measurements and {} samples (expected ≥ 1)", measurements,
          samples);
  Matrix y(samples, measurements);
  for (Eigen::Index j = 0; j < measurements; ++j)
    y.col(j) =
        uniform_noise(1.0, {.fs = 1.0, .duration = double(samples - 1)}, seed + std::uint64_t(j))
            .values()
            .col(0);
  return y;
}

PilRun processor_in_the_loop(const GeneratedCode& code, PilTarget target, const Matrix& y,
                             const PilOptions& options) {
  require_measurements(code, target, y);
  require(options.timeout_s > 0.0, "pil: the timeout must be > 0 s, found {}", options.timeout_s);
  const Toolchain tools = toolchain(target, options);
  require_tools(tools);
  const detail::TemporaryDirectory dir("quell-pil");
  const Firmware fw = build_firmware(code, target, tools, dir.path, y);
  require_fits(code, target_profile(target), fw.whole);
  PilRun run{.target = target};
  // the state struct: real x[NX]; uint32_t saturated_steps, faults
  const long long state = word_bytes(code.precision) * code.states + 8;
  run.flash_bytes = fw.controller.flash();
  run.ram_bytes = fw.controller.ram() + fw.controller_rodata + state;
  run.firmware_flash_bytes = fw.whole.flash();
  run.firmware_ram_bytes = fw.whole.ram();
  run.build_command = fw.link_command;
  run.emulator_command = emulator_command(target, tools, dir.path, options);
  const detail::CommandOutput out = detail::run_shell(run.emulator_command);
  require<FileError>(out.exit_code != kKilled, "pil: {} did not finish within {:g} s",
                     tools.emulator, options.timeout_s);
  require<FileError>(out.exit_code == 0, "pil: {} failed (exit {}): {}", run.emulator_command,
                     out.exit_code, out.output.substr(0, 2000));
  HarnessOutput h = read_harness(target, code, y.rows(), out.output);
  run.commands = std::move(h.commands);
  run.counts = step_counts(target, h, dir.path / "trace.txt", y.rows());
  run.max_count = *std::max_element(run.counts.begin(), run.counts.end());
  run.mean_count = double(std::accumulate(run.counts.begin(), run.counts.end(), 0LL)) /
                   double(run.counts.size());
  return run;
}

PilLoop processor_in_the_loop(const hardware::HardwareLoop& loop, SampledController& design,
                              const GeneratedCode& code, PilTarget target, const Matrix& d,
                              const PilOptions& options) {
  require(code.precision != Precision::float64,
          "pil: the loop compares with the host build, which is float32 or fixed point: generate "
          "float32, q15 or q31 code");
  const detail::TemporaryDirectory dir("quell-pil-host");
  std::ofstream(dir.path / code.header_name) << code.header;
  std::ofstream(dir.path / code.source_name) << code.source;
  CompiledController host(dir.path, code);
  PilLoop r{.hil = host_in_the_loop(loop, design, host, d)};
  r.run = processor_in_the_loop(code, target, r.hil.generated.measured, options);
  const Matrix& u_host = r.hil.generated.requested;
  r.max_command_difference = (r.run.commands - u_host).cwiseAbs().maxCoeff();
  r.identical = (r.run.commands.array() == u_host.array()).all();
  return r;
}

}  // namespace quell::codegen
