// The finest splitting of a matrix into decoupled diagonal blocks, in place (no permutation): the
// index j starts a new block when no entry couples an index below j to one at or above it. Modal
// state-space models (thesis eq. 3-33, A = blkdiag([0 1; −ωᵢ² −2ζᵢωᵢ])) split into 1×1 and 2×2
// blocks.
#include "quell/linalg/diagonal_blocks.hpp"

#include <algorithm>
#include <vector>

namespace quell {

using Index = Eigen::Index;

std::vector<Index> decoupled_blocks(const Matrix& A) {
  const Index n = A.rows();
  // reach[i]: the farthest index coupled to i, by its row or its column.
  std::vector<Index> reach(static_cast<std::size_t>(n), 0);
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i)
      if (A(i, j) != 0.0) {
        reach[std::size_t(i)] = std::max(reach[std::size_t(i)], j);
        reach[std::size_t(j)] = std::max(reach[std::size_t(j)], i);
      }
  std::vector<Index> sizes;
  Index start = 0, farthest = 0;
  for (Index i = 0; i < n; ++i) {
    farthest = std::max(farthest, reach[std::size_t(i)]);
    if (farthest > i) continue;
    sizes.push_back(i - start + 1);
    start = i + 1;
  }
  return sizes;
}

std::optional<std::vector<Index>> diagonal_blocks(const Matrix& A) {
  if (A.rows() == 0 || A.cols() != A.rows()) return std::nullopt;
  std::vector<Index> sizes = decoupled_blocks(A);
  if (std::any_of(sizes.begin(), sizes.end(), [](Index size) { return size > 2; }))
    return std::nullopt;
  return sizes;
}

}  // namespace quell
