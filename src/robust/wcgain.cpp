// Worst-case gain of a loop channel over uncertain real parameters (MATLAB wcgain; Zhou, Doyle &
// Glover 1996, Theorem 11.9; Packard & Doyle, Automatica 29, 1993, §10): the upper bound by
// skewed μ at each frequency of a grid, refined around its peaks by golden section (Kiefer
// 1953), and evaluated again where the worst plant peaks, so that lower ≤ upper; the lower bound
// from the worst parameter values a local search finds, verified by instantiating the plant at
// them and closing its loop with K.
#include "quell/robust/wcgain.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/norms.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/golden_section.hpp"
#include "robust/destabilizing_values.hpp"
#include "robust/negative_feedback_loop.hpp"
#include "robust/worst_case_gain.hpp"

namespace quell {
namespace {

constexpr Eigen::Index kWcgainDefaultPoints = 100;
// Each peak of the upper bound is refined to a bracket of this (relative to ω), as
// mussv_frequency's.
constexpr double kPeakTolerance = 1e-4;
// Every vertex of the box is a start of the worst-parameter search up to this many parameters
// (2⁶ = 64 H∞ norms).
constexpr std::size_t kMaxVertexParameters = 6;
// The H∞ norms of the nominal and worst loops, to this relative accuracy.
constexpr double kLoopNormTolerance = 1e-10;

struct UpperPoint {
  double w = 0.0, beta = 0.0;
};

class UpperBound {
 public:
  UpperBound(const UncertainModel& loop, Eigen::Index nd, Eigen::Index ne,
             const WcgainOptions& options)
      : loop_(loop), blocks_(loop.blocks()), nd_(nd), ne_(ne), options_(options) {}

  double add(double w, const ComplexMatrix& response) {
    const double beta =
        robust_detail::skewed_mu_gain(response, blocks_, nd_, ne_, options_.gain_tolerance);
    points_.push_back({.w = w, .beta = beta});
    if (points_.size() == 1 || beta > points_[peak_].beta) {
      peak_ = points_.size() - 1;
      peak_response_ = response;
    }
    return beta;
  }
  double evaluate(double w) {
    return add(w, freqresp(loop_.P, Vector::Constant(1, w)).response[0]);
  }
  std::vector<UpperPoint>& points() { return points_; }
  double peak_frequency() const { return points_[peak_].w; }
  // mussv of the skewed loop at the peak (its β and ω): the perturbation of its lower bound.
  MussvResult peak_mu() const {
    const double beta = points_[peak_].beta;
    if (!std::isfinite(beta) || beta == 0.0) return {};
    return mussv(robust_detail::skewed(peak_response_, ne_, beta),
                 robust_detail::with_performance_block(blocks_, nd_, ne_), options_.mussv);
  }

 private:
  const UncertainModel& loop_;
  BlockStructure blocks_;
  Eigen::Index nd_, ne_;
  const WcgainOptions& options_;
  std::vector<UpperPoint> points_;
  std::size_t peak_ = 0;
  ComplexMatrix peak_response_;
};

std::vector<std::size_t> largest_local_maxima(const std::vector<UpperPoint>& grid, int count) {
  std::vector<std::size_t> peaks;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const bool left = k == 0 || grid[k].beta >= grid[k - 1].beta;
    const bool right = k + 1 == grid.size() || grid[k].beta >= grid[k + 1].beta;
    if (left && right && std::isfinite(grid[k].beta)) peaks.push_back(k);
  }
  std::sort(peaks.begin(), peaks.end(),
            [&](std::size_t a, std::size_t b) { return grid[a].beta > grid[b].beta; });
  if (peaks.size() > static_cast<std::size_t>(count)) peaks.resize(count);
  return peaks;
}

// The starts of the worst-parameter search: the centre, the nominal values, the vertices (few
// parameters) and the real part of the skewed-μ perturbation at the upper bound's peak.
std::vector<std::vector<double>> search_starts(const UncertainModel& plant,
                                               const MussvResult& peak_mu) {
  const std::size_t k = plant.parameters.size();
  std::vector<std::vector<double>> starts{std::vector<double>(k, 0.0)};
  std::vector<double> nominal;
  for (const UncertainParameter& p : plant.parameters) nominal.push_back(p.normalized(p.nominal));
  starts.push_back(nominal);
  if (k <= kMaxVertexParameters)
    for (std::size_t mask = 0; mask < (std::size_t{1} << k); ++mask) {
      std::vector<double> vertex(k);
      for (std::size_t i = 0; i < k; ++i) vertex[i] = (mask >> i) & 1 ? 1.0 : -1.0;
      starts.push_back(vertex);
    }
  if (peak_mu.Delta.size() > 0) {
    std::vector<double> delta;
    Eigen::Index at = 0;
    for (std::size_t i = 0; i < k; at += plant.repetitions[i], ++i)
      delta.push_back(peak_mu.Delta(at, at).real());
    starts.push_back(delta);
  }
  return starts;
}

// The parameters' worst values followed by the worst delays at them (robust_detail::worst_delays),
// one candidate per channel the delay equivalent to the skewed-μ perturbation at its peak.
std::vector<double> worst_delay_values(
    const UncertainModel& plant, std::vector<double> values, const MussvResult& peak_mu,
    double peak_frequency, const std::function<double(const std::vector<double>&)>& gain) {
  values.resize(values.size() + std::size_t(plant.delay_channels()), 0.0);
  std::vector<double> candidates;
  if (peak_mu.Delta.size() > 0)
    candidates = robust_detail::destabilizing_values(plant, peak_mu.Delta, peak_frequency).values;
  candidates.erase(
      candidates.begin(),
      candidates.begin() + std::ptrdiff_t(std::min(candidates.size(), plant.parameters.size())));
  return robust_detail::worst_delays(plant, std::move(values), gain, candidates);
}

}  // namespace

