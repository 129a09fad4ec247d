// Algebraic Riccati equations, continuous (CARE) and discrete (DARE), with cross term S, on the
// diagonally balanced problem followed by Newton refinement steps when the residual asks for
// them: CARE by Laub's Schur method (LAPACK DGEES and a blocked reordering of the Hamiltonian's
// Schur form) with the generalized Schur method (SLICOT SB02OD) as fallback, DARE by SB02OD.
// Conventions are MATLAB's icare / idare.
#pragma once

#include "quell/linalg/types.hpp"

namespace quell {

struct RiccatiSolution {
  Matrix X;                         // stabilizing symmetric solution, n×n
  Matrix K;                         // state-feedback gain, m×n (u = −K x)
  ComplexVector closed_loop_poles;  // eigenvalues of A − B K
  double residual;                  // ‖residual‖_F over the sum of the Frobenius norms of the
                                    // equation's terms, relative (see each function)
};

// Solves Aᵀ X + X A − (X B + S) R⁻¹ (Bᵀ X + Sᵀ) + Q = 0 with K = R⁻¹ (Bᵀ X + Sᵀ), the solution
// that makes A − B K Hurwitz. A n×n, B n×m, Q n×n symmetric, R m×m symmetric positive definite,
// S n×m (empty means zero). Throws InvalidArgument on sizes, non-finite entries, Q or R not
// symmetric (beyond rounding: max|M − Mᵀ| > 1e3·eps·max(1, max|M|)) or R not positive definite;
// NumericalError when no stabilizing solution exists (e.g. (A, B) not stabilizable or a
// Hamiltonian eigenvalue on the imaginary axis), naming the reason, or when the computed X is
// not finite, not symmetric, or leaves a closed-loop pole with Re ≥ 0.
// residual = ‖AᵀX + XA − (XB + S)K + Q‖_F / (2‖AᵀX‖_F + ‖(XB + S)K‖_F + ‖Q‖_F).
RiccatiSolution care(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
                     const Matrix& S = Matrix());

// Solves Aᵀ X A − X − (Aᵀ X B + S)(Bᵀ X B + R)⁻¹(Bᵀ X A + Sᵀ) + Q = 0 with
// K = (Bᵀ X B + R)⁻¹ (Bᵀ X A + Sᵀ), the solution that makes A − B K Schur-stable. Sizes and
// throws as care (a closed-loop pole with |λ| ≥ 1 is a NumericalError).
// residual = ‖AᵀXA − X − (AᵀXB + S)K + Q‖_F / (‖AᵀXA‖_F + ‖X‖_F + ‖(AᵀXB + S)K‖_F + ‖Q‖_F).
RiccatiSolution dare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
                     const Matrix& S = Matrix());

}  // namespace quell
