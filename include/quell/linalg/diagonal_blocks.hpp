// The 1×1 and 2×2 diagonal blocks of a block-diagonal matrix, found in place (no permutation):
// the structure of modal state-space models (thesis eq. 3-33, A = blkdiag([0 1; −ωᵢ² −2ζᵢωᵢ])),
// which the eigenvalue, Gramian and frequency-response routines use to work block by block.
#pragma once

#include <optional>
#include <vector>

#include "quell/linalg/types.hpp"

namespace quell {

// The sizes of the finest decoupled diagonal blocks of the square matrix A, in order (summing to
// n; every entry outside them is exactly 0): index j starts a block when no nonzero entry couples
// an index below j to one at or above it. Empty for n = 0. O(n²).
std::vector<Eigen::Index> decoupled_blocks(const Matrix& A);

// decoupled_blocks(A) when every block is 1×1 or 2×2 (states k and k+1 share a block when
// A(k, k+1) ≠ 0 or A(k+1, k) ≠ 0; no tolerance: modal models are built with exact zeros), or
// nothing when A is empty, not square or has another structure. O(n²).
std::optional<std::vector<Eigen::Index>> diagonal_blocks(const Matrix& A);

}  // namespace quell
