// Continuous-time algebraic Riccati equation with cross term, on the balanced problem, by two
// methods, each followed by Newton refinement (Kleinman 1968) when its residual asks for it:
// - first Laub's Schur method (riccati_schur.cpp: "A Schur method for solving algebraic Riccati
//   equations", IEEE TAC 24(6), 1979) on the 2n×2n Hamiltonian, for speed: DGEES on 2n and a
//   blocked reordering are cheaper than QZ on the pencil of order 2n + m (on the modal benchmark
//   models 0.1 s against 0.36 s at 200 states, 3.6 s against 50 s at 800);
// - then, when the Schur method fails or its refined solution is not good (relative residual
//   above kSchurResidualTolerance, or not stabilizing), SLICOT SB02OD (van Dooren, "A generalized
//   eigenvalue approach for solving Riccati equations", SIAM J. Sci. Stat. Comput. 2(2), 1981):
//   the stable deflating subspace of the extended Hamiltonian pencil of order 2n + m, for
//   robustness: it never forms G = BR⁻¹Bᵀ, so it keeps its accuracy when R is ill-conditioned
//   and G's formation loses digits.
// The Schur method's first Newton step is solved in the Hamiltonian's Schur basis, where the
// closed loop is already quasi triangular (closed_loop_schur.hpp), and its closed-loop poles are
// the Hamiltonian's stable eigenvalues: two Schur forms of A − BK (SB03MD's and DGEEV's) are not
// computed again. The closed-loop poles of SB02OD's solution are the eigenvalues of A − BK with
// the final K (LAPACK DGEEV).
#include <optional>
#include <utility>

#include "closed_loop_schur.hpp"
#include "quell/linalg/eigenvalues.hpp"
#include "quell/linalg/lyap.hpp"
#include "quell/linalg/riccati.hpp"
#include "riccati_sb02od.hpp"
#include "riccati_schur.hpp"

