// Subspace identification (MATLAB n4sid) on SLICOT IB01AD/IB01BD (linalg's subspace_factor and
// subspace_model): the choice of block rows and the model as a discrete StateSpace.
#include "quell/identification/n4sid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "quell/base/error.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

constexpr Index kAutomaticBlockRows = 15;
constexpr Index kMinimumBlockRows = 10;

// A constant input (a zero or a DC level) does not excite the system: refused by name before
// SLICOT finds its triangular factor singular. Over several experiments an input may rest in
// some of them.
void require_varying_inputs(std::span<const Matrix> u) {
  for (Index j = 0; j < (u.empty() ? 0 : u[0].cols()); ++j) {
    double low = std::numeric_limits<double>::infinity(), high = -low;
    Index samples = 0;
    for (const Matrix& record : u)
      if (j < record.cols() && record.rows() > 0) {
        low = std::min(low, record.col(j).minCoeff());
        high = std::max(high, record.col(j).maxCoeff());
        samples += record.rows();
      }
    require(samples == 0 || high > low,
            "n4sid: input {} is constant ({}) over the {} samples: it is not persistently "
            "exciting, so the data cannot identify the system",
            j + 1, low, samples);
  }
}

Index total_samples(std::span<const Matrix> y) {
  Index samples = 0;
  for (const Matrix& record : y) samples += record.rows();
  return samples;
}

// The checks of n4sid and the compression of the data with the block rows of `options`.
SubspaceFactor factor_of(std::span<const Matrix> u, std::span<const Matrix> y, double Ts,
                         const N4sidOptions& options) {
  require(std::isfinite(Ts) && Ts > 0.0, "n4sid: the sample time Ts must be positive, got {}", Ts);
  require(!u.empty() && u.size() == y.size(),
          "n4sid: expected as many input as output records (at least one), got {} and {}", u.size(),
          y.size());
  require_varying_inputs(u);
  const Index s = n4sid_block_rows(options, total_samples(y), u[0].cols(), y[0].cols());
  require(options.order >= 0 && options.order < s,
          "n4sid: order must be in 0..{} (below the {} block rows), got {}", s - 1, s,
          options.order);
  return subspace_factor(u, y, s, options.method);
}

IdentifiedModel model_of(const SubspaceFactor& factor, Index order, double Ts) {
  SubspaceModel identified = subspace_model(factor, order);
  return {StateSpace(std::move(identified.A), std::move(identified.B), std::move(identified.C),
                     std::move(identified.D), Ts),
          std::move(identified.singular_values), identified.order};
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
  return n4sid(std::span<const Matrix>(&u, 1), std::span<const Matrix>(&y, 1), Ts, options);
}

IdentifiedModel n4sid(std::span<const Matrix> u, std::span<const Matrix> y, double Ts,
                      const N4sidOptions& options) {
  return model_of(factor_of(u, y, Ts, options), options.order, Ts);
}

std::vector<IdentifiedModel> n4sid_orders(std::span<const Matrix> u, std::span<const Matrix> y,
                                          double Ts, Index min_order, Index max_order,
                                          const N4sidOptions& options) {
  require(min_order >= 1 && min_order <= max_order,
          "n4sid: expected orders 1 <= min <= max, got {}..{}", min_order, max_order);
  N4sidOptions settings = options;
  settings.order = max_order;
  const SubspaceFactor factor = factor_of(u, y, Ts, settings);
  std::vector<IdentifiedModel> models;
  for (Index order = min_order; order <= max_order; ++order)
    models.push_back(model_of(factor, order, Ts));
  return models;
}

}  // namespace quell
