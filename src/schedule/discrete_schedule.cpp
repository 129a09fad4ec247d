// The sampled scheduled controller: point controllers discretized by zero-order hold (the state
// keeps its meaning) and interpolated multilinearly on the grid (Rugh & Shamma, Automatica
// 36(10), 2000, §4.2; Numerical Recipes 3rd ed. §3.6), θ clamped to the grid.
#include "quell/schedule/discrete_schedule.hpp"

#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/control/lqg.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/schedule/grid_interpolation.hpp"

namespace quell {

void check_discrete_schedule(const DiscreteSchedule& d) {
  check_grid(d.grid);
  require(d.controllers.size() == grid_points(d.grid),
          "schedule {}: {} controllers for {} grid points", grid_name(d.grid), d.controllers.size(),
          grid_points(d.grid));
  const StateSpace& first = d.controllers.front();
  for (const StateSpace& k : d.controllers)
    require(k.is_discrete() && k.nx() == first.nx() && k.nu() == first.nu() &&
                k.ny() == first.ny() && k.Ts() == first.Ts(),
            "schedule {}: the point controllers are not all discrete of the first's sizes",
            grid_name(d.grid));
}

DiscreteSchedule discretize_schedule(const ScheduledController& c, double Ts) {
  check_schedule(c);
  require(std::isfinite(Ts) && Ts > 0.0, "schedule {}: the sample time must be > 0, found {}",
          grid_name(c.grid), Ts);
  DiscreteSchedule d{.grid = c.grid, .controllers = {}};
  for (std::size_t i = 0; i < c.plants.size(); ++i)
    d.controllers.push_back(c2d(lqg_regulator(c.plants[i], c.K[i], c.L[i]), Ts,
                                {.method = Discretization::zoh, .prewarp_frequency = 0.0}));
  return d;
}

std::vector<double> clamped_to_grid(const ScheduleGrid& grid, std::vector<double> values) {
  require(values.size() == grid.variables.size(), "schedule {}: {} values for {} variables",
          grid_name(grid), values.size(), grid.variables.size());
  for (std::size_t k = 0; k < values.size(); ++k) {
    require(std::isfinite(values[k]), "schedule {}: {} = {} is not finite", grid_name(grid),
            grid.variables[k], values[k]);
    values[k] = std::clamp(values[k], grid.values[k].front(), grid.values[k].back());
  }
  return values;
}

StateSpace discrete_controller_at(const DiscreteSchedule& d, const std::vector<double>& values) {
  return interpolate(d.controllers, multilinear_weights(d.grid, clamped_to_grid(d.grid, values)));
}

ScheduledSampledController::ScheduledSampledController(DiscreteSchedule d) : d_(std::move(d)) {
  check_discrete_schedule(d_);
  reset();
}

Eigen::Index ScheduledSampledController::measurements() const {
  return d_.controllers.front().nu() + Eigen::Index(d_.grid.variables.size());
}

Eigen::Index ScheduledSampledController::commands() const { return d_.controllers.front().ny(); }

double ScheduledSampledController::Ts() const { return d_.controllers.front().Ts(); }

void ScheduledSampledController::reset() { x_ = Vector::Zero(d_.controllers.front().nx()); }

void ScheduledSampledController::step(const Vector& y, Vector& u) {
  require(y.size() == measurements(),
          "ScheduledSampledController::step: y has {} entries, expected {} ({} measurements and "
          "{} scheduling variables)",
          y.size(), measurements(), d_.controllers.front().nu(), d_.grid.variables.size());
  const Eigen::Index p = d_.controllers.front().nu();
  const Vector theta = y.tail(y.size() - p);
  const StateSpace k =
      discrete_controller_at(d_, std::vector<double>(theta.data(), theta.data() + theta.size()));
  const Vector measured = y.head(p);
  u = k.C() * x_ + k.D() * measured;
  x_ = k.A() * x_ + k.B() * measured;
}

}  // namespace quell
