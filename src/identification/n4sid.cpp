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

// The block rows asked for, or the default capped so that the samples suffice.
Index block_rows_for(const N4sidOptions& options, Index samples, Index m, Index l) {
  if (options.block_rows > 0) return options.block_rows;
  const Index fitting = (samples + 1) / (2 * (m + l + 1));
  const Index wanted =
      options.order > 0 ? std::max(2 * options.order, kMinimumBlockRows) : kAutomaticBlockRows;
  return std::max<Index>(2, std::min(wanted, fitting));
}

}  // namespace

IdentifiedModel n4sid(const Matrix& u, const Matrix& y, double Ts, const N4sidOptions& options) {
  require(std::isfinite(Ts) && Ts > 0.0, "n4sid: the sample time Ts must be positive, got {}", Ts);
  require(options.block_rows >= 0, "n4sid: block_rows must be >= 0 (0: automatic), got {}",
          options.block_rows);
  const Index s = block_rows_for(options, y.rows(), u.cols(), y.cols());
  SubspaceModel identified = subspace_identification(u, y, s, options.order, options.method);
  return {StateSpace(std::move(identified.A), std::move(identified.B), std::move(identified.C),
                     std::move(identified.D), Ts),
          std::move(identified.singular_values), identified.order};
}

}  // namespace quell
