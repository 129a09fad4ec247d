// Singular value decomposition through LAPACK DGESDD (Gu & Eisenstat, "A divide-and-conquer
// algorithm for the bidiagonal SVD", SIAM J. Matrix Anal. Appl. 16, 1995), with a workspace query.
#include "quell/linalg/svd.hpp"

#include <algorithm>
#include <vector>

#include "fortran.hpp"
#include "matrix_checks.hpp"
#include "quell/base/error.hpp"

namespace quell {

using fortran::fint;

SingularValueDecomposition svd(const Matrix& A, bool vectors) {
  linalg_detail::require_finite("svd", "A", A);
  const fint m = static_cast<fint>(A.rows()), n = static_cast<fint>(A.cols());
  const fint k = std::min(m, n);
  SingularValueDecomposition result{Matrix(vectors ? m : 0, vectors ? k : 0), Vector(k), Matrix()};
  if (k == 0) return result;
  Matrix work_a = A;
  Matrix Vt(vectors ? k : 1, vectors ? n : 1);
  const char* jobz = vectors ? "S" : "N";
  const fint ldu = std::max<fint>(1, m), ldvt = vectors ? k : 1;
  double* u = vectors ? result.U.data() : work_a.data();
  std::vector<fint> iwork(static_cast<std::size_t>(8 * k));
  fint info = 0, lwork = -1;
  double query = 0.0;
  fortran::clear_argument_error();
  dgesdd_(jobz, &m, &n, work_a.data(), &m, result.sigma.data(), u, &ldu, Vt.data(), &ldvt, &query,
          &lwork, iwork.data(), &info, 1);
  fortran::check_argument_error("DGESDD", info);
  lwork = static_cast<fint>(query);
  std::vector<double> work(static_cast<std::size_t>(lwork));
  fortran::clear_argument_error();
  dgesdd_(jobz, &m, &n, work_a.data(), &m, result.sigma.data(), u, &ldu, Vt.data(), &ldvt,
          work.data(), &lwork, iwork.data(), &info, 1);
  require<NumericalError>(fortran::check_argument_error("DGESDD", info) == 0,
                          "svd: DGESDD did not converge on the {}x{} matrix (info {})", m, n, info);
  if (vectors) result.V = Vt.transpose();
  return result;
}

}  // namespace quell
