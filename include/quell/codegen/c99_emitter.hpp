// Portable C99 for a discrete controller realization: a header and a source with fixed
// dimensions (#define), `static const float` coefficients printed exactly ("%.9g" round-trips a
// float), a state struct, PREFIX_init / PREFIX_reset / PREFIX_step, no dynamic memory and no
// header beyond <stdint.h> and <math.h>. One step, in float32 (or, with Precision::float64,
// `double` throughout with "%.17g" coefficients, for a target with a double FPU):
//   u = C x + D y                  (clamped to ±u_max per command when saturation is given)
//   d = Ã x + B y,  Ã = A − I      (the increment form: Ã keeps the digits A ≈ I would lose;
//                                   Middleton & Goodwin, Digital Control and Estimation: A
//                                   Unified Approach, 1990, ch. 2, the δ-operator form)
//   x ← x + d
// Ã is emitted block by block, straight-line for 1×1 and 2×2 blocks without their zero entries
// (the modal form: O(n) per step), as loops over a packed array for larger blocks (balanced).
// Anti-windup by conditional integration (Åström & Hägglund, Advanced PID Control, 2006, §3.5):
// in a step where any command saturates, the states of the marginal/unstable modes (the
// realization's `integrating` states, the controller's integrators) are held; the stable modes
// run on. A measurement that is not finite resets the state, sets u = 0 and counts a fault.
//
//   const GeneratedCode code = emit_c99(realize_controller(K, {.Ts = 1e-3}), {.prefix = "lqg"});
//   code.header, code.source       // lqg.h, lqg.c
//   code.multiply_adds             // per step, vs code.multiply_adds_needed (dense)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "quell/codegen/controller_realization.hpp"

namespace quell::codegen {

// The arithmetic of the generated code: float32 (every target; the float32 error bound applies)
// or float64 (targets with a double FPU, e.g. the Teensy 4.1's Cortex-M7: `double` throughout);
// q15 and q31 are the integer code of fixed_point_emitter.hpp (int16_t / int32_t y, u and x).
enum class Precision { float32, float64, q15, q31 };

const char* to_string(Precision precision);  // "float32" | "float64" | "q15" | "q31"

struct C99Options {
  // A C identifier (letters, digits, '_', not starting with a digit): the file names PREFIX.h,
  // PREFIX.c and every public name start with it.
  std::string prefix = "quell_controller";
  // |u_i| ≤ saturation[i] (> 0), one per command; nullopt: no clamp and no anti-windup.
  std::optional<Vector> saturation;
  std::string description;  // one line for the file comments (e.g. the source model)
  Precision precision = Precision::float32;  // float32 | float64 (emit_c99)
};

struct GeneratedCode {
  std::string prefix;
  Eigen::Index states = 0, measurements = 0, commands = 0;  // n, p (y), m (u)
  double Ts = 0.0;                                          // s
  Precision precision =
      Precision::float32;  // the C type of y, u, x: float | double | int16_t | int32_t
  // Fixed point (q15, q31): the value of one integer unit of each y_l and u_i (empty for float):
  // y_l = Y_l · input_lsb[l], u_i = U_i · output_lsb[i].
  Vector input_lsb, output_lsb;
  std::string header_name, header;        // PREFIX.h
  std::string source_name, source;        // PREFIX.c
  Eigen::Index multiply_adds = 0;         // emitted per step: m(n+p) + nnz(Ã blocks) + n·p
  Eigen::Index additions = 0;             // the x ← x + d updates (n)
  Eigen::Index flops = 0;                 // 2·multiply_adds + additions
  Eigen::Index multiply_adds_needed = 0;  // n² + n(p+m) + pm (a dense step)
  Eigen::Index coefficients = 0;          // floats in the const arrays
  std::vector<std::string> warnings;      // e.g. an unstable controller without anti-windup
};

// Throws InvalidArgument for a continuous realization, a prefix that is not a C identifier, a
// saturation of the wrong length or with an entry not finite and > 0, a coefficient that
// overflows float32 (|c| > 3.4e38), a fixed-point precision (emit_fixed_point_c99 writes those).
GeneratedCode emit_c99(const ControllerRealization& realization, const C99Options& options);

}  // namespace quell::codegen
