// The ℓ1 sums of a discrete system's impulse responses over a horizon, shared by the
// finite-wordlength bounds (float32_error_bound, fixed_point_scaling): Σ_t |A^t B| (the peak
// state per unit input, the ℓ∞→ℓ∞ gain of the input-to-state map), Σ_t |C A^t| (how a state
// error reaches the commands) and Σ_t |C A^t B| (the input-to-command gain without D). Gevers &
// Li, Parametrizations in Control, Estimation and Filtering Problems, 1993, ch. 3.
#pragma once

#include "quell/lti/state_space.hpp"

namespace quell::codegen::detail {

struct ImpulseSums {
  Matrix state_l1;           // n×p: Σ_t |A^t B|
  Matrix output_l1;          // m×n: Σ_t |C A^t|
  Matrix gain_l1;            // m×p: Σ_t |C A^t B|
  Eigen::Index horizon = 0;  // terms summed (stops early once A^t has decayed)
  bool converged = false;    // the terms had decayed before the horizon (a stable system)
};

// The sums over t = 0 .. horizon − 1 of a discrete K.
ImpulseSums impulse_sums(const StateSpace& K, Eigen::Index horizon);

}  // namespace quell::codegen::detail
