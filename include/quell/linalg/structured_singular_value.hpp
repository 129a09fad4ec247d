// Upper bound on the structured singular value μ of a complex matrix by D and G scaling (SLICOT
// AB13MD: Fan, Tits & Doyle, "Robustness in the presence of mixed parametric uncertainty and
// unmodeled dynamics", IEEE TAC 36, 1991; Packard & Doyle, "The complex structured singular
// value", Automatica 29, 1993, §9: inf_D σ̄(D M D⁻¹)).
#pragma once

#include <vector>

#include "quell/linalg/types.hpp"

namespace quell {

// One diagonal block of the structure AB13MD accepts: a full complex size×size block, or a real
// scalar (size 1; AB13MD has no repeated scalars and no real blocks larger than 1×1).
struct Ab13mdBlock {
  int size = 1;
  bool real = false;
};

// μ_Δ(M) ≤ bound, with the diagonal scalings that certify it: Mᴴ D² M + j(G M − Mᴴ G) −
// bound² D² ≤ 0 for D = diag(d) > 0 and G = diag(g) (g zero on the complex blocks; d constant
// on each block).
struct Ab13mdBound {
  double bound = 0.0;
  Vector d, g;  // the diagonals of D and G, M.rows() entries each
};

// The D/G upper bound of M (n×n, n ≥ 1) for the blocks in order along the diagonal (their sizes
// sum to n). Throws InvalidArgument if M is not square, empty or not finite, or if the blocks do
// not match it (a size < 1, a real block of size ≠ 1, sizes not summing to n); NumericalError if
// AB13MD fails (a singular system in its iteration, or an eigenvalue or SVD not converging).
Ab13mdBound mu_upper_bound_ab13md(const ComplexMatrix& M, const std::vector<Ab13mdBlock>& blocks);

// μ_Δ(M) ≤ the returned bound, for Δ = diag(δ₁, …, δₙ), δᵢ ∈ ℂ, and M n×n (n ≥ 1): the D-scaled
// largest singular value, exact for n ≤ 3 (Packard & Doyle, §9.1) and an upper bound beyond.
// Throws as mu_upper_bound_ab13md.
double mu_upper_bound_diagonal(const ComplexMatrix& M);

}  // namespace quell
