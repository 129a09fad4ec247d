// Laub's Schur method for the continuous algebraic Riccati equation (A. J. Laub, "A Schur method
// for solving algebraic Riccati equations", IEEE TAC 24(6), 1979; the data as SLICOT SB02MD
// forms it): on the balanced problem, the real Schur form of the Hamiltonian
// H = [Ā −cG; −Q̄/c −Āᵀ] by LAPACK DGEES, its stable invariant subspace [U₁; U₂] by the blocked
// reordering of stable_invariant_subspace.cpp, X̃ = c·U₂U₁⁻¹; the closed loop Ā − GX̃ = U₁T₁₁U₁⁻¹
// is returned with it for care's Newton step (closed_loop_schur.hpp).
// Why not SB02MD itself: it reorders with DTRSEN, whose level-1 rotations cost as much as DGEES
// at 800 states (DGEES 2.2 s, DTRSEN 1.9 s; the blocked reordering 0.5 s). Why not the
// structure-preserving SLICOT MB03XD + MB03ZD (Benner, Mehrmann & Xu, Numer. Math. 78(3), 1998;
// J. Comput. Appl. Math. 86, 1997): with Debian's SLICOT 5.0 they took 6.6 s + 2.9 s at 800
// states (unblocked periodic QR), and their X had residual 1e-13 where this has 3e-14.
#include "riccati_schur.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "fortran.hpp"
#include "real_schur.hpp"
#include "stable_invariant_subspace.hpp"

namespace quell::linalg_detail {
namespace {

using fortran::fint;

// The blocks of the Hamiltonian for the balanced problem, with the cross term and R folded in
// (as SLICOT SB02MT documents): with R = LLᵀ, W_B = L⁻¹Bᵀ and W_S = L⁻¹Sᵀ, G = W_BᵀW_B = BR⁻¹Bᵀ,
// Ā = A − W_BᵀW_S = A − BR⁻¹Sᵀ, Q̄ = Q − W_SᵀW_S = Q − SR⁻¹Sᵀ.
struct HamiltonianData {
  Matrix A, G, Q;
};

HamiltonianData hamiltonian_data(const BalancedRiccatiProblem& scaled,
                                 const Eigen::LLT<Matrix>& R_cholesky) {
  const auto L = R_cholesky.matrixL();
  const Matrix W_B = L.solve(scaled.B.transpose());
  const Matrix W_S = L.solve(scaled.S.transpose());
  return {scaled.A - W_B.transpose() * W_S, W_B.transpose() * W_B,
          scaled.Q - W_S.transpose() * W_S};
}

// c: X = cY turns the equation into ĀᵀY + YĀ − Y(cG)Y + Q̄/c = 0; the power of two nearest to
// √(‖Q̄‖₁/‖G‖₁) gives cG and Q̄/c equal norms (the aim of SB02MD's SCAL = 'G'), exactly. 1 when
// G or Q̄ is zero.
double riccati_scaling(const Matrix& G, const Matrix& Q) {
  const double g = G.cwiseAbs().colwise().sum().maxCoeff();
  const double q = Q.cwiseAbs().colwise().sum().maxCoeff();
  if (!(g > 0.0 && q > 0.0)) return 1.0;
  return std::exp2(std::round(0.5 * std::log2(q / g)));
}

Matrix hamiltonian(const HamiltonianData& data, double c) {
  const Eigen::Index n = data.A.rows();
  Matrix H(2 * n, 2 * n);
  H.topLeftCorner(n, n) = data.A;
  H.topRightCorner(n, n) = -c * data.G;
  H.bottomLeftCorner(n, n) = -data.Q / c;
  H.bottomRightCorner(n, n) = -data.A.transpose();
  return H;
}

// Y = U₂U₁⁻¹ for the 2n×n basis U = [U₁; U₂], from U₁ᵀYᵀ = U₂ᵀ (LU with partial pivoting,
// DGETRF/DGETRS); throws NumericalError when U₁ is singular to working precision (1-norm RCOND
// below eps, SB02MD's test): no stabilizing solution, or one too ill-conditioned to compute.
Matrix subspace_solution(const char* routine, const Matrix& U) {
  const Eigen::Index n = U.cols();
  Matrix U1 = U.topRows(n);
  Matrix Y_transpose = U.bottomRows(n).transpose();
  const fint order = static_cast<fint>(n), ld = std::max<fint>(1, order);
  const auto size = static_cast<std::size_t>(ld);
  const double norm = U1.cwiseAbs().colwise().sum().maxCoeff();
  std::vector<fint> pivots(size), iwork(size);
  std::vector<double> work(4 * size);
  double rcond = 0.0;
  fint info = 0;
  fortran::clear_argument_error();
  dgetrf_(&order, &order, U1.data(), &ld, pivots.data(), &info);
  info = fortran::check_argument_error("DGETRF", info);
  if (info == 0) {
    const char one_norm = '1';
    fortran::clear_argument_error();
    dgecon_(&one_norm, &order, U1.data(), &ld, &norm, &rcond, work.data(), iwork.data(), &info, 1);
    info = fortran::check_argument_error("DGECON", info);
  }
  require<NumericalError>(rcond >= std::numeric_limits<double>::epsilon(),
                          "{}: the stable invariant subspace of the Hamiltonian has a singular "
                          "first block (reciprocal condition {:.3g}): no stabilizing solution, or "
                          "one too ill-conditioned to compute",
                          routine, rcond);
  const char transpose = 'T';
  fortran::clear_argument_error();
  dgetrs_(&transpose, &order, &order, U1.data(), &ld, pivots.data(), Y_transpose.data(), &ld, &info,
          1);
  fortran::check_argument_error("DGETRS", info);
  return Y_transpose.transpose();
}

}  // namespace

LaubSchurSolution laub_schur_solution(const char* routine, const RiccatiProblem& problem) {
  const Eigen::Index n = problem.A.rows();
  if (n == 0) return {Matrix(0, 0), Matrix(0, 0), Matrix(0, 0)};
  const BalancedRiccatiProblem scaled = balanced(problem);
  const HamiltonianData data = hamiltonian_data(scaled, problem.R_cholesky);
  const double c = riccati_scaling(data.G, data.Q);
  RealSchur schur = real_schur(routine, "Hamiltonian matrix", hamiltonian(data, c));
  OrderedStableSchur ordered =
      ordered_stable_schur(routine, std::move(schur.T), std::move(schur.Z));
  require<NumericalError>(ordered.U.cols() == n,
                          "{}: the Hamiltonian matrix has {} eigenvalues with negative real part, "
                          "{} expected: it has eigenvalues on (or numerically on) the imaginary "
                          "axis",
                          routine, ordered.U.cols(), n);
  Matrix X = unbalanced_solution(routine, scaled.d, c * subspace_solution(routine, ordered.U));
  // x = D x̃: A − BK = D (Ã − B̃K̃) D⁻¹ = (D U₁) T₁₁ (D U₁)⁻¹.
  Matrix V = scaled.d.asDiagonal() * ordered.U.topRows(n);
  return {std::move(X), std::move(V), std::move(ordered.T11)};
}

Matrix solve_laub_schur(const char* routine, const RiccatiProblem& problem) {
  return laub_schur_solution(routine, problem).X;
}

}  // namespace quell::linalg_detail
