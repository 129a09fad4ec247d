// The 1×1 and 2×2 diagonal blocks of a block-diagonal matrix, found in place (no permutation):
// the structure of modal state-space models (thesis eq. 3-33, A = blkdiag([0 1; −ωᵢ² −2ζᵢωᵢ])),
// which the eigenvalue, Gramian and frequency-response routines use to work block by block.
#pragma once

#include <optional>
#include <vector>

#include "quell/linalg/types.hpp"

namespace quell {

// States k and k+1 share a block when A(k, k+1) ≠ 0 or A(k+1, k) ≠ 0, and every entry outside
// the blocks must be exactly 0 (no tolerance: modal models are built with exact zeros). Returns
// the block sizes in order (summing to n), or nothing when A is empty, not square or has another
// structure. O(n²).
std::optional<std::vector<Eigen::Index>> diagonal_blocks(const Matrix& A);

}  // namespace quell
