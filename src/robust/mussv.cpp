// μ bounds of a constant matrix (MATLAB mussv): the upper bound by SLICOT AB13MD (Fan, Tits &
// Doyle, IEEE TAC 36, 1991) where the structure is one it accepts, by quell's D/G minimization
// otherwise (Young, Newlin & Doyle, Int. J. Robust Nonlinear Control 5, 1995); the lower bound
// by the power iteration (Packard, Fan & Doyle, CDC 1988; Young & Doyle, IEEE TAC 42, 1997).
#include "quell/robust/mussv.hpp"

#include <algorithm>
#include <limits>

#include "quell/base/error.hpp"
#include "quell/linalg/structured_singular_value.hpp"
#include "robust/mu_bounds.hpp"

namespace quell {
namespace {

// AB13MD takes full complex blocks (square; a non-square one is padded with zero rows or
// columns of M, which leaves μ unchanged) and scalars, complex or real, but no repeated scalar.
// A structure of one real scalar is left out: AB13MD (libslicot 5.0) returns 0 for it even for
// a real M ≠ 0, where μ = |M|.
bool ab13md_accepts(const BlockStructure& blocks) {
  if (blocks.size() == 1 && blocks[0].kind == BlockKind::repeated_real) return false;
  return std::all_of(blocks.begin(), blocks.end(), [](const UncertaintyBlock& block) {
    return block.kind == BlockKind::full_complex || block.rows == 1;
  });
}

void upper_bound_ab13md(const ComplexMatrix& M, const BlockStructure& blocks, MussvResult& result) {
  const std::vector<robust_detail::BlockOffset> offsets = robust_detail::block_offsets(blocks);
  std::vector<Ab13mdBlock> square;
  Eigen::Index n = 0;
  for (const UncertaintyBlock& block : blocks) {
    square.push_back(
        {.size = std::max(block.rows, block.cols), .real = block.kind == BlockKind::repeated_real});
    n += square.back().size;
  }
  ComplexMatrix padded = ComplexMatrix::Zero(n, n);
  Eigen::Index row = 0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    Eigen::Index col = 0;
    for (std::size_t j = 0; j < blocks.size(); ++j) {
      padded.block(row, col, blocks[i].cols, blocks[j].rows) =
          M.block(offsets[i].c, offsets[j].r, blocks[i].cols, blocks[j].rows);
      col += square[j].size;
    }
    row += square[i].size;
  }
  const Ab13mdBound bound = mu_upper_bound_ab13md(padded, square);
  result.upper = bound.bound;
  result.method = MuUpperMethod::ab13md;
  Eigen::Index at = 0;
  for (const Ab13mdBlock& block : square) {
    result.D.push_back(ComplexMatrix::Constant(1, 1, bound.d(at)));
    result.G.push_back(ComplexMatrix::Constant(1, 1, block.real ? bound.g(at) : 0.0));
    at += block.size;
  }
}

}  // namespace

MussvResult mussv(const ComplexMatrix& M, const BlockStructure& blocks,
                  const MussvOptions& options) {
  check_block_structure(blocks, M.rows(), M.cols(), "mussv: M");
  require(M.allFinite(), "mussv: M has non-finite entries (NaN or Inf)");
  require(options.restarts >= 0, "mussv: restarts is {} (expected ≥ 0)", options.restarts);
  if (M.isZero(0.0)) {
    MussvResult result = robust_detail::mu_upper_bound_scalings(M, blocks);
    result.Delta = ComplexMatrix::Zero(M.cols(), M.rows());
    return result;
  }
  MussvResult result;
  // Each bound stops early when it meets the other: AB13MD's first, else the lower bound first.
  if (ab13md_accepts(blocks)) {
    upper_bound_ab13md(M, blocks, result);
    robust_detail::mu_lower_bound_power(M, blocks, options, result.upper, result);
  } else {
    robust_detail::mu_lower_bound_power(M, blocks, options, std::numeric_limits<double>::infinity(),
                                        result);
    robust_detail::mu_upper_bound_dg(M, blocks, result.lower, result);
    result.method = MuUpperMethod::dg_scaling;
  }
  return result;
}

namespace robust_detail {

double mu_upper_bound(const ComplexMatrix& M, const BlockStructure& blocks) {
  return mu_upper_bound_scalings(M, blocks).upper;
}

MussvResult mu_upper_bound_scalings(const ComplexMatrix& M, const BlockStructure& blocks) {
  MussvResult result;
  if (M.isZero(0.0)) {
    for (const UncertaintyBlock& block : blocks) {
      const Eigen::Index n = block.kind == BlockKind::full_complex ? 1 : block.rows;
      result.D.push_back(ComplexMatrix::Identity(n, n));
      result.G.push_back(ComplexMatrix::Zero(n, n));
    }
    return result;
  }
  if (ab13md_accepts(blocks)) {
    upper_bound_ab13md(M, blocks, result);
  } else {
    mu_upper_bound_dg(M, blocks, 0.0, result);
    result.method = MuUpperMethod::dg_scaling;
  }
  return result;
}

}  // namespace robust_detail

}  // namespace quell