double WorstCaseGain::gap() const {
  if (std::isinf(lower) && std::isinf(upper)) return 1.0;
  return lower > 0.0 ? upper / lower : std::numeric_limits<double>::infinity();
}

WorstCaseGain wcgain(const UncertainModel& plant, const StateSpace& K,
                     const WcgainOptions& options) {
  const Eigen::Index R = plant.perturbation_size();
  const Eigen::Index ny = plant.P.ny() - R, nu = plant.P.nu() - R;
  const Eigen::Index nd = nu - K.ny(), ne = ny - K.nu();
  require(nd >= 1 && ne >= 1,
          "wcgain: K has {} inputs and {} outputs, the plant {} outputs and {} inputs (expected "
          "K: the last y -> the last u, leaving at least one input d and one output e for the "
          "channel)",
          K.nu(), K.ny(), ny, nu);
  require(options.gain_tolerance > 0.0 && options.gain_tolerance < 1.0,
          "wcgain: gain_tolerance is {} (expected in (0, 1))", options.gain_tolerance);
  require(options.peaks >= 0, "wcgain: peaks is {} (expected ≥ 0)", options.peaks);
  const UncertainModel loop{.P = robust_detail::negative_feedback_loop(plant.P, K),
                            .parameters = plant.parameters,
                            .repetitions = plant.repetitions,
                            .delays = plant.delays};
  require(stability(loop.P) == Stability::stable,
          "wcgain: the loop at the centres of the ranges is {} (expected stable)",
          to_string(stability(loop.P)));
  const auto closed = [&](const std::vector<double>& values) {
    return robust_detail::negative_feedback_loop(instantiate(plant, values), K);
  };
  const StateSpace nominal_loop = closed(nominal_values(plant));

  Vector w = options.frequencies;
  if (w.size() == 0) {
    const Vector grid = default_frequencies(nominal_loop, kWcgainDefaultPoints);
    w.resize(grid.size() + 1);
    w << 0.0, grid;
  }
  for (Eigen::Index k = 1; k < w.size(); ++k)
    require(w(k) > w(k - 1), "wcgain: frequencies must be ascending, w[{}] = {} after w[{}] = {}",
            k, w(k), k - 1, w(k - 1));
  const FrequencyResponse response = freqresp(loop.P, w);  // checks w finite and ≥ 0
  UpperBound upper(loop, nd, ne, options);
  for (Eigen::Index k = 0; k < w.size(); ++k) upper.add(w(k), response.response[k]);
  const std::vector<UpperPoint> grid = upper.points();
  for (const std::size_t k : largest_local_maxima(grid, options.peaks)) {
    const double a = grid[k == 0 ? 0 : k - 1].w, b = grid[std::min(k + 1, grid.size() - 1)].w;
    if (b > a)
      golden_section_maximum([&](double x) { return upper.evaluate(x); }, a, b, kPeakTolerance);
  }

  WorstCaseGain result;
  const MussvResult peak_mu = upper.peak_mu();
  const robust_detail::WorstParameters worst =
      robust_detail::worst_parameters(loop, search_starts(plant, peak_mu));
  for (std::size_t i = 0; i < plant.parameters.size(); ++i) {
    const UncertainParameter& p = plant.parameters[i];
    result.worst.push_back(std::clamp(p.value(worst.delta[i]), p.lower, p.upper));
  }
  if (!plant.delays.empty())
    result.worst = worst_delay_values(plant, result.worst, peak_mu, upper.peak_frequency(),
                                      [&](const std::vector<double>& values) {
                                        return norm_hinf(closed(values), kLoopNormTolerance).value;
                                      });
  // The lower bound from the plant itself at the worst values, not from the loop's LFT.
  const StateSpace worst_loop = closed(result.worst);
  const HinfNorm worst_norm = norm_hinf(worst_loop, kLoopNormTolerance);
  result.lower = worst_norm.value;
  result.lower_frequency = worst_norm.peak_frequency;
  // The upper bound where the worst plant peaks: there it is at least σ̄ of that plant.
  if (std::isfinite(result.lower_frequency) &&
      std::none_of(upper.points().begin(), upper.points().end(),
                   [&](const UpperPoint& p) { return p.w == result.lower_frequency; }))
    upper.evaluate(result.lower_frequency);
  const HinfNorm nominal_norm = norm_hinf(nominal_loop, kLoopNormTolerance);
  result.nominal = nominal_norm.value;
  result.nominal_frequency = nominal_norm.peak_frequency;

  std::vector<UpperPoint>& points = upper.points();
  std::stable_sort(points.begin(), points.end(),
                   [](const UpperPoint& a, const UpperPoint& b) { return a.w < b.w; });
  const Eigen::Index n = static_cast<Eigen::Index>(points.size());
  result.frequency.resize(n);
  result.upper_sigma.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    result.frequency(k) = points[static_cast<std::size_t>(k)].w;
    result.upper_sigma(k) = points[static_cast<std::size_t>(k)].beta;
  }
  Eigen::Index top = 0;
  result.upper = result.upper_sigma.maxCoeff(&top);
  result.upper_frequency = result.frequency(top);
  result.nominal_sigma = sigma(nominal_loop, result.frequency).sv.col(0);
  result.worst_sigma = sigma(worst_loop, result.frequency).sv.col(0);
  return result;
}

}  // namespace quell
