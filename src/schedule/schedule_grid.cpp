// The rectangular grid of a gain schedule over several variables (docs/schedule.md).
#include "quell/schedule/schedule_grid.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"

namespace quell {

void check_grid(const ScheduleGrid& grid) {
  const std::string name = grid_name(grid);
  require(!grid.variables.empty(), "schedule: expected at least one scheduling variable, got none");
  require(grid.values.size() == grid.variables.size(),
          "schedule {}: {} variables but {} lists of grid values", name, grid.variables.size(),
          grid.values.size());
  for (std::size_t k = 0; k < grid.variables.size(); ++k) {
    const std::string& v = grid.variables[k];
    require(std::count(grid.variables.begin(), grid.variables.end(), v) == 1,
            "schedule {}: the variable {} is named twice", name, v);
    const std::vector<double>& x = grid.values[k];
    require(!x.empty(), "schedule {}: expected at least one grid value of {}, got none", name, v);
    for (std::size_t i = 0; i < x.size(); ++i)
      require(std::isfinite(x[i]) && (i == 0 || x[i] > x[i - 1]),
              "schedule {}: the grid of {} must be finite and strictly increasing, found {} "
              "after {}",
              name, v, x[i], i == 0 ? x[i] : x[i - 1]);
  }
}

std::string grid_name(const ScheduleGrid& grid) {
  return fmt::format("{}", fmt::join(grid.variables, " × "));
}

std::size_t grid_points(const ScheduleGrid& grid) {
  std::size_t n = 1;
  for (const std::vector<double>& x : grid.values) n *= x.size();
  return n;
}

std::vector<double> grid_point(const ScheduleGrid& grid, std::size_t point) {
  std::vector<double> values(grid.values.size());
  for (std::size_t k = grid.values.size(); k-- > 0;) {
    values[k] = grid.values[k][point % grid.values[k].size()];
    point /= grid.values[k].size();
  }
  return values;
}

std::string format_grid_values(const ScheduleGrid& grid, const std::vector<double>& values) {
  std::vector<std::string> items;
  for (std::size_t k = 0; k < grid.variables.size() && k < values.size(); ++k)
    items.push_back(fmt::format("{} = {}", grid.variables[k], values[k]));
  return fmt::format("{}", fmt::join(items, ", "));
}

ScheduleGrid refined_grid(const ScheduleGrid& grid, int between) {
  require(between >= 0, "schedule {}: between must be >= 0, got {}", grid_name(grid), between);
  ScheduleGrid refined{grid.variables, {}};
  for (const std::vector<double>& x : grid.values) {
    std::vector<double>& r = refined.values.emplace_back();
    for (std::size_t i = 0; i < x.size(); ++i) {
      r.push_back(x[i]);
      for (int s = 1; i + 1 < x.size() && s <= between; ++s) {
        const double t = double(s) / double(between + 1);
        r.push_back((1.0 - t) * x[i] + t * x[i + 1]);
      }
    }
  }
  return refined;
}

bool is_grid_point(const ScheduleGrid& grid, const std::vector<double>& values) {
  for (std::size_t k = 0; k < grid.values.size(); ++k)
    if (std::find(grid.values[k].begin(), grid.values[k].end(), values[k]) == grid.values[k].end())
      return false;
  return true;
}

}  // namespace quell
