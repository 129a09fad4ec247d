// The scheduled observer-based controller at values of its scheduling variables: the plant and
// gains of the corners of the grid cell interpolated multilinearly (Rugh & Shamma, Automatica
// 36(10), 2000, §4.2; Numerical Recipes 3rd ed. §3.6), the observer of MATLAB lqgreg
// (quell::lqg_regulator) on them.
#include "quell/schedule/scheduled_controller.hpp"

#include "quell/base/error.hpp"
#include "quell/control/lqg.hpp"
#include "quell/schedule/grid_interpolation.hpp"

namespace quell {

void check_schedule(const ScheduledController& c) {
  check_grid(c.grid);
  const std::string name = grid_name(c.grid);
  const std::size_t n = grid_points(c.grid);
  require(c.plants.size() == n && c.K.size() == n && c.L.size() == n,
          "schedule {}: {} grid points but {} plants, {} K, {} L", name, n, c.plants.size(),
          c.K.size(), c.L.size());
  const StateSpace& first = c.plants.front();
  for (std::size_t i = 0; i < n; ++i) {
    const StateSpace& p = c.plants[i];
    const std::string at = format_grid_values(c.grid, grid_point(c.grid, i));
    require(p.nx() == first.nx() && p.nu() == first.nu() && p.ny() == first.ny() &&
                p.Ts() == first.Ts() && p.input_names() == first.input_names() &&
                p.output_names() == first.output_names(),
            "schedule {}: the plant at {} ({} states, {} inputs, {} outputs) is not of the "
            "first's sizes and signals ({}, {}, {})",
            name, at, p.nx(), p.nu(), p.ny(), first.nx(), first.nu(), first.ny());
    require(c.K[i].rows() == p.nu() && c.K[i].cols() == p.nx() && c.L[i].rows() == p.nx() &&
                c.L[i].cols() == p.ny(),
            "schedule {}: at {} K is {}x{} and L {}x{}, expected {}x{} and {}x{}", name, at,
            c.K[i].rows(), c.K[i].cols(), c.L[i].rows(), c.L[i].cols(), p.nu(), p.nx(), p.nx(),
            p.ny());
  }
}

StateSpace scheduled_controller_at(const ScheduledController& c,
                                   const std::vector<double>& values) {
  check_schedule(c);
  const std::vector<GridWeight> at = multilinear_weights(c.grid, values);
  return lqg_regulator(interpolate(c.plants, at), interpolate(c.K, at), interpolate(c.L, at));
}

StateSpace scheduled_controller_at(const ScheduledController& c, double value) {
  require(c.grid.variables.size() == 1, "schedule {}: one value given for {} scheduling variables",
          grid_name(c.grid), c.grid.variables.size());
  return scheduled_controller_at(c, std::vector<double>{value});
}

}  // namespace quell
