// The finest splitting of a matrix into decoupled diagonal blocks, in place (no permutation): the
// index j starts a new block when no entry couples an index below j to one at or above it. Modal
// state-space models (thesis eq. 3-33, A = blkdiag([0 1; −ωᵢ² −2ζᵢωᵢ])) split into 1×1 and 2×2
// blocks.
#include "quell/linalg/diagonal_blocks.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

namespace quell {

using Index = Eigen::Index;

namespace {

// Whether any of x[0..8) is nonzero: their bit patterns OR-ed, the sign bit shifted out (−0 is
// zero; a NaN is not), so that the scan of an n×n matrix for its blocks costs about one
// instruction per entry instead of five.
bool any_nonzero8(const double* x) {
  std::uint64_t bits = 0;
  for (int k = 0; k < 8; ++k) bits |= std::bit_cast<std::uint64_t>(x[k]);
  return (bits << 1) != 0;
}

// The first index of x[0..n) whose entry is not 0 (n if none).
Index first_nonzero(const double* x, Index n) {
  Index i = 0;
  while (i + 8 <= n && !any_nonzero8(x + i)) i += 8;
  while (i < n && x[i] == 0.0) ++i;
  return i;
}

// The last index of x[0..n) whose entry is not 0, given that x[first] is.
Index last_nonzero(const double* x, Index first, Index n) {
  Index i = n;
  while (i - 8 > first && !any_nonzero8(x + i - 8)) i -= 8;
  while (x[i - 1] == 0.0) --i;
  return i - 1;
}

}  // namespace

std::vector<Index> decoupled_blocks(const Matrix& A) {
  const Index n = A.rows();
  // The entries (i, j) of column j couple every index between min(i, j) and max(i, j), so the
  // column couples [min(first, j), max(last, j)] for its first and last nonzero rows. reach[k]:
  // the farthest index coupled to k by an interval that starts at k.
  std::vector<Index> reach(static_cast<std::size_t>(n));
  for (Index k = 0; k < n; ++k) reach[std::size_t(k)] = k;
  for (Index j = 0; j < n; ++j) {
    const double* column = A.col(j).data();
    const Index first = first_nonzero(column, n);
    if (first == n) continue;
    const Index last = last_nonzero(column, first, n);
    auto& farthest = reach[std::size_t(std::min(first, j))];
    farthest = std::max(farthest, std::max(last, j));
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
