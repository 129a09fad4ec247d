// The options of the fixed-point code that `quell codegen` and `quell pil` share (docs/codegen.md,
// "Fixed point"): registered once, one spelling and one help text each.
#pragma once

#include <CLI/CLI.hpp>

namespace quell::cli {

// --fixed-point, --headroom and --input-range into the fields of the same names of `o`
// (std::string fixed_point, double headroom, std::vector<double> input_range).
template <class Options>
void add_fixed_point_options(CLI::App& c, Options& o) {
  c.add_option("--fixed-point", o.fixed_point,
               "q15 or q31: integer code instead of float32, states scaled by their l1 "
               "(peak-gain) bounds");
  c.add_option("--headroom", o.headroom,
               "factor >= 1 on the fixed-point state and command bounds (default 1)");
  c.add_option("--input-range", o.input_range,
               "|y| limits of the fixed-point scaling, one per measurement or one for all "
               "(default 1)");
}

}  // namespace quell::cli
