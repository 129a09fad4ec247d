// Singular value decomposition through LAPACK DGESDD (Gu & Eisenstat, "A divide-and-conquer
// algorithm for the bidiagonal SVD", SIAM J. Matrix Anal. Appl. 16, 1995), with a workspace query;
// the leading triplets through the bidiagonal reduction and DBDSVDX (Marques, Demmel & Vasconcelos,
// "Bidiagonal SVD computation via an associated tridiagonal eigenproblem", ACM TOMS 46, 2020).
#include "quell/linalg/svd.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "fortran.hpp"
#include "matrix_checks.hpp"
#include "quell/base/error.hpp"

namespace quell {

using fortran::fint;

namespace {

// Runs a LAPACK routine twice: a workspace query (lwork = −1), then with the workspace it asked
// for.
template <class Call>
void with_workspace(const char* name, Call call) {
  fint info = 0, lwork = -1;
  double query = 0.0;
  fortran::clear_argument_error();
  call(&query, &lwork, &info);
  fortran::check_argument_error(name, info);
  lwork = std::max<fint>(1, static_cast<fint>(query));
  std::vector<double> work(static_cast<std::size_t>(lwork));
  fortran::clear_argument_error();
  call(work.data(), &lwork, &info);
  require<NumericalError>(fortran::check_argument_error(name, info) == 0,
                          "svd: {} did not converge (info {})", name, info);
}

// The leading k triplets of a tall or square A (m ≥ n).
SingularValueDecomposition svd_leading_tall(const Matrix& A, fint k) {
  const fint m = static_cast<fint>(A.rows()), n = static_cast<fint>(A.cols());
  Matrix R = A;  // the reflectors of Q and P after DGEBRD
  Vector d(n), e(std::max<fint>(1, n - 1)), tauq(n), taup(n);
  with_workspace("DGEBRD", [&](double* work, const fint* lwork, fint* info) {
    dgebrd_(&m, &n, R.data(), &m, d.data(), e.data(), tauq.data(), taup.data(), work, lwork, info);
  });
  SingularValueDecomposition result{Matrix::Zero(m, k), d, Matrix::Zero(n, k)};
  {  // all values, to high relative accuracy
    Vector e_values = e;
    std::vector<double> work(static_cast<std::size_t>(4 * n));
    const fint zero = 0, one = 1;
    fint info = 0;
    fortran::clear_argument_error();
    dbdsqr_("U", &n, &zero, &zero, &zero, result.sigma.data(), e_values.data(), nullptr, &one,
            nullptr, &one, nullptr, &one, work.data(), &info, 1);
    require<NumericalError>(fortran::check_argument_error("DBDSQR", info) == 0,
                            "svd: DBDSQR did not converge on the {}x{} matrix (info {})", m, n,
                            info);
  }
  if (k == 0) return result;
  const fint ldz = 2 * n, il = 1;
  Matrix Z(ldz, k + 1);  // DBDSVDX needs one column beyond the NS = k it returns
  Vector s(n);
  std::vector<double> work(static_cast<std::size_t>(14 * n));
  std::vector<fint> iwork(static_cast<std::size_t>(12 * n));
  fint ns = 0, info = 0;
  const double unused = 0.0;
  fortran::clear_argument_error();
  dbdsvdx_("U", "V", "I", &n, d.data(), e.data(), &unused, &unused, &il, &k, &ns, s.data(),
           Z.data(), &ldz, work.data(), iwork.data(), &info, 1, 1, 1);
  require<NumericalError>(fortran::check_argument_error("DBDSVDX", info) == 0 && ns == k,
                          "svd: DBDSVDX found {} of the {} leading triplets (info {})", ns, k,
                          info);
  result.U.topRows(n) = Z.topLeftCorner(n, k);
  result.V = Z.bottomLeftCorner(n, k);
  with_workspace("DORMBR", [&](double* w, const fint* lwork, fint* inf) {
    dormbr_("Q", "L", "N", &m, &k, &n, R.data(), &m, tauq.data(), result.U.data(), &m, w, lwork,
            inf, 1, 1, 1);
  });
  with_workspace("DORMBR", [&](double* w, const fint* lwork, fint* inf) {
    dormbr_("P", "L", "N", &n, &k, &m, R.data(), &m, taup.data(), result.V.data(), &n, w, lwork,
            inf, 1, 1, 1);
  });
  return result;
}

}  // namespace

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
  with_workspace("DGESDD", [&](double* work, const fint* lwork, fint* info) {
    dgesdd_(jobz, &m, &n, work_a.data(), &m, result.sigma.data(), u, &ldu, Vt.data(), &ldvt, work,
            lwork, iwork.data(), info, 1);
  });
  if (vectors) result.V = Vt.transpose();
  return result;
}

SingularValueDecomposition svd_leading(const Matrix& A, Eigen::Index k) {
  linalg_detail::require_finite("svd_leading", "A", A);
  const Eigen::Index min_mn = std::min(A.rows(), A.cols());
  require(k >= 0 && k <= min_mn, "svd_leading: k = {} is outside 0..{} for the {}x{} matrix", k,
          min_mn, A.rows(), A.cols());
  if (min_mn == 0) return {Matrix(A.rows(), 0), Vector(0), Matrix(A.cols(), 0)};
  if (A.rows() >= A.cols()) return svd_leading_tall(A, static_cast<fint>(k));
  SingularValueDecomposition t = svd_leading_tall(A.transpose(), static_cast<fint>(k));
  std::swap(t.U, t.V);
  return t;
}

}  // namespace quell
