// Lyapunov (A X + X Aᵀ + F Fᵀ = 0) and Stein (A X Aᵀ − X + F Fᵀ = 0) equations of a block-diagonal
// A, after Bartels & Stewart ("Solution of the matrix equation AX + XB = C", Comm. ACM 15, 1972),
// whose back substitution on a quasi-triangular A reduces here to independent blocks: with A =
// blkdiag(Aᵢ), block (i, j) of X solves the Sylvester equation Aᵢ Xᵢⱼ + Xᵢⱼ Aⱼᵀ = −(F Fᵀ)ᵢⱼ
// (Stein: Aᵢ Xᵢⱼ Aⱼᵀ − Xᵢⱼ = −(F Fᵀ)ᵢⱼ), a Kronecker system of order ≤ 4 (Golub & Van Loan,
// Matrix Computations, 4th ed., §7.6.3). O(n²·k) for F n×k.
//
// Scaling. A modal block [0 1; −ω² −2ζω] is scaled by D = diag(1, ω) to [0 ω; −ω −2ζω] (in
// general D = diag(1, s), s = √|a₂₁/a₁₂|, equalizes the off-diagonal magnitudes); X̃ = D⁻¹XD⁻¹
// solves the equation with F̃ = D⁻¹F. Unscaled, the 4×4 system of a block with itself has
// condition ≈ ω/ζ (2e10 at ω = 1e6, ζ = 5e-5); scaled its eigenvalues are 2λ, 2λ̄ and −2ζω
// (twice), condition ≈ 1/ζ (2e4), so the solution is accurate to ~1e-12. LU with partial pivoting
// (fixed-size storage, no allocation per pair) and one step of iterative refinement.
#include "modal_lyapunov.hpp"

#include <Eigen/LU>
#include <cmath>

#include "quell/base/error.hpp"

