// The continuous algebraic Riccati equation by Laub's Schur method (A. J. Laub, "A Schur method
// for solving algebraic Riccati equations", IEEE TAC 24(6), 1979), through SLICOT SB02MD: the
// stable invariant subspace of the 2n×2n Hamiltonian [Ā −G; −Q̄ −Āᵀ], ordered real Schur form by
// DGEES, X = U₂₁U₁₁⁻¹. R and the cross term S are folded into the data as SLICOT SB02MT
// documents: G = BR⁻¹Bᵀ, Ā = A − BR⁻¹Sᵀ, Q̄ = Q − SR⁻¹Sᵀ. Private to the linalg module.
#pragma once

#include <algorithm>
#include <vector>

#include "fortran.hpp"
#include "riccati_sb02od.hpp"

namespace quell::linalg_detail {

// The data of SB02MD for the (balanced) problem: with R = LLᵀ, W_B = L⁻¹Bᵀ and W_S = L⁻¹Sᵀ,
// G = W_BᵀW_B, Ā = A − W_BᵀW_S, Q̄ = Q − W_SᵀW_S.
struct HamiltonianData {
  Matrix A, G, Q;
};

inline HamiltonianData hamiltonian_data(const BalancedRiccatiProblem& scaled,
                                        const Eigen::LLT<Matrix>& R_cholesky) {
  const auto L = R_cholesky.matrixL();
  const Matrix W_B = L.solve(scaled.B.transpose());
  const Matrix W_S = L.solve(scaled.S.transpose());
  return {scaled.A - W_B.transpose() * W_S, W_B.transpose() * W_B,
          scaled.Q - W_S.transpose() * W_S};
}

// One call of SB02MD (DICO = 'C', UPLO = 'U', SCAL = 'G': Q̄ and G scaled to equal 1-norms,
// SORT = 'S'); returns X. SB02MD symmetrizes X itself, so the asymmetry of U₂₁U₁₁⁻¹ cannot be
// checked; its test RCOND(U₁₁) < eps (INFO 5) stands in. Throws NumericalError naming the INFO
// on any failure (care then falls back on SB02OD, whose messages explain the failure).
inline Matrix call_sb02md(const char* routine, HamiltonianData data) {
  using fortran::fint;
  const fint n = static_cast<fint>(data.A.rows()), ldn = std::max<fint>(1, n);
  const fint ld2n = std::max<fint>(1, 2 * n);
  // Documented minimum max(2, 6N), plus room for DGEES's blocked Hessenberg reduction and
  // accumulation of the Schur vectors (block size 64 on the 2N×2N matrix).
  const fint ldwork = std::max<fint>(2, 6 * n) + 64 * ld2n;
  const auto size = [](fint count) { return static_cast<std::size_t>(count); };
  std::vector<double> wr(size(ld2n)), wi(size(ld2n)), dwork(size(ldwork));
  std::vector<double> S(size(ld2n) * size(ld2n)), U(size(ld2n) * size(ld2n));
  std::vector<fint> iwork(size(ld2n));
  std::vector<fortran::flogical> bwork(size(ld2n));
  double rcond = 0.0;
  fint info = 0;
  const char dico = 'C', hinv = 'D', uplo = 'U', scal = 'G', sort = 'S';
  fortran::clear_argument_error();
  sb02md_(&dico, &hinv, &uplo, &scal, &sort, &n, data.A.data(), &ldn, data.G.data(), &ldn,
          data.Q.data(), &ldn, &rcond, wr.data(), wi.data(), S.data(), &ld2n, U.data(), &ld2n,
          iwork.data(), dwork.data(), &ldwork, bwork.data(), &info, 1, 1, 1, 1, 1);
  info = fortran::check_argument_error("SB02MD", info);
  require<NumericalError>(info == 0, "{}: the Schur method failed (SB02MD info {})", routine, info);
  return std::move(data.Q);
}

// Solves the continuous Riccati equation of `problem` by SB02MD on the balanced problem (see
// balanced) and returns X, exactly symmetric; throws NumericalError on failure.
inline Matrix solve_sb02md(const char* routine, const RiccatiProblem& problem) {
  const BalancedRiccatiProblem scaled = balanced(problem);
  return unbalanced_solution(routine, scaled.d,
                             call_sb02md(routine, hamiltonian_data(scaled, problem.R_cholesky)));
}

}  // namespace quell::linalg_detail
