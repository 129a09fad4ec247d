// The point designs of a gain schedule: LQG (lqry-weighted lqr and lqe with the noise on the
// controls, MATLAB lqg's convention) at each grid value, the same weights everywhere.
#include "quell/schedule/schedule_lqg.hpp"

#include <fmt/format.h>

#include "quell/base/error.hpp"

namespace quell {

ScheduledController schedule_lqg(ScheduleGrid grid, std::vector<StateSpace> plants,
                                 const ScheduleWeights& weights) {
  ScheduledController c{.grid = std::move(grid), .plants = std::move(plants), .K = {}, .L = {}};
  c.K.resize(c.plants.size());
  c.L.resize(c.plants.size());
  for (std::size_t i = 0; i < c.plants.size(); ++i) {
    const StateSpace& p = c.plants[i];
    c.K[i] = Matrix::Zero(p.nu(), p.nx());
    c.L[i] = Matrix::Zero(p.nx(), p.ny());
  }
  check_schedule(c);
  for (std::size_t i = 0; i < c.plants.size(); ++i) {
    const StateSpace& p = c.plants[i];
    try {
      const QuadraticWeights w = output_weights(p, weights.Qy, weights.R);
      c.K[i] = lqr(p, w.Q, w.R, w.N).K;
      c.L[i] = lqe(p, p.B(), weights.Qn, weights.Rn).L;
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(fmt::format("schedule {} at {}: {}", grid_name(c.grid),
                                        format_grid_values(c.grid, grid_point(c.grid, i)),
                                        e.what()));
    } catch (const NumericalError& e) {
      throw NumericalError(fmt::format("schedule {} at {}: {}", grid_name(c.grid),
                                       format_grid_values(c.grid, grid_point(c.grid, i)),
                                       e.what()));
    }
  }
  return c;
}

ScheduledController schedule_lqg(std::string variable, std::vector<double> grid,
                                 std::vector<StateSpace> plants, const ScheduleWeights& weights) {
  return schedule_lqg(ScheduleGrid{{std::move(variable)}, {std::move(grid)}}, std::move(plants),
                      weights);
}

}  // namespace quell
