// The H∞ norm of a continuous model with block-diagonal A (modal blocks, optionally small dense
// ones), by a certified frequency search (private to the analysis module; norm_hinf calls it).
#pragma once

#include <optional>

#include "quell/analysis/norms.hpp"

namespace quell::detail {

// The contract of quell::norm_hinf for the modal search: nothing (std::nullopt) when sys is
// discrete, when A does not split into 1×1 and 2×2 diagonal blocks plus dense diagonal blocks of
// total order ≤ 64, when the pole–residue form cannot be formed accurately, or when a model of at
// most 64 states needs more than 4096 grid intervals (the general path is then the cheaper
// proof); the caller then takes the general path. Otherwise +inf (method unstable) or the certified
// norm (modal_grid).
std::optional<HinfNorm> modal_hinf_norm(const StateSpace& sys, double tol);

// The same search for ‖sys − reduced‖∞ without forming the difference (n + r states): sys with A
// of 1×1 and 2×2 diagonal blocks only, reduced with at most 64 states (its A taken as one dense
// block); nothing otherwise, when the pole–residue form cannot be formed accurately, or, as
// above, when n + r ≤ 64 and the grid would need more than 4096 intervals.
std::optional<HinfNorm> modal_hinf_norm_of_difference(const StateSpace& sys,
                                                      const StateSpace& reduced, double tol);

}  // namespace quell::detail
