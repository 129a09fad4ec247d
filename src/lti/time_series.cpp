#include "quell/lti/time_series.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "quell/base/error.hpp"
#include "quell/lti/state_space.hpp"

namespace quell {

TimeSeries::TimeSeries(Vector t, Matrix values, std::vector<std::string> names)
    : t_(std::move(t)), values_(std::move(values)), names_(std::move(names)) {
  require(t_.size() > 0, "time series: expected at least one sample, got none");
  require(values_.rows() == t_.size(), "time series: {} time samples but {} rows of values",
          t_.size(), values_.rows());
  require(std::ssize(names_) == values_.cols(), "time series: {} channels but {} names",
          values_.cols(), names_.size());
  for (Eigen::Index k = 0; k < t_.size(); ++k) {
    require(std::isfinite(t_(k)), "time series: t at sample {} is {}, expected a finite number",
            k + 1, t_(k));
    if (k > 0)
      require(t_(k) > t_(k - 1),
              "time series: t must increase strictly, but t = {} at sample {} follows t = {}",
              t_(k), k + 1, t_(k - 1));
    for (Eigen::Index j = 0; j < values_.cols(); ++j)
      require(std::isfinite(values_(k, j)),
              "time series: channel '{}' at sample {} is {}, expected a finite number", names_[j],
              k + 1, values_(k, j));
  }
  for (const auto& name : names_) require(!name.empty(), "time series: empty channel name");
}

TimeSeries::TimeSeries(Vector t, Matrix values, std::string_view prefix)
    : TimeSeries(std::move(t), values, numbered_names(prefix, values.cols())) {}

double TimeSeries::sample_time() const {
  require(samples() >= 2, "time series: a sample time needs at least two samples, got {}",
          samples());
  return (t_(samples() - 1) - t_(0)) / static_cast<double>(samples() - 1);
}

bool TimeSeries::is_uniform(double rtol) const {
  if (samples() < 2) return false;
  const double h = sample_time();
  for (Eigen::Index k = 1; k < samples(); ++k)
    if (std::abs((t_(k) - t_(k - 1)) - h) > rtol * h) return false;
  return true;
}

TimeSeries::Index TimeSeries::channel(std::string_view name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  require(it != names_.end(), "time series: no channel named '{}' (the channels are: {})", name,
          fmt::join(names_, ", "));
  return it - names_.begin();
}

TimeSeries resample(const TimeSeries& series, const Vector& t) {
  const Vector& ts = series.t();
  const double first = ts(0), last = ts(ts.size() - 1);
  const double slack = 1e-9 * std::max(last - first, std::abs(first) + std::abs(last));
  Matrix values(t.size(), series.channels());
  Eigen::Index j = 0;  // the sample interval [j, j + 1] that holds t(k)
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    require(t(k) >= first - slack && t(k) <= last + slack,
            "resample: t = {} (sample {}) is outside the series' span [{}, {}]", t(k), k + 1, first,
            last);
    while (j + 1 < ts.size() - 1 && ts(j + 1) <= t(k)) ++j;
    if (ts.size() == 1) {
      values.row(k) = series.values().row(0);
      continue;
    }
    const double w = std::clamp((t(k) - ts(j)) / (ts(j + 1) - ts(j)), 0.0, 1.0);
    values.row(k) = (1 - w) * series.values().row(j) + w * series.values().row(j + 1);
  }
  return TimeSeries(t, std::move(values), series.names());
}

TimeSeries resample_uniform(const TimeSeries& series, double fs) {
  require(std::isfinite(fs) && fs > 0.0, "resample: the rate fs must be positive, got {}", fs);
  require(series.samples() >= 2, "resample: a series of {} sample has no span to resample",
          series.samples());
  const double first = series.t()(0), span = series.t()(series.samples() - 1) - first;
  const double steps = std::floor(span * fs + 1e-9);  // checked before it becomes an Index
  require(steps < double(kMaxResampledSamples),
          "resample: {} s at {} Hz would be {:.4g} samples, more than the limit of {}", span, fs,
          steps + 1, kMaxResampledSamples);
  const Eigen::Index samples = Eigen::Index(steps) + 1;
  const Vector grid =
      (Vector::LinSpaced(samples, 0.0, double(samples - 1)).array() / fs + first).matrix();
  return resample(series, grid);
}

}  // namespace quell
