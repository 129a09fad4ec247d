// The upper linear fractional transformation Fu(P, Δ) (Zhou, Doyle & Glover, "Robust and Optimal
// Control", 1996, §10.1; MATLAB lft(Delta, P)): P has inputs [w; u] and outputs [z; y], Δ closes
// w = Δ z, and the result maps u to y.
#pragma once

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

// Fu(P, Δ) for a constant real Δ (r×q): P's first r inputs are w and its first q outputs z.
// Throws InvalidArgument if Δ is larger than P allows or not finite; as quell::feedback if
// I − D_zw Δ is singular (the loop is ill-posed, e.g. a mass driven to zero).
StateSpace upper_lft(const StateSpace& P, const Matrix& Delta);

}  // namespace quell
