// Reading YAML input files with yaml-cpp, failures as "FILE:LINE:COLUMN: FIELD: message"
// (yaml-cpp's Mark gives line and column).
#include "quell/yaml/yaml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/base/utf8.hpp"
#include "quell/yaml/nearest_name.hpp"

namespace quell {

SourceLocation source_location(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

void YamlReader::fail(SourceLocation where, std::string_view field,
                      std::string_view message) const {
  // The field and the message echo the file's bytes, which need not be UTF-8.
  throw FileError(
      valid_utf8(fmt::format("{}:{}:{}: {}: {}", file_, where.line, where.column, field, message)));
}

void YamlReader::fail(const YAML::Node& n, std::string_view field, std::string_view message) const {
  fail(source_location(n), field, message);
}

std::string YamlReader::scalar(const YAML::Node& n, std::string_view field) const {
  if (!n.IsDefined() || n.IsNull()) fail(n, field, "missing value");
  if (!n.IsScalar()) fail(n, field, "expected a single value");
  return n.Scalar();
}

double YamlReader::number(const YAML::Node& n, std::string_view field) const {
  const std::string text = scalar(n, field);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    fail(n, field, fmt::format("expected a finite number, found '{}'", text));
  return value;
}

double YamlReader::positive(const YAML::Node& n, std::string_view field) const {
  const double value = number(n, field);
  if (!(value > 0.0)) fail(n, field, fmt::format("must be > 0, found {}", value));
  return value;
}

double YamlReader::non_negative(const YAML::Node& n, std::string_view field) const {
  const double value = number(n, field);
  if (!(value >= 0.0)) fail(n, field, fmt::format("must be >= 0, found {}", value));
  return value;
}

int YamlReader::count(const YAML::Node& n, std::string_view field) const {
  const double value = number(n, field);
  if (value != std::floor(value) || value < 1.0 || value > 1e7)
    fail(n, field, fmt::format("expected a whole number >= 1, found {}", scalar(n, field)));
  return int(value);
}

int YamlReader::integer(const YAML::Node& n, std::string_view field, int low, int high) const {
  const double value = number(n, field);
  if (value != std::floor(value) || value < low || value > high)
    fail(n, field, fmt::format("expected a whole number in {}..{}, found {}", low, high, value));
  return int(value);
}

bool YamlReader::boolean(const YAML::Node& n, std::string_view field) const {
  const std::string text = scalar(n, field);
  if (text == "true") return true;
  if (text == "false") return false;
  fail(n, field, fmt::format("expected true or false, found '{}'", text));
}

Eigen::Vector3d YamlReader::vector(const YAML::Node& n, std::string_view field,
                                   std::size_t size) const {
  if (!n.IsSequence() || n.size() != size)
    fail(n, field, fmt::format("expected a list of {} numbers", size));
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < size; ++i) v[Eigen::Index(i)] = number(n[i], field);
  return v;
}

std::vector<double> YamlReader::numbers(const YAML::Node& n, std::string_view field) const {
  if (!n.IsSequence() || n.size() == 0) fail(n, field, "expected a list of numbers");
  std::vector<double> values;
  for (std::size_t i = 0; i < n.size(); ++i) values.push_back(number(n[i], field));
  return values;
}

Eigen::VectorXd YamlReader::axis(const YAML::Node& n, std::string_view field) const {
  const std::vector<double> values = numbers(n, field);
  if (values.size() < 2)
    fail(n, field, fmt::format("expected at least 2 values, found {}", values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string entry = fmt::format("{}[{}]", field, i);
    if (!(values[i] > 0.0)) fail(n[i], entry, fmt::format("must be > 0, found {}", values[i]));
    if (i > 0 && !(values[i] > values[i - 1]))
      fail(
          n[i], entry,
          fmt::format("the axis must increase: expected > {}, found {}", values[i - 1], values[i]));
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), Eigen::Index(values.size()));
}

void YamlReader::only_keys(const YAML::Node& n, std::string_view field,
                           const std::vector<std::string>& keys) const {
  if (!n.IsMap()) fail(n, field, "expected a map of key: value");
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      fail(kv.first, field.empty() ? key : fmt::format("{}.{}", field, key),
           fmt::format("unknown key{}", suggestion(key, keys)));
  }
}

YAML::Node YamlReader::required(const YAML::Node& n, const char* key,
                                std::string_view field) const {
  // yaml-cpp's operator[] on a scalar throws YAML::BadSubscript (a case whose `controller:` was a
  // line of text, fuzz/regressions/case).
  if (n.IsScalar())
    fail(n, field, fmt::format("expected a map with the key '{}', found a scalar", key));
  const YAML::Node value = n[key];
  if (!value) fail(n, field, fmt::format("missing key '{}'", key));
  return value;
}

// The offset of the first byte of `text` that does not start a well-formed UTF-8 sequence,
// text.size() when there is none.
std::size_t first_invalid_utf8(std::string_view text) {
  std::size_t offset = 0;
  while (offset < text.size()) {
    const std::size_t length = utf8_sequence_length(text.substr(offset));
    if (length == 0) return offset;
    offset += length;
  }
  return offset;
}

YAML::Node parse_yaml(std::string_view text, const YamlReader& reader) {
  // A YAML stream is Unicode text (YAML 1.2.2, §5.2; quell reads UTF-8): refused here at its first
  // bad byte, every name the readers and the checks behind them echo is UTF-8 (a sensor chain's
  // node '\xC0', fuzz/regressions/sensor).
  if (const std::size_t bad = first_invalid_utf8(text); bad < text.size()) {
    const std::string_view before = text.substr(0, bad);
    const std::size_t line_start = before.rfind('\n') + 1;  // npos + 1 = 0
    reader.fail(
        {int(std::count(before.begin(), before.end(), '\n')) + 1, int(bad - line_start) + 1},
        "yaml",
        fmt::format("byte 0x{:02X} is not UTF-8 text", static_cast<unsigned char>(text[bad])));
  }
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    reader.fail(SourceLocation{e.mark.line + 1, e.mark.column + 1}, "yaml", e.msg);
  }
}

}  // namespace quell
