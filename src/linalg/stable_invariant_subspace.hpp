// The invariant subspace of the eigenvalues with negative real part of a matrix given in real
// Schur form, by blocked reordering of the Schur form (D. Kressner, "Block algorithms for
// reordering standard and generalized Schur forms", ACM TOMS 32(4), 2006). Private to the linalg
// module.
#pragma once

#include "quell/linalg/types.hpp"

namespace quell::linalg_detail {

// T (N×N, quasi upper triangular with standardized 2×2 blocks) and Z (N×N, orthogonal) with
// M = Z T Zᵀ, as LAPACK DGEES returns them. Returns an orthonormal N×m basis of the invariant
// subspace of M that belongs to its m eigenvalues with Re λ < 0: the leading m Schur vectors
// once those eigenvalues lead T. Throws NumericalError, naming `routine`, when two diagonal
// blocks cannot be swapped stably (eigenvalues too close: DTRSEN's INFO 1) or when an
// eigenvalue changes side of the imaginary axis during the reordering (it lies numerically on
// the axis).
Matrix stable_invariant_subspace(const char* routine, Matrix T, Matrix Z);

// The same basis U with the leading block T₁₁ (m×m, quasi upper triangular) of the reordered
// Schur form: M U = U T₁₁, so T₁₁ holds the stable eigenvalues in its diagonal blocks.
struct OrderedStableSchur {
  Matrix U, T11;
};
OrderedStableSchur ordered_stable_schur(const char* routine, Matrix T, Matrix Z);

}  // namespace quell::linalg_detail
