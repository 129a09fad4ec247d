// Zeros of a descriptor system by SLICOT AG08BD (Misra, Van Dooren & Varga, Automatica 30, 1994:
// the system pencil reduced to a regular Af − λEf with the same finite zeros, and its Kronecker
// structure), then the eigenvalues of Af − λEf by LAPACK DGGEV (quell::generalized_eigenvalues).
#include "quell/linalg/descriptor_zeros.hpp"

#include <algorithm>
#include <vector>

#include "fortran.hpp"
#include "quell/linalg/generalized_eigenvalues.hpp"
#include "system_checks.hpp"

namespace quell {

using fortran::fint;

DescriptorZeros descriptor_zeros(const Matrix& E, const Matrix& A, const Matrix& B, const Matrix& C,
                                 const Matrix& D, const char* routine) {
  linalg_detail::require_system(routine, A, B, C, D);
  const Eigen::Index nx = A.rows();
  linalg_detail::require_shape(routine, "E", E, nx, nx);
  linalg_detail::require_finite(routine, "E", E);
  const fint n = static_cast<fint>(nx), m = static_cast<fint>(B.cols()),
             p = static_cast<fint>(C.rows());
  const fint lda = std::max<fint>(1, n), ldc = std::max<fint>(1, p);
  Matrix a = A, e = E, b = Matrix::Zero(lda, std::max<fint>(1, m)),
         c = Matrix::Zero(ldc, std::max<fint>(1, n)), d = Matrix::Zero(ldc, std::max<fint>(1, m));
  b.topLeftCorner(n, m) = B;
  c.topLeftCorner(p, n) = C;
  d.topLeftCorner(p, m) = D;
  std::vector<fint> infz(static_cast<std::size_t>(n + 1)),
      kronr(static_cast<std::size_t>(n + m + 1)),
      infe(static_cast<std::size_t>(1 + std::min(n + p, n + m))),
      kronl(static_cast<std::size_t>(n + p + 1)),
      iwork(static_cast<std::size_t>(n + std::max<fint>(1, m)));
  const fint big = std::max(n + p, n + m);
  fint ldwork = std::max<fint>(4 * (n + n), big * (m + n) + std::max<fint>(1, 5 * big));
  fint nfz = 0, nrank = 0, niz = 0, dinfz = 0, nkror = 0, ninfe = 0, nkrol = 0, info = 0;
  const double tol = 0.0;  // SLICOT's defaults: L·N·ε for E's rank, (L + P)(N + M)·ε elsewhere
  const auto call = [&](double* dwork, const fint* length) {
    fortran::clear_argument_error();
    ag08bd_("S", &n, &n, &m, &p, a.data(), &lda, e.data(), &lda, b.data(), &lda, c.data(), &ldc,
            d.data(), &ldc, &nfz, &nrank, &niz, &dinfz, &nkror, &ninfe, &nkrol, infz.data(),
            kronr.data(), infe.data(), kronl.data(), &tol, iwork.data(), dwork, length, &info, 1);
    fortran::check_argument_error("AG08BD", info);
  };
  double query = 0.0;
  const fint workspace_query = -1;
  call(&query, &workspace_query);
  ldwork = std::max(ldwork, static_cast<fint>(query));
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  call(dwork.data(), &ldwork);
  DescriptorZeros zeros{.infinite = niz, .normal_rank = nrank};
  zeros.right_kronecker.assign(kronr.begin(), kronr.begin() + nkror);
  zeros.left_kronecker.assign(kronl.begin(), kronl.begin() + nkrol);
  if (nfz > 0)
    zeros.finite =
        generalized_eigenvalues(a.topLeftCorner(nfz, nfz), e.topLeftCorner(nfz, nfz)).finite;
  return zeros;
}

}  // namespace quell
