// Frequency response through SLICOT TB05AD (Laub, "Efficient calculation of frequency response
// matrices from state-space models", ACM TOMS 12, 1986): A is first scaled by quell's diagonal
// balancing (D⁻¹AD, D⁻¹B, CD: powers of two, exact), then the first call (INITA = 'G',
// BALEIG = 'N') reduces it to Hessenberg form, later calls (INITA = 'H') factor the complex
// Hessenberg matrix sI − H in O(n²). TB05AD's own balancing (BALEIG = 'A') is not used: SLICOT
// 5.0 applies DGEBAL's permutations to B and C in the reverse order (the order of DGEBAK, i.e. P
// instead of Pᵀ), which is wrong whenever two of them do not commute — block-triangular models
// such as mixed-sensitivity generalized plants; balancing without permutations is all the
// frequency response needs. (BALEIG = 'C' would add a condition estimate that doubles the cost;
// a singular or overflowing solve is caught instead.)
#include "quell/linalg/hessenberg_frequency_response.hpp"

#include <algorithm>
#include <limits>

#include "fortran.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/balance.hpp"

namespace quell {
namespace {

using fortran::fint;

void require_finite(const Matrix& M, const char* name) {
  require(M.allFinite(), "HessenbergFrequencyResponse: {} must have finite entries", name);
}

}  // namespace

HessenbergFrequencyResponse::HessenbergFrequencyResponse(const Matrix& A, const Matrix& B,
                                                         const Matrix& C)
    : H_(A), B_(B), C_(C) {
  const Eigen::Index n = A.rows(), m = B.cols(), p = C.rows();
  require(A.cols() == n, "HessenbergFrequencyResponse: A must be square, got {}x{}", A.rows(),
          A.cols());
  require(B.rows() == n, "HessenbergFrequencyResponse: B must have {} rows (as A), got {}", n,
          B.rows());
  require(C.cols() == n, "HessenbergFrequencyResponse: C must have {} columns (as A), got {}", n,
          C.cols());
  require_finite(A, "A");
  require_finite(B, "B");
  require_finite(C, "C");
  iwork_.resize(n);
  dwork_.resize(std::max<Eigen::Index>(1, 2 * n));
  zwork_.resize(std::max<Eigen::Index>(1, n * (n + 2)));
  hinvb_.resize(n, m);
  g_.resize(p, m);
  if (n == 0 || m == 0 || p == 0) return;
  const Vector d = balancing_scales(A);
  H_ = d.cwiseInverse().asDiagonal() * A * d.asDiagonal();
  B_ = d.cwiseInverse().asDiagonal() * B;
  C_ = C * d.asDiagonal();

  // One-time reduction. The evaluation at freq = 0 that TB05AD does with it is discarded, and so
  // is its INFO: 1 (eigenvalues not converged) and 2 (A singular) concern only that evaluation.
  const fint fn = fint(n), fm = fint(m), fp = fint(p), ldh = std::max<fint>(1, fn);
  const fint ldwork = fint(std::max<Eigen::Index>(n - 1 + std::max({n, m, p}), 64 * n));
  Vector dwork(ldwork), evre(n), evim(n);
  const Complex zero(0.0, 0.0);
  double rcond = 0.0;
  fint info = 0;
  const fint lzwork = fint(zwork_.size());
  fortran::clear_argument_error();
  tb05ad_("N", "G", &fn, &fm, &fp, &zero, H_.data(), &ldh, B_.data(), &ldh, C_.data(), &fp, &rcond,
          g_.data(), &fp, evre.data(), evim.data(), hinvb_.data(), &ldh, iwork_.data(),
          dwork.data(), &ldwork, zwork_.data(), &lzwork, &info, 1, 1);
  fortran::check_argument_error("TB05AD", info);
}

ComplexMatrix HessenbergFrequencyResponse::operator()(Complex s) const {
  require(std::isfinite(s.real()) && std::isfinite(s.imag()),
          "HessenbergFrequencyResponse: s must be finite, got ({}, {})", s.real(), s.imag());
  const Eigen::Index n = H_.rows(), m = B_.cols(), p = C_.rows();
  if (n == 0 || m == 0 || p == 0) return ComplexMatrix::Zero(p, m);
  const fint fn = fint(n), fm = fint(m), fp = fint(p), ldh = fn;
  const fint ldwork = fint(dwork_.size()), lzwork = fint(zwork_.size());
  double rcond = 0.0;
  fint info = 0;
  // With INITA = 'H', TB05AD only reads A, B and C: the const_casts do not modify the object.
  fortran::clear_argument_error();
  tb05ad_("N", "H", &fn, &fm, &fp, &s, const_cast<double*>(H_.data()), &ldh,
          const_cast<double*>(B_.data()), &ldh, const_cast<double*>(C_.data()), &fp, &rcond,
          g_.data(), &fp, nullptr, nullptr, hinvb_.data(), &ldh, iwork_.data(), dwork_.data(),
          &ldwork, zwork_.data(), &lzwork, &info, 1, 1);
  fortran::check_argument_error("TB05AD", info);
  require<NumericalError>(info != 2 && g_.allFinite(),
                          "HessenbergFrequencyResponse: sI - A is singular to working precision "
                          "at s = ({}, {}); s is a pole of the model",
                          s.real(), s.imag());
  return g_;
}

}  // namespace quell
