// A swept variable of `quell sweep` (docs/sweep.md): a numeric field of the case file named by
// its dotted path, and the values it takes. Written PATH=LIST, LIST either a range a:step:b (the
// colon operator of MATLAB: a, a + step, … while not past b) or a list v1,v2,…; either may end in
// `deg`, values in degrees converted to radians (for the fields the case takes in radians).
//
//   const quell::sweep::SweepVariable v =
//   quell::sweep::parse_sweep_variable("model.zeta=0.01:0.01:0.05");
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace quell::sweep {

// The most values one variable, or one grid, may have (a guard against a mistyped step).
inline constexpr std::size_t kMaxSweepPoints = 10'000'000;

struct SweepVariable {
  std::string path;            // "model.zeta", "excitation.sines[0][1]" (docs/sweep.md)
  std::vector<double> values;  // in the order written (a range: increasing or decreasing), ≥ 1
  bool range = false;          // written a:step:b: Monte Carlo samples uniformly in [low, high]
  double low = 0.0;            // the smallest of values
  double high = 0.0;           // the largest of values
  std::string text;            // PATH=LIST as written
};

// Parses PATH=LIST. Throws InvalidArgument naming the text for: no '=' or an empty PATH, an
// entry that is not a finite number ("'x' is not a number"), a step of 0, an empty range (b
// before a in the direction of the step: "empty range"), more than kMaxSweepPoints values.
SweepVariable parse_sweep_variable(std::string_view text);

}  // namespace quell::sweep
