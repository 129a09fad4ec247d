// Lyapunov and Stein equations of a block-diagonal (modal) A, block by block (private to the
// analysis module; gram uses it).
#pragma once

#include <vector>

#include "quell/linalg/types.hpp"

namespace quell::detail {

// Solves A X + X Aᵀ + F Fᵀ = 0 (discrete: A X Aᵀ − X + F Fᵀ = 0), or the same with Aᵀ in place of
// A when `transpose` (the observability Gramian, without a copy of A), for A n×n block diagonal
// with the diagonal block sizes `blocks` (1 or 2, summing to n; quell::modal_blocks) and F n×k.
// Requires λi + λj ≠ 0 (λi λj ≠ 1) for every pair of eigenvalues; throws NumericalError naming
// the blocks when a block equation is singular.
Matrix modal_lyapunov(const Matrix& A, const std::vector<Eigen::Index>& blocks, const Matrix& F,
                      bool discrete, bool transpose);

}  // namespace quell::detail
