// L∞ norm through SLICOT AB13DD (Bruinsma & Steinbuch, "A fast algorithm to compute the
// H∞-norm of a transfer function matrix", Systems & Control Letters 14, 1990), with E = I; where
// AB13DD fails, quell's own level-set iteration (linf_norm_level_set.cpp).
#include "quell/linalg/linf_norm.hpp"

#include <algorithm>
#include <limits>

#include "fortran.hpp"
#include "linf_norm_checks.hpp"

namespace quell {
namespace {

using fortran::fint;

// Real workspace: the upper bound documented in AB13DD, and room for blocked LAPACK calls.
fint real_workspace(fint n, fint m, fint p) {
  return std::max(1, 15 * n * n + p * p + m * m + (6 * n + 3) * (p + m) + 4 * p * m + n * m +
                         22 * n + 7 * std::min(p, m)) +
         64 * (n + m + p);
}

fint complex_workspace(fint n, fint m, fint p) {
  return std::max(1, (n + m) * (n + p) + 2 * std::min(p, m) + std::max(p, m)) + 64 * (n + m + p);
}

}  // namespace

PeakGain linf_norm(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D, double Ts,
                   double tol) {
  linalg_detail::require_linf_arguments("linf_norm", A, B, C, D, Ts, tol);
  const fint n = fint(A.rows()), m = fint(B.cols()), p = fint(C.rows());
  if (m == 0 || p == 0) return {0.0, 0.0};
  const bool discrete = Ts > 0.0;
  const char* jobd = D.isZero(0.0) ? "Z" : "D";
  const fint ldn = std::max(1, n), ldp = std::max(1, p), lde = 1;
  double fpeak[2] = {0.0, 1.0};  // no estimate of the peak frequency
  double gpeak[2] = {0.0, 0.0};
  const fint ldwork = real_workspace(n, m, p), lcwork = complex_workspace(n, m, p);
  Eigen::VectorXi iwork(std::max(1, n));
  Vector dwork(ldwork);
  ComplexVector cwork(lcwork);
  const double no_e = 0.0;
  fint info = 0;
  fortran::clear_argument_error();
  ab13dd_(discrete ? "D" : "C", "I", "S", jobd, &n, &m, &p, fpeak, A.data(), &ldn, &no_e, &lde,
          B.data(), &ldn, C.data(), &ldp, D.data(), &ldp, gpeak, &tol, iwork.data(), dwork.data(),
          &ldwork, cwork.data(), &lcwork, &info, 1, 1, 1, 1);
  // INFO 2 (QR/QZ not converged), 3 (SVD not converged), 4 (no convergence in 30 iterations);
  // 1 (E singular) cannot occur with E = I.
  if (fortran::check_argument_error("AB13DD", info) != 0)
    return linf_norm_level_set(A, B, C, D, Ts, tol);
  // AB13DD codes a value x as the pair (x(1), x(2)) with x(2) = 0 meaning infinity; discrete
  // frequencies are in rad/sample.
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double frequency = fpeak[1] == 0.0 ? inf : fpeak[0] / (discrete ? Ts : 1.0);
  return {gpeak[1] == 0.0 ? inf : gpeak[0], frequency};
}

}  // namespace quell
