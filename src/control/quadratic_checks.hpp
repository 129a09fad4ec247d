// The checks LQR and the Kalman filter make before their Riccati solve, so that a failure is
// reported in the terms of the design problem instead of an eigenvalue of the Hamiltonian pencil:
// weights (definiteness), stabilizability of (A, B) and the absence of unobservable modes on the
// stability boundary, both by the Popov–Belevitch–Hautus rank test (Hautus, "Controllability
// and observability conditions of linear autonomous systems", Indag. Math. 31, 1969; Zhou,
// Doyle & Glover, Robust and Optimal Control, 1996, Thm. 3.2 and Cor. 13.8). Private to the
// control module.
#pragma once

#include <string>
#include <vector>

#include "quell/linalg/types.hpp"

namespace quell::control_detail {

enum class Time { continuous, discrete };

// The words of one design problem, so that the regulator and (by duality) the estimator report
// in their own terms.
struct ProblemWords {
  const char* routine;       // "lqr", "lqe"
  const char* Q;             // the state weight, e.g. "Q" or "G Qn G^T"
  const char* R;             // the control weight, e.g. "R" or "Rn"
  const char* N;             // the cross weight, e.g. "N" or "G Nn"
  const char* pair;          // "(A, B)" or "(A, C)"
  const char* stabilizable;  // "stabilizable" or "detectable"
  const char* signals;       // "the inputs" or "the outputs"
  const char* unobserved;    // what an unweighted boundary mode is, e.g. "unobservable in Q"
};

// Throws InvalidArgument unless Q is n×n, R m×m, N n×m or empty, all finite (naming them with
// `words`).
void require_weight_shapes(const ProblemWords& words, Eigen::Index n, Eigen::Index m,
                           const Matrix& Q, const Matrix& R, const Matrix& N);

// Throws InvalidArgument unless M (square, symmetric) has every eigenvalue > 0.
void require_positive_definite(const char* routine, const char* name, const Matrix& M);

// Throws InvalidArgument unless Q − N R⁻¹ Nᵀ (N empty = 0) is positive semidefinite, i.e. its
// smallest eigenvalue ≥ −kSemidefiniteTolerance·max|eigenvalue|.
void require_semidefinite_cost(const ProblemWords& words, const Matrix& Q, const Matrix& R,
                               const Matrix& N);

// PBH test at each eigenvalue λ of A on or outside the stability boundary: throws
// InvalidArgument "(A, B) is not stabilizable: the mode at ... is not stabilizable from the
// inputs (...)" naming λ, its frequency and the state where the PBH null vector is largest
// (`state_names`, n of them) when σ_min/σ_max of [A − λI, B] ≤ kRankTolerance, on the balanced A
// with each row divided by the size of its terms: the verdict does not depend on a diagonal
// scaling of the states (tests/control/test_pbh_scaling.cpp).
void require_stabilizable(const ProblemWords& words, Time time, const Matrix& A, const Matrix& B,
                          const std::vector<std::string>& state_names, double Ts);

// PBH test of (Q̃, Ã), Ã = A − B R⁻¹ Nᵀ, Q̃ = Q − N R⁻¹ Nᵀ, at each eigenvalue of Ã on the
// stability boundary (imaginary axis / unit circle, to kBoundaryTolerance): such a mode that Q̃
// does not see makes the Hamiltonian pencil singular on the boundary (no stabilizing solution).
void require_no_unweighted_boundary_mode(const ProblemWords& words, Time time, const Matrix& A,
                                         const Matrix& B, const Matrix& Q, const Matrix& R,
                                         const Matrix& N,
                                         const std::vector<std::string>& state_names, double Ts);

}  // namespace quell::control_detail
