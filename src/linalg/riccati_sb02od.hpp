// The part of care and dare they share: argument validation, the state balancing of the problem
// and the check of its solution, the call of SLICOT SB02OD (van Dooren, "A generalized
// eigenvalue approach for solving Riccati equations", SIAM J. Sci. Stat. Comput. 2(2), 1981:
// deflating subspace of the extended Hamiltonian / symplectic pencil, ordered generalized Schur
// form), Newton refinement and the stability check. Private to the linalg module.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "fortran.hpp"
#include "matrix_checks.hpp"
#include "quell/linalg/balance.hpp"
#include "quell/linalg/riccati.hpp"

namespace quell::linalg_detail {

enum class RiccatiTime { continuous, discrete };

// SB02OD returns X = U₂₁U₁₁⁻¹, symmetric only to about cond(U₁₁)·eps; an asymmetry above 1e-6
// relative means fewer than six correct digits, which we report instead of returning.
inline constexpr double kSolutionSymmetryTolerance = 1e-6;

// The data of a Riccati equation after validation: Q and R exactly symmetric, S n×m (zero when
// given empty), R's Cholesky factor.
struct RiccatiProblem {
  Matrix A, B, Q, R, S;
  Eigen::LLT<Matrix> R_cholesky;
};

inline RiccatiProblem validated_riccati_problem(const char* routine, const Matrix& A,
                                                const Matrix& B, const Matrix& Q, const Matrix& R,
                                                const Matrix& S) {
  require_square(routine, "A", A);
  const Eigen::Index n = A.rows();
  require(B.rows() == n, "{}: B must have {} rows (as A), got {}x{}", routine, n, B.rows(),
          B.cols());
  const Eigen::Index m = B.cols();
  require_shape(routine, "Q", Q, n, n);
  require_shape(routine, "R", R, m, m);
  require(S.size() == 0 || (S.rows() == n && S.cols() == m),
          "{}: S must be {}x{} or empty, got {}x{}", routine, n, m, S.rows(), S.cols());
  require_finite(routine, "A", A);
  require_finite(routine, "B", B);
  require_finite(routine, "Q", Q);
  require_finite(routine, "R", R);
  require_finite(routine, "S", S);
  require_symmetric(routine, "Q", Q);
  require_symmetric(routine, "R", R);
  RiccatiProblem problem{
      A, B, symmetric_part(Q), symmetric_part(R), S.size() == 0 ? Matrix(Matrix::Zero(n, m)) : S,
      {}};
  problem.R_cholesky.compute(problem.R);
  require(problem.R_cholesky.info() == Eigen::Success,
          "{}: R must be symmetric positive definite, its Cholesky factorization fails "
          "(min eigenvalue {:.3g})",
          routine,
          m == 0 ? 0.0 : Eigen::SelfAdjointEigenSolver<Matrix>(problem.R).eigenvalues().minCoeff());
  return problem;
}

inline const char* sb02od_failure(fortran::fint info, RiccatiTime time) {
  const bool continuous = time == RiccatiTime::continuous;
  switch (info) {
    case 1:
      return "the extended matrix pencil is singular (check R and the scaling of the data)";
    case 2:
      return "the QZ algorithm failed to converge on the extended matrix pencil";
    case 3:
    case 4:
    case 5:
      return continuous
                 ? "the Hamiltonian pencil has eigenvalues on (or numerically on) the imaginary "
                   "axis: (A, B) is not stabilizable or (Q, A) has an unobservable mode on the "
                   "imaginary axis, so no stabilizing solution exists"
                 : "the symplectic pencil has eigenvalues on (or numerically on) the unit "
                   "circle: (A, B) is not stabilizable or (Q, A) has an unobservable mode on the "
                   "unit circle, so no stabilizing solution exists";
    case 6:
      return "the stable deflating subspace has a singular first block (X would be infinite): "
             "no stabilizing solution exists, (A, B) is probably not stabilizable";
    default:
      return "SB02OD failed";
  }
}

// One call of SB02OD (JOBB = 'B', FACT = 'N', UPLO = 'U', JOBL = 'N', SORT = 'S') on the data
// A, B, Q, R, L (= S); returns X. Q, R and L are modified internally and restored on exit.
inline Matrix call_sb02od(const char* routine, RiccatiTime time, const Matrix& A, const Matrix& B,
                          Matrix& Q, Matrix& R, Matrix& L) {
  using fortran::fint;
  const fint n = static_cast<fint>(A.rows()), m = static_cast<fint>(B.cols());
  const fint p = 0, ldn = std::max<fint>(1, n), ldm = std::max<fint>(1, m);
  const fint lds = std::max<fint>(1, 2 * n + m), ldu = std::max<fint>(1, 2 * n);
  // Documented minimum max(7(2N+1)+16, 16N, 2N+M, 3M), plus room for blocked QZ and QR.
  const fint ldwork = std::max({7 * (2 * n + 1) + 16, 16 * n, 2 * n + m, 3 * m}) + 32 * lds;
  const auto size = [](fint count) { return static_cast<std::size_t>(count); };
  Matrix X(ldn, ldn);
  std::vector<double> alfar(size(ldu)), alfai(size(ldu)), beta(size(ldu));
  std::vector<double> S(size(lds) * size(lds)), T(size(lds) * size(lds)), U(size(ldu) * size(ldu));
  std::vector<double> dwork(size(ldwork));
  std::vector<fint> iwork(size(std::max({fint{1}, m, 2 * n})));
  std::vector<fortran::flogical> bwork(size(ldu));
  double rcond = 0.0;
  const double tol = 0.0;  // SB02OD's default, machine precision
  fint info = 0;
  const char dico = time == RiccatiTime::continuous ? 'C' : 'D';
  const char jobb = 'B', fact = 'N', uplo = 'U', jobl = 'N', sort = 'S';
  fortran::clear_argument_error();
  sb02od_(&dico, &jobb, &fact, &uplo, &jobl, &sort, &n, &m, &p, A.data(), &ldn, B.data(), &ldn,
          Q.data(), &ldn, R.data(), &ldm, L.data(), &ldn, &rcond, X.data(), &ldn, alfar.data(),
          alfai.data(), beta.data(), S.data(), &lds, T.data(), &lds, U.data(), &ldu, &tol,
          iwork.data(), dwork.data(), &ldwork, bwork.data(), &info, 1, 1, 1, 1, 1, 1);
  info = fortran::check_argument_error("SB02OD", info);
  require<NumericalError>(info == 0, "{}: {} (SB02OD info {})", routine, sb02od_failure(info, time),
                          info);
  X.conservativeResize(n, n);
  return X;
}

// The problem in scaled state coordinates x = D x̃, D = diag(d) with d from A
// (balancing_scales): Ã = D⁻¹AD, B̃ = D⁻¹B, Q̃ = DQD, S̃ = DS (R unchanged); its solution is
// X̃ = DXD. Without it SB02OD fails (info 4) on the thesis cantilever: the modal blocks
// [0 1; −ω² −2ζω] with ω up to 5e4 have eigenvector condition ~ω, balanced they have ~1.
struct BalancedRiccatiProblem {
  Vector d;
  Matrix A, B, Q, S;
};

inline BalancedRiccatiProblem balanced(const RiccatiProblem& problem) {
  Vector d = balancing_scales(problem.A);
  const auto D = d.asDiagonal();
  const auto D_inverse = d.cwiseInverse().asDiagonal();
  Matrix A = D_inverse * problem.A * D;
  Matrix B = D_inverse * problem.B;
  Matrix Q = D * problem.Q * D;
  Matrix S = D * problem.S;
  return {std::move(d), std::move(A), std::move(B), std::move(Q), std::move(S)};
}

// X = D⁻¹X̃D⁻¹ from the solution X̃ of the balanced problem, made exactly symmetric; throws
// NumericalError if X̃ is not finite or not symmetric to kSolutionSymmetryTolerance.
inline Matrix unbalanced_solution(const char* routine, const Vector& d, const Matrix& X_balanced) {
  const auto D_inverse = d.cwiseInverse().asDiagonal();
  const Matrix X = D_inverse * X_balanced * D_inverse;
  require<NumericalError>(X.allFinite(), "{}: the solution X has non-finite entries", routine);
  const double asymmetry = X.size() == 0 ? 0.0 : (X - X.transpose()).cwiseAbs().maxCoeff();
  const double magnitude = X.size() == 0 ? 0.0 : X.cwiseAbs().maxCoeff();
  require<NumericalError>(asymmetry <= kSolutionSymmetryTolerance * magnitude,
                          "{}: the computed X is not symmetric (max|X - X^T| = {:.3g}, max|X| = "
                          "{:.3g}): the equation is too ill-conditioned",
                          routine, asymmetry, magnitude);
  return symmetric_part(X);
}

// Solves the Riccati equation of `problem` by SB02OD on the balanced problem and returns the
// symmetric part of X; throws NumericalError on failure.
inline Matrix solve_sb02od(const char* routine, RiccatiTime time, const RiccatiProblem& problem) {
  BalancedRiccatiProblem scaled = balanced(problem);
  Matrix R = problem.R;
  return unbalanced_solution(routine, scaled.d,
                             call_sb02od(routine, time, scaled.A, scaled.B, scaled.Q, R, scaled.S));
}

// A candidate solution X with its gain K, the residual matrix of the equation at X and its norm
// relative to the size of the equation's terms.
struct RiccatiIterate {
  Matrix X, K, residual_matrix;
  double residual;
};

// Iterative refinement by Newton's method (Kleinman, IEEE TAC 13(1), 1968, continuous; Hewer,
// IEEE TAC 16(4), 1971, discrete; as a refinement step, Benner & Byers, IEEE TAC 43(1), 1998):
// X ← X + Δ with Δ from the Lyapunov equation of the closed loop, `correction(iterate)`, and
// `evaluate(X)` giving the new iterate, while the relative residual is above `residual_goal`
// (no step at all when the first iterate meets it). The balanced generalized Schur solution of
// a lightly damped modal model (ω up to 5e4) has relative residual ~1e-6; one step brings it to
// ~1e-14. Stops when a step does not halve the residual, keeping the best iterate.
inline constexpr double kNewtonResidualGoal = 1e-14;  // a few rounding errors relative to the terms
template <class Evaluate, class Correction>
RiccatiIterate newton_refined(RiccatiIterate iterate, Evaluate evaluate, Correction correction,
                              double residual_goal = kNewtonResidualGoal) {
  constexpr int kMaxNewtonSteps = 3;
  for (int step = 0; step < kMaxNewtonSteps && iterate.residual > residual_goal; ++step) {
    Matrix X;
    try {
      X = iterate.X + correction(iterate);
    } catch (const NumericalError&) {
      break;  // the closed loop is not stable enough for a Lyapunov step: keep the Schur solution
    }
    RiccatiIterate next = evaluate(symmetric_part(X));
    if (!(next.residual < 0.5 * iterate.residual)) break;
    iterate = std::move(next);
  }
  return iterate;
}

inline bool is_stable(RiccatiTime time, const Complex& pole) {
  return time == RiccatiTime::continuous ? pole.real() < 0.0 : std::abs(pole) < 1.0;
}

// Whether every closed-loop pole is stable (Re < 0, or |.| < 1).
inline bool stabilizing(RiccatiTime time, const ComplexVector& poles) {
  return std::all_of(poles.begin(), poles.end(),
                     [time](const Complex& pole) { return is_stable(time, pole); });
}

// Throws NumericalError unless every closed-loop pole is stable, naming the first unstable one.
inline void require_stabilizing(const char* routine, RiccatiTime time, const ComplexVector& poles) {
  const bool continuous = time == RiccatiTime::continuous;
  for (const Complex& pole : poles) {
    require<NumericalError>(is_stable(time, pole),
                            "{}: the computed solution does not stabilize: closed-loop pole "
                            "{:.6g}{:+.6g}i has {} {:.3g}; is (A, B) stabilizable, and (Q, A) "
                            "free of unobservable modes on the {}?",
                            routine, pole.real(), pole.imag(), continuous ? "real part" : "modulus",
                            continuous ? pole.real() : std::abs(pole),
                            continuous ? "imaginary axis" : "unit circle");
  }
}

}  // namespace quell::linalg_detail
