// A histogram of sampled values with Sturges's number of equal-width bins (H. A. Sturges, "The
// choice of a class interval", J. Am. Stat. Assoc. 21, 1926: k = ⌈log₂ n⌉ + 1), for the report's
// distributions over Monte-Carlo samples (the robust stage's RMS of the performance output).
#pragma once

#include <vector>

#include "quell/linalg/types.hpp"

namespace quell::study {

struct Histogram {
  Vector edges;   // bins + 1 ascending edges, from the smallest value to the largest
  Vector counts;  // per bin the number of values in [edges(i), edges(i + 1)), the last closed
};

// The histogram of the finite values (NaN and ±inf left out; empty edges and counts for none). All
// values equal: one bin of width max(|value|, 1)·1e-6 about them.
Histogram histogram(const std::vector<double>& values);

}  // namespace quell::study
