// Sturges's rule (J. Am. Stat. Assoc. 21, 1926): k = ⌈log₂ n⌉ + 1 equal-width bins over the range.
#include "quell/study/histogram.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace quell::study {
namespace {

// The width of the one bin of values that are all equal, relative to max(|value|, 1).
constexpr double kDegenerateWidth = 1e-6;

}  // namespace

Histogram histogram(const std::vector<double>& values) {
  std::vector<double> finite;
  std::copy_if(values.begin(), values.end(), std::back_inserter(finite),
               [](double v) { return std::isfinite(v); });
  if (finite.empty()) return {};
  const auto [lo, hi] = std::minmax_element(finite.begin(), finite.end());
  const double low = *lo, high = *hi;
  const Eigen::Index bins =
      high > low ? Eigen::Index(std::ceil(std::log2(double(finite.size())))) + 1 : 1;
  const double half = 0.5 * kDegenerateWidth * std::max(std::abs(low), 1.0);
  Histogram h{.edges = high > low ? Vector(Vector::LinSpaced(bins + 1, low, high))
                                  : Vector((Vector(2) << low - half, high + half).finished()),
              .counts = Vector::Zero(bins)};
  const double width = (h.edges(bins) - h.edges(0)) / double(bins);
  for (const double v : finite) {
    const auto bin = Eigen::Index(std::floor((v - h.edges(0)) / width));
    h.counts(std::clamp<Eigen::Index>(bin, 0, bins - 1)) += 1.0;
  }
  return h;
}

}  // namespace quell::study
