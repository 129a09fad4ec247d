// The text of a mixed-sensitivity weight (quell augw/mixsyn --ws, --wu, --wt): a gain or the three
// parameters of MATLAB makeweight (Skogestad & Postlethwaite, "Multivariable Feedback Control",
// 2nd ed., eq. 2.105), the numbers read by std::from_chars.
#include "quell/control/weight_text.hpp"

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/base/text.hpp"
#include "quell/base/utf8.hpp"
#include "quell/control/makeweight.hpp"

namespace quell {
namespace {

// The number that is all of `item` (a leading '+' allowed), or throws.
double weight_number(std::string_view field, std::string_view text, std::string_view item) {
  if (item.starts_with('+') && !item.substr(1).starts_with('-')) item.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
  require(!item.empty() && error == std::errc() && end == item.data() + item.size(),
          "{}: expected a gain or \"dc,wc,hf\" (makeweight), got '{}'", field, text);
  require(std::isfinite(value), "{}: '{}' is not finite", field, item);
  return value;
}

}  // namespace

StateSpace parse_weight(std::string_view field, std::string_view text) {
  require(is_valid_utf8(text), "{}: not UTF-8 text", field);
  std::vector<double> values;
  for (const std::string_view item : text::split(text, ','))
    values.push_back(weight_number(field, text, text::trimmed(item)));
  require(values.size() == 1 || values.size() == 3,
          "{}: expected 1 value (a gain) or 3 (dc,wc,hf), got {} in '{}'", field, values.size(),
          text);
  if (values.size() == 1) return weight_gain(values[0]);
  try {
    return makeweight(values[0], values[1], values[2]);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(fmt::format("{} '{}': {}", field, text, e.what()));
  }
}

}  // namespace quell
