// Residue form of the frequency response of a block-diagonal (modal) model: each block's
// (sI − A_k)⁻¹ written as adj(sI − A_k)/det(sI − A_k) (Cramer's rule for 2×2 blocks), so that
// G(s) = D + Σ_k (s·R1_k + R0_k)/q_k(s) costs one complex division per block and point, and
// many points are one real-by-complex matrix product (p·m × blocks) · (blocks × points).
#include "quell/analysis/modal_frequency_response.hpp"

#include <cmath>
#include <limits>

#include "quell/analysis/gram.hpp"
#include "quell/base/error.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// vec(x yᵀ) for a column x (p) and a row y (m): the p·m entries of the outer product, column-major.
Vector outer(const Vector& x, const Vector& y) {
  Matrix product = x * y.transpose();
  return product.reshaped();
}

void require_point(Complex s, Index point) {
  require(std::isfinite(s.real()) && std::isfinite(s.imag()),
          "modal frequency response: point {} must be finite, got {}{:+}i", point, s.real(),
          s.imag());
}

// |q| and 1/q from |q|² = q·q̄: a square root and two real divisions, where std::abs (hypot)
// and the complex division of the run-time library (scaled against overflow) took a quarter
// of a modal bode; those where |q|² leaves the normal range.
struct Reciprocal {
  double magnitude;
  Complex value;
};

Reciprocal reciprocal(Complex q) {
  const double squared = std::norm(q);
  if (std::isnormal(squared)) return {std::sqrt(squared), std::conj(q) / squared};
  return {std::abs(q), 1.0 / q};
}

[[noreturn]] void throw_at_pole(Complex s, Index j, const ModalTerm& term) {
  throw NumericalError(fmt::format(
      "modal frequency response: point {} ({}{:+}i) is a pole of the block at states {}..{} to "
      "working precision",
      j + 1, s.real(), s.imag(), term.first_state + 1, term.first_state + term.size));
}

}  // namespace

ModalFrequencyResponse::ModalFrequencyResponse(const StateSpace& sys)
    : ModalFrequencyResponse(sys, [&] {
        std::optional<std::vector<Index>> sizes = modal_blocks(sys.A());
        require(sizes.has_value(),
                "modal frequency response: A ({}x{}) is not block diagonal with 1x1 and 2x2 "
                "blocks",
                sys.nx(), sys.nx());
        return *sizes;
      }()) {}

std::optional<ModalFrequencyResponse> ModalFrequencyResponse::of(const StateSpace& sys) {
  std::optional<std::vector<Index>> sizes = modal_blocks(sys.A());
  if (!sizes) return std::nullopt;
  return ModalFrequencyResponse(sys, *sizes);
}

ModalFrequencyResponse::ModalFrequencyResponse(const StateSpace& sys,
                                               const std::vector<Index>& sizes)
    : R1_(Matrix::Zero(sys.ny() * sys.nu(), Index(sizes.size()))),
      R0_(Matrix::Zero(sys.ny() * sys.nu(), Index(sizes.size()))),
      D_(sys.D()) {
  const Matrix& A = sys.A();
  const Matrix& B = sys.B();
  const Matrix& C = sys.C();
  terms_.reserve(sizes.size());
  Index k = 0;
  for (std::size_t block = 0; block < sizes.size(); ++block) {
    const auto j = Index(block);
    if (sizes[block] == 1) {
      terms_.push_back({k, 1, A(k, k), 0.0});
      R0_.col(j) = outer(C.col(k), B.row(k).transpose());
    } else {
      const double a = A(k, k), b = A(k, k + 1), c = A(k + 1, k), d = A(k + 1, k + 1);
      terms_.push_back({k, 2, a + d, a * d - b * c});
      const Vector c0b0 = outer(C.col(k), B.row(k).transpose());
      const Vector c0b1 = outer(C.col(k), B.row(k + 1).transpose());
      const Vector c1b0 = outer(C.col(k + 1), B.row(k).transpose());
      const Vector c1b1 = outer(C.col(k + 1), B.row(k + 1).transpose());
      R1_.col(j) = c0b0 + c1b1;
      R0_.col(j) = -d * c0b0 + b * c0b1 + c * c1b0 - a * c1b1;
    }
    k += sizes[block];
  }
}

ComplexMatrix ModalFrequencyResponse::evaluate(const ComplexVector& s) const {
  const auto blocks = Index(terms_.size());
  // 1/q_k(s_j) = alpha_re + i·alpha_im and s_j/q_k(s_j) = beta_re + i·beta_im, blocks × points,
  // so that G is four real matrix products. At s = jω (a frequency response) the products with
  // s are real products with ω, the same numbers std::complex gives, without its calls.
  Matrix alpha_re(blocks, s.size()), alpha_im(blocks, s.size());
  Matrix beta_re(blocks, s.size()), beta_im(blocks, s.size());
  for (Index j = 0; j < s.size(); ++j) {
    require_point(s(j), j + 1);
    const double magnitude = std::abs(s(j));
    const bool imaginary = s(j).real() == 0.0;
    for (Index k = 0; k < blocks; ++k) {
      const ModalTerm& term = terms_[std::size_t(k)];
      const Complex q = term.denominator(s(j));
      const double scale = term.size == 1
                               ? magnitude + std::abs(term.trace)
                               : magnitude * magnitude + std::abs(term.trace) * magnitude +
                                     std::abs(term.determinant);
      const Reciprocal inverse = reciprocal(q);
      if (!(inverse.magnitude > kEpsilon * scale)) throw_at_pole(s(j), j, term);
      alpha_re(k, j) = inverse.value.real();
      alpha_im(k, j) = inverse.value.imag();
      if (term.size == 1) {
        beta_re(k, j) = beta_im(k, j) = 0.0;
      } else if (imaginary) {  // jω·(a + ib) = −ωb + iωa
        beta_re(k, j) = -s(j).imag() * inverse.value.imag();
        beta_im(k, j) = s(j).imag() * inverse.value.real();
      } else {
        const Complex ratio = s(j) * inverse.value;
        beta_re(k, j) = ratio.real();
        beta_im(k, j) = ratio.imag();
      }
    }
  }
  ComplexMatrix g(D_.size(), s.size());
  g.real() = R1_ * beta_re + R0_ * alpha_re;
  g.imag() = R1_ * beta_im + R0_ * alpha_im;
  g.real().colwise() += D_.reshaped();
  return g;
}

ComplexMatrix ModalFrequencyResponse::operator()(Complex s) const {
  const ComplexMatrix g = evaluate(ComplexVector::Constant(1, s));
  return g.reshaped(D_.rows(), D_.cols());
}

}  // namespace quell
