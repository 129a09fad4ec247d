// Subspace identification of a discrete state-space model from input-output samples (SLICOT
// IB01AD + IB01BD: Verhaegen & Dewilde, "Subspace model identification", Int. J. Control 56,
// 1992 (MOESP); Van Overschee & De Moor, "N4SID: subspace algorithms for the identification of
// combined deterministic-stochastic systems", Automatica 30, 1994).
#pragma once

#include <span>

#include "quell/linalg/types.hpp"

namespace quell {

enum class SubspaceMethod { n4sid, moesp };

struct SubspaceModel {
  Matrix A, B, C, D;       // x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k]
  Vector singular_values;  // the L·s values that show the order (s block rows), descending
  Eigen::Index order = 0;
};

// IB01AD's processed triangular factor of the block Hankel matrices of the data: what IB01BD
// needs to give a model of any order below the block rows, so models of several orders (a
// stabilization diagram) cost one data compression.
struct SubspaceFactor {
  Matrix R;                          // 2(m + l)s × 2(m + l)s (more rows for MOESP)
  Vector singular_values;            // the L·s values that show the order, descending
  Eigen::Index estimated_order = 0;  // the singular value with the largest logarithmic gap
  Eigen::Index block_rows = 0, inputs = 0, outputs = 0, samples = 0;
  SubspaceMethod method = SubspaceMethod::n4sid;
};

// The factor of one or several experiments: u[e] (samples_e × m, m ≥ 0) and y[e]
// (samples_e × l, l ≥ 1) sampled together in each experiment e, the experiments not connected in
// time (IB01AD's sequential processing, BATCH 'F', 'I', 'L' with CONCT 'N': each experiment adds
// the columns of its own block Hankel matrices), s block rows (s ≥ 2). One experiment needs
// samples ≥ 2(m + l + 1)s − 1; several need ≥ 2s samples each and that total. The Cholesky
// factorization of the correlation matrix is used; when it fails on several experiments the
// QR factorization is (on one, IB01AD falls back by itself). Throws InvalidArgument for no
// experiment, u and y of unequal sizes or column counts across experiments, sizes outside these
// bounds or entries that are not finite; NumericalError when the SVD does not converge or
// every singular value is zero.
SubspaceFactor subspace_factor(std::span<const Matrix> u, std::span<const Matrix> y,
                               Eigen::Index block_rows, SubspaceMethod method);

// The model of order n (1..s−1; 0: the factor's estimated order) from the factor (IB01BD, on a
// copy of R). Throws InvalidArgument for an order outside 0..s−1; NumericalError when the SVD
// does not converge, a triangular factor is singular (the data do not excite the system), or the
// estimated order is 0.
SubspaceModel subspace_model(const SubspaceFactor& factor, Eigen::Index order);

}  // namespace quell
