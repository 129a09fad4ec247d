// The scheduled observer-based controller at a value of its scheduling variable: the plant and
// gains of the two neighbouring grid values interpolated linearly (Rugh & Shamma, Automatica
// 36(10), 2000, §4.2), the observer of MATLAB lqgreg (quell::lqg_regulator) on them.
#include "quell/schedule/scheduled_controller.hpp"

#include <cmath>

#include "quell/base/error.hpp"
#include "quell/control/lqg.hpp"
#include "quell/schedule/grid_interpolation.hpp"

namespace quell {

void check_schedule(const ScheduledController& c) {
  const std::size_t n = c.grid.size();
  require(n >= 1, "schedule {}: expected at least one grid value, got none", c.variable);
  require(c.plants.size() == n && c.K.size() == n && c.L.size() == n,
          "schedule {}: {} grid values but {} plants, {} K, {} L", c.variable, n, c.plants.size(),
          c.K.size(), c.L.size());
  const StateSpace& first = c.plants.front();
  for (std::size_t i = 0; i < n; ++i) {
    require(std::isfinite(c.grid[i]) && (i == 0 || c.grid[i] > c.grid[i - 1]),
            "schedule {}: the grid must be finite and strictly increasing, found {} after {}",
            c.variable, c.grid[i], i == 0 ? c.grid[i] : c.grid[i - 1]);
    const StateSpace& p = c.plants[i];
    require(p.nx() == first.nx() && p.nu() == first.nu() && p.ny() == first.ny() &&
                p.Ts() == first.Ts() && p.input_names() == first.input_names() &&
                p.output_names() == first.output_names(),
            "schedule {}: the plant at grid value {} ({} states, {} inputs, {} outputs) is not "
            "of the first's sizes and signals ({}, {}, {})",
            c.variable, c.grid[i], p.nx(), p.nu(), p.ny(), first.nx(), first.nu(), first.ny());
    require(c.K[i].rows() == p.nu() && c.K[i].cols() == p.nx() && c.L[i].rows() == p.nx() &&
                c.L[i].cols() == p.ny(),
            "schedule {}: at grid value {} K is {}x{} and L {}x{}, expected {}x{} and {}x{}",
            c.variable, c.grid[i], c.K[i].rows(), c.K[i].cols(), c.L[i].rows(), c.L[i].cols(),
            p.nu(), p.nx(), p.nx(), p.ny());
  }
}

StateSpace scheduled_controller_at(const ScheduledController& c, double value) {
  check_schedule(c);
  const GridInterval at = grid_interval(c.grid, value, c.variable);
  if (at.t == 0.0) return lqg_regulator(c.plants[at.i], c.K[at.i], c.L[at.i]);
  return lqg_regulator(interpolate(c.plants, at), interpolate(c.K[at.i], c.K[at.i + 1], at.t),
                       interpolate(c.L[at.i], c.L[at.i + 1], at.t));
}

}  // namespace quell
