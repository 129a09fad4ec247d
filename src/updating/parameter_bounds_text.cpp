// The text PATH[LOWER:UPPER] of a parameter of FE model updating (`quell update --parameters`;
// Friswell and Mottershead 1995, ch. 7): the structure parameter and the bounds of its fit.
#include "quell/updating/parameter_bounds_text.hpp"

#include <charconv>

#include "quell/base/error.hpp"
#include "quell/base/utf8.hpp"
#include "quell/fem/structure_parameter.hpp"

namespace quell {
namespace {

double bound_number(std::string_view text, std::string_view item) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  require(error == std::errc() && end == text.data() + text.size() && !text.empty(),
          "--parameters: '{}': the bound '{}' is not a number", item, text);
  return value;
}

}  // namespace

ParameterBounds parse_parameter_bounds(const fem::Structure& s, std::string_view item) {
  require(is_valid_utf8(item), "--parameters: '{}' is not UTF-8 text", valid_utf8(item));
  const std::size_t open = item.rfind('[');
  const std::size_t colon = item.rfind(':');
  require(open != std::string_view::npos && !item.empty() && item.back() == ']' &&
              colon != std::string_view::npos && colon > open,
          "--parameters: expected PATH[LOWER:UPPER] (e.g. materials.steel.E[1e11:3e11]), got '{}'",
          item);
  return {fem::parse_structure_parameter(s, item.substr(0, open)),
          bound_number(item.substr(open + 1, colon - open - 1), item),
          bound_number(item.substr(colon + 1, item.size() - colon - 2), item)};
}

}  // namespace quell
