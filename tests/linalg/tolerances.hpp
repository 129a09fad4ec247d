// Tolerances the linalg tests share, each with its reason.
#pragma once

namespace quell::testing {

// Closed forms evaluated in double precision: a few rounding errors.
inline constexpr double kClosedFormTolerance = 1e-12;
// The relative residual of a backward-stable solve (for Riccati equations after Newton
// refinement): ~n·eps; 1e-12 allows n = 60 with margin.
inline constexpr double kResidualTolerance = 1e-12;
// Two formulations or two algorithms of the same well-conditioned problem (conditioning ~1e2).
inline constexpr double kSecondMethodTolerance = 1e-10;

}  // namespace quell::testing
