// Time series in CSV files (RFC 4180 without quoting): a header row `t,name1,...`, one row per
// sample. Numbers are parsed with fast_float (Lemire, "Number Parsing at a Gigabyte per
// Second", Softw. Pract. Exper. 51, 2021; the algorithm of libstdc++'s std::from_chars, without
// its wrapper: ~25 against ~30 ns a number here) in one pass over the memory-mapped file,
// straight into the columns, and printed with std::to_chars at precision 17 (the text of
// printf's %.17g, by Adams's Ryu printf, PLDI 2019: ~90 ns a number, {fmt} 9's "{:.17g}" ~140)
// into a buffer written chunk by chunk. Both are independent of the C locale, and 17 significant
// digits read back to the same double. A row that does not parse is parsed again field by field,
// with std::from_chars, to name the field and what is wrong with it.
#include "quell/io/csv.hpp"

#include <fast_float/fast_float.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

#include "file_content.hpp"
#include "mapped_file.hpp"
#include "quell/base/error.hpp"
#include "quell/base/text.hpp"
#include "quell/io/atomic_file.hpp"
#include "text_file.hpp"

namespace quell {
namespace {

namespace fs = std::filesystem;

using text::split;
using text::trimmed;

// The longest text of a double at 17 significant digits: "-1.2345678901234567e-308".
constexpr std::size_t kMaxNumberChars = 24;
// Rows formatted per write: 4 columns of them fill ~0.8 MB, which stays in the cache.
constexpr Eigen::Index kChunkRows = 8192;

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

const char* skip_blanks(const char* p, const char* end) {
  while (p != end && is_blank(*p)) ++p;
  return p;
}

// The number in `field` (spaces around it and one leading '+' allowed), or nullopt when it is
// not one.
std::optional<double> number(std::string_view field) {
  std::string_view text = trimmed(field);
  if (text.size() > 1 && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

// The error of a data row the fast parse rejected: the field count, else the first field that
// is not a finite number.
[[noreturn]] void throw_row_error(const fs::path& path, std::size_t line, std::string_view row,
                                  const std::vector<std::string>& names) {
  const auto fields = split(row, ',');
  require<FileError>(fields.size() == names.size(), "{}:{}: expected {} fields, got {}",
                     io::display(path), line, names.size(), fields.size());
  for (std::size_t j = 0; j < fields.size(); ++j) {
    const auto value = number(fields[j]);
    require<FileError>(value.has_value(), "{}:{}: column '{}': '{}' is not a number",
                       io::display(path), line, names[j], trimmed(fields[j]));
    require<FileError>(std::isfinite(*value), "{}:{}: column '{}': '{}' is not a finite number",
                       io::display(path), line, names[j], trimmed(fields[j]));
  }
  throw FileError(fmt::format("{}:{}: cannot parse the row", io::display(path), line));
}

std::vector<std::string> header_names(const fs::path& path, std::string_view header) {
  std::vector<std::string> names;
  for (const auto field : split(header, ',')) names.emplace_back(trimmed(field));
  require<FileError>(names[0] == "t", "{}:1: first column must be 't', got '{}'", io::display(path),
                     names[0]);
  for (std::size_t j = 1; j < names.size(); ++j)
    require<FileError>(!names[j].empty(), "{}:1: column {} has an empty name", io::display(path),
                       j + 1);
  return names;
}

// Parses the data rows [begin, end) (no trailing blank lines) into the columns: t, then values.
// Returns false at the first row that is not `columns` finite numbers separated by commas, with
// `row_begin` at that row.
bool parse_rows(const char* begin, const char* end, Vector& t, Matrix& values,
                const char*& row_begin) {
  const Eigen::Index columns = values.cols() + 1;
  const char* p = begin;
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    row_begin = p;
    for (Eigen::Index j = 0; j < columns; ++j) {
      p = skip_blanks(p, end);
      if (p != end && *p == '+') ++p;
      double value = 0.0;
      const auto [after, error] = fast_float::from_chars(p, end, value);
      if (error != std::errc() || !std::isfinite(value)) return false;
      p = skip_blanks(after, end);
      const char separator = j + 1 < columns ? ',' : '\n';
      if (p != end && *p != separator) return false;
      if (p == end && j + 1 < columns) return false;
      (j == 0 ? t(k) : values(k, j - 1)) = value;
      if (p != end) ++p;
    }
  }
  return true;
}

// Writes the CSV text of a header and columns of numbers, 17 significant digits, to `path`. The
// columns come as blocks side by side, so that t and the values of a series need not be copied
// into one matrix. The rows are formatted into a buffer of kChunkRows rows that is written and
// reused, so the text is never held whole (tens of MB for 10⁶ samples, whose allocation and
// first touch would cost as much as formatting them).
void write_csv_text(const fs::path& path, const std::vector<std::string>& header,
                    const std::vector<Eigen::Map<const Matrix>>& blocks, Eigen::Index rows) {
  std::string buffer = fmt::format("{}\n", fmt::join(header, ","));
  const std::size_t row_chars = header.size() * (kMaxNumberChars + 1) + 1;
  bool header_written = false;
  Eigen::Index k = 0;
  io::write_text_file(path, [&]() -> std::string_view {
    if (!header_written) {
      header_written = true;
      return buffer;
    }
    const Eigen::Index last = std::min(rows, k + kChunkRows);
    buffer.resize(static_cast<std::size_t>(last - k) * row_chars);
    char* out = buffer.data();
    for (; k < last; ++k) {
      const char* const row = out;
      for (const auto& block : blocks)
        for (Eigen::Index j = 0; j < block.cols(); ++j) {
          out =
              std::to_chars(out, out + kMaxNumberChars, block(k, j), std::chars_format::general, 17)
                  .ptr;
          *out++ = ',';
        }
      if (out == row) ++out;
      out[-1] = '\n';  // in place of the last comma
    }
    return {buffer.data(), static_cast<std::size_t>(out - buffer.data())};
  });
}

// InvalidArgument unless every name can stand in a header row (no comma, no line break).
void require_csv_names(const fs::path& path, const std::vector<std::string>& names) {
  for (const auto& name : names)
    require(name.find_first_of(",\r\n") == std::string::npos,
            "{}: column name '{}' cannot be written to CSV (it holds a comma or a line break)",
            io::display(path), name);
}

void write_csv_atomically(const fs::path& path, const std::vector<std::string>& header,
                          const std::vector<Eigen::Map<const Matrix>>& blocks, Eigen::Index rows) {
  write_atomically(
      path, [&](const fs::path& temporary) { write_csv_text(temporary, header, blocks, rows); });
}

}  // namespace

TimeSeries read_csv(const fs::path& path) {
  const io::MappedFile file(path);
  const std::string_view text = file.bytes();
  const char* const begin = text.data();
  // Trailing blank lines (and the last line's trailing blanks) hold no data.
  const char* end = begin + text.size();
  while (end != begin && (is_blank(end[-1]) || end[-1] == '\n')) --end;
  require<FileError>(end != begin,
                     "{}: no data rows (the file is empty; expected a header 't,name1,...' and "
                     "one row per sample)",
                     io::display(path));
  const char* header_end = std::find(begin, end, '\n');
  const std::vector<std::string> names =
      header_names(path, std::string_view(begin, static_cast<std::size_t>(header_end - begin)));
  require<FileError>(header_end != end, "{}: no data rows after the header", io::display(path));
  const char* const data = header_end + 1;
  const auto samples = static_cast<Eigen::Index>(std::count(data, end, '\n')) + 1;
  Vector t(samples);
  Matrix values(samples, std::ssize(names) - 1);
  const char* row = data;
  if (!parse_rows(data, end, t, values, row)) {
    const char* row_end = std::find(row, end, '\n');
    const auto line = static_cast<std::size_t>(std::count(begin, row, '\n')) + 1;
    throw_row_error(path, line, std::string_view(row, static_cast<std::size_t>(row_end - row)),
                    names);
  }
  try {
    return TimeSeries(std::move(t), std::move(values),
                      std::vector<std::string>(names.begin() + 1, names.end()));
  } catch (const InvalidArgument& error) {
    throw FileError(
        fmt::format("{}: {} (sample k is on line k + 1)", io::display(path), error.what()));
  }
}

void write_csv(const fs::path& path, const std::vector<std::string>& header,
               const Matrix& columns) {
  require(std::ssize(header) == columns.cols(), "{}: {} column names for {} columns",
          io::display(path), header.size(), columns.cols());
  require_csv_names(path, header);
  const Eigen::Map<const Matrix> all(columns.data(), columns.rows(), columns.cols());
  write_csv_atomically(path, header, {all}, columns.rows());
}

void write_csv(const fs::path& path, const TimeSeries& series) {
  require_csv_names(path, series.names());
  std::vector<std::string> header{"t"};
  header.insert(header.end(), series.names().begin(), series.names().end());
  const Eigen::Index rows = series.samples();
  write_csv_atomically(path, header,
                       {Eigen::Map<const Matrix>(series.t().data(), rows, 1),
                        Eigen::Map<const Matrix>(series.values().data(), rows, series.channels())},
                       rows);
}

}  // namespace quell
