// The level set {ω ≥ 0 : γ is a singular value of G(jω)} of a continuous transfer matrix, as the
// imaginary-axis eigenvalues of a Hamiltonian matrix (Boyd, Balakrishnan & Kabamba, "A bisection
// method for computing the H∞ norm of a transfer matrix and related problems", Math. Control
// Signals Systems 2, 1989, Theorem 1), computed by SLICOT MB03XD.
#pragma once

#include <vector>

#include "quell/linalg/types.hpp"

namespace quell {

// G(s) = C (sI − A)⁻¹ B + D: A n×n, B n×m, C p×n, D p×m, finite; γ > σ_max(D). Returns the
// frequencies ω ≥ 0, ascending, at which γ is a singular value of G(jω): the ω with jω an
// eigenvalue of
//   H(γ) = [A − B R⁻¹ Dᵀ C,   −γ B R⁻¹ Bᵀ       ]     R = DᵀD − γ²I,
//          [γ Cᵀ S⁻¹ C,       −(A − B R⁻¹ Dᵀ C)ᵀ],   S = DDᵀ − γ²I,
// after diagonal balancing of A (quell::balancing_scales; G is unchanged). The eigenvalues are
// those of MB03XD (symplectic balancing, BALANC = 'B'), which keeps them in exact (λ, −λ) pairs;
// λ counts as imaginary when |Re λ| ≤ 1e-8·|λ| (see kImaginaryAxisTol in the source), which
// reports a spurious ω near a lightly damped pole only for damping ratios below 1e-8. When the
// periodic QR of MB03XD does not converge, the eigenvalues of H(γ) are computed by LAPACK DGEEV
// instead, with the same test. Throws InvalidArgument on sizes, non-finite entries or
// γ ≤ σ_max(D); NumericalError when neither eigenvalue solver converges.
std::vector<double> level_set_frequencies(const Matrix& A, const Matrix& B, const Matrix& C,
                                          const Matrix& D, double gamma);

}  // namespace quell
