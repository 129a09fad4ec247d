// The processors of processor-in-the-loop (issue 23) and the cost model that turns the measured
// cost of one controller step into the shortest sample period the board supports.
//
//   atmega2560  Arduino MEGA 2560 (thesis §5.1): 8-bit AVR at 16 MHz, no FPU (avr-gcc's 32-bit
//               float is software), 256 KiB flash, 8 KiB SRAM (ATmega2560 datasheet, Atmel
//               2549Q, §1 and §8); emulated by simavr, which counts cycles exactly.
//   cortex_m7   Teensy 4.1 (thesis §5.2): i.MX RT1062 Cortex-M7 at 600 MHz with a double
//               precision FPU, 8 MiB flash, 1 MiB RAM (PJRC Teensy 4.1 page); emulated by QEMU's
//               mps2-an500 (a Cortex-M7), whose count is of instructions, not cycles.
//
// The shortest sample period:
//   Ts_min = (N / f_clock + p · t_adc) · (1 + margin)
// N the cycles (ATmega2560) or instructions (Cortex-M7, taken as one cycle each: the M7 issues up
// to two per cycle, a cache or flash miss costs more) of the worst step, p the measurements each
// read by one analogRead of t_adc, `margin` the stated share for the timer interrupt's entry and
// exit and the stepper pulses (AccelStepper::run in loop()).
//
//   const TargetProfile t = target_profile(PilTarget::atmega2560);
//   min_sample_time(t, 18000, 1)   // (18000/16e6 + 104e-6)·1.25 = 1.54 ms
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "quell/linalg/types.hpp"

namespace quell::codegen {

enum class PilTarget { atmega2560, cortex_m7 };

// Parses "atmega2560" | "cortex-m7" (InvalidArgument otherwise, listing the choices).
PilTarget parse_pil_target(std::string_view name);
const char* to_string(PilTarget target);  // "atmega2560" | "cortex-m7"

struct TargetProfile {
  const char* board = "";       // e.g. "Arduino MEGA 2560 (ATmega2560)"
  const char* count_unit = "";  // what the emulator counts: "cycles" | "instructions"
  double clock_hz = 0.0;
  long long flash_bytes = 0, ram_bytes = 0;
  long long stack_reserve_bytes = 0;  // RAM kept free for the stack and the Arduino core
  double adc_read_s = 0.0;            // one analogRead
  double margin = 0.0;                // share added for the interrupt and the stepper pulses
};

TargetProfile target_profile(PilTarget target);

// Ts_min above. Throws InvalidArgument for counts_per_step < 0 or measurements < 0.
double min_sample_time(const TargetProfile& target, double counts_per_step,
                       Eigen::Index measurements);

// nullopt when Ts ≥ min_sample_time; else why not, in one sentence: "the BOARD cannot sample at
// Ts = T s: its slowest step takes N UNIT (… s at F MHz), with p analogRead of … s and the 25%
// margin Ts >= … s". Throws as min_sample_time.
std::optional<std::string> sample_time_shortfall(const TargetProfile& target,
                                                 double counts_per_step, Eigen::Index measurements,
                                                 double Ts);

}  // namespace quell::codegen
