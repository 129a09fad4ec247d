// Singular value decomposition (LAPACK DGESDD, divide and conquer, through the multithreaded
// BLAS): A = U diag(σ) Vᵀ.
#pragma once

#include "quell/linalg/types.hpp"

namespace quell {

struct SingularValueDecomposition {
  Matrix U;      // m×k, k = min(m, n) (empty when vectors = false)
  Vector sigma;  // k, descending, ≥ 0
  Matrix V;      // n×k (empty when vectors = false)
};

// Throws InvalidArgument for non-finite entries, NumericalError when DGESDD does not converge.
SingularValueDecomposition svd(const Matrix& A, bool vectors = true);

// All singular values of A but only the k leading singular vector pairs (U m×k, V n×k), for
// 0 ≤ k ≤ min(m, n): one bidiagonal reduction (DGEBRD), the values by DBDSQR (high relative
// accuracy), the k triplets by DBDSVDX, back-transformed by DORMBR — O(mn·min(m, n)) for the
// reduction plus O(mnk), instead of the full U and V of svd (balanced truncation to k states of
// an n-state model needs k of them). Throws as svd, and InvalidArgument for k out of range.
SingularValueDecomposition svd_leading(const Matrix& A, Eigen::Index k);

}  // namespace quell
