// Additive spectral decomposition through SLICOT TB01KD (Safonov, Jonckheere, Verma & Limebeer,
// "Synthesis of positive real multivariable feedback systems", Int. J. Control 45, 1987): an
// ordered real Schur form, then the Sylvester equation A11 X − X A22 = A12 (LAPACK DTRSYL) to
// zero the coupling block.
#include "quell/linalg/spectral_separation.hpp"

#include <vector>

#include "fortran.hpp"
#include "matrix_checks.hpp"
#include "quell/base/error.hpp"

namespace quell {

using fortran::fint;

SpectralSeparation spectral_separation(const Matrix& A, const Matrix& B, const Matrix& C,
                                       double alpha) {
  linalg_detail::require_square("spectral separation", "A", A);
  linalg_detail::require_shape("spectral separation", "B", B, A.rows(), B.cols());
  linalg_detail::require_shape("spectral separation", "C", C, C.rows(), A.rows());
  for (const Matrix* M : {&A, &B, &C})
    linalg_detail::require_finite("spectral separation", "A, B, C", *M);
  require(std::isfinite(alpha), "spectral separation: alpha must be finite, got {}", alpha);
  const fint n = static_cast<fint>(A.rows()), m = static_cast<fint>(B.cols()),
             p = static_cast<fint>(C.rows());
  SpectralSeparation s{A, B, C, 0, ComplexVector(n)};
  if (n == 0) return s;
  const fint lda = n, ldb = n, ldc = std::max<fint>(1, p),
             ldwork = std::max<fint>(1, 3 * n + n * n);
  Matrix c_work = p > 0 ? C : Matrix::Zero(1, n);
  Matrix U(n, n);
  std::vector<double> wr(static_cast<std::size_t>(n)), wi(static_cast<std::size_t>(n)),
      dwork(static_cast<std::size_t>(ldwork));
  fint ndim = 0, info = 0;
  fortran::clear_argument_error();
  tb01kd_("C", "S", "G", &n, &m, &p, &alpha, s.A.data(), &lda, s.B.data(), &ldb, c_work.data(),
          &ldc, &ndim, U.data(), &n, wr.data(), wi.data(), dwork.data(), &ldwork, &info, 1, 1, 1);
  info = fortran::check_argument_error("TB01KD", info);
  require<NumericalError>(info != 1, "spectral separation: the QR algorithm did not converge");
  require<NumericalError>(info != 2, "spectral separation: reordering the Schur form failed");
  require<NumericalError>(info != 3,
                          "spectral separation: the two parts cannot be decoupled (eigenvalues "
                          "too close on both sides of Re = {:.3g})",
                          alpha);
  if (p > 0) s.C = c_work;
  s.inside = ndim;
  for (fint k = 0; k < n; ++k)
    s.eigenvalues(k) = Complex(wr[static_cast<std::size_t>(k)], wi[static_cast<std::size_t>(k)]);
  return s;
}

}  // namespace quell
