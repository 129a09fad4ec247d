// Processor-in-the-loop (issue 23): the generated controller cross-compiled with a small harness
// for the board's processor and run in an emulator of it, stepped over a measurement sequence
// linked into the firmware's flash; the commands it computes come back bit for bit, with the
// cost of every step:
//   atmega2560  avr-gcc -mmcu=atmega2560 -Os (the Arduino IDE's setting), avr-libc's libm;
//               simavr -m atmega2560 -f 16000000, cycles per step by Timer1 at the CPU clock
//   cortex-m7   arm-none-eabi-gcc with the Teensy 4.1 flags of cortex_m7_flags (hard float);
//               qemu-system-arm -M mps2-an500 -semihosting, instructions per step from its
//               one-instruction-per-block execution trace (-singlestep -d exec,nochain)
// A step's cost is the call as the caller sees it (argument set-up, call, body, return), the
// cost of the empty measurement subtracted (and on the ATmega2560 the cycles of Timer1's overflow
// interrupts, measured by the harness: steps of more than 2¹⁶ cycles count exactly too). The host
// compares the commands with the design's.
//
//   const GeneratedCode code = emit_c99(realize_controller(K, {.Ts = 1e-3}), {.prefix = "k"});
//   const Matrix y = pil_test_sequence(code.measurements, 200);
//   const PilRun run = processor_in_the_loop(code, PilTarget::atmega2560, y);
//   run.commands        // 200 × code.commands, the AVR's float32 results
//   run.max_count       // cycles of the slowest step
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "quell/codegen/c99_emitter.hpp"
#include "quell/codegen/host_in_the_loop.hpp"
#include "quell/codegen/pil_target.hpp"
#include "quell/vibration/excitation.hpp"

namespace quell::codegen {

// quell's standard test sequence for a controller on its own: `samples` rows, one column per
// measurement, column j uniform in [−1, 1) from uniform_noise(1, ..., seed + j) (bit-identical on
// every platform), so ‖y‖∞ < 1 and the float32 bound applies per unit as it is. Throws
// InvalidArgument for measurements < 1 or samples < 1.
Matrix pil_test_sequence(Eigen::Index measurements, Eigen::Index samples,
                         std::uint64_t seed = default_excitation_seed);

struct PilOptions {
  std::string compiler;      // empty: avr-gcc | arm-none-eabi-gcc
  std::string emulator;      // empty: simavr | qemu-system-arm
  double timeout_s = 120.0;  // the emulator is killed after this long (coreutils timeout)
};

struct PilRun {
  PilTarget target = PilTarget::atmega2560;
  // samples × code.commands: the emulated commands (fixed point: integer × code.output_lsb)
  Matrix commands;
  std::vector<long long> counts;  // per step: cycles (atmega2560) | instructions (cortex-m7)
  long long max_count = 0;        // of the slowest step
  double mean_count = 0.0;
  // The controller on the target: flash = its code and constants; RAM = its .data and .bss (on
  // the AVR also its .rodata, which avr-gcc copies to SRAM) + the state struct the caller owns.
  long long flash_bytes = 0, ram_bytes = 0;
  long long firmware_flash_bytes = 0, firmware_ram_bytes = 0;  // the whole PIL firmware
  std::string build_command, emulator_command;
};

// Throws InvalidArgument for a prefix starting with quell_pil (the harness's names), a y of the
// wrong width, empty, with an entry that is not a finite
// float, a table too large for the harness (atmega2560: 32 KiB of near flash; cortex-m7: 2000
// steps of trace), a firmware whose flash or RAM (with the stack reserve) exceeds the board's
// (by how many bytes); FileError when a compiler, size tool, the emulator or `timeout` is missing
// (naming the Debian package), when the build fails (with the compiler's output), the emulator
// fails or times out, or its output is not the harness's.
PilRun processor_in_the_loop(const GeneratedCode& code, PilTarget target, const Matrix& y,
                             const PilOptions& options = {});

// The sampled loop with the plant on the host: quell hil's comparison (host_in_the_loop) of the
// design with the float32 (or fixed-point) code built for the host, then the emulated processor fed
// the measurements that code received in the loop. Commands equal bit for bit make the emulated
// loop the host loop (the plant sees the same inputs at every sample, by induction), so its
// deviation from the design is the HIL one; otherwise the largest difference says how far that
// holds.
struct PilLoop {
  HilComparison hil;                    // design vs the host float32 build, in the loop
  PilRun run;                           // the emulated processor on hil.generated.measured
  double max_command_difference = 0.0;  // max |u_emulated − u_host| on those measurements
  bool identical = false;               // every command bit for bit
};

// Throws as host_in_the_loop and processor_in_the_loop, and InvalidArgument for double code (the
// host build is float32 or fixed point).
PilLoop processor_in_the_loop(const hardware::HardwareLoop& loop, SampledController& design,
                              const GeneratedCode& code, PilTarget target, const Matrix& d,
                              const PilOptions& options = {});

}  // namespace quell::codegen
