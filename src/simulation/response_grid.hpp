// Private to quell's simulation module: the check shared by impulse, step and initial.
#pragma once

#include <cmath>

#include "quell/base/error.hpp"
#include "quell/linalg/types.hpp"

namespace quell::detail {

// The excitation (impulse, step, initial state) acts at t = 0, as MATLAB assumes, so the grid
// must start there (to within the lsim grid tolerance of one step); lsim checks the rest.
inline void require_grid_from_zero(const Vector& t, const char* function) {
  require(t.size() >= 1, "{}: the time grid t is empty, expected at least one sample", function);
  for (Eigen::Index k = 0; k < t.size(); ++k)
    require(std::isfinite(t(k)), "{}: the time grid t must be finite, got t({}) = {}", function,
            k + 1, t(k));
  const double step = t.size() >= 2 ? t(1) - t(0) : 1.0;
  require(std::abs(t(0)) <= 1e-6 * std::abs(step),
          "{}: the time grid must start at t = 0, where the excitation acts; got t(0) = {}",
          function, t(0));
}

}  // namespace quell::detail
