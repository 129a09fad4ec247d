// μ bounds over frequency: quell::mussv at each point of a grid of M(jω) (quell::freqresp, the
// residue form for modal models), then a golden-section search (Kiefer 1953) on the largest
// local maxima of the upper bound between their grid neighbours (Packard & Doyle, Automatica 29,
// 1993, §10: the peak over ω is what robust stability needs). The upper bound is computed
// everywhere first; the power-iteration lower bound (most of the cost) then runs from the
// largest upper bound down and only where the upper bound exceeds the best lower bound found:
// elsewhere lower ≤ μ ≤ upper ≤ peak_lower, so it cannot raise the peak (Young & Doyle, IEEE
// TAC 42, 1997, use the same envelope argument for the peak's gap).
#include "quell/robust/mussv_frequency.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/golden_section.hpp"
#include "robust/mu_bounds.hpp"

namespace quell {
namespace {

struct FrequencyPoint {
  double w = 0.0, upper = 0.0, lower = 0.0;
  ComplexMatrix response;
};

// The upper bound at each point, the responses kept for the lower bound's pass.
class Sweep {
 public:
  Sweep(const StateSpace& M, const BlockStructure& blocks) : M_(M), blocks_(blocks) {}

  void add(double w, const ComplexMatrix& response) {
    points_.push_back(
        {.w = w, .upper = robust_detail::mu_upper_bound(response, blocks_), .response = response});
  }
  double evaluate(double w) {
    add(w, freqresp(M_, Vector::Constant(1, w)).response[0]);
    return points_.back().upper;
  }
  std::vector<FrequencyPoint>& points() { return points_; }

 private:
  const StateSpace& M_;
  const BlockStructure& blocks_;
  std::vector<FrequencyPoint> points_;
};

// The indices of the grid's local maxima of the upper bound, largest first, at most `count`.
std::vector<std::size_t> local_maxima(const std::vector<FrequencyPoint>& grid, int count) {
  std::vector<std::size_t> peaks;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const bool left = k == 0 || grid[k].upper >= grid[k - 1].upper;
    const bool right = k + 1 == grid.size() || grid[k].upper >= grid[k + 1].upper;
    if (left && right) peaks.push_back(k);
  }
  std::sort(peaks.begin(), peaks.end(),
            [&](std::size_t a, std::size_t b) { return grid[a].upper > grid[b].upper; });
  if (peaks.size() > static_cast<std::size_t>(count)) peaks.resize(count);
  return peaks;
}

}  // namespace

double MussvFrequencyResult::gap() const {
  return peak_lower > 0.0 ? peak_upper / peak_lower : std::numeric_limits<double>::infinity();
}

MussvFrequencyResult mussv_frequency(const StateSpace& M, const BlockStructure& blocks,
                                     const Vector& w, const MussvFrequencyOptions& options) {
  check_block_structure(blocks, M.ny(), M.nu(), "mussv_frequency: M");
  require(w.size() >= 1, "mussv_frequency: no frequencies (expected at least one)");
  for (Eigen::Index k = 1; k < w.size(); ++k)
    require(w(k) > w(k - 1),
            "mussv_frequency: frequencies must be ascending, w[{}] = {} after w[{}] = {}", k, w(k),
            k - 1, w(k - 1));
  require(options.peaks >= 0, "mussv_frequency: peaks is {} (expected ≥ 0)", options.peaks);
  require(options.peak_tolerance > 0.0, "mussv_frequency: peak_tolerance is {} (expected > 0)",
          options.peak_tolerance);
  const FrequencyResponse response = freqresp(M, w);  // checks w finite and ≥ 0
  Sweep sweep(M, blocks);
  for (Eigen::Index k = 0; k < w.size(); ++k) sweep.add(w(k), response.response[k]);
  const std::vector<FrequencyPoint> grid = sweep.points();
  for (const std::size_t k : local_maxima(grid, options.peaks)) {
    const double a = grid[k == 0 ? 0 : k - 1].w, b = grid[std::min(k + 1, grid.size() - 1)].w;
    if (b > a)
      golden_section_maximum([&](double x) { return sweep.evaluate(x); }, a, b,
                             options.peak_tolerance);
  }
  std::vector<FrequencyPoint>& points = sweep.points();
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return points[a].upper > points[b].upper; });
  MussvResult worst;
  double worst_w = 0.0;
  bool found = false;
  for (const std::size_t k : order) {
    FrequencyPoint& p = points[k];
    if (!options.lower_everywhere && found && p.upper <= worst.lower) continue;
    MussvResult r = mussv(p.response, blocks, options.mussv);
    p.upper = r.upper;
    p.lower = r.lower;
    if (!found || r.lower > worst.lower) {
      worst = std::move(r);
      worst_w = p.w;
      found = true;
    }
  }
  std::stable_sort(points.begin(), points.end(),
                   [](const FrequencyPoint& a, const FrequencyPoint& b) { return a.w < b.w; });
  MussvFrequencyResult result;
  const Eigen::Index n = static_cast<Eigen::Index>(points.size());
  result.frequency.resize(n);
  result.upper.resize(n);
  result.lower.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const FrequencyPoint& p = points[static_cast<std::size_t>(k)];
    result.frequency(k) = p.w;
    result.upper(k) = p.upper;
    result.lower(k) = p.lower;
  }
  Eigen::Index top = 0;
  result.peak_upper = result.upper.maxCoeff(&top);
  result.peak_upper_frequency = result.frequency(top);
  result.peak_lower = worst.lower;
  result.peak_lower_frequency = worst_w;
  result.worst = std::move(worst);
  return result;
}

}  // namespace quell
