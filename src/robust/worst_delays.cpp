// The worst loop delays of an uncertain loop by cyclic coordinate search (Nocedal & Wright,
// "Numerical Optimization", 2nd ed., 2006, §9.3) over each channel's θ ∈ [0, τ]: a uniform grid
// and the delays equivalent to the skewed-μ perturbation (Skogestad & Postlethwaite 2005, §7.4),
// each candidate the H∞ norm of the loop with the delays as Padé approximants, so that every
// value returned is attained: a lower bound on the worst case.
#include <algorithm>
#include <cmath>

#include "robust/worst_case_gain.hpp"

namespace quell::robust_detail {
namespace {

// Points of each channel's grid over [0, τ], the ends included (a delay's worst case is often
// the largest, but a resonance can peak at a smaller one).
constexpr int kDelayPoints = 9;
constexpr int kMaxDelaySweeps = 3;

}  // namespace

std::vector<double> worst_delays(const UncertainModel& plant, std::vector<double> values,
                                 const std::function<double(const std::vector<double>&)>& gain,
                                 const std::vector<double>& candidates) {
  double best = gain(values);
  for (int sweep = 0; sweep < kMaxDelaySweeps && !std::isinf(best); ++sweep) {
    bool improved = false;
    std::size_t k = plant.parameters.size(), channel = 0;
    for (const LoopDelay& d : plant.delays)
      for (std::size_t j = 0; j < d.inputs.size(); ++j, ++k, ++channel) {
        std::vector<double> thetas;
        for (int p = 0; p < kDelayPoints; ++p)
          thetas.push_back(d.max_delay * double(p) / double(kDelayPoints - 1));
        if (channel < candidates.size())
          thetas.push_back(std::clamp(candidates[channel], 0.0, d.max_delay));
        for (const double theta : thetas) {
          std::vector<double> trial = values;
          trial[k] = theta;
          const double value = gain(trial);
          if (value <= best) continue;
          best = value;
          values = std::move(trial);
          improved = true;
          if (std::isinf(best)) return values;
        }
      }
    if (!improved) break;
  }
  return values;
}

}  // namespace quell::robust_detail
