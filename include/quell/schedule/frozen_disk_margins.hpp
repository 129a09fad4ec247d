// The robustness of a gain schedule at its grid points: at each, the multi-loop disk margin
// (Seiler, Packard & Gahinet, "An introduction to disk margins", IEEE Control Systems Magazine
// 40(5), 2020; quell/analysis/diskmargin.hpp) of the frozen loop broken at the plant's control
// inputs, L = −K(θ) P(θ) (negative feedback; K(θ) = scheduled_controller_at, which carries the
// sign u = −K x̂): the independent complex gain and phase variations in all the actuator channels
// at once that the loop at that pose tolerates.
//
//   const std::vector<FrozenMargin> m = frozen_disk_margins(c, plant_at);
//   m[i].input.alpha, m[i].input.gain_margin[0..1], m[i].input.phase_margin_deg
#pragma once

#include <functional>
#include <vector>

#include "quell/analysis/diskmargin.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/schedule/scheduled_controller.hpp"

namespace quell {

struct FrozenMargin {
  std::vector<double> values;  // the grid point θ
  DiskMargin input;            // multi-loop, at the plant's control inputs (α = 0: unstable)
};

// At every grid point (grid_point's numbering), `plant_at(θ)` the plant to check there (the
// schedule's inputs and outputs, any states). Throws InvalidArgument as check_schedule and for a
// plant of other inputs or outputs; NumericalError as multiloop_disk_margin.
std::vector<FrozenMargin> frozen_disk_margins(
    const ScheduledController& c,
    const std::function<StateSpace(const std::vector<double>&)>& plant_at,
    const DiskMarginOptions& options = {});

}  // namespace quell
