// Solves with the A of a state-space model, using its block-diagonal (modal) structure when it has
// one (thesis eq. 3-33): O(n·k) instead of the O(n³) of a dense LU.
#pragma once

#include "quell/linalg/types.hpp"

namespace quell {

struct StateMatrixSolve {
  Matrix X;            // A⁻¹ F
  double rcond = 0.0;  // reciprocal condition number of A in the 1-norm (exact for the blocks
                       // of a modal A; for a dense one, the LU's estimate for the balanced
                       // D⁻¹AD, quell::balancing_scales)
};

// A⁻¹ F for square A (n×n) and F (n×k): block by block when quell::modal_blocks(A) finds 1×1 and
// 2×2 blocks, else by a partial-pivoting LU of the balanced A. Throws InvalidArgument on sizes; a
// singular A is reported by rcond (0 for a singular block), not thrown: callers name what it means
// for them.
StateMatrixSolve solve_state_matrix(const Matrix& A, const Matrix& F);

}  // namespace quell
