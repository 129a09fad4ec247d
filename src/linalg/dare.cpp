// Discrete-time algebraic Riccati equation with cross term, through SLICOT SB02OD (van Dooren,
// "A generalized eigenvalue approach for solving Riccati equations", SIAM J. Sci. Stat. Comput.
// 2(2), 1981): the stable deflating subspace of the extended symplectic pencil of order 2n + m,
// on the balanced problem, then Newton refinement (Hewer 1971).
#include <Eigen/Cholesky>

#include "quell/linalg/eigenvalues.hpp"
#include "quell/linalg/lyap.hpp"
#include "quell/linalg/riccati.hpp"
#include "riccati_sb02od.hpp"

namespace quell {
namespace {

using linalg_detail::RiccatiIterate;
using linalg_detail::RiccatiProblem;

// K = (BᵀXB + R)⁻¹(BᵀXA + Sᵀ) and the residual AᵀXA − X − (AᵀXB + S)K + Q, relative to
// ‖AᵀXA‖_F + ‖X‖_F + ‖(AᵀXB + S)K‖_F + ‖Q‖_F; computed independently of SB02OD.
RiccatiIterate evaluate_dare(const RiccatiProblem& problem, Matrix X) {
  const Matrix XB = X * problem.B;
  // BᵀXB + R is symmetric, positive definite when X ≥ 0.
  const Eigen::LDLT<Matrix> gram(
      linalg_detail::symmetric_part(problem.B.transpose() * XB + problem.R));
  require<NumericalError>(gram.info() == Eigen::Success && gram.isPositive(),
                          "dare: B^T X B + R is not positive definite for the computed X");
  Matrix K = gram.solve(XB.transpose() * problem.A + problem.S.transpose());
  const Matrix AtXA = problem.A.transpose() * X * problem.A;
  const Matrix coupling = (problem.A.transpose() * XB + problem.S) * K;
  Matrix residual = linalg_detail::symmetric_part(AtXA - X - coupling + problem.Q);
  const double scale = AtXA.norm() + X.norm() + coupling.norm() + problem.Q.norm();
  const double relative = scale == 0.0 ? 0.0 : residual.norm() / scale;
  return {std::move(X), std::move(K), std::move(residual), relative};
}

// The Newton correction Δ: (A − BK)ᵀΔ(A − BK) − Δ + residual = 0.
Matrix dare_newton_correction(const RiccatiProblem& problem, const RiccatiIterate& iterate) {
  const Matrix closed_loop = problem.A - problem.B * iterate.K;
  return dlyap(closed_loop.transpose(), iterate.residual_matrix).X;
}

}  // namespace

RiccatiSolution dare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R,
                     const Matrix& S) {
  using linalg_detail::RiccatiTime;
  const RiccatiProblem problem = linalg_detail::validated_riccati_problem("dare", A, B, Q, R, S);
  RiccatiIterate solution = linalg_detail::newton_refined(
      evaluate_dare(problem, linalg_detail::solve_sb02od("dare", RiccatiTime::discrete, problem)),
      [&](Matrix X) { return evaluate_dare(problem, std::move(X)); },
      [&](const RiccatiIterate& iterate) { return dare_newton_correction(problem, iterate); });
  ComplexVector poles = eigenvalues(problem.A - problem.B * solution.K, "dare", "A - B K");
  linalg_detail::require_stabilizing("dare", RiccatiTime::discrete, poles);
  return {std::move(solution.X), std::move(solution.K), std::move(poles), solution.residual};
}

}  // namespace quell
