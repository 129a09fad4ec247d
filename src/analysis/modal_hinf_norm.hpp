// The H∞ norm of a continuous model with block-diagonal A (modal blocks, optionally small dense
// ones), by a certified frequency search (private to the analysis module; norm_hinf calls it).
#pragma once

#include <optional>

#include "quell/analysis/norms.hpp"

namespace quell::detail {

// The contract of quell::norm_hinf for the modal search: nothing (std::nullopt) when sys is
// discrete, when A does not split into 1×1 and 2×2 diagonal blocks plus dense diagonal blocks of
// total order ≤ 64, or when the pole–residue form cannot be formed accurately; the caller then
// takes the general path. Otherwise +inf (method unstable) or the certified norm (modal_grid).
std::optional<HinfNorm> modal_hinf_norm(const StateSpace& sys, double tol);

}  // namespace quell::detail
