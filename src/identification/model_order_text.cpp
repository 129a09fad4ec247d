// The text of the model orders of quell ident (--order N|auto) and quell modes (--orders MIN:MAX,
// a stabilization diagram's range; Peeters & De Roeck, "Stochastic system identification for
// operational modal analysis: a review", J. Dyn. Sys. Meas. Control 123, 2001, §4.3).
#include "quell/identification/model_order_text.hpp"

#include <charconv>

#include "quell/base/error.hpp"
#include "quell/base/utf8.hpp"

namespace quell {
namespace {

// The positive whole number that is all of `text`, else 0.
Eigen::Index positive_integer(std::string_view text) {
  Eigen::Index value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && value >= 1 ? value : 0;
}

}  // namespace

Eigen::Index parse_model_order(std::string_view text) {
  require(is_valid_utf8(text), "--order: not UTF-8 text");
  if (text == "auto") return 0;
  const Eigen::Index order = positive_integer(text);
  require(order >= 1, "--order: expected a positive number of states or auto, got '{}'", text);
  return order;
}

ModelOrderRange parse_model_order_range(std::string_view text) {
  require(is_valid_utf8(text), "--orders: not UTF-8 text");
  const std::size_t colon = text.find(':');
  const ModelOrderRange range{
      .min = positive_integer(text.substr(0, colon)),
      .max = colon == std::string_view::npos ? 0 : positive_integer(text.substr(colon + 1))};
  require(range.min >= 1 && range.max > range.min,
          "--orders: expected MIN:MAX with 1 <= MIN < MAX, got '{}'", text);
  return range;
}

}  // namespace quell
