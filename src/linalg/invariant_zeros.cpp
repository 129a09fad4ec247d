// Invariant zeros by SLICOT AB08ND (Emami-Naeini & Van Dooren, Automatica 18, 1982: orthogonal
// reductions of the system pencil to a regular pencil (AF, BF) with the same finite zeros), then
// the generalized eigenvalues of (AF, BF) by LAPACK DGGEV, as Octave's zero and MATLAB's tzero.
#include "quell/linalg/invariant_zeros.hpp"

#include <algorithm>
#include <vector>

#include "fortran.hpp"
#include "quell/base/error.hpp"
#include "system_checks.hpp"

namespace quell {

using fortran::fint;

namespace {

// Generalized eigenvalues of (AF, BF); BF is regular by construction, a β this small relative
// to |α| would be an infinite eigenvalue (none are expected, none are returned).
ComplexVector pencil_eigenvalues(Matrix AF, Matrix BF, const char* routine) {
  const fint n = static_cast<fint>(AF.rows());
  Vector alphar(n), alphai(n), beta(n);
  fint info = 0, lwork = -1;
  double query = 0.0, unused = 0.0;
  const fint one = 1;
  fortran::clear_argument_error();
  dggev_("N", "N", &n, AF.data(), &n, BF.data(), &n, alphar.data(), alphai.data(), beta.data(),
         &unused, &one, &unused, &one, &query, &lwork, &info, 1, 1);
  fortran::check_argument_error("DGGEV", info);
  lwork = std::max<fint>(8 * n, static_cast<fint>(query));
  std::vector<double> work(static_cast<std::size_t>(lwork));
  fortran::clear_argument_error();
  dggev_("N", "N", &n, AF.data(), &n, BF.data(), &n, alphar.data(), alphai.data(), beta.data(),
         &unused, &one, &unused, &one, work.data(), &lwork, &info, 1, 1);
  require<NumericalError>(
      fortran::check_argument_error("DGGEV", info) == 0,
      "{}: the QZ algorithm did not converge on the {}x{} zero pencil (info {})", routine, n, n,
      info);
  std::vector<Complex> zeros;
  for (fint i = 0; i < n; ++i)
    if (beta[i] != 0.0) zeros.emplace_back(alphar[i] / beta[i], alphai[i] / beta[i]);
  return Eigen::Map<const ComplexVector>(zeros.data(), Eigen::Index(zeros.size()));
}

}  // namespace

ComplexVector invariant_zeros(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D,
                              const char* routine) {
  linalg_detail::require_system(routine, A, B, C, D);
  const Eigen::Index nx = A.rows();
  if (nx == 0) return {};
  const fint n = static_cast<fint>(nx), m = static_cast<fint>(B.cols()),
             p = static_cast<fint>(C.rows());
  const fint lda = std::max<fint>(1, n), ldc = std::max<fint>(1, p);
  const fint ldaf = std::max<fint>(1, n + m), ldbf = std::max<fint>(1, n + p);
  Matrix af(ldaf, n + std::min(p, m)), bf(ldbf, n + m);
  std::vector<fint> infz(static_cast<std::size_t>(n)),
      kronr(static_cast<std::size_t>(std::max(n, m) + 1)),
      kronl(static_cast<std::size_t>(std::max(n, p) + 1)),
      iwork(static_cast<std::size_t>(std::max<fint>(1, std::max(m, p))));
  const fint s = std::max(m, p);
  fint ldwork = std::max<fint>(1, std::max(s, n) + std::max(3 * s - 1, n + s));
  fint nu = 0, rank = 0, dinfz = 0, nkror = 0, nkrol = 0, info = 0;
  const double tol = 0.0;  // SLICOT's default, √((n + p)(n + m))·ε
  double query = 0.0;
  const fint workspace_query = -1;
  const double* d = D.size() ? D.data() : &tol;
  const double* b = B.size() ? B.data() : &tol;
  const double* c = C.size() ? C.data() : &tol;
  fortran::clear_argument_error();
  ab08nd_("S", &n, &m, &p, A.data(), &lda, b, &lda, c, &ldc, d, &ldc, &nu, &rank, &dinfz, &nkror,
          &nkrol, infz.data(), kronr.data(), kronl.data(), af.data(), &ldaf, bf.data(), &ldbf, &tol,
          iwork.data(), &query, &workspace_query, &info, 1);
  fortran::check_argument_error("AB08ND", info);
  ldwork = std::max(ldwork, static_cast<fint>(query));
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  fortran::clear_argument_error();
  ab08nd_("S", &n, &m, &p, A.data(), &lda, b, &lda, c, &ldc, d, &ldc, &nu, &rank, &dinfz, &nkror,
          &nkrol, infz.data(), kronr.data(), kronl.data(), af.data(), &ldaf, bf.data(), &ldbf, &tol,
          iwork.data(), dwork.data(), &ldwork, &info, 1);
  fortran::check_argument_error("AB08ND", info);
  if (nu == 0) return {};
  return pencil_eigenvalues(af.topLeftCorner(nu, nu), bf.topLeftCorner(nu, nu), routine);
}

}  // namespace quell
