// Cholesky factors of symmetric positive definite matrices and products with them, through LAPACK
// and the (multithreaded) BLAS: the dense kernels of the square-root balancing method.
#pragma once

#include <optional>

#include "quell/linalg/types.hpp"

namespace quell {

// The lower-triangular L with W = L Lᵀ (LAPACK DPOTRF; only W's lower triangle is read), or
// std::nullopt when W is not numerically positive definite. InvalidArgument for a non-square or
// non-finite W.
std::optional<Matrix> cholesky_lower(const Matrix& W);

// L₁ᵀ M for a lower-triangular L₁ (BLAS DTRMM: half the flops of a general product).
// InvalidArgument when the sizes do not fit.
Matrix lower_transpose_times(const Matrix& L1, const Matrix& M);

}  // namespace quell
