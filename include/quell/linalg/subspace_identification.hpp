// Subspace identification of a discrete state-space model from input-output samples (SLICOT
// IB01AD + IB01BD: Verhaegen & Dewilde, "Subspace model identification", Int. J. Control 56,
// 1992 (MOESP); Van Overschee & De Moor, "N4SID: subspace algorithms for the identification of
// combined deterministic-stochastic systems", Automatica 30, 1994).
#pragma once

#include "quell/linalg/types.hpp"

namespace quell {

enum class SubspaceMethod { n4sid, moesp };

struct SubspaceModel {
  Matrix A, B, C, D;       // x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k]
  Vector singular_values;  // the L·s values that show the order (s block rows), descending
  Eigen::Index order = 0;
};

// u (samples × m, m ≥ 0) and y (samples × l, l ≥ 1) sampled together; s block rows (s ≥ 2,
// samples ≥ 2(m + l + 1)s − 1); order n in 1..s−1, or 0 for the singular value with the largest
// logarithmic gap to its successor. Throws InvalidArgument for sizes outside these bounds or
// entries that are not finite; NumericalError when the SVD does not converge, a triangular factor
// is singular (the data do not excite the system), or every singular value is zero.
SubspaceModel subspace_identification(const Matrix& u, const Matrix& y, Eigen::Index block_rows,
                                      Eigen::Index order, SubspaceMethod method);

}  // namespace quell
