// The frozen-pose stability of a gain schedule (Rugh & Shamma, Automatica 36(10), 2000, §3: the
// "frozen-parameter" closed loops, a necessary condition for the slowly varying loop): at every
// grid value and at `between` equally spaced values inside each interval, the scheduled
// controller at θ (scheduled_controller_at) closed around the plant at θ (close_loop), and the
// largest real part of its poles.
//
//   const FrozenStability s = frozen_pose_stability(c, [&](double q2) { return plant_at(q2); }, 9);
//   s.stable  // every frozen loop's poles in the open left half-plane
#pragma once

#include <functional>
#include <vector>

#include "quell/lti/state_space.hpp"
#include "quell/schedule/scheduled_controller.hpp"

namespace quell {

struct FrozenLoop {
  double value = 0.0;              // θ
  bool grid_point = false;         // θ is a grid value (a point design)
  bool stable = false;             // every pole Re < 0 (|.| < 1 discrete)
  double worst_pole_margin = 0.0;  // max Re λ (max |λ| − 1 discrete)
};

struct FrozenStability {
  std::vector<FrozenLoop> loops;  // ascending θ
  bool stable = false;            // every loop stable
  FrozenLoop worst;               // the loop of the largest worst_pole_margin
};

// `plant_at(θ)` is the plant to check at θ (controls → measurements as the schedule's plants:
// the same inputs and outputs, any states, e.g. more modes than the design). `between` ≥ 0
// values per interval. Throws InvalidArgument as check_schedule, for between < 0 or a plant of
// other inputs or outputs, and what plant_at throws.
FrozenStability frozen_pose_stability(const ScheduledController& c,
                                      const std::function<StateSpace(double)>& plant_at,
                                      int between);

}  // namespace quell
