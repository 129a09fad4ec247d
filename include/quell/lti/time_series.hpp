// TimeSeries: sampled signals on a common time grid, one column per channel.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "quell/linalg/types.hpp"

namespace quell {

// Invariants (checked by the constructor, InvalidArgument otherwise): at least one sample,
// t strictly increasing and finite, values is samples × channels and finite, one non-empty
// name per channel.
class TimeSeries {
 public:
  using Index = Eigen::Index;

  TimeSeries(Vector t, Matrix values, std::vector<std::string> names);
  // Names default to prefix1..prefixN.
  TimeSeries(Vector t, Matrix values, std::string_view prefix = "u");

  const Vector& t() const { return t_; }
  const Matrix& values() const { return values_; }
  const std::vector<std::string>& names() const { return names_; }
  Index samples() const { return t_.size(); }
  Index channels() const { return values_.cols(); }

  // True when the grid is uniform to within rtol of its mean step (and has ≥ 2 samples).
  bool is_uniform(double rtol = 1e-6) const;
  // Mean step (t_end − t_0)/(N − 1); throws InvalidArgument for a single sample.
  double sample_time() const;
  // Position of channel `name`; throws InvalidArgument listing the channels.
  Index channel(std::string_view name) const;

 private:
  Vector t_;
  Matrix values_;
  std::vector<std::string> names_;
};

// The series at times `t` (ascending, within [t_0, t_end] of `series` up to 1e-9 of its span),
// linearly interpolated between samples; exact at coinciding samples. Throws InvalidArgument
// naming the first time outside the span.
TimeSeries resample(const TimeSeries& series, const Vector& t);

// The most samples resample_uniform makes (80 MB per channel; 28 min at 6 kHz).
inline constexpr Eigen::Index kMaxResampledSamples = 10'000'000;

// The series on the uniform grid t₀ + k/fs (k = 0, 1, ... while within t_end, up to 1e-9 of a
// step): uneven samples (a microcontroller's jittery timestamps) made uniform by resample's linear
// interpolation, exact for a signal linear between samples; its error for a smooth signal is at
// most h²/8 · max|x″| (h the largest original step). Throws InvalidArgument for fs ≤ 0 (or not
// finite), a series of fewer than 2 samples, and a grid of more than kMaxResampledSamples (a
// time column that jumps to 1e12 s must not ask for petabytes).
TimeSeries resample_uniform(const TimeSeries& series, double fs);

}  // namespace quell
