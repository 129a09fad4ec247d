// The argument checks of the routines that take a whole state-space system (A, B, C, D): sizes
// that agree and finite entries, each failure an InvalidArgument naming the routine and the
// matrix (matrix_checks.hpp). Private to the module.
#pragma once

#include "matrix_checks.hpp"

namespace quell::linalg_detail {

// A n×n, B n×m, C p×n, D p×m, all finite.
inline void require_system(const char* routine, const Matrix& A, const Matrix& B, const Matrix& C,
                           const Matrix& D) {
  require_square(routine, "A", A);
  require_shape(routine, "B", B, A.rows(), B.cols());
  require_shape(routine, "C", C, C.rows(), A.rows());
  require_shape(routine, "D", D, C.rows(), B.cols());
  require_finite(routine, "A", A);
  require_finite(routine, "B", B);
  require_finite(routine, "C", C);
  require_finite(routine, "D", D);
}

}  // namespace quell::linalg_detail
