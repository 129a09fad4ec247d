// Eigenvalues of a general real matrix by LAPACK DGEEV, values only (Golub & Van Loan, Matrix
// Computations, 4th ed., §7.5).
#include "quell/linalg/eigenvalues.hpp"

#include <algorithm>
#include <vector>

#include "fortran.hpp"
#include "matrix_checks.hpp"
#include "quell/base/error.hpp"

namespace quell {

ComplexVector eigenvalues(const Matrix& M, const char* routine, const char* name) {
  using fortran::fint;
  linalg_detail::require_square(routine, name, M);
  linalg_detail::require_finite(routine, name, M);
  Matrix work_matrix = M;  // DGEEV overwrites it
  const fint n = static_cast<fint>(M.rows()), lda = std::max<fint>(1, n), one = 1;
  std::vector<double> wr(static_cast<std::size_t>(n)), wi(static_cast<std::size_t>(n));
  double unused = 0.0, optimal = 0.0;
  fint info = 0;
  const char no_vectors = 'N';
  const auto call = [&](double* work, fint lwork) {
    fortran::clear_argument_error();
    dgeev_(&no_vectors, &no_vectors, &n, work_matrix.data(), &lda, wr.data(), wi.data(), &unused,
           &one, &unused, &one, work, &lwork, &info, 1, 1);
    info = fortran::check_argument_error("DGEEV", info);
  };
  ComplexVector values(n);
  if (n == 0) return values;
  call(&optimal, -1);  // workspace query
  std::vector<double> work(static_cast<std::size_t>(std::max(optimal, 4.0 * lda)));
  call(work.data(), static_cast<fint>(work.size()));
  require<NumericalError>(info == 0,
                          "{}: the QR algorithm did not converge on the {}x{} matrix {} (DGEEV "
                          "info {})",
                          routine, n, n, name, info);
  for (fint k = 0; k < n; ++k) {
    const auto index = static_cast<std::size_t>(k);
    values(k) = Complex(wr[index], wi[index]);
  }
  return values;
}

}  // namespace quell
