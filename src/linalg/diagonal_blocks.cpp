// Detection of a block-diagonal (modal) A with 1×1 and 2×2 diagonal blocks, in place: the
// structure of thesis eq. 3-33 (A = blkdiag([0 1; −ωᵢ² −2ζᵢωᵢ])).
#include "quell/linalg/diagonal_blocks.hpp"

#include <vector>

namespace quell {
namespace {

using Index = Eigen::Index;

// True when every entry of A outside the diagonal blocks is exactly zero.
bool zero_outside(const Matrix& A, const std::vector<Index>& sizes) {
  Index start = 0;
  for (const Index size : sizes) {
    for (Index j = start; j < start + size; ++j) {
      if (start > 0 && !A.col(j).head(start).isZero(0.0)) return false;
      const Index below = start + size;
      if (below < A.rows() && !A.col(j).tail(A.rows() - below).isZero(0.0)) return false;
    }
    start += size;
  }
  return true;
}

}  // namespace

std::optional<std::vector<Index>> diagonal_blocks(const Matrix& A) {
  const Index n = A.rows();
  if (n == 0 || A.cols() != n) return std::nullopt;
  std::vector<Index> sizes;
  for (Index k = 0; k < n;) {
    const bool pair = k + 1 < n && (A(k, k + 1) != 0.0 || A(k + 1, k) != 0.0);
    sizes.push_back(pair ? 2 : 1);
    k += sizes.back();
  }
  if (!zero_outside(A, sizes)) return std::nullopt;
  return sizes;
}

}  // namespace quell
