// The worst point of a sweep for one quantity (docs/sweep.md "Report"): the largest value of a
// quantity that is worse higher, the smallest of one worse lower, over the points where it has
// a value. Ties go to the first in the order of the CSV export (by the swept values).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "quell/sweep/point_record.hpp"
#include "quell/sweep/sweep_quantity.hpp"

namespace quell::sweep {

struct WorstPoint {
  std::int64_t point = 0;     // the row of the grid
  std::vector<double> swept;  // its swept values
  double value = 0.0;         // the quantity there (±inf kept: an unstable loop's peak)
};

// None when no record has a value of `quantity`.
std::optional<WorstPoint> worst_point(const std::vector<PointRecord>& records,
                                      const SweepQuantity& quantity);

}  // namespace quell::sweep
