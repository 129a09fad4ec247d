// Fixed-point C99 for a controller realization scaled by fixed_point_scaling.hpp: Q15 (int16_t
// states, inputs and outputs, int16_t coefficients, int32_t accumulators) or Q31 (int32_t with
// int64_t accumulators), integer arithmetic only (no float, no libm: the ATmega2560 runs it
// without avr-gcc's software float). The same increment form as c99_emitter.hpp, each row
// straight-line with its coefficients as integer literals (zero ones left out) and its shift as
// a constant (an AVR shifts by a constant without a loop):
//   U_i = sat(⌊(Σ_j C_ij X_j + Σ_l D_il Y_l + 2^(s−1)) / 2^s⌋)      (then ±UMAX when saturation)
//   D_i = ⌊(Σ_j Ã_ij X_j + Σ_l B_il Y_l + 2^(s−1)) / 2^s⌋,  X_i ← sat(X_i + D_i)
// Rounding is round half up (add half an LSB, then an arithmetic right shift: what gcc, avr-gcc
// and arm-none-eabi-gcc do for a signed >>, implementation-defined in C99 §6.5.7); sat clips to
// the word [−2^F, 2^F − 1] and counts the step in saturated_steps. Integer code has no FMA
// contraction and no rounding mode: every compiler and processor gives the same bits.
//
//   const FixedPointScaling s = fixed_point_scaling(r, {.format = FixedPointFormat::q15});
//   const GeneratedCode code = emit_fixed_point_c99(r, s, {.prefix = "k"});
//   k_step(&state, Y, U)   // int16_t Y[K_NY] = round(y / code.input_lsb), U · code.output_lsb
#pragma once

#include "quell/codegen/c99_emitter.hpp"
#include "quell/codegen/fixed_point_scaling.hpp"

namespace quell::codegen {

// options.precision is not used (the scaling's format is). Throws InvalidArgument as emit_c99
// (continuous realization, prefix, saturation), and for a scaling of another realization (its
// sizes differ).
GeneratedCode emit_fixed_point_c99(const ControllerRealization& realization,
                                   const FixedPointScaling& scaling, const C99Options& options);

}  // namespace quell::codegen
