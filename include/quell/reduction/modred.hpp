// Elimination of chosen states (MATLAB modred): truncation or singular perturbation (matched DC
// gain).
#pragma once

#include <vector>

#include "quell/lti/state_space.hpp"

namespace quell {

// truncate: drop the states (A₁₁, B₁, C₁, D). match_dc: set ẋ₂ = 0 (singular perturbation,
// thesis eq. 3-46): A₁₁ − A₁₂A₂₂⁻¹A₂₁, B₁ − A₁₂A₂₂⁻¹B₂, C₁ − C₂A₂₂⁻¹A₂₁, D − C₂A₂₂⁻¹B₂, which
// keeps the DC gain G(0) exactly.
enum class ModredMethod { truncate, match_dc };

// `eliminate`: 0-based states to remove (any order, no repeats); the kept states keep their order
// and names. Continuous models only for match_dc. Throws InvalidArgument for an index out of
// range or repeated, NumericalError when A₂₂ is singular (reciprocal condition ≤ 1e-14) for
// match_dc.
StateSpace modred(const StateSpace& sys, const std::vector<Eigen::Index>& eliminate,
                  ModredMethod method);

}  // namespace quell
