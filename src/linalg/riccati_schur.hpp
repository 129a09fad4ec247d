// The continuous algebraic Riccati equation by Laub's Schur method (A. J. Laub, "A Schur method
// for solving algebraic Riccati equations", IEEE TAC 24(6), 1979): X from the stable invariant
// subspace of the 2n×2n Hamiltonian of the balanced problem. Private to the linalg module.
#pragma once

#include "quell/linalg/types.hpp"
#include "riccati_sb02od.hpp"

namespace quell::linalg_detail {

// Solves the continuous Riccati equation of `problem` (see care) on the balanced problem (see
// balanced) and returns X, exactly symmetric (n×n). Throws NumericalError, naming `routine` and
// the reason, when the QR algorithm fails, the Hamiltonian has other than n eigenvalues with
// negative real part (eigenvalues on or near the imaginary axis), the Schur form cannot be
// reordered, the subspace's first block is singular to working precision, or X is not finite or
// not symmetric (see unbalanced_solution); care then falls back on SB02OD.
Matrix solve_laub_schur(const char* routine, const RiccatiProblem& problem);

}  // namespace quell::linalg_detail
