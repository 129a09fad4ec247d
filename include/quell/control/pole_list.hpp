// The closed-loop poles of a pole placement written as text, the value of `--poles` of quell place
// (docs/cli.md): real and complex numbers in the rectangular form a + bi (ISO 80000-2, item
// 2-15.4).
//
//   const quell::ComplexVector poles = quell::parse_pole_list("-1,-2,-0.5+3i,-0.5-3i");
#pragma once

#include <string_view>

#include "quell/linalg/types.hpp"

namespace quell {

// Parses comma-separated poles, each "a", "a+bi", "a-bi" or "bi" (j also for i; a and b decimal
// numbers with an optional exponent, "i" alone for 1i, spaces around an entry allowed), in the
// order given. The count and the conjugate pairs are place's to check. Throws InvalidArgument
// "--poles: 'ENTRY' is not a number or a complex number (expected a, a+bi, a-bi or bi, e.g.
// -0.5+3i)" for an entry of another form (an empty one included), "--poles: 'ENTRY' is not
// finite" for inf or nan, and "--poles: not UTF-8 text" for bytes that are not.
ComplexVector parse_pole_list(std::string_view text);

}  // namespace quell
