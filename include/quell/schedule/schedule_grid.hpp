// The rectangular grid of a gain schedule over several scheduling variables (docs/schedule.md
// "Several variables"): each variable's grid values, the grid's points the Cartesian product,
// numbered row-major (the last variable's index fastest: point p = (…(i₀ n₁ + i₁) n₂ + …) +
// i_{d−1}).
//
//   const ScheduleGrid g{{"q2", "q3"}, {{0, pi / 6, pi / 3}, {0, pi / 4}}};
//   grid_points(g)    // 6
//   grid_point(g, 3)  // {pi / 6, 0}
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace quell {

struct ScheduleGrid {
  std::vector<std::string> variables;       // the scheduling variables ("q2", "q3")
  std::vector<std::vector<double>> values;  // each variable's grid values, strictly increasing
};

// Throws InvalidArgument "schedule NAME: …" (NAME as grid_name) for no variable, not one value
// list per variable, a variable named twice, a variable without values, values not finite or
// not strictly increasing.
void check_grid(const ScheduleGrid& grid);

// "q2", or "q2 × q3" for several variables.
std::string grid_name(const ScheduleGrid& grid);

// The number of grid points, the product of the variables' value counts.
std::size_t grid_points(const ScheduleGrid& grid);

// The values of the variables at grid point `point` (< grid_points).
std::vector<double> grid_point(const ScheduleGrid& grid, std::size_t point);

// "q2 = 0.5, q3 = 1": values of the grid's variables for messages.
std::string format_grid_values(const ScheduleGrid& grid, const std::vector<double>& values);

// The grid with `between` ≥ 0 equally spaced values inserted inside each interval of each
// variable (the poses of a frozen-pose check at and between the grid points in every direction).
ScheduleGrid refined_grid(const ScheduleGrid& grid, int between);

// Whether every value of `values` is one of its variable's grid values (a grid point).
bool is_grid_point(const ScheduleGrid& grid, const std::vector<double>& values);

}  // namespace quell
