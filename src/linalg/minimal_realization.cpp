// Minimal realization by SLICOT TB01PD (orthogonal staircase reductions of (A, B) and (Aᵀ, Cᵀ),
// Varga 1991), with balancing (EQUIL 'S').
#include "quell/linalg/minimal_realization.hpp"

#include <algorithm>
#include <vector>

#include "fortran.hpp"
#include "fortran_static_state.hpp"
#include "matrix_checks.hpp"
#include "quell/base/error.hpp"

namespace quell {

using fortran::fint;

Triplet reduce_realization(const Matrix& A, const Matrix& B, const Matrix& C, RealizationPart part,
                           double tol) {
  using namespace linalg_detail;
  require_square("minreal", "A", A);
  require_shape("minreal", "B", B, A.rows(), B.cols());
  require_shape("minreal", "C", C, C.rows(), A.rows());
  require_finite("minreal", "A", A);
  require_finite("minreal", "B", B);
  require_finite("minreal", "C", C);
  require(tol >= 0.0, "minreal: tol must be >= 0, got {}", tol);
  const fint n = static_cast<fint>(A.rows()), m = static_cast<fint>(B.cols()),
             p = static_cast<fint>(C.rows());
  if (n == 0) return {A, B, C};
  const fint width = std::max({fint{1}, m, p});
  Matrix a = A, b = Matrix::Zero(n, width), c = Matrix::Zero(width, n);
  b.leftCols(m) = B;
  c.topRows(p) = C;
  const char* job = part == RealizationPart::minimal        ? "M"
                    : part == RealizationPart::controllable ? "C"
                                                            : "O";
  std::vector<fint> iwork(static_cast<std::size_t>(n + width));
  const fint ldwork = std::max<fint>(1, n + std::max({n, 3 * m, 3 * p})) * 4;
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  fint nr = 0, info = 0;
  const auto lock = fortran::lock_static_state();  // TB01PD → TB01UD → MB01PD
  fortran::clear_argument_error();
  tb01pd_(job, "S", &n, &m, &p, a.data(), &n, b.data(), &n, c.data(), &width, &nr, &tol,
          iwork.data(), dwork.data(), &ldwork, &info, 1, 1);
  fortran::check_argument_error("TB01PD", info);
  return {a.topLeftCorner(nr, nr), b.topLeftCorner(nr, m), c.topLeftCorner(p, nr)};
}

}  // namespace quell
