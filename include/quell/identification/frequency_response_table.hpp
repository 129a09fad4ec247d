// A measured frequency response as a table (the FRF file of quell fitfrf, docs/cli.md): a
// frequency column f in Hz, then per output NAME_re and NAME_im (tfestimate's H1; a column
// NAME_coherence may follow and is not used), made into the samples vector_fitting fits.
//
//   const TimeSeries table = read_csv("frf.csv", "f");
//   const FrequencyResponseTable frf = frequency_response_table(table, {}, 0.0, 40.0, "frf.csv");
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "quell/linalg/types.hpp"
#include "quell/lti/time_series.hpp"

namespace quell {

struct FrequencyResponseTable {
  std::vector<std::string> outputs;     // NAME of each row of a response
  Vector f;                             // Hz, the table's frequencies in [fmin, fmax]
  std::vector<ComplexMatrix> response;  // per frequency, outputs.size() × 1: NAME_re + j NAME_im
};

// The outputs `outputs` of `table` (its time column holds the frequencies; empty `outputs`:
// every NAME with both NAME_re and NAME_im, in column order) at the frequencies in
// [fmin, fmax]. Throws InvalidArgument naming `source` when there is no such output, a NAME_re
// or NAME_im column is missing (listing the columns), or fmin ≥ fmax.
FrequencyResponseTable frequency_response_table(
    const TimeSeries& table, std::vector<std::string> outputs, double fmin = 0.0,
    double fmax = std::numeric_limits<double>::infinity(), std::string_view source = "<table>");

}  // namespace quell
