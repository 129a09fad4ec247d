// Generalized Lyapunov equations through SLICOT SG03AD (Penzl, "Numerical solution of generalized
// Lyapunov equations", Adv. Comput. Math. 8, 1998: the QZ form of A − λE, then Bartels–Stewart
// block back substitution), and their Cholesky factors through SLICOT SG03BD (Penzl's extension
// of Hammarling's method, IMA J. Numer. Anal. 2, 1982, on the same QZ form).
//
// Sign conventions. SG03AD with TRANS = 'T' solves A X Eᵀ + E X Aᵀ = SCALE·Y (continuous) and
// A X Aᵀ − E X Eᵀ = SCALE·Y (discrete); Y = −Q gives MATLAB's lyap(A, Q, [], E) and
// dlyap(A, Q, [], E), X = X_out / SCALE. SG03BD with TRANS = 'N' on (Aᵀ, Eᵀ, Bᵀ) solves
// A X Eᵀ + E X Aᵀ = −SCALE² B Bᵀ (A X Aᵀ − E X Eᵀ discrete) with X = Uᵀ U: MATLAB's
// lyapchol(A, B, E) / dlyapchol(A, B, E), R = U / SCALE.
#include "quell/linalg/generalized_lyap.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "fortran.hpp"
#include "matrix_checks.hpp"
#include "quell/base/error.hpp"

