// Controllability and observability Gramians of a stable model (MATLAB gram), from the Lyapunov
// solvers of the linalg module, or, for a modal (block-diagonal) A, block by block in O(n²).
#pragma once

#include <optional>
#include <vector>

#include "quell/linalg/diagonal_blocks.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

enum class GramianType { controllability, observability };

// dense: quell::lyap / dlyap (SLICOT SB03MD, O(n³)). modal: A must be block diagonal in place
// (modal_blocks below); the equation splits into one small Sylvester equation per pair of
// blocks, O(n²·max(1, m or p)). automatic: modal when modal_blocks(A) finds blocks, else dense.
enum class GramMethod { automatic, dense, modal };

// Wc solves A Wc + Wc Aᵀ + B Bᵀ = 0, Wo solves Aᵀ Wo + Wo A + Cᵀ C = 0 (discrete: the Stein
// equations). Throws InvalidArgument naming the least stable pole when sys is not stable by the
// tolerance of quell::stability (marginal models too: rigid modes have no finite Gramian), and
// for method = modal when A is not block diagonal.
Matrix gram(const StateSpace& sys, GramianType type, GramMethod method = GramMethod::automatic);

// The diagonal blocks of a modal A (quell::diagonal_blocks,
// include/quell/linalg/diagonal_blocks.hpp: 1×1 and 2×2 blocks in place, exact zeros outside them),
// or nothing for another structure.
inline std::optional<std::vector<Eigen::Index>> modal_blocks(const Matrix& A) {
  return diagonal_blocks(A);
}

}  // namespace quell
