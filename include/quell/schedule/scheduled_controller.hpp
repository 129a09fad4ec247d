// A gain-scheduled observer-based controller over one scheduling variable θ (a joint variable of
// the arm): at each grid value θᵢ a design plant Pᵢ = (Aᵢ, Bᵢ, Cᵢ, Dᵢ) on a consistent modal
// basis (aligned_modal_plants.hpp) and its regulator and estimator gains Kᵢ, Lᵢ; between θᵢ and
// θᵢ₊₁, with t = (θ − θᵢ)/(θᵢ₊₁ − θᵢ), every one of these matrices is interpolated linearly,
// X(θ) = (1 − t) Xᵢ + t Xᵢ₊₁, and the controller is the observer of the interpolated plant
// (lqg_regulator, MATLAB lqgreg):
//   x̂' = A(θ) x̂ + B(θ) u + L(θ) (y − C(θ) x̂ − D(θ) u),   u = −K(θ) x̂.
// This is the "fixed structure, interpolated gains" scheduling of Rugh & Shamma, "Research on
// gain scheduling", Automatica 36(10), 2000, §4.2 (the controller's state keeps its meaning,
// the modal coordinates of the plant, so interpolation between designs is meaningful); at a grid
// value it is that point's design exactly.
//
//   const ScheduledController c = schedule_lqg("q2", grid, plants, {...});   // schedule_lqg.hpp
//   const StateSpace K45 = scheduled_controller_at(c, std::numbers::pi / 4);
#pragma once

#include <string>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

struct ScheduledController {
  std::string variable;            // the scheduling variable ("q2")
  std::vector<double> grid;        // θᵢ, strictly increasing, ≥ 1 value
  std::vector<StateSpace> plants;  // Pᵢ: the same sizes, signals and sample time at every θᵢ
  std::vector<Matrix> K;           // Kᵢ: controls × states, u = −K x̂
  std::vector<Matrix> L;           // Lᵢ: states × measurements
};

// Throws InvalidArgument naming the entry when `c` is not a schedule: no grid value, a grid not
// strictly increasing or not finite, plants/K/L not one per grid value, a plant of other sizes,
// signals or sample time than the first, a K or L of other sizes than its plant asks.
void check_schedule(const ScheduledController& c);

// The controller at θ = `value` (grid.front() ≤ value ≤ grid.back()): lqg_regulator of the
// interpolated plant and gains, its inputs the plant's outputs, its outputs the plant's inputs.
// Throws InvalidArgument as check_schedule, and naming the variable, the value and the grid's
// range for a value outside it or not finite.
StateSpace scheduled_controller_at(const ScheduledController& c, double value);

}  // namespace quell
