// Linear interpolation over a grid of a scheduling variable (docs/schedule.md): the interval of
// a value and its fraction, and state-space models tabulated at the grid values interpolated
// entry by entry, X(θ) = (1 − t) Xᵢ + t Xᵢ₊₁, t = (θ − θᵢ)/(θᵢ₊₁ − θᵢ) — meaningful for models on
// one consistent basis (aligned_modal_plants.hpp); and over a rectangular grid of several
// variables (schedule_grid.hpp) the multilinear (tensor-product) interpolation, bilinear for two
// variables (Press, Teukolsky, Vetterling, Flannery, "Numerical Recipes", 3rd ed., 2007, §3.6):
// X(θ) = Σ over the cell's corners c of Πₖ wₖ(c) X_c, wₖ = 1 − tₖ at the lower value of
// variable k and tₖ at the upper.
#pragma once

#include <string_view>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/schedule/schedule_grid.hpp"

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

// A corner of a grid cell and its weight in the multilinear interpolation.
struct GridWeight {
  std::size_t point = 0;  // the grid point (grid_point's numbering)
  double weight = 0.0;
};

// The corners of the cell of `values` (one per variable) and their weights Πₖ (1 − tₖ or tₖ),
// tₖ from grid_interval on variable k; a variable at one of its grid values (tₖ = 0) contributes
// one corner, so at a grid point the result is that point with weight 1. Throws InvalidArgument
// as check_grid, for not one value per variable, and as grid_interval (naming the variable).
std::vector<GridWeight> multilinear_weights(const ScheduleGrid& grid,
                                            const std::vector<double>& values);

// Σ weight · tabulated[point] (the same sizes): tabulated[point] itself for one corner of
// weight 1. Throws InvalidArgument for a point past `tabulated`.
Matrix interpolate(const std::vector<Matrix>& tabulated, const std::vector<GridWeight>& weights);

// The model at the weights of models tabulated at the grid points (the same sizes, signals and
// sample time): A, B, C, D interpolated, the signals of the first corner's model; that model
// itself for one corner. Throws InvalidArgument for a point past `models`.
StateSpace interpolate(const std::vector<StateSpace>& models,
                       const std::vector<GridWeight>& weights);

}  // namespace quell
