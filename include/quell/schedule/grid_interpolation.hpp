// Linear interpolation over a grid of a scheduling variable (docs/schedule.md): the interval of
// a value and its fraction, and state-space models tabulated at the grid values interpolated
// entry by entry, X(θ) = (1 − t) Xᵢ + t Xᵢ₊₁, t = (θ − θᵢ)/(θᵢ₊₁ − θᵢ) — meaningful for models on
// one consistent basis (aligned_modal_plants.hpp).
#pragma once

#include <string_view>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

struct GridInterval {
  std::size_t i = 0;  // grid[i] ≤ value (value = grid[i] exactly: t = 0)
  double t = 0.0;     // in [0, 1); 0 at a grid value, and for the last grid value (i = last)
};

// The interval of `value` in `grid` (strictly increasing, ≥ 1 value). Throws InvalidArgument
// "schedule NAME: NAME = V is outside the grid [A, B]" for a value outside it or not finite
// (`variable` names it).
GridInterval grid_interval(const std::vector<double>& grid, double value,
                           std::string_view variable);

// (1 − t) a + t b.
Matrix interpolate(const Matrix& a, const Matrix& b, double t);

// The model at `at` of models tabulated at the grid values (the same sizes, signals and sample
// time): models[at.i] itself when t = 0, else A, B, C, D interpolated, the signals of
// models[at.i]. Throws InvalidArgument when at.i + 1 is past the models for t > 0.
StateSpace interpolate(const std::vector<StateSpace>& models, const GridInterval& at);

}  // namespace quell
