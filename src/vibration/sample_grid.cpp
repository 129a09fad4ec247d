// The sample grid of the excitation generators: MATLAB's t = 0:1/fs:duration.
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/vibration/excitation.hpp"

namespace quell {

namespace {
constexpr double max_samples = 1e9;  // 8 GB of doubles: a typo, not a study
}  // namespace

Vector sample_times(const SampleGrid& grid) {
  require(std::isfinite(grid.fs) && grid.fs > 0.0, "excitation: fs must be > 0 Hz, got {}",
          grid.fs);
  require(std::isfinite(grid.duration) && grid.duration >= 0.0,
          "excitation: duration must be ≥ 0 s, got {}", grid.duration);
  const double last = std::round(grid.duration * grid.fs);
  require(last < max_samples, "excitation: duration·fs = {} samples, expected fewer than {}",
          last + 1.0, max_samples);
  const auto samples = static_cast<Eigen::Index>(last) + 1;
  Vector t(samples);
  for (Eigen::Index k = 0; k < samples; ++k) t(k) = static_cast<double>(k) / grid.fs;
  return t;
}

}  // namespace quell
