// The model comparison of thesis sections 3.9–3.11 (Tables 3.4–3.6): each model's response to
// the same input against a reference response (the Newmark "FEA transient"), as the RMS of the
// difference (thesis eq. 3-47) and that RMS normalized by the worst model's.
#pragma once

#include <string_view>
#include <vector>

#include "quell/lti/state_space.hpp"
#include "quell/lti/time_series.hpp"
#include "quell/simulation/time_response.hpp"

namespace quell {

struct ModelComparison {
  Vector rms;             // per model: RMS of (model − reference) at the output
  Vector normalized_rms;  // rms / max(rms): the worst model is 1
};

// Simulates each model (lsim with `hold`) on the time grid of `input` — whose channels are the
// models' inputs, matched by name when the names agree as a set, else by position — takes its
// output `output`, interpolates it linearly onto the reference's time grid (which must lie within
// the input's span) and compares it with the reference's channel `output`. Throws
// InvalidArgument naming the model (by its position, 1-based) or the channel that does not fit.
ModelComparison compare_models(const TimeSeries& reference, const std::vector<StateSpace>& models,
                               const TimeSeries& input, std::string_view output,
                               InputHold hold = InputHold::foh);

// `input` with its channels as the signals `names` (a model's inputs, in order): by name when the
// names agree as a set, else by position when the counts agree (then renamed). Throws
// InvalidArgument otherwise, listing both.
TimeSeries channels_as(const TimeSeries& input, const std::vector<std::string>& names);

}  // namespace quell