namespace quell {
namespace {

using linalg_detail::RiccatiIterate;
using linalg_detail::RiccatiProblem;
using linalg_detail::RiccatiTime;

// The Schur solution is kept when, after refinement, its relative residual is at most 1e-10
// (ten correct digits in the equation): either method + Newton reaches ~1e-16 on the thesis
// models (bench/compare_octave_lqr.sh) and below 1e-12 on the random tests, so a residual above
// this means the Schur method lost accuracy (e.g. R with cond ~1e14: G = BR⁻¹Bᵀ loses digits).
constexpr double kSchurResidualTolerance = 1e-10;

// A Newton step (a Lyapunov solve: 0.8 to 1.2 s at 800 states, as much as a third of the Schur
// method) is taken only when the relative residual is above 1e-13, about 500 eps: the Schur
// solution of a well-conditioned problem has ~n·eps relative residual (3e-14 measured on the
// 800-state modal models), which a step can only bring to 1e-16, never to more correct digits
// in X than its conditioning allows; the lightly damped models start at 1e-7 and take the step.
constexpr double kNewtonResidualThreshold = 1e-13;

// K = R⁻¹(BᵀX + Sᵀ) and the residual AᵀX + XA − (XB + S)K + Q, relative to
// 2‖AᵀX‖_F + ‖(XB + S)K‖_F + ‖Q‖_F; computed independently of the Schur method and SB02OD.
RiccatiIterate evaluate_care(const RiccatiProblem& problem, Matrix X) {
  Matrix K = problem.R_cholesky.solve(problem.B.transpose() * X + problem.S.transpose());
  const Matrix AtX = problem.A.transpose() * X;
  const Matrix coupling = (X * problem.B + problem.S) * K;
  Matrix residual = linalg_detail::symmetric_part(AtX + AtX.transpose() - coupling + problem.Q);
  const double scale = 2.0 * AtX.norm() + coupling.norm() + problem.Q.norm();
  const double relative = scale == 0.0 ? 0.0 : residual.norm() / scale;
  return {std::move(X), std::move(K), std::move(residual), relative};
}

// The Newton correction Δ: (A − BK)ᵀΔ + Δ(A − BK) + residual = 0.
Matrix care_newton_correction(const RiccatiProblem& problem, const RiccatiIterate& iterate) {
  const Matrix closed_loop = problem.A - problem.B * iterate.K;
  return lyap(closed_loop.transpose(), iterate.residual_matrix).X;
}

// A refined solution with the eigenvalues of its closed loop A − BK.
struct CareCandidate {
  RiccatiIterate iterate;
  ComplexVector poles;
  bool stabilizing;
};

RiccatiIterate refined_iterate(const RiccatiProblem& problem, RiccatiIterate iterate) {
  return linalg_detail::newton_refined(
      std::move(iterate), [&](Matrix next) { return evaluate_care(problem, std::move(next)); },
      [&](const RiccatiIterate& current) { return care_newton_correction(problem, current); },
      kNewtonResidualThreshold);
}

CareCandidate with_poles(const RiccatiProblem& problem, RiccatiIterate iterate) {
  ComplexVector poles = eigenvalues(problem.A - problem.B * iterate.K, "care", "A - B K");
  const bool stabilizing = linalg_detail::stabilizing(RiccatiTime::continuous, poles);
  return {std::move(iterate), std::move(poles), stabilizing};
}

CareCandidate refined_candidate(const RiccatiProblem& problem, Matrix X) {
  return with_poles(problem, refined_iterate(problem, evaluate_care(problem, std::move(X))));
}

// The Schur solution refined: the first Newton step in the Schur basis (kept when it halves the
// residual, as newton_refined keeps a step), further steps by lyap. Its poles: the Hamiltonian's
// stable eigenvalues when the refined residual meets kSchurResidualTolerance (then K is the
// stabilizing gain to ten digits in the equation); else those of A − BK, for better_candidate.
CareCandidate schur_refined_candidate(const RiccatiProblem& problem,
                                      linalg_detail::LaubSchurSolution schur) {
  RiccatiIterate iterate = evaluate_care(problem, std::move(schur.X));
  if (iterate.residual > kNewtonResidualThreshold) {
    if (const auto delta = linalg_detail::newton_correction_in_schur_basis(
            schur.V, schur.T11, iterate.residual_matrix)) {
      RiccatiIterate next =
          evaluate_care(problem, linalg_detail::symmetric_part(iterate.X + *delta));
      if (next.residual < 0.5 * iterate.residual) iterate = std::move(next);
    }
  }
  iterate = refined_iterate(problem, std::move(iterate));
  if (iterate.residual > kSchurResidualTolerance) return with_poles(problem, std::move(iterate));
  ComplexVector poles = linalg_detail::quasi_triangular_eigenvalues(schur.T11);
  const bool stabilizing = linalg_detail::stabilizing(RiccatiTime::continuous, poles);
  return {std::move(iterate), std::move(poles), stabilizing};
}

// The Schur method's refined solution, or nothing when it (or the refinement) fails.
std::optional<CareCandidate> schur_candidate(const RiccatiProblem& problem) {
  try {
    return schur_refined_candidate(problem, linalg_detail::laub_schur_solution("care", problem));
  } catch (const NumericalError&) {
    return std::nullopt;
  }
}

// The stabilizing candidate with the smaller residual (the pencil's when neither stabilizes).
CareCandidate better_candidate(std::optional<CareCandidate> schur, CareCandidate pencil) {
  const bool keep_schur =
      schur && schur->stabilizing &&
      (!pencil.stabilizing || schur->iterate.residual < pencil.iterate.residual);
  return keep_schur ? std::move(*schur) : std::move(pencil);
}

RiccatiSolution care_solution(CareCandidate candidate) {
  linalg_detail::require_stabilizing("care", RiccatiTime::continuous, candidate.poles);
  return {std::move(candidate.iterate.X), std::move(candidate.iterate.K),
          std::move(candidate.poles), candidate.iterate.residual};
}

}  // namespace

RiccatiSolution care(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
                     const Matrix& S) {
  const RiccatiProblem problem = linalg_detail::validated_riccati_problem("care", A, B, Q, R, S);
  std::optional<CareCandidate> schur = schur_candidate(problem);
  if (schur && schur->stabilizing && schur->iterate.residual <= kSchurResidualTolerance)
    return care_solution(std::move(*schur));
  std::optional<CareCandidate> pencil;
  try {
    pencil = refined_candidate(
        problem, linalg_detail::solve_sb02od("care", RiccatiTime::continuous, problem));
  } catch (const NumericalError&) {
    if (!schur || !schur->stabilizing) throw;  // SB02OD's message names the reason
  }
  return care_solution(pencil ? better_candidate(std::move(schur), std::move(*pencil))
                              : std::move(*schur));
}

}  // namespace quell
