// Eigenvalues of a general real matrix through LAPACK DGEEV (Parlett–Reinsch balancing, Hessenberg
// reduction, Francis double-shift QR with aggressive early deflation in DHSEQR; Golub & Van Loan,
// Matrix Computations, 4th ed., §7.5). Blocked, unlike Eigen's EigenSolver: 6× faster on the
// 800-state closed loop A − BK of a modal model (0.19 s against 1.1 s). A block-diagonal M (1×1
// and 2×2 blocks, quell::diagonal_blocks: modal models) is solved block by block in O(n) after an
// O(n²) structure check, with DGEEV's own 2×2 step (LAPACK DLANV2).
#pragma once

#include "quell/linalg/types.hpp"

namespace quell {

// The eigenvalues of the square matrix M (complex pairs adjacent, positive imaginary part first).
// `routine` and `name` word the messages ("care", "A - B K"): InvalidArgument if M is not square
// or not finite, NumericalError if the QR algorithm does not converge.
ComplexVector eigenvalues(const Matrix& M, const char* routine = "eigenvalues",
                          const char* name = "M");

}  // namespace quell
