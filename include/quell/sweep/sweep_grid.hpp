// The points of a sweep (docs/sweep.md): the Cartesian product of the variables' values, or N
// seeded uniform random points in their ranges (Monte Carlo). Point k is the same on every
// machine, thread, shard and MPI rank: the grid is a pure function of the variables (and seed).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/sweep/sweep_variable.hpp"

namespace quell::sweep {

struct SweepGrid {
  std::vector<std::string> paths;  // one per variable, in the order given
  Matrix values;                   // points × variables: row k is point k
  // The grid in words, its identity in the result store: "model.zeta=0:0.01:0.05 × r=1,10" or
  // "monte carlo 100 points, seed 7: model.zeta=0:0.01:0.05, …".
  std::string description;
};

// Every combination, the first variable varying slowest (row-major, as nested loops in the order
// given). Throws InvalidArgument for no variables, a path given twice, or more than
// kMaxSweepPoints points.
SweepGrid cartesian_grid(const std::vector<SweepVariable>& variables);

// `samples` points; for each, every variable drawn in the order given from one std::mt19937_64
// seeded with `seed` (its output is fixed by the C++ standard): a range uniformly in [low, high]
// (53 random bits), a list one of its values with equal probability. Throws InvalidArgument as
// cartesian_grid and for samples of 0 or more than kMaxSweepPoints.
SweepGrid monte_carlo_grid(const std::vector<SweepVariable>& variables, std::size_t samples,
                           std::uint64_t seed);

}  // namespace quell::sweep
