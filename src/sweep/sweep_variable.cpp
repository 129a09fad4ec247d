// PATH=LIST of `quell sweep --over` (docs/sweep.md). The range a:step:b follows MATLAB's colon
// operator (MATLAB documentation, "colon, :"): n = floor((b − a)/step) + 1 values a + k·step, the
// floor taken with a relative slack so that 0:0.1:0.3 ends at (about) 0.3 as written.
#include "quell/sweep/sweep_variable.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "quell/base/error.hpp"
#include "quell/base/text.hpp"
#include "quell/base/utf8.hpp"

namespace quell::sweep {
namespace {

// (b − a)/step within this of a whole number counts as that number: the rounding of a decimal
// step (0.1 is not a binary fraction) must not drop the last value written.
constexpr double kColonSlack = 1e-10;

double entry_value(std::string_view entry, std::string_view text) {
  const std::string_view trimmed = text::trimmed(entry);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(trimmed.data(), trimmed.data() + trimmed.size(), value);
  require(!trimmed.empty() && ec == std::errc() && end == trimmed.data() + trimmed.size() &&
              std::isfinite(value),
          "--over {}: '{}' is not a number", text, trimmed);
  return value;
}

std::vector<double> colon_values(std::string_view list, std::string_view text) {
  const std::vector<std::string_view> parts = text::split(list, ':');
  require(parts.size() == 3, "--over {}: a range is a:step:b, got {} fields", text, parts.size());
  const double a = entry_value(parts[0], text);
  const double step = entry_value(parts[1], text);
  const double b = entry_value(parts[2], text);
  require(step != 0.0, "--over {}: the step must not be 0", text);
  const double steps = (b - a) / step;
  require(steps > -kColonSlack, "--over {}: empty range ({} is {} {} with a step of {})", text, b,
          step > 0 ? "below" : "above", a, step);
  const double count = std::floor(steps + kColonSlack * std::max(1.0, std::abs(steps))) + 1.0;
  require(count <= double(kMaxSweepPoints), "--over {}: {} values, more than the {} allowed", text,
          count, kMaxSweepPoints);
  std::vector<double> values(static_cast<std::size_t>(count));
  for (std::size_t k = 0; k < values.size(); ++k) values[k] = a + double(k) * step;
  return values;
}

}  // namespace

SweepVariable parse_sweep_variable(std::string_view text) {
  require(is_valid_utf8(text), "--over {}: not UTF-8 text", valid_utf8(text));
  const std::size_t equals = text.find('=');
  require(equals != std::string_view::npos, "--over {}: expected PATH=LIST", text);
  SweepVariable v{.path = std::string(text::trimmed(text.substr(0, equals))),
                  .text = std::string(text)};
  require(!v.path.empty(), "--over {}: expected PATH=LIST, the PATH is empty", text);
  std::string_view list = text::trimmed(text.substr(equals + 1));
  const bool degrees = list.ends_with("deg");
  if (degrees) list.remove_suffix(3);
  require(!text::trimmed(list).empty(), "--over {}: the list of values is empty", text);
  v.range = list.find(':') != std::string_view::npos;
  if (v.range) {
    v.values = colon_values(list, text);
  } else {
    for (std::string_view entry : text::split(list, ','))
      v.values.push_back(entry_value(entry, text));
    require(v.values.size() <= kMaxSweepPoints, "--over {}: more than the {} values allowed", text,
            kMaxSweepPoints);
  }
  if (degrees)
    for (double& x : v.values) x *= std::numbers::pi / 180.0;
  const auto [low, high] = std::minmax_element(v.values.begin(), v.values.end());
  v.low = *low;
  v.high = *high;
  return v;
}

}  // namespace quell::sweep
