// The CSV export of a sweep's records (RFC 4180: comma separated, CRLF not required, a field
// holding a comma, quote or line break quoted with its quotes doubled).
#include "quell/sweep/csv_export.hpp"

#include <algorithm>
#include <array>
#include <charconv>

#include "quell/base/error.hpp"

namespace quell::sweep {
namespace {

void append_number(std::string& out, double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), result.ptr);
}

void append_field(std::string& out, std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
    out += text;
    return;
  }
  out += '"';
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

}  // namespace

bool exported_before(const PointRecord& a, const PointRecord& b) {
  return a.swept != b.swept ? a.swept < b.swept : a.point < b.point;
}

std::string csv_table(const std::vector<std::string>& variables, std::vector<PointRecord> records) {
  for (const PointRecord& r : records)
    require(r.swept.size() == variables.size(), "point {}: {} swept values for {} variables",
            r.point, r.swept.size(), variables.size());
  std::sort(records.begin(), records.end(), exported_before);
  std::array<std::size_t, kArrayColumns.size()> lengths{};
  std::size_t kinds = 0;
  for (const PointRecord& r : records) {
    for (std::size_t a = 0; a < lengths.size(); ++a)
      lengths[a] = std::max(lengths[a], r.arrays[a].size());
    kinds = std::max(kinds, r.tracked_kinds.size());
  }

  std::string out;
  std::vector<std::string> header(variables);
  for (const std::string_view name : kScalarColumns) header.emplace_back(name);
  for (std::size_t a = 0; a < lengths.size(); ++a)
    for (std::size_t i = 1; i <= lengths[a]; ++i)
      header.push_back(std::string(kArrayColumns[a]) + "[" + std::to_string(i) + "]");
  for (std::size_t i = 1; i <= kinds; ++i)
    header.push_back("tracked_kinds[" + std::to_string(i) + "]");
  header.emplace_back("error");
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (c > 0) out += ',';
    append_field(out, header[c]);
  }
  out += '\n';
  for (const PointRecord& r : records) {
    for (std::size_t j = 0; j < r.swept.size(); ++j) {
      if (j > 0) out += ',';
      append_number(out, r.swept[j]);
    }
    for (const auto& scalar : r.scalars) {
      out += ',';
      if (scalar) append_number(out, *scalar);
    }
    for (std::size_t a = 0; a < lengths.size(); ++a)
      for (std::size_t i = 0; i < lengths[a]; ++i) {
        out += ',';
        if (i < r.arrays[a].size()) append_number(out, r.arrays[a][i]);
      }
    for (std::size_t i = 0; i < kinds; ++i) {
      out += ',';
      if (i < r.tracked_kinds.size()) append_field(out, r.tracked_kinds[i]);
    }
    out += ',';
    append_field(out, r.error);
    out += '\n';
  }
  return out;
}

}  // namespace quell::sweep
