// Monte-Carlo check of an uncertain plant under a controller (MATLAB usample and a loop per
// sample; Zhou, Doyle & Glover, "Robust and Optimal Control", 1996, §10.2, for the parameters as
// δ ∈ [−1, 1]): seeded random parameter values, each plant closed with K, the fraction of stable
// loops and the distribution of a channel's H∞ norm (its RMS-to-RMS gain) and H2 norm (the RMS of
// e under unit white noise on d). A second oracle of robstab, independent of μ: no sample drawn
// within the margin (scale below robstab's lower bound) may destabilize.
#pragma once

#include <cstdint>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/robust/uncertain_model.hpp"

namespace quell {

struct MonteCarloOptions {
  int samples = 1000;      // ≥ 1
  std::uint64_t seed = 1;  // of usample's generator: the same seed, the same samples
  // Each parameter drawn uniformly in [n − scale·(n − l), n + scale·(u − n)] about its nominal n
  // (1: its range [l, u]; robstab's margin k: the box it certifies) and each delay in
  // [0, scale·max_delay]. > 0.
  double scale = 1.0;
};

// Order statistics of the gains of the stable samples (0 when there is none); p95 the 95th
// percentile by nearest rank.
struct GainDistribution {
  double min = 0.0, median = 0.0, p95 = 0.0, max = 0.0, mean = 0.0;
};

// The order statistics of any values (the gains of the stable samples, or another quantity per
// sample, as the study's tip RMS): all 0 for none.
GainDistribution gain_distribution(std::vector<double> gains);

struct MonteCarloResult {
  std::vector<std::vector<double>> values;  // per sample the values (value_names: then delays)
  std::vector<bool> stable;                 // per sample: the loop is stable
  // Per sample the channel's norms; +inf for an unstable (or ill-posed) loop, H2 also +inf where
  // the channel has a feedthrough; empty when K leaves no channel.
  Vector hinf, h2;
  int stable_count = 0;
  GainDistribution hinf_distribution, h2_distribution;  // over the stable samples
  double stable_fraction() const;
};

// The loop of `plant` under u = −K y (K from the last K.nu() outputs to the last K.ny() inputs,
// as robstab and wcgain), its channel d → e the first inputs and outputs K leaves (as wcgain),
// at options.samples parameter sets (a K that uses every input and output: stability alone). A
// sample that makes the loop ill-posed (a mass driven to zero outside the ranges) counts as
// unstable. Throws InvalidArgument if K does not fit the plant or the options are out of range
// (naming them).
MonteCarloResult monte_carlo(const UncertainModel& plant, const StateSpace& K,
                             const MonteCarloOptions& options = {});

}  // namespace quell
