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
// (twice), condition ≈ 1/ζ (2e4), so the solution is accurate to ~1e-12. Full-pivoting LU and one
// step of iterative refinement.
#include "modal_lyapunov.hpp"

#include <Eigen/LU>
#include <cmath>

#include "quell/base/error.hpp"

namespace quell::detail {
namespace {

using Index = Eigen::Index;
using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 4, 1>;

// One diagonal block in scaled coordinates: Ã = D⁻¹AᵢD and F̃ = D⁻¹Fᵢ, D = diag(1, scale).
struct ScaledBlock {
  Index start = 0;
  Index size = 1;
  double scale = 1.0;
  Small A;
  Matrix F;
};

ScaledBlock scaled_block(const Matrix& A, const Matrix& F, Index start, Index size) {
  ScaledBlock block{start, size, 1.0, A.block(start, start, size, size), F.middleRows(start, size)};
  if (size == 2 && A(start, start + 1) != 0.0 && A(start + 1, start) != 0.0) {
    block.scale = std::sqrt(std::abs(A(start + 1, start) / A(start, start + 1)));
    block.A(0, 1) *= block.scale;
    block.A(1, 0) /= block.scale;
    block.F.row(1) /= block.scale;
  }
  return block;
}

// The Kronecker matrix of X ↦ Aᵢ X + X Aⱼᵀ (discrete X ↦ Aᵢ X Aⱼᵀ − X) on vec(X), column-major.
Small kronecker_operator(const Small& Ai, const Small& Aj, bool discrete) {
  const Index p = Ai.rows(), q = Aj.rows();
  Small M = Small::Zero(p * q, p * q);
  for (Index l = 0; l < q; ++l)
    for (Index k = 0; k < q; ++k) {
      if (discrete)
        M.block(l * p, k * p, p, p) = Aj(l, k) * Ai;
      else
        M.block(l * p, k * p, p, p).diagonal().setConstant(Aj(l, k));
    }
  if (discrete)
    M -= Small::Identity(p * q, p * q);
  else
    for (Index l = 0; l < q; ++l) M.block(l * p, l * p, p, p) += Ai;
  return M;
}

// X̃ᵢⱼ of the scaled equation, p×q.
Small solve_pair(const ScaledBlock& bi, const ScaledBlock& bj, bool discrete) {
  const Small M = kronecker_operator(bi.A, bj.A, discrete);
  const Small Q = bi.F * bj.F.transpose();
  const SmallVector rhs = -Q.reshaped();
  const Eigen::FullPivLU<Small> lu(M);
  require<NumericalError>(lu.isInvertible(),
                          "modal Lyapunov equation: blocks at states {} and {} of A have "
                          "eigenvalues that make the equation singular",
                          bi.start + 1, bj.start + 1);
  SmallVector x = lu.solve(rhs);
  x += lu.solve(SmallVector(rhs - M * x));
  return x.reshaped(bi.size, bj.size);
}

}  // namespace

Matrix modal_lyapunov(const Matrix& A, const std::vector<Index>& blocks, const Matrix& F,
                      bool discrete) {
  std::vector<ScaledBlock> scaled;
  scaled.reserve(blocks.size());
  Index start = 0;
  for (const Index size : blocks) {
    scaled.push_back(scaled_block(A, F, start, size));
    start += size;
  }
  Matrix X(A.rows(), A.rows());
  for (std::size_t i = 0; i < scaled.size(); ++i)
    for (std::size_t j = i; j < scaled.size(); ++j) {
      const ScaledBlock& bi = scaled[i];
      const ScaledBlock& bj = scaled[j];
      Small Xij = solve_pair(bi, bj, discrete);
      if (i == j) Xij = (0.5 * (Xij + Xij.transpose())).eval();
      if (bi.size == 2) Xij.row(1) *= bi.scale;
      if (bj.size == 2) Xij.col(1) *= bj.scale;
      X.block(bi.start, bj.start, bi.size, bj.size) = Xij;
      X.block(bj.start, bi.start, bj.size, bi.size) = Xij.transpose();
    }
  return X;
}

}  // namespace quell::detail
