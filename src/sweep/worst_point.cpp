// The worst point of a sweep for one quantity: the extreme over the points that have a value,
// the first in the export's order (swept values, then point) among equals.
#include "quell/sweep/worst_point.hpp"

#include "quell/sweep/csv_export.hpp"

namespace quell::sweep {

std::optional<WorstPoint> worst_point(const std::vector<PointRecord>& records,
                                      const SweepQuantity& quantity) {
  const PointRecord* worst = nullptr;
  double worst_value = 0.0;
  for (const PointRecord& r : records) {
    const std::optional<double> v = quantity.value(r);
    if (!v) continue;
    const bool worse = quantity.worse == Worse::higher ? *v > worst_value : *v < worst_value;
    if (worst == nullptr || worse || (*v == worst_value && exported_before(r, *worst))) {
      worst = &r;
      worst_value = *v;
    }
  }
  if (worst == nullptr) return std::nullopt;
  return WorstPoint{.point = worst->point, .swept = worst->swept, .value = worst_value};
}

}  // namespace quell::sweep
