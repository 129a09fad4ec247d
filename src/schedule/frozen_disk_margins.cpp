// Disk margins of a gain schedule's frozen loops at its grid points (Seiler, Packard & Gahinet,
// IEEE CSM 40(5), 2020): L = −K(θ) P(θ), broken at the plant's control inputs.
#include "quell/schedule/frozen_disk_margins.hpp"

#include "quell/base/error.hpp"
#include "quell/lti/interconnect.hpp"

namespace quell {

std::vector<FrozenMargin> frozen_disk_margins(
    const ScheduledController& c,
    const std::function<StateSpace(const std::vector<double>&)>& plant_at,
    const DiskMarginOptions& options) {
  check_schedule(c);
  const StateSpace& design = c.plants.front();
  std::vector<FrozenMargin> margins;
  for (std::size_t p = 0; p < grid_points(c.grid); ++p) {
    std::vector<double> values = grid_point(c.grid, p);
    const StateSpace plant = plant_at(values);
    require(plant.input_names() == design.input_names() &&
                plant.output_names() == design.output_names(),
            "frozen_disk_margins: the plant at {} has other inputs or outputs ({} → {}) than the "
            "schedule's ({} → {})",
            format_grid_values(c.grid, values), plant.nu(), plant.ny(), design.nu(), design.ny());
    const StateSpace KP = series(plant, scheduled_controller_at(c, values));
    const StateSpace L(KP.A(), KP.B(), -KP.C(), -KP.D(), KP.Ts());
    margins.push_back({.values = std::move(values), .input = multiloop_disk_margin(L, options)});
  }
  return margins;
}

}  // namespace quell
