// The square-root balancing of Laub, Heath, Paige & Ward, "Computation of system balancing
// transformations and other applications of simultaneous diagonalization algorithms", IEEE TAC
// 32(2), 1987, and Tombs & Laub, "The reduction to balanced form via square-root methods", 1987:
// with Wc = Lc Lcᵀ, Wo = Lo Loᵀ and Loᵀ Lc = U Σ Vᵀ, T = Lc V Σ^{-1/2} and T⁻¹ = Σ^{-1/2} Uᵀ Loᵀ
// give T⁻¹ Wc T⁻ᵀ = Tᵀ Wo T = Σ; the first k columns alone balance and truncate (Tombs & Laub).
//
// The factors come from a Jacobi-scaled Cholesky (LAPACK; pivoted LDLᵀ if Ŵ is only semidefinite):
// W = S Ŵ S with S = diag(√Wᵢᵢ), so that
// Ŵ has a unit diagonal and the span of the Gramian diagonals (1e-15..1e0 on the thesis models:
// Wc of a mode's position is b²/(4ζω³)) does not decide the pivots; pivots below zero by rounding
// are set to 0. For lightly damped modal models Ŵ is close to the identity (off-diagonal entries
// O(ζ)), so the factorization is well conditioned.
#include "square_root.hpp"

#include <Eigen/Cholesky>
#include <limits>
#include <optional>
#include <utility>

#include "quell/linalg/cholesky.hpp"

namespace quell::detail {
namespace {

using Index = Eigen::Index;

struct GramianFactor {
  Matrix L;                 // W = L Lᵀ
  bool triangular = false;  // L lower triangular (Cholesky), or a permuted one (LDLᵀ)
};

// L with W = L Lᵀ, W symmetric positive semidefinite: the Cholesky factor of Ŵ (LAPACK) when it is
// numerically positive definite (the usual case), else the pivoted LDLᵀ.
GramianFactor gramian_factor(const Matrix& W) {
  const Vector s = W.diagonal().cwiseMax(0.0).cwiseSqrt();
  const Vector s_inv = (s.array() > 0.0).select(s.cwiseInverse(), 0.0);
  const Matrix W_hat = s_inv.asDiagonal() * W * s_inv.asDiagonal();
  if (const std::optional<Matrix> L = cholesky_lower(W_hat)) return {s.asDiagonal() * *L, true};
  const Eigen::LDLT<Matrix> ldlt(W_hat);
  const Vector d = ldlt.vectorD().cwiseMax(0.0).cwiseSqrt();
  const Matrix L = ldlt.matrixL();
  const Matrix factor = ldlt.transpositionsP().transpose() * Matrix(L * d.asDiagonal());
  return {s.asDiagonal() * factor, false};
}

}  // namespace

SquareRootFactors square_root_factors(const StateSpace& sys, GramMethod method, Index vectors) {
  return square_root_factors(gram(sys, GramianType::controllability, method),
                             gram(sys, GramianType::observability, method), vectors);
}

SquareRootFactors square_root_factors(Matrix Wc, Matrix Wo, Index vectors) {
  SquareRootFactors f;
  f.Wc = std::move(Wc);
  f.Wo = std::move(Wo);
  GramianFactor c = gramian_factor(f.Wc), o = gramian_factor(f.Wo);
  f.product = o.triangular ? lower_transpose_times(o.L, c.L) : Matrix(o.L.transpose() * c.L);
  f.Lc = std::move(c.L);
  f.Lo = std::move(o.L);
  f.svd = vectors == 0 || vectors == f.Wc.rows() ? svd(f.product, vectors > 0)
                                                 : svd_leading(f.product, vectors);
  return f;
}

Index numerical_rank(const Vector& hsv) { return numerical_rank(hsv, hsv.size()); }

Index numerical_rank(const Vector& hsv, Index n) {
  if (hsv.size() == 0) return 0;
  const double floor = double(n) * std::numeric_limits<double>::epsilon() * hsv(0);
  Index rank = 0;
  while (rank < hsv.size() && hsv(rank) > floor) ++rank;
  return rank;
}

BalancingProjection balancing_projection(const SquareRootFactors& f, const Matrix& B, Index k) {
  const Vector root_inv = f.svd.sigma.head(k).cwiseSqrt().cwiseInverse();
  BalancingProjection p{f.Lc * f.svd.V.leftCols(k) * root_inv.asDiagonal(),
                        root_inv.asDiagonal() * f.svd.U.leftCols(k).transpose() * f.Lo.transpose()};
  orient_balanced_states(p, B);
  return p;
}

void orient_balanced_states(BalancingProjection& p, const Matrix& B) {
  const Matrix Bb = p.Tinv * B;
  for (Index i = 0; i < Bb.rows(); ++i) {
    Index at = 0;
    Bb.row(i).cwiseAbs().maxCoeff(&at);
    if (Bb(i, at) < 0.0) {
      p.T.col(i) *= -1.0;
      p.Tinv.row(i) *= -1.0;
    }
  }
}

}  // namespace quell::detail
