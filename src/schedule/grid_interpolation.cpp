// Linear interpolation over a scheduling grid, multilinear over a rectangular grid of several
// variables (Numerical Recipes, 3rd ed., §3.6; docs/schedule.md).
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

std::vector<GridWeight> multilinear_weights(const ScheduleGrid& grid,
                                            const std::vector<double>& values) {
  check_grid(grid);
  require(values.size() == grid.variables.size(),
          "schedule {}: expected {} values (one per variable), got {}", grid_name(grid),
          grid.variables.size(), values.size());
  std::vector<GridWeight> corners{{.point = 0, .weight = 1.0}};
  for (std::size_t k = 0; k < values.size(); ++k) {
    const GridInterval at = grid_interval(grid.values[k], values[k], grid.variables[k]);
    const std::size_t n = grid.values[k].size();
    std::vector<GridWeight> next;
    for (const GridWeight& c : corners) {
      next.push_back({.point = c.point * n + at.i, .weight = c.weight * (1.0 - at.t)});
      if (at.t > 0.0) next.push_back({.point = c.point * n + at.i + 1, .weight = c.weight * at.t});
    }
    corners = std::move(next);
  }
  return corners;
}

namespace {

// Σ weight · part(point) over the corners; part(point) itself for one corner of weight 1.
template <class Part>
Matrix weighted_sum(const std::vector<GridWeight>& weights, const Part& part) {
  if (weights.size() == 1 && weights.front().weight == 1.0) return part(weights.front().point);
  const Matrix& first = part(weights.front().point);
  Matrix sum = Matrix::Zero(first.rows(), first.cols());
  for (const GridWeight& w : weights) sum += w.weight * part(w.point);
  return sum;
}

void require_points(const std::vector<GridWeight>& weights, std::size_t tabulated) {
  require(!weights.empty(), "interpolate: no grid point to interpolate");
  for (const GridWeight& w : weights)
    require(w.point < tabulated, "interpolate: grid point {} of {} tabulated values", w.point,
            tabulated);
}

}  // namespace

Matrix interpolate(const std::vector<Matrix>& tabulated, const std::vector<GridWeight>& weights) {
  require_points(weights, tabulated.size());
  return weighted_sum(weights, [&](std::size_t p) -> const Matrix& { return tabulated[p]; });
}

StateSpace interpolate(const std::vector<StateSpace>& models,
                       const std::vector<GridWeight>& weights) {
  require_points(weights, models.size());
  const StateSpace& first = models[weights.front().point];
  if (weights.size() == 1 && weights.front().weight == 1.0) return first;
  return StateSpace(
             weighted_sum(weights, [&](std::size_t p) -> const Matrix& { return models[p].A(); }),
             weighted_sum(weights, [&](std::size_t p) -> const Matrix& { return models[p].B(); }),
             weighted_sum(weights, [&](std::size_t p) -> const Matrix& { return models[p].C(); }),
             weighted_sum(weights, [&](std::size_t p) -> const Matrix& { return models[p].D(); }),
             first.Ts())
      .with_signals_of(first);
}

}  // namespace quell
