// The closed loop of care's Schur solution in its Schur basis (closed_loop_schur.hpp): its
// eigenvalues from the diagonal blocks of T₁₁, and the Newton correction of Kleinman (1968) as
// a quasi-triangular Lyapunov equation, LAPACK DTRSYL (Bartels & Stewart 1972; Golub & Van Loan,
// Matrix Computations, 4th ed., §7.6.3), in O(n³) products instead of the Hessenberg reduction and
// QR iterations of a new Schur form (SB03MD).
#include "closed_loop_schur.hpp"

#include <Eigen/LU>
#include <cmath>

#include "fortran.hpp"

namespace quell::linalg_detail {
namespace {

using fortran::fint;

// Δ's rounding grows with cond(V)·ε; at 1e8 the correction keeps about eight digits, which is
// all the Newton step needs (it is applied to an X whose residual is 1e-7 or smaller and then
// checked). Below it the step is solved by lyap.
constexpr double kMinBasisRcond = 1e-8;

}  // namespace

ComplexVector quasi_triangular_eigenvalues(const Matrix& T) {
  const Eigen::Index n = T.rows();
  ComplexVector lambda(n);
  for (Eigen::Index k = 0; k < n;) {
    if (k + 1 < n && T(k + 1, k) != 0.0) {
      const double imaginary = std::sqrt(std::abs(T(k, k + 1))) * std::sqrt(std::abs(T(k + 1, k)));
      lambda(k) = Complex(T(k, k), imaginary);
      lambda(k + 1) = Complex(T(k, k), -imaginary);
      k += 2;
    } else {
      lambda(k) = Complex(T(k, k), 0.0);
      k += 1;
    }
  }
  return lambda;
}

std::optional<Matrix> newton_correction_in_schur_basis(const Matrix& V, const Matrix& T11,
                                                       const Matrix& residual) {
  const Eigen::Index n = V.rows();
  if (n == 0) return Matrix(0, 0);
  const Eigen::PartialPivLU<Matrix> lu(V.transpose());  // of Vᵀ: both solves are with Vᵀ
  if (!(lu.rcond() >= kMinBasisRcond)) return std::nullopt;
  Matrix Y = -(V.transpose() * residual * V);
  const fint order = static_cast<fint>(n), isgn = 1;
  const char transpose = 'T', no = 'N';
  double scale = 1.0;
  fint info = 0;
  fortran::clear_argument_error();
  dtrsyl_(&transpose, &no, &isgn, &order, &order, T11.data(), &order, T11.data(), &order, Y.data(),
          &order, &scale, &info, 1, 1);
  info = fortran::check_argument_error("DTRSYL", info);
  if (info != 0 || !(scale > 0.0)) return std::nullopt;
  // Δ = V⁻ᵀ (Y/scale) V⁻¹: W = V⁻ᵀY, then Δ = W V⁻¹ = (V⁻ᵀ Wᵀ)ᵀ.
  const Matrix W = lu.solve(Y / scale);
  Matrix delta = lu.solve(W.transpose()).transpose();
  if (!delta.allFinite()) return std::nullopt;
  return delta;
}

}  // namespace quell::linalg_detail
