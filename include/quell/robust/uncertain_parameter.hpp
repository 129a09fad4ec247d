// An uncertain real parameter (MATLAB ureal): a nominal value and a range, normalized so that
// δ ∈ [−1, 1] spans the range linearly (Zhou, Doyle & Glover, "Robust and Optimal Control", 1996,
// §10.2: parametric uncertainty as δ ∈ [−1, 1] in an LFT).
#pragma once

#include <string>

namespace quell {

struct UncertainParameter {
  std::string name;
  double nominal = 0.0, lower = 0.0, upper = 0.0;  // lower < upper, nominal in [lower, upper]

  double center() const { return 0.5 * (lower + upper); }
  double half_range() const { return 0.5 * (upper - lower); }
  double value(double delta) const { return center() + delta * half_range(); }
  double normalized(double value) const { return (value - center()) / half_range(); }
};

// A parameter in [lower, upper]. Throws InvalidArgument naming the parameter for an empty name,
// non-finite numbers, an empty or inverted range (lower ≥ upper) or a nominal outside it.
UncertainParameter uncertain_range(std::string name, double nominal, double lower, double upper);

// nominal ± percent·|nominal|/100 (MATLAB ureal(name, nominal, 'Percentage', percent)). Throws
// as uncertain_range, also for percent ≤ 0 or a zero nominal (an empty range).
UncertainParameter uncertain_percent(std::string name, double nominal, double percent);

}  // namespace quell
