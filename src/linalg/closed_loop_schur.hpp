// The closed loop of care's Schur solution in the basis of the Hamiltonian's stable invariant
// subspace (Laub, IEEE TAC 24(6), 1979: A − GX = U₁T₁₁U₁⁻¹), and the Newton correction of
// Kleinman (IEEE TAC 13(1), 1968) solved in that basis: the quasi-triangular Lyapunov equation
// by LAPACK DTRSYL (Bartels & Stewart, Comm. ACM 15(9), 1972) instead of a new Schur form of
// A − BK. Private to the linalg module.
#pragma once

#include <optional>

#include "quell/linalg/types.hpp"

namespace quell::linalg_detail {

// The eigenvalues of a quasi upper triangular T (n×n, standardized 2×2 blocks [a b; c a] with
// bc < 0, as DGEES and DTRSEN leave them), in the order of its diagonal blocks.
ComplexVector quasi_triangular_eigenvalues(const Matrix& T);

// Δ with FᵀΔ + ΔF + residual = 0 for F = V T11 V⁻¹ (V, T11 and residual n×n; T11 quasi upper
// triangular with eigenvalues in the open left half-plane): Δ = V⁻ᵀYV⁻¹, T11ᵀY + YT11 =
// −VᵀresidualV. nullopt when V is too ill-conditioned for that change of basis (1-norm
// reciprocal condition below kMinBasisRcond) or DTRSYL perturbed T11 (eigenvalues too close to
// the imaginary axis): the caller then solves with lyap.
std::optional<Matrix> newton_correction_in_schur_basis(const Matrix& V, const Matrix& T11,
                                                       const Matrix& residual);

}  // namespace quell::linalg_detail
