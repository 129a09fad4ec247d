// The model orders of subspace identification written as text: `--order` of quell ident (a number
// of states or auto, n4sid.hpp) and `--orders` of quell modes (the range of a stabilization
// diagram, stabilization_diagram.hpp; Peeters & De Roeck 2001, §4.3), docs/cli.md.
//
//   const Eigen::Index n = quell::parse_model_order("auto");              // 0: N4sidOptions's auto
//   const quell::ModelOrderRange r = quell::parse_model_order_range("2:30");  // 2..30
#pragma once

#include <Eigen/Core>
#include <string_view>

namespace quell {

// The orders min..max of a stabilization diagram, 1 <= min < max.
struct ModelOrderRange {
  Eigen::Index min = 0;
  Eigen::Index max = 0;
};

// A positive whole number of states, or "auto" (returned as 0, N4sidOptions::order's automatic
// order). Throws InvalidArgument "--order: expected a positive number of states or auto, got
// 'TEXT'" otherwise (a sign, spaces, a fraction, zero or a number beyond Eigen::Index included),
// "--order: not UTF-8 text" for bytes that are not.
Eigen::Index parse_model_order(std::string_view text);

// "MIN:MAX", whole numbers with 1 <= MIN < MAX. Throws InvalidArgument "--orders: expected MIN:MAX
// with 1 <= MIN < MAX, got 'TEXT'" otherwise, "--orders: not UTF-8 text" for bytes that are not.
ModelOrderRange parse_model_order_range(std::string_view text);

}  // namespace quell
