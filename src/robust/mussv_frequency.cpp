// μ bounds over frequency: quell::mussv at each point of a grid of M(jω) (quell::freqresp, the
// residue form for modal models), then a golden-section search (Kiefer 1953) on the largest
// local maxima of the upper bound between their grid neighbours (Packard & Doyle, Automatica 29,
// 1993, §10: the peak over ω is what robust stability needs).
#include "quell/robust/mussv_frequency.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/golden_section.hpp"

namespace quell {
namespace {

struct FrequencyPoint {
  double w = 0.0, upper = 0.0, lower = 0.0;
};

class Sweep {
 public:
  Sweep(const StateSpace& M, const BlockStructure& blocks, const MussvOptions& options)
      : M_(M), blocks_(blocks), options_(options) {}

  void add(double w, const ComplexMatrix& response) {
    MussvResult r = mussv(response, blocks_, options_);
    points_.push_back({.w = w, .upper = r.upper, .lower = r.lower});
    if (points_.size() == 1 || r.lower > worst_.lower) {
      worst_ = std::move(r);
      worst_w_ = w;
    }
  }
  double evaluate(double w) {
    add(w, freqresp(M_, Vector::Constant(1, w)).response[0]);
    return points_.back().upper;
  }
  std::vector<FrequencyPoint>& points() { return points_; }
  MussvResult& worst() { return worst_; }
  double worst_w() const { return worst_w_; }

 private:
  const StateSpace& M_;
  const BlockStructure& blocks_;
  const MussvOptions& options_;
  std::vector<FrequencyPoint> points_;
  MussvResult worst_;
  double worst_w_ = 0.0;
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
  Sweep sweep(M, blocks, options.mussv);
  for (Eigen::Index k = 0; k < w.size(); ++k) sweep.add(w(k), response.response[k]);
  const std::vector<FrequencyPoint> grid = sweep.points();
  for (const std::size_t k : local_maxima(grid, options.peaks)) {
    const double a = grid[k == 0 ? 0 : k - 1].w, b = grid[std::min(k + 1, grid.size() - 1)].w;
    if (b > a)
      golden_section_maximum([&](double x) { return sweep.evaluate(x); }, a, b,
                             options.peak_tolerance);
  }
  std::vector<FrequencyPoint>& points = sweep.points();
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
  result.peak_lower = sweep.worst().lower;
  result.peak_lower_frequency = sweep.worst_w();
  result.worst = std::move(sweep.worst());
  return result;
}

}  // namespace quell
