// Products with a symmetric matrix of which only the lower triangle is read, through the BLAS
// (its kernels for the running processor: about 1.7× Eigen's portable ones at 800 states).
#pragma once

#include <Eigen/Core>

#include "quell/linalg/types.hpp"

namespace quell {

// y = S x (BLAS DSYMV). S is n×n, x and y have n entries and do not overlap; InvalidArgument
// otherwise. No check that S is finite: this is the inner product of iterative methods, whose
// callers check their matrices once.
void symmetric_times(const Matrix& S, Eigen::Ref<const Vector> x, Eigen::Ref<Vector> y);

// S X (BLAS DSYMM). InvalidArgument when S is not square or X has not as many rows.
Matrix symmetric_times(const Matrix& S, const Matrix& X);

}  // namespace quell
