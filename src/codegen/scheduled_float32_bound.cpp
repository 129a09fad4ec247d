// The frozen-time float32 bound of the generated scheduled controller: float32_error_bound
// (Higham 2002, §3.1) of the frozen controllers on the refined grid, inflated by the rounding of
// the corner weights and their sum (scheduled_float32_bound.hpp).
#include "quell/codegen/scheduled_float32_bound.hpp"

#include <cmath>

#include "quell/base/error.hpp"

namespace quell::codegen {

ScheduledFloat32Bound scheduled_float32_error_bound(const DiscreteSchedule& schedule, int between,
                                                    Eigen::Index horizon) {
  check_discrete_schedule(schedule);
  require(between >= 0, "scheduled_float32_error_bound: between must be >= 0, found {}", between);
  require(horizon >= 1, "scheduled_float32_error_bound: the horizon must be >= 1, found {}",
          horizon);
  const StateSpace& first = schedule.controllers.front();
  const auto L = double(first.nx() + first.nu());
  const auto v = double(schedule.grid.variables.size());
  ScheduledFloat32Bound b{.inflation = (L + std::exp2(v) + v + 8.0) / (L + 2.0)};
  const ScheduleGrid poses = refined_grid(schedule.grid, between);
  for (std::size_t i = 0; i < grid_points(poses); ++i) {
    const std::vector<double> theta = grid_point(poses, i);
    const StateSpace k = discrete_controller_at(schedule, theta);
    const ControllerRealization frozen{.controller = k,
                                       .form = RealizationForm::balanced,
                                       .blocks = {k.nx()},
                                       .integrating = std::vector<bool>(std::size_t(k.nx()), false),
                                       .continuous_poles = {},
                                       .transformation_condition = 1.0};
    const double bound = float32_error_bound(frozen, horizon).bound;
    if (bound > b.frozen) {
      b.frozen = bound;
      b.worst = theta;
    }
    ++b.poses;
  }
  b.bound = b.frozen * b.inflation;
  return b;
}

}  // namespace quell::codegen
