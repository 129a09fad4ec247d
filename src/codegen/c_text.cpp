// C source text for the emitters: "%.9g" float literals (9 significant digits identify a
// binary32 uniquely, IEEE 754-2008 §5.12.2; 17 a binary64), identifiers, initializers.
#include "codegen/c_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "quell/base/error.hpp"

namespace quell::codegen::detail {

std::string float_literal(double value, std::string_view what) {
  require(std::abs(value) <= double(std::numeric_limits<float>::max()),
          "C code: coefficient {} = {} overflows float32", what, value);
  std::string text = fmt::format("{:.9g}", double(float(value)));
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text + "f";
}

std::string double_literal(double value) {
  std::string text = fmt::format("{:.17g}", value);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string upper(std::string_view text) {
  std::string result(text);
  for (char& c : result) c = char(std::toupper(static_cast<unsigned char>(c)));
  return result;
}

bool is_identifier(std::string_view name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

std::string initializer(const Matrix& M, std::string_view what, bool as_rows, bool in_double) {
  std::string text = "{";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    if (as_rows) text += i ? ",\n  {" : "\n  {";
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      if (j) text += ", ";
      text += in_double ? double_literal(M(i, j))
                        : float_literal(M(i, j), fmt::format("{}({},{})", what, i, j));
    }
    if (as_rows) text += "}";
  }
  return text + (as_rows ? "\n}" : "}");
}

void check_c99_options(const ControllerRealization& r, const C99Options& o,
                       std::string_view emitter) {
  require(r.controller.is_discrete(), "{}: the realization must be discrete", emitter);
  require(is_identifier(o.prefix),
          "{}: prefix '{}' is not a C identifier (letters, digits, '_', not starting with "
          "a digit)",
          emitter, o.prefix);
  if (!o.saturation) return;
  const Vector& s = *o.saturation;
  require(s.size() == r.controller.ny(),
          "{}: saturation has {} entries, expected one per command ({})", emitter, s.size(),
          r.controller.ny());
  for (Eigen::Index i = 0; i < s.size(); ++i)
    require(std::isfinite(s[i]) && s[i] > 0.0,
            "{}: saturation[{}] must be finite and > 0, found {}", emitter, i, s[i]);
}

}  // namespace quell::codegen::detail
