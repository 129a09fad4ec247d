// The Monte-Carlo check of an uncertain loop: usample's seeded values (MATLAB usample), scaled
// about the nominals (robstab's boxes), each plant Fu(P, Δ) closed with −K (Zhou, Doyle & Glover
// 1996, §10.1–10.2), its delays as Padé approximants (quell::evaluate), and judged by its poles
// (quell::stability) and its channel's norms (quell::norm_hinf, quell::norm_h2).
#include "quell/robust/monte_carlo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "quell/analysis/norms.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "robust/monte_carlo_samples.hpp"
#include "robust/negative_feedback_loop.hpp"

namespace quell {
namespace {

constexpr double kPercentile = 0.95;

}  // namespace

GainDistribution gain_distribution(std::vector<double> gains) {
  if (gains.empty()) return {};
  std::sort(gains.begin(), gains.end());
  const std::size_t n = gains.size();
  const auto rank = [&](double q) {
    return gains[std::min(n - 1, static_cast<std::size_t>(std::ceil(q * double(n))) - 1)];
  };
  return {.min = gains.front(),
          .median = n % 2 == 1 ? gains[n / 2] : 0.5 * (gains[n / 2 - 1] + gains[n / 2]),
          .p95 = rank(kPercentile),
          .max = gains.back(),
          .mean = std::accumulate(gains.begin(), gains.end(), 0.0) / double(n)};
}

double MonteCarloResult::stable_fraction() const {
  return stable.empty() ? 0.0 : double(stable_count) / double(stable.size());
}

namespace robust_detail {

std::vector<std::vector<double>> monte_carlo_samples(const UncertainModel& plant,
                                                     const MonteCarloOptions& options) {
  require(options.samples >= 1, "monte_carlo: samples is {} (expected ≥ 1)", options.samples);
  require(std::isfinite(options.scale) && options.scale > 0.0,
          "monte_carlo: scale is {} (expected > 0)", options.scale);
  std::vector<std::vector<double>> samples = usample(plant, options.samples, options.seed);
  for (std::vector<double>& values : samples)
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (i >= plant.parameters.size()) {  // a delay, in [0, scale·τ]
        values[i] *= options.scale;
        continue;
      }
      const UncertainParameter& p = plant.parameters[i];
      values[i] = p.nominal + options.scale * (values[i] - p.nominal);
    }
  return samples;
}

MonteCarloResult monte_carlo_at(const UncertainModel& plant, const StateSpace& K,
                                std::vector<std::vector<double>> samples) {
  const Eigen::Index R = plant.perturbation_size();
  const Eigen::Index ny = plant.P.ny() - R, nu = plant.P.nu() - R;
  require(K.nu() <= ny && K.ny() <= nu,
          "monte_carlo: K has {} inputs and {} outputs, the plant {} outputs and {} inputs "
          "(expected K: y -> u)",
          K.nu(), K.ny(), ny, nu);
  const bool channel = K.nu() < ny && K.ny() < nu;
  MonteCarloResult r;
  const double inf = std::numeric_limits<double>::infinity();
  if (channel) r.hinf = r.h2 = Vector::Constant(Eigen::Index(samples.size()), inf);
  std::vector<double> hinf, h2;
  for (std::vector<double>& values : samples) {
    const Eigen::Index k = Eigen::Index(r.values.size());
    bool stable = false;
    try {
      const StateSpace loop = negative_feedback_loop(evaluate(plant, values), K);
      stable = stability(loop) == Stability::stable;
      if (stable && channel) {
        r.hinf(k) = norm_hinf(loop).value;
        r.h2(k) = norm_h2(loop);
        hinf.push_back(r.hinf(k));
        if (std::isfinite(r.h2(k))) h2.push_back(r.h2(k));
      }
    } catch (const NumericalError&) {  // ill-posed: I − D_zw Δ singular
    }
    r.values.push_back(std::move(values));
    r.stable.push_back(stable);
    r.stable_count += stable ? 1 : 0;
  }
  r.hinf_distribution = gain_distribution(std::move(hinf));
  r.h2_distribution = gain_distribution(std::move(h2));
  return r;
}

}  // namespace robust_detail

MonteCarloResult monte_carlo(const UncertainModel& plant, const StateSpace& K,
                             const MonteCarloOptions& options) {
  return robust_detail::monte_carlo_at(plant, K,
                                       robust_detail::monte_carlo_samples(plant, options));
}

}  // namespace quell
