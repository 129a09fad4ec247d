// A measured frequency response as a table (what `quell tfestimate -o` writes; MATLAB's
// tfestimate H1, Bendat & Piersol, Random Data, 4th ed., §9.2): the frequency f (Hz) in the time
// column's place, then NAME_re, NAME_im (and NAME_coherence, ignored) per output, read into the
// frequencies and responses vector fitting takes (quell/identification/vector_fitting.hpp).
#pragma once

#include <string>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/time_series.hpp"

namespace quell {

struct MeasuredFrequencyResponse {
  std::vector<std::string> outputs;     // the NAMEs, in order
  Vector w;                             // rad/s, the table's frequencies within [fmin, fmax]
  std::vector<ComplexMatrix> response;  // per frequency, outputs × 1
};

// The outputs `outputs` of `table` (its time column the frequency in Hz; empty: every NAME with
// a NAME_re column) at the frequencies fmin ≤ f ≤ fmax (Hz). Throws InvalidArgument naming
// `source` for a table without NAME_re, NAME_im columns ("no NAME_re, NAME_im columns (the
// columns are: f, ...)"), a NAME whose parts are missing (named with `field`), or fmin ≥ fmax.
MeasuredFrequencyResponse frequency_response_table(const TimeSeries& table,
                                                   std::vector<std::string> outputs, double fmin,
                                                   double fmax, const std::string& field,
                                                   const std::string& source);

}  // namespace quell
