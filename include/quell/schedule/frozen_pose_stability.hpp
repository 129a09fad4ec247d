// The frozen-pose stability of a gain schedule (Rugh & Shamma, Automatica 36(10), 2000, §3: the
// "frozen-parameter" closed loops, a necessary condition for the slowly varying loop): at every
// point of the schedule's grid refined by `between` equally spaced values inside each interval of
// each variable (refined_grid: at and between the grid points in every direction, the cells'
// insides included), the scheduled controller at θ (scheduled_controller_at) closed around the
// plant at θ (close_loop), and the largest real part of its poles.
//
//   const FrozenStability s = frozen_pose_stability(
//       c, [&](const std::vector<double>& q) { return plant_at(q[0]); }, 9);
//   s.stable  // every frozen loop's poles in the open left half-plane
#pragma once

#include <functional>
#include <vector>

#include "quell/lti/state_space.hpp"
#include "quell/schedule/scheduled_controller.hpp"

namespace quell {

struct FrozenLoop {
  std::vector<double> values;      // θ, one value per scheduling variable
  bool grid_point = false;         // θ is a grid point (a point design)
  bool stable = false;             // every pole Re < 0 (|.| < 1 discrete)
  double worst_pole_margin = 0.0;  // max Re λ (max |λ| − 1 discrete)
};

struct FrozenStability {
  std::vector<FrozenLoop> loops;  // the refined grid's points, numbered as grid_point
  bool stable = false;            // every loop stable
  FrozenLoop worst;               // the loop of the largest worst_pole_margin
};

// `plant_at(θ)` is the plant to check at θ (controls → measurements as the schedule's plants:
// the same inputs and outputs, any states, e.g. more modes than the design). `between` ≥ 0
// values per interval. Throws InvalidArgument as check_schedule, for between < 0 or a plant of
// other inputs or outputs, and what plant_at throws.
FrozenStability frozen_pose_stability(
    const ScheduledController& c,
    const std::function<StateSpace(const std::vector<double>&)>& plant_at, int between);

}  // namespace quell
