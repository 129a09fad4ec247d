// Frozen-pose stability of a gain schedule (Rugh & Shamma, Automatica 36(10), 2000, §3): the
// scheduled controller at θ closed around the plant at θ, at the grid points and between them in
// every direction.
#include "quell/schedule/frozen_pose_stability.hpp"

#include <numeric>

#include "quell/base/error.hpp"
#include "quell/control/lqg.hpp"

namespace quell {
namespace {

FrozenLoop frozen_loop(const ScheduledController& c,
                       const std::function<StateSpace(const std::vector<double>&)>& plant_at,
                       std::vector<double> values) {
  const StateSpace plant = plant_at(values);
  const StateSpace& design = c.plants.front();
  require(
      plant.input_names() == design.input_names() && plant.output_names() == design.output_names(),
      "frozen_pose_stability: the plant at {} has other inputs or outputs ({} → {}) than the "
      "schedule's ({} → {})",
      format_grid_values(c.grid, values), plant.nu(), plant.ny(), design.nu(), design.ny());
  std::vector<Eigen::Index> controls(std::size_t(plant.nu())), measured(std::size_t(plant.ny()));
  std::iota(controls.begin(), controls.end(), Eigen::Index{0});
  std::iota(measured.begin(), measured.end(), Eigen::Index{0});
  const ClosedLoop loop = close_loop(plant, scheduled_controller_at(c, values), controls, measured);
  const bool grid_point = is_grid_point(c.grid, values);
  return {.values = std::move(values),
          .grid_point = grid_point,
          .stable = loop.stable,
          .worst_pole_margin = loop.worst_pole_margin};
}

}  // namespace

FrozenStability frozen_pose_stability(
    const ScheduledController& c,
    const std::function<StateSpace(const std::vector<double>&)>& plant_at, int between) {
  check_schedule(c);
  require(between >= 0, "frozen_pose_stability: between must be >= 0, got {}", between);
  const ScheduleGrid checked = refined_grid(c.grid, between);
  FrozenStability result;
  for (std::size_t p = 0; p < grid_points(checked); ++p)
    result.loops.push_back(frozen_loop(c, plant_at, grid_point(checked, p)));
  result.stable = true;
  result.worst = result.loops.front();
  for (const FrozenLoop& loop : result.loops) {
    result.stable = result.stable && loop.stable;
    if (loop.worst_pole_margin > result.worst.worst_pole_margin) result.worst = loop;
  }
  return result;
}

}  // namespace quell
