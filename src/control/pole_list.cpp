// The text of a list of poles (quell place --poles): complex numbers in rectangular form, a + bi
// (ISO 80000-2:2019, item 2-15.4), the real and imaginary parts read by std::from_chars.
#include "quell/control/pole_list.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/base/text.hpp"
#include "quell/base/utf8.hpp"

namespace quell {
namespace {

// A whole decimal number with an optional sign; a sign alone (or nothing) is ±1 where
// `unit_allowed`, as the "-" of "-i".
std::optional<double> parse_real(std::string_view text, bool unit_allowed) {
  if (unit_allowed && (text.empty() || text == "+")) return 1.0;
  if (unit_allowed && text == "-") return -1.0;
  if (text.starts_with('+')) {  // std::from_chars takes a '-' only
    text.remove_prefix(1);
    if (text.starts_with('-')) return std::nullopt;
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// The sign that starts the imaginary part of `body` (the entry without its i), not an exponent's;
// body.size() when there is none (a pure imaginary number).
std::size_t imaginary_start(std::string_view body) {
  for (std::size_t k = body.size(); k-- > 1;)
    if ((body[k] == '+' || body[k] == '-') && body[k - 1] != 'e' && body[k - 1] != 'E') return k;
  return body.size();
}

std::optional<Complex> parse_complex(std::string_view entry) {
  if (entry.empty()) return std::nullopt;
  if (entry.back() != 'i' && entry.back() != 'j') {
    const std::optional<double> re = parse_real(entry, false);
    if (!re) return std::nullopt;
    return Complex(*re, 0.0);
  }
  const std::string_view body = entry.substr(0, entry.size() - 1);
  const std::size_t split = imaginary_start(body);
  const std::optional<double> re =
      split == body.size() ? std::optional<double>(0.0) : parse_real(body.substr(0, split), false);
  const std::optional<double> im = parse_real(body.substr(split == body.size() ? 0 : split), true);
  if (!re || !im) return std::nullopt;
  return Complex(*re, *im);
}

}  // namespace

ComplexVector parse_pole_list(std::string_view text) {
  require(is_valid_utf8(text), "--poles: not UTF-8 text");
  std::vector<Complex> poles;
  for (const std::string_view item : text::split(text, ',')) {
    const std::string_view entry = text::trimmed(item);
    const std::optional<Complex> pole = parse_complex(entry);
    require(pole.has_value(),
            "--poles: '{}' is not a number or a complex number (expected a, a+bi, a-bi or bi, "
            "e.g. -0.5+3i)",
            entry);
    require(std::isfinite(pole->real()) && std::isfinite(pole->imag()),
            "--poles: '{}' is not finite", entry);
    poles.push_back(*pole);
  }
  return Eigen::Map<const ComplexVector>(poles.data(), Eigen::Index(poles.size()));
}

}  // namespace quell
