// Continuous-time algebraic Riccati equation with cross term, through SLICOT SB02OD (van Dooren,
// "A generalized eigenvalue approach for solving Riccati equations", SIAM J. Sci. Stat. Comput.
// 2(2), 1981): the stable deflating subspace of the extended Hamiltonian pencil of order 2n + m,
// on the balanced problem, then Newton refinement (Kleinman 1968).
#include <Eigen/Eigenvalues>

#include "quell/linalg/lyap.hpp"
#include "quell/linalg/riccati.hpp"
#include "riccati_sb02od.hpp"

namespace quell {
namespace {

using linalg_detail::RiccatiIterate;
using linalg_detail::RiccatiProblem;

// K = R⁻¹(BᵀX + Sᵀ) and the residual AᵀX + XA − (XB + S)K + Q, relative to
// 2‖AᵀX‖_F + ‖(XB + S)K‖_F + ‖Q‖_F; computed independently of SB02OD.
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

}  // namespace

RiccatiSolution care(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
                     const Matrix& S) {
  using linalg_detail::RiccatiTime;
  const RiccatiProblem problem = linalg_detail::validated_riccati_problem("care", A, B, Q, R, S);
  RiccatiIterate solution = linalg_detail::newton_refined(
      evaluate_care(problem, linalg_detail::solve_sb02od("care", RiccatiTime::continuous, problem)),
      [&](Matrix X) { return evaluate_care(problem, std::move(X)); },
      [&](const RiccatiIterate& iterate) { return care_newton_correction(problem, iterate); });
  ComplexVector poles =
      Eigen::EigenSolver<Matrix>(problem.A - problem.B * solution.K, false).eigenvalues();
  linalg_detail::require_stabilizing("care", RiccatiTime::continuous, poles);
  return {std::move(solution.X), std::move(solution.K), std::move(poles), solution.residual};
}

}  // namespace quell
