// The Monte-Carlo check of an uncertain model array (MATLAB usample on a uss array): the samples
// drawn once (one family of Δ), each member's loop judged at every one as monte_carlo's, the
// stable counts summed and the stable samples' gains pooled into one distribution
// (gain_distribution).
#include "quell/robust/monte_carlo_array.hpp"

#include <cmath>
#include <utility>

#include "robust/array_members.hpp"
#include "robust/monte_carlo_samples.hpp"

namespace quell {
namespace {

// The largest H∞ gain of the member's stable samples (0 without a channel or a stable sample).
double largest_gain(const MonteCarloResult& r) { return r.hinf_distribution.max; }

}  // namespace

double ArrayMonteCarloResult::stable_fraction() const {
  return samples == 0 ? 0.0 : double(stable_count) / double(samples);
}

ArrayMonteCarloResult monte_carlo(const UncertainModelArray& array, const StateSpace& K,
                                  const MonteCarloOptions& options, int threads) {
  robust_detail::check_array_controller("monte_carlo", array, K);
  const std::vector<std::vector<double>> samples =
      robust_detail::monte_carlo_samples(array.members[0], options);
  ArrayMonteCarloResult r;
  r.members = robust_detail::analyse_members<MonteCarloResult>(
      "monte_carlo", array.members.size(), threads,
      [&](std::size_t i) { return robust_detail::monte_carlo_at(array.members[i], K, samples); });
  std::vector<double> hinf, h2;
  for (std::size_t i = 0; i < r.members.size(); ++i) {
    const MonteCarloResult& m = r.members[i];
    r.samples += int(m.stable.size());
    r.stable_count += m.stable_count;
    for (Eigen::Index k = 0; k < m.hinf.size(); ++k) {
      if (!m.stable[std::size_t(k)]) continue;
      hinf.push_back(m.hinf(k));
      if (std::isfinite(m.h2(k))) h2.push_back(m.h2(k));
    }
    const MonteCarloResult& w = r.members[r.worst];
    if (m.stable_count < w.stable_count ||
        (m.stable_count == w.stable_count && largest_gain(m) > largest_gain(w)))
      r.worst = i;
  }
  r.hinf_distribution = gain_distribution(std::move(hinf));
  r.h2_distribution = gain_distribution(std::move(h2));
  return r;
}

}  // namespace quell
