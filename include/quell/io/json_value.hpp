// Numeric results as JSON values (nlohmann::json), for the CLI's --json output and JSON files:
// matrices as nested row arrays, non-finite numbers as the strings "inf", "-inf", "nan".
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "quell/linalg/types.hpp"

namespace quell {

// A finite value as a JSON number (printed to read back as the same double), +inf, -inf and
// NaN as the strings "inf", "-inf", "nan".
nlohmann::json json_number(double value);
// json_number of the value, or null when there is none (a figure that could not be computed).
nlohmann::json json_number(const std::optional<double>& value);
nlohmann::json json_matrix(const Matrix& M);          // [[row 1], [row 2], ...]
nlohmann::json json_vector(const Vector& v);          // [v1, v2, ...]
nlohmann::json json_complex(const ComplexVector& v);  // [[re, im], ...]

}  // namespace quell
