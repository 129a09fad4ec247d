// A rational cover of an unknown loop delay (Skogestad & Postlethwaite, "Multivariable Feedback
// Control", 2nd ed. 2005, §7.4: a neglected delay θ as multiplicative uncertainty,
// e^{−sθ} = 1 + W(s)·δ, |δ| ≤ 1 complex): the first-order weight
//   W(s) = k·τs / (1 + τs/2),  k = kDelayCoverGain,
// whose magnitude bounds |e^{−jωθ} − 1| = 2|sin(ωθ/2)| for every delay θ ∈ [0, τ] and every ω:
// its envelope over θ is 2 sin(min(ωτ, π)/2). Without k (S&P's θs/(1 + θs/2)) the bound fails
// near ωτ ≈ 2.6; k is the least gain that holds, at most this factor above the envelope at any ω
// (it touches at ωτ = 2.571; at ω → 0 and ω → ∞ the cover exceeds the envelope by k).
#pragma once

#include "quell/lti/state_space.hpp"

namespace quell {

// max over x > 0 of 2 sin(min(x, π)/2)·√(1 + x²/4) / x, rounded up (measured on a grid of 2·10⁵
// points of x ∈ [10⁻⁴, 10⁴]: 1.2157293).
inline constexpr double kDelayCoverGain = 1.21573;

// W(s) for delays up to `max_delay` (s), one state: SISO, stable, minimum phase except for its
// zero at s = 0 (W(0) = 0: a delay does not change the static gain). Throws InvalidArgument if
// max_delay is not finite and > 0.
StateSpace delay_cover(double max_delay);

}  // namespace quell
