// Normalized RMS comparison of models against a reference response (thesis eq. 3-47, Tables
// 3.4–3.6).
#include "quell/simulation/compare_models.hpp"

#include <algorithm>
#include <set>

#include "quell/base/error.hpp"
#include "quell/signal/rms.hpp"

namespace quell {

TimeSeries channels_as(const TimeSeries& input, const std::vector<std::string>& wanted) {
  const auto count = std::ssize(wanted);
  const std::set<std::string> have(input.names().begin(), input.names().end());
  if (have == std::set<std::string>(wanted.begin(), wanted.end()) &&
      std::ssize(have) == input.channels()) {
    Matrix values(input.samples(), count);
    for (Eigen::Index j = 0; j < count; ++j)
      values.col(j) = input.values().col(input.channel(wanted[std::size_t(j)]));
    return TimeSeries(input.t(), std::move(values), wanted);
  }
  require(input.channels() == count,
          "the input has {} channels ({}) and the model {} inputs ({}): expected the same names "
          "or as many channels as inputs",
          input.channels(), fmt::join(input.names(), ", "), count, fmt::join(wanted, ", "));
  return TimeSeries(input.t(), input.values(), wanted);
}

ModelComparison compare_models(const TimeSeries& reference, const std::vector<StateSpace>& models,
                               const TimeSeries& input, std::string_view output, InputHold hold) {
  require(!models.empty(), "compare: no models to compare");
  const Vector ref = reference.values().col(reference.channel(output));
  ModelComparison result{Vector(std::ssize(models)), Vector()};
  for (std::size_t i = 0; i < models.size(); ++i) {
    const StateSpace& sys = models[i];
    try {
      const Eigen::Index k = sys.output_index(output);
      const TimeSeries y = lsim(sys, channels_as(input, sys.input_names()), {.hold = hold});
      result.rms(Eigen::Index(i)) = rms_difference(resample(y, reference.t()).values().col(k), ref);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(fmt::format("compare: model {}: {}", i + 1, e.what()));
    }
  }
  // Every model equal to the reference: nothing to normalize by.
  result.normalized_rms = result.rms.maxCoeff() > 0.0 ? normalized_by_max(result.rms) : result.rms;
  return result;
}

}  // namespace quell
