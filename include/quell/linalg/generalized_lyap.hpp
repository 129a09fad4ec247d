// Generalized (descriptor) Lyapunov equations A X Eᵀ + E X Aᵀ + Q = 0 and A X Aᵀ − E X Eᵀ + Q = 0
// (MATLAB lyap(A, Q, [], E) / dlyap(A, Q, [], E)) by SLICOT SG03AD (Penzl, "Numerical solution of
// generalized Lyapunov equations", Adv. Comput. Math. 8, 1998: Bartels–Stewart on the QZ form),
// and their Cholesky factors for Q = B Bᵀ (MATLAB lyapchol(A, B, E) / dlyapchol(A, B, E)) by
// SLICOT SG03BD (Penzl's extension of Hammarling's method, on the same QZ form).
#pragma once

#include "quell/linalg/lyap.hpp"
#include "quell/linalg/types.hpp"

namespace quell {

// Solves A X Eᵀ + E X Aᵀ + Q = 0 for X (A, E, Q n×n, Q symmetric; X symmetric). Needs the pencil
// A − λE to have no eigenvalue pair with λi + λj = 0 (E nonsingular, no infinite eigenvalue);
// residual ‖A X Eᵀ + E X Aᵀ + Q‖_F / (2‖A X Eᵀ‖_F + ‖Q‖_F). Throws NumericalError when the
// equation is singular or nearly so (SG03AD's report, or a residual above 1e-8), or the QZ
// algorithm fails; InvalidArgument on sizes,
// non-finite entries or a non-symmetric Q (naming A, E or Q).
LyapunovSolution glyap(const Matrix& A, const Matrix& E, const Matrix& Q);

// Solves A X Aᵀ − E X Eᵀ + Q = 0 (needs λi λj ≠ 1 for the pencil's eigenvalues); residual
// ‖A X Aᵀ − E X Eᵀ + Q‖_F / (‖A X Aᵀ‖_F + ‖E X Eᵀ‖_F + ‖Q‖_F). Throws as glyap.
LyapunovSolution dglyap(const Matrix& A, const Matrix& E, const Matrix& Q);

// Solves A X Eᵀ + E X Aᵀ + B Bᵀ = 0 with X = Rᵀ R, R n×n upper triangular, without forming B Bᵀ
// (A, E n×n, B n×m; the pencil A − λE c-stable: every eigenvalue finite with Re λ < 0). residual
// as glyap's, for X = Rᵀ R. Throws NumericalError when the pencil is not c-stable (naming its
// least stable eigenvalue), singular (E singular: an infinite eigenvalue), QZ fails or the
// residual exceeds 1e-8; InvalidArgument on sizes or non-finite entries (naming A, E or B).
LyapunovFactor glyapchol(const Matrix& A, const Matrix& E, const Matrix& B);

// Solves A X Aᵀ − E X Eᵀ + B Bᵀ = 0 with X = Rᵀ R (the pencil d-stable: |λ| < 1); throws as
// glyapchol.
LyapunovFactor dglyapchol(const Matrix& A, const Matrix& E, const Matrix& B);

}  // namespace quell
