// The two steps of monte_carlo (monte_carlo.cpp), private to the robust module: the samples
// drawn, then the loop judged at each, so that an array's members share one draw
// (monte_carlo_array.cpp).
#pragma once

#include <vector>

#include "quell/lti/state_space.hpp"
#include "quell/robust/monte_carlo.hpp"
#include "quell/robust/uncertain_model.hpp"

namespace quell::robust_detail {

// usample's options.samples values with options.seed, scaled about the nominals by
// options.scale (delays by scale). Throws InvalidArgument for samples < 1 or scale not > 0.
std::vector<std::vector<double>> monte_carlo_samples(const UncertainModel& plant,
                                                     const MonteCarloOptions& options);

// The loop under u = −K y at each sample (monte_carlo). Throws InvalidArgument if K does not fit.
MonteCarloResult monte_carlo_at(const UncertainModel& plant, const StateSpace& K,
                                std::vector<std::vector<double>> samples);

}  // namespace quell::robust_detail
