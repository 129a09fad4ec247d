// Subspace identification (MATLAB n4sid) on SLICOT IB01AD/IB01BD (linalg's
// subspace_identification): the choice of block rows and the model as a discrete StateSpace.
#include "quell/identification/n4sid.hpp"

#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

constexpr Index kAutomaticBlockRows = 15;
constexpr Index kMinimumBlockRows = 10;

// A constant input (a zero or a DC level) does not excite the system: refused by name before
// SLICOT finds its triangular factor singular.
void require_varying_inputs(const Matrix& u) {
  for (Index j = 0; j < u.cols(); ++j)
    require(u.rows() == 0 || u.col(j).maxCoeff() > u.col(j).minCoeff(),
            "n4sid: input {} is constant ({}) over the {} samples: it is not persistently "
            "exciting, so the data cannot identify the system",
            j + 1, u(0, j), u.rows());
}

}  // namespace

Index n4sid_block_rows(const N4sidOptions& options, Index samples, Index m, Index l) {
  require(options.block_rows >= 0, "n4sid: block_rows must be >= 0 (0: automatic), got {}",
          options.block_rows);
  if (options.block_rows > 0) return options.block_rows;
  const Index fitting = (samples + 1) / (2 * (m + l + 1));
  const Index wanted =
      options.order > 0 ? std::max(2 * options.order, kMinimumBlockRows) : kAutomaticBlockRows;
  const Index s = std::max<Index>(2, std::min(wanted, fitting));
  require(options.order < s,
          "n4sid: order {} is larger than the data allow: {} samples of {} inputs and {} outputs "
          "give at most {} block rows, so at most {} states (an order n needs {} samples)",
          options.order, samples, m, l, s, s - 1, 2 * (m + l + 1) * (options.order + 1) - 1);
  return s;
}

IdentifiedModel n4sid(const Matrix& u, const Matrix& y, double Ts, const N4sidOptions& options) {
  require(std::isfinite(Ts) && Ts > 0.0, "n4sid: the sample time Ts must be positive, got {}", Ts);
  require_varying_inputs(u);
  const Index s = n4sid_block_rows(options, y.rows(), u.cols(), y.cols());
  SubspaceModel identified = subspace_identification(u, y, s, options.order, options.method);
  return {StateSpace(std::move(identified.A), std::move(identified.B), std::move(identified.C),
                     std::move(identified.D), Ts),
          std::move(identified.singular_values), identified.order};
}

}  // namespace quell
