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

// The same X with the closed loop of its gain K = R⁻¹(BᵀX + Sᵀ) in the Schur basis of the
// Hamiltonian: A − BK = V T11 V⁻¹ (up to the rounding of X), V = D U₁ (n×n; D the balancing,
// U₁ the first block of the stable invariant subspace), T11 (n×n) quasi upper triangular with the
// Hamiltonian's n stable eigenvalues, the closed-loop poles of the exact solution. Throws as
// solve_laub_schur.
struct LaubSchurSolution {
  Matrix X, V, T11;
};
LaubSchurSolution laub_schur_solution(const char* routine, const RiccatiProblem& problem);

}  // namespace quell::linalg_detail
