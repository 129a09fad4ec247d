// The Monte-Carlo check of an uncertain model array under one controller (MATLAB usample and a
// loop per sample, on a uss array): monte_carlo (monte_carlo.hpp) of each member, the counts and
// the gains pooled over the members, and the worst member.
#pragma once

#include <cstddef>
#include <vector>

#include "quell/lti/state_space.hpp"
#include "quell/robust/monte_carlo.hpp"
#include "quell/robust/uncertain_model_array.hpp"

namespace quell {

struct ArrayMonteCarloResult {
  // Per member its run, at the same samples: drawn once (one family of Δ, check), each member
  // equal to its own monte_carlo with the same options.
  std::vector<MonteCarloResult> members;
  int samples = 0;       // pooled: members × options.samples
  int stable_count = 0;  // pooled: the sum of the members' stable counts
  // Over the stable samples of every member (the finite H2 norms for h2, as monte_carlo's).
  GainDistribution hinf_distribution, h2_distribution;
  // The member with the fewest stable samples (of equal counts, the largest H∞ gain), first by
  // index.
  std::size_t worst = 0;
  double stable_fraction() const;  // stable_count / samples
};

// monte_carlo(member, K, options) of every member, on `threads` threads (run_tasks; the result
// does not depend on it). Throws InvalidArgument as check(array), for K that does not fit the
// members or threads < 1, and as monte_carlo (the options).
ArrayMonteCarloResult monte_carlo(const UncertainModelArray& array, const StateSpace& K,
                                  const MonteCarloOptions& options = {}, int threads = 1);

}  // namespace quell
