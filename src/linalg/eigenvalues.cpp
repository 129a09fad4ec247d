// Eigenvalues of a general real matrix by LAPACK DGEEV, values only (Golub & Van Loan, Matrix
// Computations, 4th ed., §7.5); of a block-diagonal matrix with 1×1 and 2×2 blocks (modal models)
// block by block in O(n) after the O(n²) structure check, each 2×2 block by LAPACK DLANV2, the
// standardization DGEEV itself ends with.
#include "quell/linalg/eigenvalues.hpp"

#include <algorithm>
#include <vector>

#include "fortran.hpp"
#include "matrix_checks.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/diagonal_blocks.hpp"

namespace quell {
namespace {

using fortran::fint;

ComplexVector block_eigenvalues(const Matrix& M, const std::vector<Eigen::Index>& sizes) {
  ComplexVector values(M.rows());
  Eigen::Index k = 0;
  for (const Eigen::Index size : sizes) {
    if (size == 1) {
      values(k) = M(k, k);
    } else {
      double a = M(k, k), b = M(k, k + 1), c = M(k + 1, k), d = M(k + 1, k + 1);
      double rt1r = 0.0, rt1i = 0.0, rt2r = 0.0, rt2i = 0.0, cs = 0.0, sn = 0.0;
      dlanv2_(&a, &b, &c, &d, &rt1r, &rt1i, &rt2r, &rt2i, &cs, &sn);
      values(k) = Complex(rt1r, rt1i);
      values(k + 1) = Complex(rt2r, rt2i);
    }
    k += size;
  }
  return values;
}

ComplexVector dgeev_eigenvalues(const Matrix& M, const char* routine, const char* name) {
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

}  // namespace

ComplexVector eigenvalues(const Matrix& M, const char* routine, const char* name) {
  linalg_detail::require_square(routine, name, M);
  linalg_detail::require_finite(routine, name, M);
  if (const std::optional<std::vector<Eigen::Index>> sizes = diagonal_blocks(M))
    return block_eigenvalues(M, *sizes);
  return dgeev_eigenvalues(M, routine, name);
}

}  // namespace quell
