// The scaling of a controller realization for fixed-point code (Q15 or Q31): every state, input
// and output gets a power-of-two range 2^e, and is stored as the integer X with x = X · 2^(e−F)
// (F = 15 | 31 fraction bits), so that |X| < 2^F holds for every input within its range.
//
// The state ranges come from the ℓ∞→ℓ∞ gain of the input-to-state map, the ℓ1 norm of its
// impulse response (Jackson, "On the interaction of roundoff noise and dynamic range in digital
// filters", Bell Syst. Tech. J. 49(2), 1970, the L1 scaling rule; Gevers & Li 1993, ch. 3):
//   x̄_j = Σ_l (Σ_{t≥0} |(A^t B)_jl|) ȳ_l        (the peak |x_j| over all |y_l| ≤ ȳ_l)
//   ū_i = Σ_l (|D_il| + Σ_{t≥0} |(C A^t B)_il|) ȳ_l
//   e = ⌈log₂(headroom · bound)⌉
// Each accumulation of the increment-form step (c99_emitter.hpp), d_i = Σ Ã_ij x_j + Σ B_il y_l
// and u_i = Σ C_ij x_j + Σ D_il y_l, is a row of integer coefficients in the row's own Q format:
// with c'_j = c_j · 2^(e_src − e_dst) (the coefficient from source integers to destination
// integers), k = ⌈log₂ Σ_j |c'_j|⌉ and shift s = F − k, the coefficient is round(c'_j · 2^s)
// (at most 2^F − 1 in magnitude), and
//   D = sat(⌊(Σ_j coefficient_j · X_j + 2^(s−1)) / 2^s⌋)     (round half up; saturate to the word)
// Since Σ|coefficient_j| ≤ 2^F, |Σ coefficient_j X_j| ≤ 2^2F: a 32-bit accumulator for Q15 and a
// 64-bit one for Q31 cannot overflow. x ← sat(x + d).
//
// Closed-loop scaling (the overload with a ClosedLoopPlant): an integrating or unstable
// controller has no bounded open-loop state range, but in a stable loop its states are bounded.
// The same ℓ1 rule is applied to the closed loop's maps from the exogenous inputs w (|w_l| ≤ w̄_l)
// to each controller state, command and measurement (Jackson 1970 applied to the closed-loop
// impulse response; the peak-to-peak gain of a stable system, Dahleh & Diaz-Bobillo, "Control of
// Uncertain Systems: A Linear Programming Approach", 1995, ch. 4), and the Q formats are then
// chosen by the same routine. The error bound propagates the state errors and the command errors
// through the closed loop (the plant reacts to them) instead of the controller alone.
//
// The predicted error is the first-order bound of float32_error_bound.hpp with fixed-point
// errors: per step, the exact coefficient errors Δc (quantized − exact, in real units) times the
// peaks, the input quantization (½ LSB of y) through B and D, and the rounding of each
// accumulation (½ LSB of its destination), the state errors propagated by Σ_t |C A^t|.
//
//   const FixedPointScaling s = fixed_point_scaling(r, {.format = FixedPointFormat::q15});
//   s.state_exponent       // e_j per state; s.state_shift, s.A ... the integer rows
//   s.bound                // max_k |u_fixed − u_double| over inputs |y_l| ≤ ȳ_l
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "quell/codegen/controller_realization.hpp"
#include "quell/hardware/hardware_loop.hpp"

namespace quell::codegen {

enum class FixedPointFormat { q15, q31 };

// Parses "q15" | "q31" (InvalidArgument otherwise, listing the choices).
FixedPointFormat parse_fixed_point_format(std::string_view name);
const char* to_string(FixedPointFormat format);  // "q15" | "q31"
int fraction_bits(FixedPointFormat format);      // 15 | 31

using IntegerMatrix = Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic>;

struct FixedPointOptions {
  FixedPointFormat format = FixedPointFormat::q15;
  // ≥ 1: each bound is multiplied by it before it is rounded up to a power of two (which adds a
  // factor 1 to 2 of its own).
  double headroom = 1.0;
  // |y_l| ≤ input_range[l] (> 0), one per measurement (or one for all); empty: 1 each (quell's
  // standard test sequence, pil_test_sequence).
  Vector input_range;
  Eigen::Index horizon = 1000000;  // samples of the impulse-response sums at most
};

struct FixedPointScaling {
  FixedPointFormat format = FixedPointFormat::q15;
  int fraction_bits = 15;                                            // F
  std::vector<int> state_exponent, input_exponent, output_exponent;  // value = integer · 2^(e−F)
  Vector state_lsb, input_lsb, output_lsb;  // 2^(e−F): the value of one integer unit
  Vector state_bound, output_bound;         // x̄_j, ū_i for |y_l| ≤ ȳ_l
  Vector input_range;                       // ȳ_l
  // The integer coefficients of d = Ã x + B y (rows: states) and u = C x + D y (rows: commands),
  // from the source integers to the row's, scaled by 2^shift of the row.
  IntegerMatrix A, B, C, D;
  std::vector<int> state_shift, output_shift;
  Vector per_command;  // predicted max |u_fixed,i − u_double,i| for |y_l| ≤ ȳ_l
  double bound = 0.0;  // max of per_command
  Eigen::Index horizon = 0;
};

// Throws InvalidArgument for a continuous realization, an input range of the wrong length or not
// finite and > 0, a headroom not finite or < 1, a horizon < 1; and when the states cannot be
// scaled: a marginal or unstable mode (the realization's integrating states: their peak is
// unbounded) or impulse-response sums that have not converged within the horizon (both name the
// states), or a row whose gain needs more integer bits than the format has.
FixedPointScaling fixed_point_scaling(const ControllerRealization& realization,
                                      const FixedPointOptions& options = {});

// The loop of the closed-loop scaling: the plant sampled at the controller's Ts (zoh), inputs
// [w; u] (u: the controller's commands, its last K.ny() inputs) and outputs y (the controller's
// measurements, K.nu() of them), and the exogenous inputs' ranges (disturbance, terrain, noise).
struct ClosedLoopPlant {
  StateSpace plant;
  Vector exogenous_range;  // |w_l| ≤ exogenous_range[l] (> 0), one per w (or one for all)
};

// The ClosedLoopPlant of a sampled loop (quell hil's and pil's): its sampled plant from
// [disturbances; controls] to the measured outputs, followed by the loop's measurement delay
// z^−d; |d_l| ≤ disturbance_range[l]. Throws InvalidArgument for a loop with a sensor chain (its
// quantization and noise are not a linear map of the disturbances: scale with input_range).
// Actuator limits are not modelled: the bounds hold while no actuator saturates.
ClosedLoopPlant closed_loop_plant(const hardware::HardwareLoop& loop,
                                  const Vector& disturbance_range);

// As above with the bounds from the closed loop: the measurement range is the closed loop's
// (options.input_range must be empty), integrating controller states are allowed. Throws
// InvalidArgument for a continuous plant or one of another Ts, sizes that do not match the
// controller, a bad exogenous range, an algebraic loop (I − D_K D_u singular) and an unstable or
// marginal closed loop (the message gives its largest |pole|).
FixedPointScaling fixed_point_scaling(const ControllerRealization& realization,
                                      const ClosedLoopPlant& loop,
                                      const FixedPointOptions& options = {});

// The integer of `value` in units of `lsb`: rounded to nearest, clipped to the format's word
// [−2^F, 2^F − 1] (an input beyond its range saturates, it does not wrap). NaN gives 0.
std::int64_t to_fixed(double value, double lsb, FixedPointFormat format);

}  // namespace quell::codegen
