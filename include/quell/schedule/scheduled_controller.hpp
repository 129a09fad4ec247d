// A gain-scheduled observer-based controller over scheduling variables θ (joint variables of the
// arm, on a rectangular grid: schedule_grid.hpp): at each grid point θᵢ a design plant Pᵢ = (Aᵢ,
// Bᵢ, Cᵢ, Dᵢ) on a consistent modal basis (aligned_modal_plants.hpp) and its regulator and
// estimator gains Kᵢ, Lᵢ; between the grid points every one of these matrices is interpolated
// multilinearly (grid_interpolation.hpp; over one variable, with t = (θ − θᵢ)/(θᵢ₊₁ − θᵢ), X(θ) =
// (1 − t) Xᵢ + t Xᵢ₊₁), and the controller is the observer of the interpolated plant
// (lqg_regulator, MATLAB lqgreg):
//   x̂' = A(θ) x̂ + B(θ) u + L(θ) (y − C(θ) x̂ − D(θ) u),   u = −K(θ) x̂.
// This is the "fixed structure, interpolated gains" scheduling of Rugh & Shamma, "Research on
// gain scheduling", Automatica 36(10), 2000, §4.2 (the controller's state keeps its meaning,
// the modal coordinates of the plant, so interpolation between designs is meaningful); at a grid
// point it is that point's design exactly.
//
//   const ScheduledController c = schedule_lqg("q2", grid, plants, {...});   // schedule_lqg.hpp
//   const StateSpace K45 = scheduled_controller_at(c, std::numbers::pi / 4);
//   const StateSpace K2 = scheduled_controller_at(c2, {q2, q3});  // a q2 × q3 schedule
#pragma once

#include <string>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/schedule/schedule_grid.hpp"

namespace quell {

struct ScheduledController {
  ScheduleGrid grid;               // the scheduling variables and their grid values
  std::vector<StateSpace> plants;  // Pᵢ at each grid point (grid_point's numbering): the same
                                   // sizes, signals and sample time at every point
  std::vector<Matrix> K;           // Kᵢ: controls × states, u = −K x̂
  std::vector<Matrix> L;           // Lᵢ: states × measurements
};

// Throws InvalidArgument naming the entry when `c` is not a schedule: a grid check_grid refuses,
// plants/K/L not one per grid point, a plant of other sizes, signals or sample time than the
// first, a K or L of other sizes than its plant asks.
void check_schedule(const ScheduledController& c);

// The controller at θ = `values` (one per variable, each inside its grid): lqg_regulator of the
// interpolated plant and gains, its inputs the plant's outputs, its outputs the plant's inputs.
// Throws InvalidArgument as check_schedule, and naming the variable, the value and the grid's
// range for a value outside it or not finite.
StateSpace scheduled_controller_at(const ScheduledController& c, const std::vector<double>& values);

// The same for a schedule over one variable. Throws InvalidArgument also for a schedule over
// several.
StateSpace scheduled_controller_at(const ScheduledController& c, double value);

}  // namespace quell
