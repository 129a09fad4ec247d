// Blocked Cholesky factorization (LAPACK DPOTRF; Golub & Van Loan, Matrix Computations, 4th ed.,
// §4.2.9) and the triangular product of BLAS DTRMM.
#include "quell/linalg/cholesky.hpp"

#include "fortran.hpp"
#include "matrix_checks.hpp"
#include "quell/base/error.hpp"

namespace quell {

using fortran::fint;

std::optional<Matrix> cholesky_lower(const Matrix& W) {
  require(W.rows() == W.cols(), "cholesky_lower: W is {}x{}; expected a square matrix", W.rows(),
          W.cols());
  linalg_detail::require_finite("cholesky_lower", "W", W);
  Matrix L = W;
  const fint n = static_cast<fint>(W.rows());
  if (n == 0) return L;
  fint info = 0;
  fortran::clear_argument_error();
  dpotrf_("L", &n, L.data(), &n, &info, 1);
  if (fortran::check_argument_error("DPOTRF", info) != 0) return std::nullopt;
  L.triangularView<Eigen::StrictlyUpper>().setZero();
  return L;
}

Matrix lower_transpose_times(const Matrix& L1, const Matrix& M) {
  require(L1.rows() == L1.cols() && L1.rows() == M.rows(),
          "lower_transpose_times: L1 is {}x{} and M {}x{}; expected a square L1 with as many rows "
          "as M",
          L1.rows(), L1.cols(), M.rows(), M.cols());
  Matrix product = M;
  const fint m = static_cast<fint>(M.rows()), n = static_cast<fint>(M.cols());
  if (m == 0 || n == 0) return product;
  const double one = 1.0;
  fortran::clear_argument_error();
  dtrmm_("L", "L", "T", "N", &m, &n, &one, L1.data(), &m, product.data(), &m, 1, 1, 1, 1);
  fortran::check_argument_error("DTRMM", 0);
  return product;
}

}  // namespace quell
