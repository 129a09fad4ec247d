// Linear interpolation over a scheduling grid (docs/schedule.md).
#include "quell/schedule/grid_interpolation.hpp"

#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"

namespace quell {

GridInterval grid_interval(const std::vector<double>& grid, double value,
                           std::string_view variable) {
  require(!grid.empty(), "schedule {}: expected at least one grid value, got none", variable);
  require(std::isfinite(value) && value >= grid.front() && value <= grid.back(),
          "schedule {}: {} = {} is outside the grid [{}, {}]", variable, variable, value,
          grid.front(), grid.back());
  // the last grid value at or below value
  const std::size_t i =
      std::size_t(std::upper_bound(grid.begin(), grid.end(), value) - grid.begin()) - 1;
  if (value == grid[i]) return {.i = i, .t = 0.0};
  return {.i = i, .t = (value - grid[i]) / (grid[i + 1] - grid[i])};
}

Matrix interpolate(const Matrix& a, const Matrix& b, double t) { return (1.0 - t) * a + t * b; }

StateSpace interpolate(const std::vector<StateSpace>& models, const GridInterval& at) {
  require(at.i < models.size() && (at.t == 0.0 || at.i + 1 < models.size()),
          "interpolate: interval {} (t = {}) of {} models", at.i, at.t, models.size());
  if (at.t == 0.0) return models[at.i];
  const StateSpace& a = models[at.i];
  const StateSpace& b = models[at.i + 1];
  return StateSpace(interpolate(a.A(), b.A(), at.t), interpolate(a.B(), b.B(), at.t),
                    interpolate(a.C(), b.C(), at.t), interpolate(a.D(), b.D(), at.t), a.Ts())
      .with_signals_of(a);
}

}  // namespace quell