namespace quell {
namespace {

using fortran::fint;

enum class PencilTime { continuous, discrete };

// SG03AD perturbs a singular equation silently in some cases (a pencil eigenvalue at exactly 0
// in 1×1); a relative residual above 1e-8, where a backward-stable solve leaves ~1e-14, says
// that the returned X does not solve the equation.
constexpr double kSingularResidual = 1e-8;

double generalized_residual(const Matrix& A, const Matrix& E, const Matrix& X, const Matrix& Q,
                            PencilTime time) {
  if (time == PencilTime::continuous) {
    const Matrix AXE = A * X * E.transpose();
    const double scale = 2.0 * AXE.norm() + Q.norm();
    return scale == 0.0 ? 0.0 : (AXE + AXE.transpose() + Q).norm() / scale;
  }
  const Matrix AXA = A * X * A.transpose(), EXE = E * X * E.transpose();
  const double scale = AXA.norm() + EXE.norm() + Q.norm();
  return scale == 0.0 ? 0.0 : (AXA - EXE + Q).norm() / scale;
}

LyapunovSolution solve_sg03ad(const char* routine, const Matrix& A, const Matrix& E,
                              const Matrix& Q, PencilTime time) {
  linalg_detail::require_square(routine, "A", A);
  linalg_detail::require_shape(routine, "E", E, A.rows(), A.rows());
  linalg_detail::require_shape(routine, "Q", Q, A.rows(), A.rows());
  linalg_detail::require_finite(routine, "A", A);
  linalg_detail::require_finite(routine, "E", E);
  linalg_detail::require_finite(routine, "Q", Q);
  linalg_detail::require_symmetric(routine, "Q", Q);
  const fint n = static_cast<fint>(A.rows()), ld = std::max<fint>(1, n);
  Matrix a = A, e = E, q(ld, ld), z(ld, ld);
  Matrix X = -linalg_detail::symmetric_part(Q);
  // Documented minimum max(1, 4N) for JOB = 'X', FACT = 'N', plus room for blocked QZ.
  const fint ldwork = std::max<fint>(1, 4 * n) + 32 * n + 16;
  std::vector<double> alphar(static_cast<std::size_t>(ld)), alphai(alphar.size()),
      beta(alphar.size()), dwork(static_cast<std::size_t>(ldwork));
  std::vector<fint> iwork(1);
  double scale = 1.0, sep = 0.0, ferr = 0.0;
  fint info = 0;
  const char dico = time == PencilTime::continuous ? 'C' : 'D', job = 'X', fact = 'N', trans = 'T',
             uplo = 'U';
  fortran::clear_argument_error();
  sg03ad_(&dico, &job, &fact, &trans, &uplo, &n, a.data(), &ld, e.data(), &ld, q.data(), &ld,
          z.data(), &ld, X.data(), &ld, &scale, &sep, &ferr, alphar.data(), alphai.data(),
          beta.data(), iwork.data(), dwork.data(), &ldwork, &info, 1, 1, 1, 1, 1);
  info = fortran::check_argument_error("SG03AD", info);
  require<NumericalError>(info != 2, "{}: the QZ algorithm failed on the pencil A - lambda E",
                          routine);
  require<NumericalError>(info == 0,
                          "{}: the generalized Lyapunov equation is singular: the pencil A - "
                          "lambda E has eigenvalues with {} (or an infinite one)",
                          routine, time == PencilTime::continuous ? "li + lj = 0" : "li lj = 1");
  X = linalg_detail::symmetric_part(X) / scale;
  require<NumericalError>(X.allFinite(), "{}: the solution overflows (SG03AD scale {:.3g})",
                          routine, scale);
  const double residual = generalized_residual(A, E, X, Q, time);
  require<NumericalError>(residual <= kSingularResidual,
                          "{}: the generalized Lyapunov equation is singular or nearly so (the "
                          "solution has relative residual {:.3g})",
                          routine, residual);
  return {std::move(X), residual};
}

// The eigenvalue of the pencil farthest into the unstable region (largest Re λ, or |λ|
// discrete) from SG03BD's α/β, for the message of an unstable pencil.
Complex least_stable(const std::vector<double>& alphar, const std::vector<double>& alphai,
                     const std::vector<double>& beta, PencilTime time) {
  Complex worst(-INFINITY, 0.0);
  for (std::size_t i = 0; i < beta.size(); ++i) {
    const Complex lambda =
        beta[i] == 0.0 ? Complex(INFINITY, 0.0) : Complex(alphar[i], alphai[i]) / beta[i];
    const bool worse = time == PencilTime::continuous ? lambda.real() > worst.real()
                                                      : std::abs(lambda) > std::abs(worst);
    if (worse || i == 0) worst = lambda;
  }
  return worst;
}

LyapunovFactor solve_sg03bd(const char* routine, const Matrix& A, const Matrix& E, const Matrix& B,
                            PencilTime time) {
  linalg_detail::require_square(routine, "A", A);
  linalg_detail::require_shape(routine, "E", E, A.rows(), A.rows());
  linalg_detail::require_shape(routine, "B", B, A.rows(), B.cols());
  linalg_detail::require_finite(routine, "A", A);
  linalg_detail::require_finite(routine, "E", E);
  linalg_detail::require_finite(routine, "B", B);
  const fint n = static_cast<fint>(A.rows()), m = static_cast<fint>(B.cols());
  const fint ld = std::max<fint>(1, n), ldb = std::max<fint>({1, m, n});
  Matrix a = A.transpose(), e = E.transpose(), q(ld, ld), z(ld, ld);
  Matrix u = Matrix::Zero(ldb, std::max<fint>(1, n));
  u.topLeftCorner(m, n) = B.transpose();
  // Documented minimum max(1, 4N, 6N − 6) for FACT = 'N', plus room for blocked QZ.
  const fint ldwork = std::max<fint>({1, 4 * n, 6 * n - 6}) + 32 * n + 16;
  std::vector<double> alphar(static_cast<std::size_t>(n)), alphai(alphar.size()),
      beta(alphar.size()), dwork(static_cast<std::size_t>(ldwork));
  double scale = 1.0;
  fint info = 0;
  const char dico = time == PencilTime::continuous ? 'C' : 'D', fact = 'N', trans = 'N';
  fortran::clear_argument_error();
  sg03bd_(&dico, &fact, &trans, &n, &m, a.data(), &ld, e.data(), &ld, q.data(), &ld, z.data(), &ld,
          u.data(), &ldb, &scale, alphar.data(), alphai.data(), beta.data(), dwork.data(), &ldwork,
          &info, 1, 1, 1);
  info = fortran::check_argument_error("SG03BD", info);
  require<NumericalError>(info != 4, "{}: the QZ algorithm failed on the pencil A - lambda E",
                          routine);
  if (info == 5 || info == 6) {
    const Complex worst = least_stable(alphar, alphai, beta, time);
    throw NumericalError(fmt::format(
        "{}: the pencil A - lambda E is not {}: it has the eigenvalue {}", routine,
        time == PencilTime::continuous ? "stable (Re < 0)" : "Schur stable (|lambda| < 1)",
        linalg_detail::eigenvalue_text(worst)));
  }
  require<NumericalError>(info == 0,
                          "{}: the pencil A - lambda E is singular or nearly so (E singular, or "
                          "an infinite eigenvalue): SG03BD info {}",
                          routine, info);
  Matrix R = u.topLeftCorner(n, n).triangularView<Eigen::Upper>();
  R /= scale;
  require<NumericalError>(R.allFinite(), "{}: the factor overflows (SG03BD scale {:.3g})", routine,
                          scale);
  const double residual = generalized_residual(A, E, R.transpose() * R, B * B.transpose(), time);
  require<NumericalError>(residual <= kSingularResidual,
                          "{}: the generalized Lyapunov equation is singular or nearly so (the "
                          "factor's product has relative residual {:.3g})",
                          routine, residual);
  return {std::move(R), residual};
}

}  // namespace

LyapunovFactor glyapchol(const Matrix& A, const Matrix& E, const Matrix& B) {
  return solve_sg03bd("glyapchol", A, E, B, PencilTime::continuous);
}

LyapunovFactor dglyapchol(const Matrix& A, const Matrix& E, const Matrix& B) {
  return solve_sg03bd("dglyapchol", A, E, B, PencilTime::discrete);
}

LyapunovSolution glyap(const Matrix& A, const Matrix& E, const Matrix& Q) {
  return solve_sg03ad("glyap", A, E, Q, PencilTime::continuous);
}

LyapunovSolution dglyap(const Matrix& A, const Matrix& E, const Matrix& Q) {
  return solve_sg03ad("dglyap", A, E, Q, PencilTime::discrete);
}

}  // namespace quell
