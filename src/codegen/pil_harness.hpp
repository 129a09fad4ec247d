// The firmware around a generated controller for processor-in-the-loop (issue 23): a main
// program per target that steps PREFIX over a measurement table linked into flash and reports,
// per step, the commands (the bits of each float, in hexadecimal) and, on the ATmega2560, the
// cycles of the step; on the Cortex-M7 the step lies between the calls of quell_pil_begin and
// quell_pil_end, whose instructions the emulator's trace counts. The harness's own names all
// start with quell_pil.
#pragma once

#include <string>

#include "quell/codegen/c99_emitter.hpp"
#include "quell/codegen/pil_target.hpp"

namespace quell::codegen::detail {

struct PilFirmwareSource {
  std::string main_source;    // pil_main.c
  std::string linker_script;  // pil.ld (the Cortex-M7; empty for the ATmega2560, avr-gcc's own)
};

// One line per step: "S CYCLES U0 U1 ... E" (ATmega2560, over USART0) or "S U0 U1 ... E"
// (Cortex-M7, semihosting SYS_WRITE0); first "C EMPTY ISR E" (the ATmega2560's cost of the empty
// measurement and of one Timer1 overflow interrupt), last "D". Words of 8 hexadecimal digits (a
// float, a count, a Q15 or Q31 integer sign-extended to 32 bits) or 16 (a double: the Cortex-M7
// with code.precision float64; the ATmega2560 harness has no double). y: samples ×
// code.measurements, each entry a float (or a double; fixed point: to_fixed with
// code.input_lsb, clipped to the word).
PilFirmwareSource pil_harness(PilTarget target, const GeneratedCode& code, const Matrix& y);

}  // namespace quell::codegen::detail
