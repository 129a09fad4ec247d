// Frequency response of a modal (block-diagonal) model in residue form, O(n·p·m) per point:
//   G(s) = D + Σ_k (s·R1_k + R0_k) / q_k(s),
// one term per diagonal block A_k of A: for a 2×2 block [a b; c d],
// q_k(s) = det(sI − A_k) = s² − (a + d)s + (ad − bc) and C_k adj(sI − A_k) B_k = s·R1_k + R0_k;
// for a 1×1 block a, q_k(s) = s − a and R1_k = 0. Thesis eq. 3-33 gives the blocks
// [0 1; −ωᵢ² −2ζᵢωᵢ] (q = s² + 2ζω s + ω²).
#pragma once

#include <optional>
#include <vector>

#include "quell/lti/state_space.hpp"

namespace quell {

// One diagonal block of A: q(s) = s² − trace·s + determinant (size 2) or s − trace (size 1).
struct ModalTerm {
  Eigen::Index first_state;  // 0-based index of the block's first state
  Eigen::Index size;         // 1 or 2
  double trace;              // a + d (size 2), a (size 1)
  double determinant;        // ad − bc (size 2), unused (0) for size 1

  // q(s); at s = jω its real and imaginary parts without complex rounding. Inline: the modal
  // frequency response evaluates it for every block at every point.
  Complex denominator(Complex s) const {
    if (size == 1) return s - trace;
    if (s.real() == 0.0) {
      const double w = s.imag();
      return {determinant - w * w, -trace * w};
    }
    return s * (s - trace) + determinant;
  }
};

// Immutable after construction; every member is const and allocates only its result, so one
// object may be shared by threads.
class ModalFrequencyResponse {
 public:
  // sys with A block diagonal as quell::modal_blocks finds it (include/quell/analysis/gram.hpp);
  // continuous or discrete (then G is evaluated at z). Throws InvalidArgument when A is not
  // block diagonal. Memory: 2·(number of blocks)·p·m doubles for the residues.
  explicit ModalFrequencyResponse(const StateSpace& sys);

  // The response object when sys is modal, nothing otherwise (no exception).
  static std::optional<ModalFrequencyResponse> of(const StateSpace& sys);

  // G(s), p×m, D included. Throws NumericalError when s is a pole of a block to working
  // precision (|q_k(s)| ≤ ε·(|s|² + |trace|·|s| + |determinant|)), InvalidArgument when s is not
  // finite.
  ComplexMatrix operator()(Complex s) const;

  // G at every point of s: column j is G(s_j) stored column-major (p·m rows: entry (i, l) of G
  // at row i + p·l). Same exceptions as operator(), naming the point's 1-based index.
  ComplexMatrix evaluate(const ComplexVector& s) const;

  const std::vector<ModalTerm>& terms() const { return terms_; }
  // Column k is R1_k (resp. R0_k) of terms()[k], stored column-major (p·m rows).
  const Matrix& R1() const { return R1_; }
  const Matrix& R0() const { return R0_; }
  const Matrix& D() const { return D_; }

 private:
  ModalFrequencyResponse(const StateSpace& sys, const std::vector<Eigen::Index>& sizes);

  std::vector<ModalTerm> terms_;
  Matrix R1_, R0_;  // p·m × blocks
  Matrix D_;        // p×m
};

}  // namespace quell
