// The measured records of an identification made ready for it (Ljung, System Identification,
// 2nd ed., §14.1: the data handling before the estimation): column selection, resampling onto a
// uniform grid (quell::resample_uniform), detrending (quell::detrend) and decimation with an
// anti-alias filter (quell::decimate).
#include "quell/identification/measured_experiments.hpp"

#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/signal/decimate.hpp"

namespace quell {
namespace {

// Relative agreement of two experiments' sample times (the CSV's printed digits).
constexpr double kSampleTimeTol = 1e-6;

}  // namespace

Matrix named_columns(const TimeSeries& record, const std::vector<std::string>& names,
                     const std::string& field, const std::string& source) {
  Matrix columns(record.samples(), Eigen::Index(names.size()));
  const auto& have = record.names();
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto it = std::find(have.begin(), have.end(), names[k]);
    require(it != have.end(), "{}: {} names '{}', which is not a column (the columns are: t, {})",
            source, field, names[k], fmt::join(have, ", "));
    columns.col(Eigen::Index(k)) = record.values().col(it - have.begin());
  }
  return columns;
}

MeasuredExperiments measured_experiments(std::span<const TimeSeries> records,
                                         std::span<const std::string> sources,
                                         const RecordColumns& columns,
                                         const RecordHandling& handling) {
  require(!records.empty() && records.size() == sources.size(),
          "measured_experiments: expected one source name per record (at least one), got {} "
          "records and {} names",
          records.size(), sources.size());
  require(handling.decimate >= 1, "decimate: expected a factor of at least 1, got {}",
          handling.decimate);
  MeasuredExperiments experiments;
  for (std::size_t e = 0; e < records.size(); ++e) {
    const std::string& source = sources[e];
    const TimeSeries record =
        handling.resample > 0.0 ? resample_uniform(records[e], handling.resample) : records[e];
    require(record.is_uniform(), "{}: expected uniform samples (at least 2)", source);
    double Ts = record.sample_time();
    Matrix u = named_columns(record, columns.inputs, columns.inputs_field, source);
    Matrix y = named_columns(record, columns.outputs, columns.outputs_field, source);
    if (handling.detrend) {
      u = detrend(u, *handling.detrend);
      y = detrend(y, *handling.detrend);
    }
    if (handling.decimate > 1) {
      u = decimate(u, handling.decimate);
      y = decimate(y, handling.decimate);
      Ts *= double(handling.decimate);
    }
    require(e == 0 || std::abs(Ts - experiments.Ts) <= kSampleTimeTol * experiments.Ts,
            "{}: sample time {} s, but {} has {} s: the experiments must share one", source, Ts,
            sources[0], experiments.Ts);
    experiments.Ts = Ts;
    experiments.u.push_back(std::move(u));
    experiments.y.push_back(std::move(y));
  }
  return experiments;
}

}  // namespace quell
