// The Hampel identifier (Pearson, IEEE Trans. Control Syst. Technol. 10(1), 2002, §IV; Davies &
// Gather, J. Amer. Statist. Assoc. 88, 1993) on consecutive blocks of 2k + 1 samples, medians by
// std::nth_element: O(N) for the column, not O(N k) for a window moved sample by sample
// (1e5 samples × 3 columns: 0.39 s of CPU with the moving window).
#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/signal/sample_checks.hpp"

namespace quell {
namespace {

// 1.4826 · MAD estimates σ for Gaussian samples (1/Φ⁻¹(3/4)).
constexpr double kMadToDeviation = 1.4826;

double median(std::vector<double>& values) {
  const auto middle = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// The smallest positive difference between two values of x (0 if all are equal).
double quantization_step(const Eigen::Ref<const Eigen::VectorXd>& x) {
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  double step = 0.0;
  for (std::size_t k = 1; k < sorted.size(); ++k)
    if (const double gap = sorted[k] - sorted[k - 1]; gap > 0.0 && (step == 0.0 || gap < step))
      step = gap;
  return step;
}

// Each block of 2k + 1 samples (a remainder of at most k samples joins the last block) against
// its own median and MAD.
std::vector<Eigen::Index> outliers_of(const Eigen::Ref<const Eigen::VectorXd>& x,
                                      const HampelOptions& options) {
  const double step = quantization_step(x);
  const Eigen::Index width = 2 * options.half_window + 1;
  std::vector<Eigen::Index> samples;
  std::vector<double> window, deviations;
  for (Eigen::Index first = 0; first < x.size();) {
    Eigen::Index last = std::min(first + width, x.size());
    if (x.size() - last <= options.half_window) last = x.size();
    window.assign(x.data() + first, x.data() + last);
    const double m = median(window);
    deviations.resize(window.size());
    std::transform(window.begin(), window.end(), deviations.begin(),
                   [m](double v) { return std::abs(v - m); });
    const double scale = std::max(kMadToDeviation * median(deviations), step);
    for (Eigen::Index i = first; i < last; ++i)
      if (std::abs(x(i) - m) > options.threshold * scale) samples.push_back(i);
    first = last;
  }
  return samples;
}

}  // namespace

std::vector<Outliers> find_outliers(const Eigen::Ref<const Eigen::MatrixXd>& x,
                                    const HampelOptions& options) {
  require(options.half_window >= 1, "find_outliers: half_window must be >= 1, got {}",
          options.half_window);
  require(options.threshold > 0.0, "find_outliers: threshold must be > 0, got {}",
          options.threshold);
  require(x.allFinite(), "find_outliers: the samples must be finite");
  std::vector<Outliers> found;
  for (Eigen::Index j = 0; j < x.cols(); ++j)
    if (std::vector<Eigen::Index> samples = outliers_of(x.col(j), options); !samples.empty())
      found.push_back({j, std::move(samples)});
  return found;
}

}  // namespace quell
