// The measured records of an identification made ready for it (what MATLAB's iddata, detrend and
// resample do for a test engineer; Ljung, System Identification, 2nd ed., §14.1): the named input
// and output columns of each record (one record per experiment), uneven samples (the Arduino's
// jittery 148 Hz) resampled onto a uniform grid, each column's mean or linear trend removed, and
// the samples decimated behind a zero-phase anti-alias filter — in that order.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "quell/lti/time_series.hpp"
#include "quell/signal/detrend.hpp"

namespace quell {

struct RecordHandling {
  double resample = 0.0;  // Hz: resample_uniform at this rate; 0: the samples must be uniform
  std::optional<Trend> detrend;  // none: keep the trend
  Eigen::Index decimate = 1;     // keep every R-th sample after decimate's fir1(30, 1/R)
};

// The columns of a record an identification uses, and the names of the fields that gave them
// (for the messages: "--inputs" on the command line, "identify.inputs" in a case file).
struct RecordColumns {
  std::vector<std::string> inputs, outputs;
  std::string inputs_field = "inputs", outputs_field = "outputs";
};

struct MeasuredExperiments {
  std::vector<Matrix> u, y;  // per experiment: samples × inputs, samples × outputs
  double Ts = 0.0;           // the common sample time after the handling, s
};

// The columns `names` of `record` side by side (samples × names). Throws InvalidArgument
// "SOURCE: FIELD names 'X', which is not a column (the columns are: t, ...)".
Matrix named_columns(const TimeSeries& record, const std::vector<std::string>& names,
                     const std::string& field, const std::string& source);

// Each record (sources[e] names it in messages; as many sources as records, at least one)
// handled as above. Throws InvalidArgument naming the source for a missing column, uneven
// samples without `resample` ("expected uniform samples"), experiments whose sample times differ
// after the handling, decimate < 1, and as resample_uniform, detrend and decimate.
MeasuredExperiments measured_experiments(std::span<const TimeSeries> records,
                                         std::span<const std::string> sources,
                                         const RecordColumns& columns,
                                         const RecordHandling& handling);

}  // namespace quell
