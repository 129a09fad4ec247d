// Piecewise-linear interpolation on a strictly increasing axis (the look-up tables of the motor
// files): the bracketing interval and the fraction within it, no allocation.
#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace quell::hardware::detail {

// x lies in [axis(i), axis(i + 1)] at fraction t ∈ [0, 1], after clamping x to the axis.
struct Bracket {
  Eigen::Index i = 0;
  double t = 0.0;
};

inline Bracket bracket(const Eigen::VectorXd& axis, double x) {
  const Eigen::Index last = axis.size() - 1;
  if (!(x > axis[0])) return {0, 0.0};
  if (!(x < axis[last])) return {last - 1, 1.0};
  const double* begin = axis.data();
  const Eigen::Index upper = std::upper_bound(begin, begin + axis.size(), x) - begin;
  const Eigen::Index i = upper - 1;
  return {i, (x - axis[i]) / (axis[i + 1] - axis[i])};
}

// The linear interpolant of values (on the bracket's axis).
inline double interpolate(const Eigen::VectorXd& values, const Bracket& b) {
  return (1.0 - b.t) * values[b.i] + b.t * values[b.i + 1];
}

}  // namespace quell::hardware::detail
