// A⁻¹F block by block for a block-diagonal A (the inverse of a block-diagonal matrix is the
// block-diagonal matrix of the blocks' inverses; Golub & Van Loan, Matrix Computations, 4th ed.,
// §1.3.6), else by LU with partial pivoting (Eigen::PartialPivLU, LAPACK DGETRF's algorithm) of
// the balanced Ã = D⁻¹AD (Golub & Van Loan §3.5.2 on row and column scaling): a controller's
// Schur-decoupled A with poles from 7 to 1.4e5 rad/s has rcond 4e-15 as it stands although it is
// far from singular; balanced, rcond measures the solve's actual accuracy.
#include "quell/analysis/modal_solve.hpp"

#include <Eigen/LU>
#include <algorithm>

#include "quell/analysis/gram.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/balance.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

StateMatrixSolve solve_blocks(const Matrix& A, const std::vector<Index>& blocks, const Matrix& F) {
  StateMatrixSolve result{Matrix(F.rows(), F.cols()), 0.0};
  double norm = 0.0, inverse_norm = 0.0;
  Index start = 0;
  for (const Index size : blocks) {
    const Eigen::Matrix2d block =
        size == 2 ? Eigen::Matrix2d(A.block<2, 2>(start, start))
                  : Eigen::Matrix2d(Eigen::Vector2d(A(start, start), 1.0).asDiagonal());
    const double det = block.determinant();
    if (det == 0.0) return {Matrix(), 0.0};
    const Eigen::Matrix2d inverse = block.inverse();
    norm = std::max(norm, block.topLeftCorner(size, size).cwiseAbs().colwise().sum().maxCoeff());
    inverse_norm = std::max(
        inverse_norm, inverse.topLeftCorner(size, size).cwiseAbs().colwise().sum().maxCoeff());
    result.X.middleRows(start, size) =
        inverse.topLeftCorner(size, size) * F.middleRows(start, size);
    start += size;
  }
  result.rcond = 1.0 / (norm * inverse_norm);
  return result;
}

}  // namespace

StateMatrixSolve solve_state_matrix(const Matrix& A, const Matrix& F) {
  require(A.rows() == A.cols() && F.rows() == A.rows(),
          "solve_state_matrix: A is {}x{} and F {}x{}; expected a square A with as many rows as F",
          A.rows(), A.cols(), F.rows(), F.cols());
  if (A.rows() == 0) return {Matrix(0, F.cols()), 1.0};
  if (const auto blocks = modal_blocks(A)) return solve_blocks(A, *blocks, F);
  const Vector d = balancing_scales(A);
  const Eigen::PartialPivLU<Matrix> lu(d.cwiseInverse().asDiagonal() * A * d.asDiagonal());
  return {d.asDiagonal() * lu.solve(d.cwiseInverse().asDiagonal() * F), lu.rcond()};
}

}  // namespace quell
