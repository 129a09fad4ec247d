// Local maxima of a sampled spectrum with quadratic interpolation of the peak (J. O. Smith,
// "Spectral Audio Signal Processing", W3K Publishing 2011, "Quadratic Interpolation of Spectral
// Peaks").
#include "quell/signal/spectrum_peaks.hpp"

#include <algorithm>

#include "quell/base/error.hpp"

namespace quell {
namespace {

using Eigen::Index;

void check(const Eigen::Ref<const Eigen::VectorXd>& f, const Eigen::Ref<const Eigen::VectorXd>& y) {
  require(f.size() == y.size(), "spectrum peaks: {} frequencies but {} values", f.size(), y.size());
  require(y.size() >= 3, "spectrum peaks: expected ≥ 3 samples, got {}", y.size());
  require(f.allFinite() && y.allFinite(), "spectrum peaks: non-finite frequency or value");
  for (Index k = 1; k < f.size(); ++k)
    require(f(k) > f(k - 1), "spectrum peaks: frequencies not increasing at sample {} ({} ≤ {})", k,
            f(k), f(k - 1));
}

// The vertex of the parabola through the maximum y(i) and its neighbours.
SpectrumPeak interpolate(const Eigen::Ref<const Eigen::VectorXd>& f,
                         const Eigen::Ref<const Eigen::VectorXd>& y, Index i) {
  const double a = y(i - 1), b = y(i), c = y(i + 1);
  const double curvature = a - 2.0 * b + c;  // < 0 at a strict maximum, 0 only on a flat line
  const double p = curvature == 0.0 ? 0.0 : 0.5 * (a - c) / curvature;
  const double spacing = 0.5 * (f(i + 1) - f(i - 1));
  return {f(i) + p * spacing, b - 0.25 * (a - c) * p, i};
}

}  // namespace

std::vector<SpectrumPeak> find_spectrum_peaks(const Eigen::Ref<const Eigen::VectorXd>& f,
                                              const Eigen::Ref<const Eigen::VectorXd>& y,
                                              const PeakOptions& options) {
  check(f, y);
  std::vector<SpectrumPeak> peaks;
  for (Index i = 1; i + 1 < y.size(); ++i) {
    if (!(y(i) > y(i - 1) && y(i) > options.threshold)) continue;
    Index end = i;  // the last sample of a flat top starting at i
    while (end + 1 < y.size() && y(end + 1) == y(i)) ++end;
    if (end + 1 < y.size() && y(end + 1) < y(i)) peaks.push_back(interpolate(f, y, i));
  }
  std::stable_sort(peaks.begin(), peaks.end(),
                   [](const SpectrumPeak& l, const SpectrumPeak& r) { return l.value > r.value; });
  if (options.max_peaks > 0 && peaks.size() > static_cast<std::size_t>(options.max_peaks))
    peaks.resize(static_cast<std::size_t>(options.max_peaks));
  return peaks;
}

}  // namespace quell
