// The μ upper bound certified by D and G scalings: the largest generalized eigenvalue of
// (Mᴴ D_c² M + j(G M − Mᴴ Gᴴ), D_r²) (Fan, Tits & Doyle, IEEE TAC 36, 1991, Theorem 4.1; Young,
// Newlin & Doyle, Int. J. Robust Nonlinear Control 5, 1995, §3).
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"
#include "robust/mu_bounds.hpp"

namespace quell {
namespace robust_detail {

std::vector<BlockOffset> block_offsets(const BlockStructure& blocks) {
  std::vector<BlockOffset> offsets;
  BlockOffset next;
  for (const UncertaintyBlock& block : blocks) {
    offsets.push_back(next);
    next.r += block.rows;
    next.c += block.cols;
  }
  return offsets;
}

AssembledScalings assemble_scalings(const BlockStructure& blocks,
                                    const std::vector<ComplexMatrix>& X,
                                    const std::vector<ComplexMatrix>& G) {
  const Eigen::Index nr = perturbation_rows(blocks), nc = perturbation_cols(blocks);
  AssembledScalings s{.Xc = ComplexMatrix::Zero(nc, nc),
                      .Xr = ComplexMatrix::Zero(nr, nr),
                      .G = ComplexMatrix::Zero(nr, nc)};
  const std::vector<BlockOffset> offsets = block_offsets(blocks);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const UncertaintyBlock& block = blocks[i];
    const BlockOffset& at = offsets[i];
    if (block.kind == BlockKind::full_complex) {
      s.Xc.diagonal().segment(at.c, block.cols).setConstant(X[i](0, 0));
      s.Xr.diagonal().segment(at.r, block.rows).setConstant(X[i](0, 0));
    } else {
      s.Xc.block(at.c, at.c, block.cols, block.cols) = X[i];
      s.Xr.block(at.r, at.r, block.rows, block.rows) = X[i];
      if (block.kind == BlockKind::repeated_real)
        s.G.block(at.r, at.c, block.rows, block.cols) = G[i];
    }
  }
  return s;
}

ScaledPencil scaled_pencil(const ComplexMatrix& M, const AssembledScalings& s) {
  const Complex j(0.0, 1.0);
  const ComplexMatrix GM = s.G * M;
  ComplexMatrix A = M.adjoint() * s.Xc * M + j * (GM - GM.adjoint());
  A = (0.5 * (A + A.adjoint())).eval();
  const Eigen::LLT<ComplexMatrix> chol(s.Xr);
  require(chol.info() == Eigen::Success, "mu_scaled_bound: D_r² is not positive definite");
  // λ of (A, X_r) = λ of L⁻¹ A L⁻ᴴ, eigenvectors V = L⁻ᴴ U.
  const ComplexMatrix LinvA = chol.matrixL().solve(A);
  const ComplexMatrix B = chol.matrixL().solve(LinvA.adjoint()).adjoint();
  const Eigen::SelfAdjointEigenSolver<ComplexMatrix> eig(0.5 * (B + B.adjoint()));
  require<NumericalError>(eig.info() == Eigen::Success,
                          "mu_scaled_bound: the Hermitian eigenvalue problem did not converge");
  return {.lambda = eig.eigenvalues(), .V = chol.matrixU().solve(eig.eigenvectors())};
}

}  // namespace robust_detail

double mu_scaled_bound(const ComplexMatrix& M, const BlockStructure& blocks,
                       const std::vector<ComplexMatrix>& D, const std::vector<ComplexMatrix>& G) {
  check_block_structure(blocks, M.rows(), M.cols(), "mu_scaled_bound: M");
  require(D.size() == blocks.size() && G.size() == blocks.size(),
          "mu_scaled_bound: {} D and {} G scalings for {} blocks (expected one each per block)",
          D.size(), G.size(), blocks.size());
  std::vector<ComplexMatrix> X;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const Eigen::Index n = blocks[i].kind == BlockKind::full_complex ? 1 : blocks[i].rows;
    require(D[i].rows() == n && D[i].cols() == n && G[i].rows() == n && G[i].cols() == n,
            "mu_scaled_bound: block {} needs {}x{} D and G, got D {}x{} and G {}x{}", i + 1, n, n,
            D[i].rows(), D[i].cols(), G[i].rows(), G[i].cols());
    require(blocks[i].kind == BlockKind::repeated_real || G[i].isZero(0.0),
            "mu_scaled_bound: block {} is complex, its G must be zero", i + 1);
    X.push_back(D[i] * D[i].adjoint());
  }
  const robust_detail::ScaledPencil pencil =
      robust_detail::scaled_pencil(M, robust_detail::assemble_scalings(blocks, X, G));
  return std::sqrt(std::max(pencil.lambda(pencil.lambda.size() - 1), 0.0));
}

}  // namespace quell
