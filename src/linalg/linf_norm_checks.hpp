// Argument checks of the L∞-norm routines (linf_norm, linf_norm_level_set). Private to the
// linalg module.
#pragma once

#include <cmath>

#include "quell/base/error.hpp"
#include "quell/linalg/types.hpp"

namespace quell::linalg_detail {

inline void require_linf_arguments(const char* routine, const Matrix& A, const Matrix& B,
                                   const Matrix& C, const Matrix& D, double Ts, double tol) {
  const Eigen::Index n = A.rows();
  require(A.cols() == n, "{}: A must be square, got {}x{}", routine, A.rows(), A.cols());
  require(B.rows() == n, "{}: B must have {} rows (as A), got {}", routine, n, B.rows());
  require(C.cols() == n, "{}: C must have {} columns (as A), got {}", routine, n, C.cols());
  require(D.rows() == C.rows() && D.cols() == B.cols(), "{}: D must be {}x{}, got {}x{}", routine,
          C.rows(), B.cols(), D.rows(), D.cols());
  require(A.allFinite() && B.allFinite() && C.allFinite() && D.allFinite(),
          "{}: A, B, C and D must have finite entries", routine);
  require(std::isfinite(Ts) && Ts >= 0.0, "{}: Ts must be 0 or positive, got {}", routine, Ts);
  require(tol >= 0.0 && tol < 1.0, "{}: tol must be in [0, 1), got {}", routine, tol);
}

}  // namespace quell::linalg_detail