namespace quell::detail {
namespace {

using Index = Eigen::Index;
using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>;

// Smallest pivot, relative to the largest, of a pair's Kronecker matrix below which the pair's
// equation counts as singular (λᵢ + λⱼ = 0, e.g. two rigid modes).
constexpr double kSingularPivot = 1e-14;

// One diagonal block in scaled coordinates: Ã = D⁻¹AᵢD, D = diag(1, scale).
struct ScaledBlock {
  Index start = 0;
  Index size = 1;
  double scale = 1.0;
  Small A;
};

ScaledBlock scaled_block(const Matrix& A, Index start, Index size, bool transpose) {
  ScaledBlock block{start, size, 1.0, A.block(start, start, size, size)};
  if (transpose) block.A.transposeInPlace();
  if (size == 2 && block.A(0, 1) != 0.0 && block.A(1, 0) != 0.0) {
    block.scale = std::sqrt(std::abs(block.A(1, 0) / block.A(0, 1)));
    block.A(0, 1) *= block.scale;
    block.A(1, 0) /= block.scale;
  }
  return block;
}

// The Kronecker matrix of X ↦ Aᵢ X + X Aⱼᵀ (discrete X ↦ Aᵢ X Aⱼᵀ − X) on vec(X), column-major,
// for p×p Aᵢ and q×q Aⱼ (fixed sizes: this runs for every pair of blocks).
template <int p, int q>
Eigen::Matrix<double, p * q, p * q> kronecker_operator(const Small& Ai, const Small& Aj,
                                                       bool discrete) {
  using Operator = Eigen::Matrix<double, p * q, p * q>;
  const Eigen::Matrix<double, p, p> ai = Ai;
  Operator M = Operator::Zero();
  for (int l = 0; l < q; ++l)
    for (int k = 0; k < q; ++k) {
      if (discrete)
        M.template block<p, p>(l * p, k * p) = Aj(l, k) * ai;
      else
        M.template block<p, p>(l * p, k * p).diagonal().setConstant(Aj(l, k));
    }
  if (discrete)
    M -= Operator::Identity();
  else
    for (int l = 0; l < q; ++l) M.template block<p, p>(l * p, l * p) += ai;
  return M;
}

// Whether the LU factors' pivots are all above kSingularPivot relative to the largest one (the
// cheap singularity test: a rigid mode paired with itself gives a zero pivot).
template <class Factors>
bool pivots_regular(const Factors& lu) {
  const auto pivots = lu.diagonal().cwiseAbs();
  return pivots.minCoeff() > kSingularPivot * pivots.maxCoeff();
}

// X̃ᵢⱼ (p×q) of the scaled equation with right-hand side Q̃ᵢⱼ.
template <int p, int q>
Eigen::Matrix<double, p, q> solve_pair(const ScaledBlock& bi, const ScaledBlock& bj,
                                       const Eigen::Matrix<double, p, q>& Q, bool discrete) {
  using Rhs = Eigen::Matrix<double, p * q, 1>;
  const auto M = kronecker_operator<p, q>(bi.A, bj.A, discrete);
  const Rhs rhs = -Q.reshaped();
  const Eigen::PartialPivLU<Eigen::Matrix<double, p * q, p * q>> lu(M);
  require<NumericalError>(pivots_regular(lu.matrixLU()),
                          "modal Lyapunov equation: blocks at states {} and {} of A have "
                          "eigenvalues that make the equation singular",
                          bi.start + 1, bj.start + 1);
  Rhs x = lu.solve(rhs);
  x += lu.solve(Rhs(rhs - M * x));
  return x.reshaped(p, q);
}

// Block (i, j) of X from the scaled rows F̃ᵢ, F̃ⱼ, back in the original coordinates, in fixed-size
// storage (this runs for every pair of blocks: n²/4 times for a modal model).
template <int p, int q, class Rows>
Eigen::Matrix<double, p, q> pair_block(const ScaledBlock& bi, const ScaledBlock& bj, const Rows& F,
                                       bool discrete, bool diagonal) {
  const Eigen::Matrix<double, p, q> Q =
      F.middleRows(bi.start, p).lazyProduct(F.middleRows(bj.start, q).transpose());
  Eigen::Matrix<double, p, q> X = solve_pair<p, q>(bi, bj, Q, discrete);
  if constexpr (p == q)
    if (diagonal) X = (0.5 * (X + X.transpose())).eval();
  if constexpr (p == 2) X.row(1) *= bi.scale;
  if constexpr (q == 2) X.col(1) *= bj.scale;
  return X;
}

template <int p, int q, class Rows>
void store_pair(const ScaledBlock& bi, const ScaledBlock& bj, const Rows& F, bool discrete,
                bool diagonal, Matrix& X) {
  const Eigen::Matrix<double, p, q> Xij = pair_block<p, q>(bi, bj, F, discrete, diagonal);
  X.block<p, q>(bi.start, bj.start) = Xij;
  X.block<q, p>(bj.start, bi.start) = Xij.transpose();
}

template <class Rows>
void store_pair(const ScaledBlock& bi, const ScaledBlock& bj, const Rows& F, bool discrete,
                bool diagonal, Matrix& X) {
  if (bi.size == 2 && bj.size == 2) return store_pair<2, 2>(bi, bj, F, discrete, diagonal, X);
  if (bi.size == 2) return store_pair<2, 1>(bi, bj, F, discrete, diagonal, X);
  if (bj.size == 2) return store_pair<1, 2>(bi, bj, F, discrete, diagonal, X);
  store_pair<1, 1>(bi, bj, F, discrete, diagonal, X);
}

}  // namespace

Matrix modal_lyapunov(const Matrix& A, const std::vector<Index>& blocks, const Matrix& F,
                      bool discrete, bool transpose) {
  std::vector<ScaledBlock> scaled;
  scaled.reserve(blocks.size());
  Index start = 0;
  for (const Index size : blocks) {
    scaled.push_back(scaled_block(A, start, size, transpose));
    start += size;
  }
  // F̃ = D⁻¹F, row-major: Q̃ᵢⱼ = F̃ᵢ F̃ⱼᵀ is formed per pair from contiguous rows (no n×n Q).
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> F_scaled = F;
  for (const ScaledBlock& b : scaled)
    if (b.size == 2) F_scaled.row(b.start + 1) /= b.scale;
  Matrix X(A.rows(), A.rows());
  for (std::size_t i = 0; i < scaled.size(); ++i)
    for (std::size_t j = i; j < scaled.size(); ++j)
      store_pair(scaled[i], scaled[j], F_scaled, discrete, i == j, X);
  return X;
}

}  // namespace quell::detail
