// The H∞ norm of the error of a reduction, ‖G − G_r‖∞, without forming G − G_r.
#pragma once

#include "quell/analysis/norms.hpp"

namespace quell {

// norm_hinf(parallel(sys, −reduced), tol), without forming that n + r-state model (and copying
// sys's n×n A into it) when sys is continuous with A of 1×1 and 2×2 diagonal blocks only and
// reduced has at most 64 states: norm_hinf's modal search then runs on sys's blocks and reduced's
// A as one dense block, with feedthrough D − D_r. Otherwise (or when the pole–residue form cannot
// be formed accurately) the difference is formed and goes to norm_hinf. Throws InvalidArgument
// for tol outside [0, 1) or when the two differ in inputs, outputs or Ts.
HinfNorm norm_hinf_difference(const StateSpace& sys, const StateSpace& reduced, double tol = 1e-10);

}  // namespace quell
