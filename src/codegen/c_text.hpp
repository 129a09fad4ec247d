// C source text shared by the emitters (c99_emitter.cpp, fixed_point_emitter.cpp,
// teensy_sketch.cpp): exact float
// literals, identifiers, initializers.
#pragma once

#include <string>
#include <string_view>

#include "quell/codegen/c99_emitter.hpp"
#include "quell/linalg/types.hpp"

namespace quell::codegen::detail {

// A float literal that reads back as the float nearest to `value` ("%.9g" is exact for float,
// IEEE 754-2008 §5.12.2). Throws InvalidArgument naming `what` when |value| overflows float.
std::string float_literal(double value, std::string_view what);

// A double literal that reads back as `value` ("%.17g" round-trips a binary64).
std::string double_literal(double value);

// "{a, b, ...}" (as_rows = false, M's entries row by row) or "{\n  {...},\n  {...}\n}", of
// float literals (or double literals for `in_double`).
std::string initializer(const Matrix& M, std::string_view what, bool as_rows,
                        bool in_double = false);

// Letters, digits and '_', not starting with a digit.
bool is_identifier(std::string_view name);

std::string upper(std::string_view text);

// The checks every emitter makes (EMITTER names it in the message): a discrete realization, a
// prefix that is a C identifier, a saturation with one finite entry > 0 per command.
void check_c99_options(const ControllerRealization& r, const C99Options& o,
                       std::string_view emitter);

}  // namespace quell::codegen::detail
