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

}  // namespace quell
