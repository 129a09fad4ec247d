// Removal of a trend from sampled signals, as MATLAB detrend(x, 0 | 1) and scipy.signal.detrend
// (type 'constant' | 'linear'): the least-squares fit of a constant or of a line in the sample
// index, subtracted from each column.
#pragma once

#include <Eigen/Core>
#include <string>

namespace quell {

enum class Trend {
  mean,    // subtract the column's mean
  linear,  // subtract the column's least-squares line a + b·k (k the sample index)
};

// Each column of x (samples × channels) minus its trend. The line's slope is
// b = Σ (k − k̄) x_k / Σ (k − k̄)², its value at k̄ the mean. Throws InvalidArgument for an empty or
// non-finite x, and for a linear trend of a single sample.
Eigen::MatrixXd detrend(const Eigen::Ref<const Eigen::MatrixXd>& x, Trend trend);

// "mean" | "linear" (InvalidArgument otherwise, naming the accepted words).
Trend parse_trend(const std::string& name);

}  // namespace quell
